/**
 * The basis panel: H0..H3 over t ∈ [0, 1] (or 1 − t and t in linear mode; B0..B3 for Bézier,
 * b0..b3 for the other bases), each in its geometry row's colour, with the current t, dots at
 * the functions' values at t and the values. Curves come from basisAt with the matrix the curve is
 * drawn with (drawMatrix). The static layer is cached and redrawn only on resize, mode or basis
 * change. The y-range is the lecture's for Hermite and lerp, else the basis's own (basisRange).
 */
import { basisAt, GEOMETRY_KEYS, type Mat4 } from '../../math/hermite';
import { vec4 } from '../../math/vec';
import type { BasisChoice } from '../../model/bases/basisChoice';
import { functionLetter } from '../../model/bases/basisTex';
import { formatNumber } from '../../model/core/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../../model/display/palette';
import type { AppState } from '../../model/state/intents';
import { drawMatrix, entriesFor, type Mode, otherBasis, type Scene, sceneT } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { createMemo } from '../kit/memo';
import {
  attachScrub,
  createSurface,
  drawLabel,
  drawTLine,
  type PlotLabel,
  type PlotRect,
  type PlotStyle,
  tToX,
} from './plotCanvas';
import { createPlotMarker } from './plotMarker';

const KEYS = GEOMETRY_KEYS;
const LABELS = ['H₀', 'H₁', 'H₂', 'H₃'];
const LERP_LABELS = ['1 − t', 't'];
const SUBSCRIPTS = ['₀', '₁', '₂', '₃'];
const Y_MIN = -0.25;
const Y_MAX = 1.1;
const SAMPLES = 128;
const PLOT_LABEL = 'Plot of the basis functions over t from 0 to 1; drag to set t';

/** The four functions' names in a basis: H₀…H₃ (Hermite), B₀…B₃ (Bézier), b₀…b₃ (others). */
export const basisLabels = (id: BasisChoice['id']): string[] =>
  id === 'hermite' ? [...LABELS] : SUBSCRIPTS.map((d) => `${functionLetter(id)}${d}`);

/**
 * The plot's y-range for matrix m: the min and max of its four functions on [0, 1] (sampled, the
 * ends included), widened to hold 0 and 1 (the reference lines), padded by a tenth of the span.
 */
