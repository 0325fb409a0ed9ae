/**
 * The basis panel: H0..H3 over t ∈ [0, 1] (or 1 − t and t in linear mode), each in its geometry
 * entry's colour, with the current t, dots at Hᵢ(t) and their values. Curves come from
 * basisAt (the one matrix). The static layer is cached and redrawn only on resize or mode change.
 */
import { basisAt, GEOMETRY_KEYS } from '../math/hermite';
import { vec4 } from '../math/vec';
import { formatNumber } from '../model/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../model/palette';
import { basisFor, entriesFor, type Mode, sceneT } from '../model/scene';
import type { AppState, Store } from '../model/store';
import {
  attachScrub,
  createSurface,
  drawLabel,
  drawTLine,
  type PlotLabel,
  type PlotRect,
  type PlotStyle,
  readPlotStyle,
  tToX,
} from './plotCanvas';

const KEYS = GEOMETRY_KEYS;
const LABELS = ['H₀', 'H₁', 'H₂', 'H₃'];
const LERP_LABELS = ['1 − t', 't'];
const Y_MIN = -0.25;
const Y_MAX = 1.1;
const SAMPLES = 128;

/** The basis plot. */
export interface BasisPlot {
  update(state: AppState): void;
  /** The labels drawn by the last update (CSS px in the canvas). */
  readonly labels: readonly PlotLabel[];
  readonly style: PlotStyle;
}

/** Create the basis plot on `canvas`; dragging on it scrubs t. */
export function createBasisPlot(canvas: HTMLCanvasElement, store: Store, invalidate: () => void = () => {}): BasisPlot {
  const surface = createSurface(canvas, invalidate);
  const layer = document.createElement('canvas');
  let layerMode: Mode | null = null;
  // read from CSS on resize only (getComputedStyle forces style)
  let style: PlotStyle = { font: '13px sans-serif', fontPx: 13, lineH: 17, stroke: 1 };
  let rect: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  // Legend slots: where "H₀ = 0.500" … go, laid out once per resize from the widest value text.
  const legendAt: { x: number; y: number }[] = [];
  const labels: PlotLabel[] = []; // static labels first, then the legend (see staticCount)
  let staticCount = 0;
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
    style = readPlotStyle(canvas);
    c.font = style.font;
    // Legend: as many "H₀ = −0.000" per row as fit, measured with the widest value.
    const n = entriesFor(mode).length;
    const names = mode === 'linear' ? LERP_LABELS : LABELS;
    const itemW = Math.max(...names.slice(0, n).map((l) => c.measureText(`${l} = −0.000`).width)) + style.fontPx;
    const cols = Math.max(1, Math.min(n, Math.floor((w - 8) / itemW)));
    const rows = Math.ceil(n / cols);
    legendAt.length = 0;
    for (let i = 0; i < n; i++) legendAt.push({ x: 8 + (i % cols) * itemW, y: 2 + Math.floor(i / cols) * style.lineH });
    const legendH = rows * style.lineH + 4;
    const axisW = c.measureText('0.5').width + 10;
    rect = {
      left: axisW,
      top: legendH + style.fontPx / 2,
      width: Math.max(10, w - axisW - c.measureText('1').width),
      height: Math.max(10, hgt - legendH - style.fontPx / 2 - style.lineH - 4),
    };
    c.fillStyle = '#fff';
    c.fillRect(0, 0, w, hgt);
    // axes and reference lines at H = 0, ½ and 1
    c.strokeStyle = CANVAS_COLOR.gridMajor;
    c.lineWidth = style.stroke;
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
    c.fillStyle = '#333';
    let k = 0;
    for (const v of [0, 1])
      k = drawLabel(c, style, labels, k, String(v), rect.left - 5, y(v) - style.lineH / 2, 'right');
    const below = rect.top + rect.height + 2;
    for (const t of [0, 0.5, 1]) k = drawLabel(c, style, labels, k, String(t), tToX(rect, t), below, 'center');
    k = drawLabel(c, style, labels, k, 't', tToX(rect, 0.75), below, 'center');
    staticCount = k;
    // the basis curves
    const m = basisFor(mode);
    c.lineWidth = 3 * style.stroke;
    c.lineJoin = 'round';
    for (let i = 0; i < n; i++) {
      c.strokeStyle = ENTRY_COLOR[KEYS[i] ?? 'p0'];
      c.beginPath();
      for (let j = 0; j <= SAMPLES; j++) {
        const t = j / SAMPLES;
        basisAt(t, m, values);
        const px = tToX(rect, t);
        const py = y(values[i] ?? 0);
        if (j === 0) c.moveTo(px, py);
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
      if (!resized && mode === layerMode && sceneT(state.scene) === lastT) return;
      lastT = sceneT(state.scene);
      if (resized || layerMode !== mode) drawStatic(mode);
      const { ctx, dpr } = surface;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(layer, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const t = sceneT(state.scene);
      const x = drawTLine(ctx, rect, t, style.stroke);
      basisAt(t, basisFor(mode), values);
      const n = entriesFor(mode).length;
      ctx.font = style.font;
      let k = staticCount;
      for (let i = 0; i < n; i++) {
        const color = ENTRY_COLOR[KEYS[i] ?? 'p0'];
        const v = values[i] ?? 0;
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.arc(x, y(v), 4 + style.stroke, 0, Math.PI * 2);
        ctx.fill();
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 1.5;
        ctx.stroke();
        const label = mode === 'linear' ? LERP_LABELS[i] : LABELS[i];
        const at = legendAt[i] ?? { x: 8, y: 2 };
        k = drawLabel(ctx, style, labels, k, `${label} = ${formatNumber(v, 3)}`, at.x, at.y);
      }
      labels.length = k;
    },
    labels,
    get style() {
      return style;
    },
  };
}
