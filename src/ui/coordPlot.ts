/**
 * The coordinate-functions panel (the lecture's "separate into coordinate functions" step):
 * x(t) and y(t) over t ∈ [0, 1], stacked, each with its end values (p0's and p1's colours) and its
 * end slopes x′0, x′1 (p′0's and p′1's colours), and the current t. Redrawn when the state changes.
 */
import { curvePoint, type Geometry, type Mat4 } from '../math/hermite';
import { vec2 } from '../math/vec';
import { formatNumber } from '../model/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../model/palette';
import { basisFor, sceneSegment, sceneT } from '../model/scene';
import type { AppState, Store } from '../model/store';
import {
  attachScrub,
  createSurface,
  drawLabel,
  drawLegend,
  drawTLine,
  type LegendItem,
  type PlotLabel,
  type PlotRect,
  type PlotStyle,
  readPlotStyle,
  tToX,
} from './plotCanvas';

// 40 chords: on a ~300 px plot the chord error of a cubic is < 0.1 px.
const SAMPLES = 40;
const SLOPE_LEN_PX = 30;

/** The coordinate-functions plot. */
export interface CoordPlot {
  update(state: AppState): void;
  /** The labels drawn by the last update (CSS px in the canvas). */
  readonly labels: readonly PlotLabel[];
  readonly style: PlotStyle;
}

const p = vec2();
const xs = new Float64Array(SAMPLES + 1);
const ys = new Float64Array(SAMPLES + 1);

// Reused legend entries (the texts change with the numbers; the objects do not).
const items: LegendItem[] = [0, 1, 2, 3].map(() => ({ text: '', color: '' }));
const linearItems = items.slice(0, 2);

function legendItems(g: Geometry, axis: 0 | 1, n: string, linear: boolean): LegendItem[] {
  const keys = ['p0', 'p1', 'dp0', 'dp1'] as const;
  const names = [`${n}₀`, `${n}₁`, `${n}′₀`, `${n}′₁`];
  for (let i = 0; i < 4; i++) {
    const it = items[i];
    const key = keys[i];
    if (!it || !key) continue;
    it.text = `${names[i]} = ${formatNumber(g[key][axis])}`;
    it.color = ENTRY_COLOR[key];
  }
  return linear ? linearItems : items;
}

/** Create the plot on `canvas`; dragging on it scrubs t. */
export function createCoordPlot(canvas: HTMLCanvasElement, store: Store, invalidate: () => void = () => {}): CoordPlot {
  const surface = createSurface(canvas, invalidate);
  let outer: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  attachScrub(canvas, store, () => outer);
  const labels: PlotLabel[] = [];
  let k = 0; // labels written this update
  // read from CSS on resize only (getComputedStyle forces style)
  let style: PlotStyle = { font: '13px sans-serif', fontPx: 13, lineH: 17, stroke: 1 };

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
    c.lineWidth = style.stroke;
    c.strokeRect(r.left + 0.5, r.top + 0.5, r.width, r.height);
    if (lo < 0 && hi > 0) {
      c.strokeStyle = CANVAS_COLOR.axis;
      c.beginPath();
      c.moveTo(r.left, y(0));
      c.lineTo(r.left + r.width, y(0));
      c.stroke();
    }
    c.strokeStyle = CANVAS_COLOR.curve;
    c.lineWidth = 2.5 * style.stroke;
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
        const ux = (dx / len) * SLOPE_LEN_PX * style.stroke;
        const uy = (dy / len) * SLOPE_LEN_PX * style.stroke;
        const x0 = tToX(r, end);
        const y0 = y(samples[end * SAMPLES] ?? 0);
        c.strokeStyle = ENTRY_COLOR[key];
        c.lineWidth = 3 * style.stroke;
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
      c.arc(tToX(r, end), y(samples[end * SAMPLES] ?? 0), 4 + style.stroke, 0, Math.PI * 2);
      c.fill();
    }
    // current t
    curvePoint(g, t, m, p);
    const xt = drawTLine(c, r, t, style.stroke);
    c.fillStyle = CANVAS_COLOR.point;
    c.beginPath();
    c.arc(xt, y(p[axis]), 3.5 + style.stroke, 0, Math.PI * 2);
    c.fill();
    // the name in the left margin, beside the plot
    c.fillStyle = '#333';
    k = drawLabel(c, style, labels, k, `${axis === 0 ? 'x' : 'y'}(t)`, 4, r.top + (r.height - style.lineH) / 2);
  };

  let lastScene: AppState['scene'] | null = null;
  return {
    update(state) {
      const resized = surface.sync();
      if (!resized && state.scene === lastScene) return;
      lastScene = state.scene;
      const { ctx, dpr, cssWidth: w, cssHeight: hgt } = surface;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, w, hgt);
      if (resized) style = readPlotStyle(canvas);
      ctx.font = style.font;
      const left = Math.ceil(ctx.measureText('y(t)').width) + 10;
      const g = sceneSegment(state.scene);
      const m = basisFor(state.scene.mode);
      const linear = state.scene.mode === 'linear';
      for (let j = 0; j <= SAMPLES; j++) {
        curvePoint(g, j / SAMPLES, m, p);
        xs[j] = p[0];
        ys[j] = p[1];
      }
      // Each coordinate: a legend of its end values (and end slopes) above its plot, so no label
      // sits on a curve and none overlaps another, whatever the panel's size.
      const width = Math.max(10, w - left - 6);
      outer = { left, top: 2, width, height: hgt - 4 };
      k = 0;
      let y = 2;
      for (const axis of [0, 1] as const) {
        const n = axis === 0 ? 'x' : 'y';
        const items = legendItems(g, axis, n, linear);
        const legend = drawLegend(ctx, style, labels, k, items, left, y, width);
        k = legend.index;
        const ph = Math.max(10, (hgt - 2 - 8) / 2 - legend.height - 2);
        drawOne({ left, top: y + legend.height + 1, width, height: ph }, g, m, axis, sceneT(state.scene), linear);
        y += legend.height + 1 + ph + 8;
      }
      labels.length = k;
    },
    labels,
    get style() {
      return style;
    },
  };
}
