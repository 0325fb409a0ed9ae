/**
 * The basis panel: H0..H3 over t ∈ [0, 1] (or 1 − t and t in linear mode), each in its geometry
 * entry's colour, with the current t, dots at Hᵢ(t) and their values. Curves come from
 * basisAt (the one matrix). The static layer is cached and redrawn only on resize or mode change.
 */
import { basisAt, GEOMETRY_KEYS } from '../math/hermite';
import { vec4 } from '../math/vec';
import { formatNumber } from '../model/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../model/palette';
import { basisFor, entriesFor, type Mode } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { attachScrub, createSurface, drawTLine, type PlotRect, plotFont, tToX } from './plotCanvas';

const KEYS = GEOMETRY_KEYS;
const LABELS = ['H₀', 'H₁', 'H₂', 'H₃'];
const LERP_LABELS = ['1 − t', 't'];
const Y_MIN = -0.25;
const Y_MAX = 1.1;
const SAMPLES = 128;

/** The basis plot. */
export interface BasisPlot {
  update(state: AppState): void;
}

/** Create the basis plot on `canvas`; dragging on it scrubs t. */
export function createBasisPlot(canvas: HTMLCanvasElement, store: Store, invalidate: () => void = () => {}): BasisPlot {
  const surface = createSurface(canvas, invalidate);
  const layer = document.createElement('canvas');
  let layerMode: Mode | null = null;
  let legendCols = 4;
  let font = '12px sans-serif'; // read from CSS on resize only (getComputedStyle forces style)
  let legendLine = 16;
  let rect: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  const values = vec4();
  const y = (v: number) => rect.top + ((Y_MAX - v) / (Y_MAX - Y_MIN)) * rect.height;
  attachScrub(canvas, store, () => rect);

  const drawStatic = (mode: Mode) => {
    const { cssWidth: w, cssHeight: hgt, dpr } = surface;
    layer.width = canvas.width;
    layer.height = canvas.height;
    const c = layer.getContext('2d');
    if (!c) return;
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    font = plotFont(canvas, 0.85);
    c.font = font;
    // Legend: one row of four, or two rows of two when the plot is narrow.
    legendCols = w / 4 < 96 ? 2 : 4;
    const lineH = Math.round(Number.parseFloat(font) * 1.35);
    const legendH = lineH * (4 / legendCols) + 2;
    legendLine = lineH;
    rect = { left: 34, top: legendH + 6, width: Math.max(10, w - 48), height: Math.max(10, hgt - legendH - 30) };
    c.fillStyle = '#fff';
    c.fillRect(0, 0, w, hgt);
    // axes and reference lines at H = 0 and H = 1
    c.strokeStyle = CANVAS_COLOR.gridMajor;
    c.lineWidth = 1;
    for (const v of [0, 0.5, 1]) {
      c.beginPath();
      c.moveTo(rect.left, Math.round(y(v)) + 0.5);
      c.lineTo(rect.left + rect.width, Math.round(y(v)) + 0.5);
      c.stroke();
    }
    c.strokeStyle = CANVAS_COLOR.axis;
    c.beginPath();
    c.moveTo(rect.left + 0.5, rect.top);
    c.lineTo(rect.left + 0.5, rect.top + rect.height);
    c.stroke();
    c.fillStyle = '#444';
    c.textAlign = 'right';
    c.textBaseline = 'middle';
    for (const v of [0, 1]) c.fillText(String(v), rect.left - 6, y(v));
    c.textAlign = 'center';
    c.textBaseline = 'top';
    for (const t of [0, 0.5, 1]) c.fillText(String(t), tToX(rect, t), rect.top + rect.height + 4);
    c.fillText('t', rect.left + rect.width / 2 + 24, rect.top + rect.height + 4);
    // the basis curves
    const m = basisFor(mode);
    const n = entriesFor(mode).length;
    c.lineWidth = 3;
    c.lineJoin = 'round';
    for (let i = 0; i < n; i++) {
      c.strokeStyle = ENTRY_COLOR[KEYS[i] ?? 'p0'];
      c.beginPath();
      for (let k = 0; k <= SAMPLES; k++) {
        const t = k / SAMPLES;
        basisAt(t, m, values);
        const px = tToX(rect, t);
        const py = y(values[i] ?? 0);
        if (k === 0) c.moveTo(px, py);
        else c.lineTo(px, py);
      }
      c.stroke();
    }
    layerMode = mode;
  };

  let lastT = Number.NaN;
  return {
    update(state) {
      const resized = surface.sync();
      const mode = state.scene.mode;
      // The plot depends on t and the mode only: dragging a handle never redraws it.
      if (!resized && mode === layerMode && state.scene.t === lastT) return;
      lastT = state.scene.t;
      if (resized || layerMode !== mode) drawStatic(mode);
      const { ctx, dpr } = surface;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(layer, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const t = state.scene.t;
      const x = drawTLine(ctx, rect, t);
      basisAt(t, basisFor(mode), values);
      const n = entriesFor(mode).length;
      ctx.font = font;
      ctx.textBaseline = 'top';
      ctx.textAlign = 'left';
      const cols = Math.min(n, legendCols);
      const slot = (surface.cssWidth - 8) / cols;
      for (let i = 0; i < n; i++) {
        const color = ENTRY_COLOR[KEYS[i] ?? 'p0'];
        const v = values[i] ?? 0;
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.arc(x, y(v), 5, 0, Math.PI * 2);
        ctx.fill();
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 1.5;
        ctx.stroke();
        const label = mode === 'linear' ? LERP_LABELS[i] : LABELS[i];
        ctx.fillText(`${label} = ${formatNumber(v, 3)}`, 8 + (i % cols) * slot, 4 + Math.floor(i / cols) * legendLine);
      }
    },
  };
}