export function basisRange(m: Mat4): { min: number; max: number } {
  let lo = 0;
  let hi = 1;
  const v = vec4();
  for (let j = 0; j <= SAMPLES; j++) {
    basisAt(j / SAMPLES, m, v);
    for (const x of v) {
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
  }
  const pad = (hi - lo) / 10;
  return { min: lo - pad, max: hi + pad };
}

/** What the plot draws for a scene: the mode, and the basis when it is not the lecture's. */
const plotBasis = (scene: Scene): BasisChoice | null => (otherBasis(scene) ? scene.basis : null);

/** The basis plot. */
export interface BasisPlot {
  update(state: AppState): void;
  /** The labels drawn by the last update (CSS px in the canvas). */
  readonly labels: readonly PlotLabel[];
  readonly style: PlotStyle;
  /** Draws so far of the static picture (curves, axes, labels) and of the t marker. */
  readonly paints: { readonly pictures: number; readonly markers: number };
}

/** Create the basis plot on `canvas`; dragging on it scrubs t. */
export function createBasisPlot(canvas: HTMLCanvasElement, store: Store, invalidate: () => void = () => {}): BasisPlot {
  const surface = createSurface(canvas, invalidate);
  const layer = document.createElement('canvas');
  let fontSet = '';
  const layerFor = createMemo<[Mode, BasisChoice | null]>(); // what the static layer was drawn for
  let yMin = Y_MIN;
  let yMax = Y_MAX;
  let names = LABELS;
  let matrix: Mat4 = drawMatrix(store.state.scene);
  // read from CSS after a resize or a change of the page's classes (surface.style)
  let style: PlotStyle = { font: '13px sans-serif', fontPx: 13, lineH: 17, stroke: 1 };
  let rect: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  // Legend slots: where "H₀ = 0.500" … go, laid out once per resize from the widest value text.
  const legendAt: { x: number; y: number }[] = [];
  const labels: PlotLabel[] = []; // static labels first, then the legend (see staticCount)
  let staticCount = 0;
  // Rows above this (CSS px) are the legend's, which t changes; the marker is drawn below it.
  let bandBottom = 0;
  const values = vec4();
  const y = (v: number) => rect.top + ((yMax - v) / (yMax - yMin)) * rect.height;
  attachScrub(canvas, store, () => rect);

  const drawStatic = (mode: Mode, basis: BasisChoice | null, m: Mat4) => {
    matrix = m;
    const range = basis ? basisRange(m) : { min: Y_MIN, max: Y_MAX };
    yMin = range.min;
    yMax = range.max;
    names = mode === 'linear' ? LERP_LABELS : basis ? basisLabels(basis.id) : LABELS;
    canvas.setAttribute(
      'aria-label',
      basis
        ? `Plot of the ${basis.name} basis functions ${[0, 1, 2, 3].map((i) => `${functionLetter(basis.id)}${i}`).join(', ')} over t from 0 to 1; drag to set t`
        : PLOT_LABEL,
    );
    const { cssWidth: w, cssHeight: hgt, dpr } = surface;
    layer.width = canvas.width;
    layer.height = canvas.height;
    const c = layer.getContext('2d', { willReadFrequently: true });
    if (!c) return;
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    style = surface.style();
    c.font = style.font;
    // Legend: as many "H₀ = −0.000" per row as fit, measured with the widest value.
    const n = entriesFor(mode).length;
    const itemW = Math.max(...names.slice(0, n).map((l) => c.measureText(`${l} = −0.000`).width)) + style.fontPx;
    const cols = Math.max(1, Math.min(n, Math.floor((w - 8) / itemW)));
    const rows = Math.ceil(n / cols);
    legendAt.length = 0;
    for (let i = 0; i < n; i++) legendAt.push({ x: 8 + (i % cols) * itemW, y: 2 + Math.floor(i / cols) * style.lineH });
    const legendH = rows * style.lineH + 4;
    bandBottom = legendH + style.fontPx / 4; // the legend's rows, clear of the plot's top (legendH + fontPx / 2)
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
    layerFor.remember(mode, basis);
  };

  const shownT = createMemo<[number]>();
  // The static layer is the picture under the marker; the legend, which t changes, is drawn on a
  // canvas of its rows outside the document (text there forces no style recalc) and copied over.
  const marker = createPlotMarker(surface, () => layer);
  const legend = document.createElement('canvas');
  const legendCtx = legend.getContext('2d', { willReadFrequently: true });
  let pictures = 0;
  /** The legend "H₀ = 0.500" … at t over the static layer's band, copied onto the page's canvas. */
  const drawLegend = (mode: Mode, k0: number): number => {
    const { dpr } = surface;
    const band = Math.max(1, Math.ceil(bandBottom * dpr));
    if (!legendCtx) return k0;
    if (legend.width !== layer.width || legend.height !== band) {
      legend.width = layer.width;
      legend.height = band;
      fontSet = ''; // a resized canvas's context starts over
    }
    // Set only when it changes (assigning ctx.font costs a font parse each time).
    if (fontSet !== style.font) {
      legendCtx.font = style.font;
      fontSet = style.font;
    }
    legendCtx.setTransform(1, 0, 0, 1, 0, 0);
    legendCtx.drawImage(layer, 0, 0, layer.width, band, 0, 0, layer.width, band);
    legendCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
    let k = k0;
    for (let i = 0; i < entriesFor(mode).length; i++) {
      legendCtx.fillStyle = ENTRY_COLOR[KEYS[i] ?? 'p0'];
      const at = legendAt[i] ?? { x: 8, y: 2 };
      k = drawLabel(legendCtx, style, labels, k, `${names[i]} = ${formatNumber(values[i] ?? 0, 3)}`, at.x, at.y);
    }
    // opaque (the layer's band under the text): drawn over, it replaces the band's pixels
    const page = marker.ctx;
    page.setTransform(1, 0, 0, 1, 0, 0);
    page.globalCompositeOperation = 'source-over';
    page.imageSmoothingEnabled = false;
    page.drawImage(legend, 0, 0);
    return k;
  };
  /** The line at t and the functions' dots, on the page's canvas (plotMarker.ts). */
  const drawMarker = (mode: Mode, t: number, fresh: boolean) => {
    const reach = 4 + style.stroke + 3; // the dots' radius, their white rim and a pixel of anti-aliasing
    const x = tToX(rect, t);
    marker.begin(x - reach, bandBottom, x + reach, surface.cssHeight, fresh);
    const c = marker.ctx;
    drawTLine(c, rect, t, style.stroke);
    for (let i = 0; i < entriesFor(mode).length; i++) {
      c.fillStyle = ENTRY_COLOR[KEYS[i] ?? 'p0'];
      c.beginPath();
      c.arc(x, y(values[i] ?? 0), 4 + style.stroke, 0, Math.PI * 2);
      c.fill();
      c.strokeStyle = '#fff';
      c.lineWidth = 1.5;
      c.stroke();
    }
    marker.end();
  };
  return {
    update(state) {
      const resized = surface.sync();
      const mode = state.scene.mode;
      const basis = plotBasis(state.scene);
      // The plot depends on t, the mode and the basis only: dragging a handle never redraws it.
      const moved = shownT.changed(sceneT(state.scene));
      const layerStale = layerFor.differs(mode, basis);
      if (!resized && !layerStale && !moved) return;
      const whole = resized || layerStale;
      if (whole) drawStatic(mode, basis, drawMatrix(state.scene));
      const t = sceneT(state.scene);
      basisAt(t, matrix, values);
      if (whole) {
        // the static picture copied whole (a resized canvas starts blank)
        const page = marker.ctx;
        page.setTransform(1, 0, 0, 1, 0, 0);
        page.globalCompositeOperation = 'copy';
        page.drawImage(layer, 0, 0);
        page.globalCompositeOperation = 'source-over';
        pictures++;
      }
      // the legend's band and the marker; t alone draws nothing else
      labels.length = drawLegend(mode, staticCount);
      drawMarker(mode, t, whole);
    },
    get paints() {
      return { pictures, markers: marker.drawn };
    },
    labels,
    get style() {
      return style;
    },
  };
}
