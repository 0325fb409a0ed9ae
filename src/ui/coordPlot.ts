/**
 * The coordinate-functions panel (the lecture's "separate into coordinate functions" step):
 * x(t) and y(t) over t ∈ [0, 1], stacked, each with its end values (p0's and p1's colours) and its
 * end slopes x′0, x′1 (p′0's and p′1's colours), and the current t. Redrawn when the state changes.
 */
import { curvePoint, type Geometry, type Mat4 } from '../math/hermite';
import { vec2 } from '../math/vec';
import { formatNumber } from '../model/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../model/palette';
import { basisFor } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { attachScrub, createSurface, drawTLine, type PlotRect, plotFont, tToX } from './plotCanvas';

// 40 chords: on a ~300 px plot the chord error of a cubic is < 0.1 px.
const SAMPLES = 40;
const SLOPE_LEN_PX = 30;

/** The coordinate-functions plot. */
export interface CoordPlot {
  update(state: AppState): void;
}

const p = vec2();
const xs = new Float64Array(SAMPLES + 1);
const ys = new Float64Array(SAMPLES + 1);

/** Create the plot on `canvas`; dragging on it scrubs t. */
export function createCoordPlot(canvas: HTMLCanvasElement, store: Store, invalidate: () => void = () => {}): CoordPlot {
  const surface = createSurface(canvas, invalidate);
  let outer: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  attachScrub(canvas, store, () => outer);

  const drawOne = (r: PlotRect, g: Geometry, m: Mat4, axis: 0 | 1, t: number, linear: boolean) => {
    const c = surface.ctx;
    const samples = axis === 0 ? xs : ys;
    let lo = Number.POSITIVE_INFINITY;
    let hi = Number.NEGATIVE_INFINITY;
    for (let k = 0; k <= SAMPLES; k++) {
      const v = samples[k] ?? 0;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    const pad = Math.max((hi - lo) * 0.12, 0.1);
    lo -= pad;
    hi += pad;
    const y = (v: number) => r.top + ((hi - v) / (hi - lo)) * r.height;
    c.strokeStyle = CANVAS_COLOR.gridMajor;
    c.lineWidth = 1;
    c.strokeRect(r.left + 0.5, r.top + 0.5, r.width, r.height);
    if (lo < 0 && hi > 0) {
      c.strokeStyle = CANVAS_COLOR.axis;
      c.beginPath();
      c.moveTo(r.left, y(0));
      c.lineTo(r.left + r.width, y(0));
      c.stroke();
    }
    c.strokeStyle = CANVAS_COLOR.curve;
    c.lineWidth = 2.5;
    c.beginPath();
    for (let k = 0; k <= SAMPLES; k++) {
      const px = tToX(r, k / SAMPLES);
      const py = y(samples[k] ?? 0);
      if (k === 0) c.moveTo(px, py);
      else c.lineTo(px, py);
    }
    c.stroke();
    // End slopes x′0 and x′1 as short segments of fixed pixel length.
    if (!linear) {
      const sx = r.width;
      const sy = r.height / (hi - lo);
      for (const [end, key] of [
        [0, 'dp0'],
        [1, 'dp1'],
      ] as const) {
        const slope = g[key][axis];
        const dx = sx;
        const dy = -slope * sy;
        const len = Math.hypot(dx, dy) || 1;
        const ux = (dx / len) * SLOPE_LEN_PX;
        const uy = (dy / len) * SLOPE_LEN_PX;
        const x0 = tToX(r, end);
        const y0 = y(samples[end * SAMPLES] ?? 0);
        c.strokeStyle = ENTRY_COLOR[key];
        c.lineWidth = 3;
        c.beginPath();
        c.moveTo(x0 - (end === 1 ? ux : 0), y0 - (end === 1 ? uy : 0));
        c.lineTo(x0 + (end === 0 ? ux : 0), y0 + (end === 0 ? uy : 0));
        c.stroke();
      }
    }
    for (const [end, key] of [
      [0, 'p0'],
      [1, 'p1'],
    ] as const) {
      c.fillStyle = ENTRY_COLOR[key];
      c.beginPath();
      c.arc(tToX(r, end), y(samples[end * SAMPLES] ?? 0), 5, 0, Math.PI * 2);
      c.fill();
    }
    // current t
    curvePoint(g, t, m, p);
    const xt = drawTLine(c, r, t);
    c.fillStyle = CANVAS_COLOR.point;
    c.beginPath();
    c.arc(xt, y(p[axis]), 4.5, 0, Math.PI * 2);
    c.fill();
    // labels
    const name = axis === 0 ? 'x' : 'y';
    c.fillStyle = '#333';
    c.textBaseline = 'top';
    c.textAlign = 'left';
    c.fillText(`${name}(t)`, 4, r.top + 2);
    c.fillStyle = ENTRY_COLOR.p0;
    c.fillText(`${name}₀ = ${formatNumber(g.p0[axis])}`, r.left + 6, r.top + 2);
    c.textAlign = 'right';
    c.fillStyle = ENTRY_COLOR.p1;
    c.fillText(`${name}₁ = ${formatNumber(g.p1[axis])}`, r.left + r.width - 6, r.top + r.height - 18);
    if (!linear) {
      c.textBaseline = 'bottom';
      c.fillStyle = ENTRY_COLOR.dp0;
      c.textAlign = 'left';
      c.fillText(`${name}′₀ = ${formatNumber(g.dp0[axis])}`, r.left + 6, r.top + r.height - 2);
      c.fillStyle = ENTRY_COLOR.dp1;
      c.textAlign = 'right';
      c.textBaseline = 'top';
      c.fillText(`${name}′₁ = ${formatNumber(g.dp1[axis])}`, r.left + r.width - 6, r.top + 2);
    }
  };

  let lastScene: AppState['scene'] | null = null;
  let font = '12px sans-serif'; // read from CSS on resize only (getComputedStyle forces style)
  return {
    update(state) {
      const resized = surface.sync();
      if (!resized && state.scene === lastScene) return;
      lastScene = state.scene;
      const { ctx, dpr, cssWidth: w, cssHeight: hgt } = surface;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, w, hgt);
      if (resized) font = plotFont(canvas, 0.8);
      ctx.font = font;
      const left = 44;
      const gap = 8;
      const ph = (hgt - gap - 6) / 2;
      outer = { left, top: 2, width: Math.max(10, w - left - 6), height: hgt - 4 };
      const top: PlotRect = { left, top: 2, width: outer.width, height: ph };
      const bottom: PlotRect = { left, top: 2 + ph + gap, width: outer.width, height: ph };
      const m = basisFor(state.scene.mode);
      const linear = state.scene.mode === 'linear';
      for (let k = 0; k <= SAMPLES; k++) {
        curvePoint(state.scene.geometry, k / SAMPLES, m, p);
        xs[k] = p[0];
        ys[k] = p[1];
      }
      drawOne(top, state.scene.geometry, m, 0, state.scene.t, linear);
      drawOne(bottom, state.scene.geometry, m, 1, state.scene.t, linear);
    },
  };
}
