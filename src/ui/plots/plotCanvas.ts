/**
 * Shared plumbing for the Canvas 2D panel plots: sizing to CSS size × devicePixelRatio, the plot
 * rectangle, t ↔ pixel, and scrubbing t by dragging.
 */
import { CANVAS_COLOR } from '../../model/display/palette';
import { uAtLocalT } from '../../model/state/scene';
import type { Store } from '../../model/state/store';

/** A plot area in CSS px inside its canvas. */
export interface PlotRect {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/**
 * A canvas sized for crisp drawing in CSS px units. Drawing goes to a backing canvas outside the
 * document, and `present` copies it onto the page's canvas: text drawn or measured on a canvas in
 * the document makes the browser compute the document's style first (fillText, measureText,
 * font), which after the panels have changed their numbers is a forced style recalc every frame.
 */
export interface PlotSurface {
  readonly canvas: HTMLCanvasElement;
  /** The backing canvas's context: draw here, then `present`. */
  readonly ctx: CanvasRenderingContext2D;
  /** CSS size of the canvas at the last `sync`. */
  cssWidth: number;
  cssHeight: number;
  dpr: number;
  /**
   * How the plot draws text and lines (readPlotStyle), read after layout when the canvas is
   * resized and again after the page's classes change (projector mode, an embed), never on a
   * redraw: reading a computed style in a frame that changed the page forces a style recalc.
   */
  style(): PlotStyle;
  /** Resize the backing store if the element's size or DPR changed; true when it did. */
  sync(): boolean;
  /**
   * Copy what was drawn onto the page's canvas: all of it, or only the device-px column ranges
   * [x0, x1) listed as pairs in `columns` (plotStrips.ts; the backing must be opaque there).
   */
  present(columns?: readonly number[]): void;
}

/**
 * Wrap a canvas as a plot surface. Its CSS size comes from a ResizeObserver, so a frame never
 * forces a synchronous layout by reading clientWidth after the panels have changed text. Both
 * canvases are CPU-rasterised (willReadFrequently): a plot is small, and its many-chord paths
 * cost far more as GPU raster work in software GL (SwiftShader: ~200 ms a frame for the
 * 1 000-segment coordinate plot) than on the CPU.
 */
export function createSurface(
  canvas: HTMLCanvasElement,
  onResize: () => void = () => {},
  /**
   * false: do not read the canvas's size now but wait for the observer's first report (a plot
   * built in a frame that changed the page, where reading it forces a layout; it draws from the
   * next frame, which `onResize` asks for).
   */
  sizeNow = true,
): PlotSurface {
  const shown = canvas.getContext('2d', { willReadFrequently: true });
  const backing = canvas.ownerDocument.createElement('canvas');
  const ctx = backing.getContext('2d', { willReadFrequently: true });
  if (!ctx || !shown) throw new Error('Hermite Lab: no 2D canvas context for the plots');
  let observedW = sizeNow ? canvas.clientWidth : 0;
  let observedH = sizeNow ? canvas.clientHeight : 0;
  let style: PlotStyle | null = null;
  let styleRead = -1; // the page classes' generation the style was read in
  const ro = new ResizeObserver((entries) => {
    for (const e of entries) {
      observedW = e.contentRect.width;
      observedH = e.contentRect.height;
    }
    // here, after layout, the computed style is up to date: reading it costs no recalc
    style = readPlotStyle(canvas);
    styleRead = pageClasses();
    onResize();
  });
  ro.observe(canvas);
  const s: PlotSurface = {
    canvas,
    ctx,
    cssWidth: 0,
    cssHeight: 0,
    dpr: 1,
    style() {
      const now = pageClasses();
      if (style === null || styleRead !== now) {
        style = readPlotStyle(canvas);
        styleRead = now;
      }
      return style;
    },
    sync() {
      const dpr = window.devicePixelRatio || 1;
      if (observedW === s.cssWidth && observedH === s.cssHeight && dpr === s.dpr) return false;
      s.cssWidth = observedW;
      s.cssHeight = observedH;
      s.dpr = dpr;
      canvas.width = Math.max(1, Math.round(observedW * dpr));
      canvas.height = Math.max(1, Math.round(observedH * dpr));
      backing.width = canvas.width;
      backing.height = canvas.height;
      return true;
    },
    present(columns) {
      if (!columns) {
        shown.globalCompositeOperation = 'copy';
        shown.drawImage(backing, 0, 0);
        return;
      }
      // Read back and put: drawImage from a canvas drawn on since its last copy costs as much
      // as copying all of it (~2 ms for a 400×220 plot here, whatever the rectangle), reading
      // and putting back a few columns a fraction of that. Exact: the backing is opaque.
      for (let i = 0; i + 1 < columns.length; i += 2) {
        const x0 = columns[i] ?? 0;
        const cw = (columns[i + 1] ?? 0) - x0;
        if (cw > 0) shown.putImageData(ctx.getImageData(x0, 0, cw, backing.height), x0, 0);
      }
    },
  };
  return s;
}

/** How a plot draws text and lines, read from CSS (font-size and --plot-stroke) on resize only. */
export interface PlotStyle {
  readonly font: string;
  /** Label font size, CSS px. */
  readonly fontPx: number;
  /** Line-height for a row of labels, CSS px. */
  readonly lineH: number;
  /** Stroke width multiplier: 1 normally, larger in projector mode (CSS --plot-stroke). */
  readonly stroke: number;
}

// How many times the body's classes changed (projector mode, an embed): a plot's font size and
// stroke scale follow them (style.css), so a change makes every plot read its style again.
let classChanges = 0;
let classWatch: MutationObserver | null = null;
function pageClasses(): number {
  if (classWatch === null && typeof MutationObserver !== 'undefined' && typeof document !== 'undefined') {
    classWatch = new MutationObserver(() => {
      classChanges++;
    });
    classWatch.observe(document.body, { attributes: true, attributeFilter: ['class'] });
  }
  return classChanges;
}

/** The plot's label font and stroke scale from its canvas element's computed style. */
export function readPlotStyle(canvas: HTMLElement): PlotStyle {
  const cs = getComputedStyle(canvas);
  const fontPx = Number.parseFloat(cs.fontSize) || 13;
  const stroke = Number.parseFloat(cs.getPropertyValue('--plot-stroke')) || 1;
  return { font: `${fontPx}px system-ui, "DejaVu Sans", sans-serif`, fontPx, lineH: Math.ceil(fontPx * 1.3), stroke };
}

/** A label drawn on a plot: its text and box in CSS px from the canvas's top-left corner. */
export interface PlotLabel {
  text: string;
  left: number;
  top: number;
  width: number;
  height: number;
}

/**
 * The width of `text` in `font` (CSS px), measured on a canvas outside the document: measureText
 * on a plot's own canvas makes the browser compute the document's style first (a forced style
 * recalc each frame, after the panels have changed their numbers). `font` is a resolved CSS font
 * (readPlotStyle's), so the result is the same.
 */
let measurer: CanvasRenderingContext2D | null = null;
let measurerFont = '';
export function textWidth(text: string, font: string): number {
  measurer ??= document.createElement('canvas').getContext('2d');
  if (!measurer) return text.length * 8;
  if (measurerFont !== font) {
    measurer.font = font;
    measurerFont = font;
  }
  return measurer.measureText(text).width;
}

/**
 * Draw `text` with its box's top-left at (x, y) — or its top-right when `align` is 'right' — and
 * record the box in `out` (reused objects; tests read them to prove no two labels overlap).
 */
export function drawLabel(
  c: CanvasRenderingContext2D,
  style: PlotStyle,
  out: PlotLabel[],
  index: number,
  text: string,
  x: number,
  y: number,
  align: 'left' | 'right' | 'center' = 'left',
): number {
  const next = placeLabel(style, out, index, text, x, y, align);
  fillLabel(c, style, out[index] as PlotLabel);
  return next;
}

/** drawLabel's layout alone: record the box of `text` in out[index] and return index + 1. */
export function placeLabel(
  style: PlotStyle,
  out: PlotLabel[],
  index: number,
  text: string,
  x: number,
  y: number,
  align: 'left' | 'right' | 'center' = 'left',
): number {
  const width = textWidth(text, style.font);
  const left = align === 'left' ? x : align === 'right' ? x - width : x - width / 2;
  const box = out[index] ?? { text: '', left: 0, top: 0, width: 0, height: 0 };
  box.text = text;
  box.left = left;
  box.top = y;
  box.width = width;
  box.height = style.lineH;
  out[index] = box;
  return index + 1;
}

/** Draw a label placed by placeLabel, in the context's fill style. */
export function fillLabel(c: CanvasRenderingContext2D, style: PlotStyle, box: PlotLabel): void {
  c.textAlign = 'left';
  c.textBaseline = 'top';
  c.fillText(box.text, box.left, box.top + (style.lineH - style.fontPx) / 2);
}

/** Pixel x of parameter t inside a plot rectangle. */
export const tToX = (r: PlotRect, t: number): number => r.left + t * r.width;

/** The vertical line at the current t, in the moving point's colour. */
export function drawTLine(c: CanvasRenderingContext2D, r: PlotRect, t: number, stroke = 1): number {
  const x = tToX(r, t);
  c.strokeStyle = CANVAS_COLOR.point;
  c.lineWidth = 2 * stroke;
  c.beginPath();
  c.moveTo(x, r.top);
  c.lineTo(x, r.top + r.height);
  c.stroke();
  return x;
}

/** Let the user drag on `canvas` to set t (pointer capture; touch included). */
export function attachScrub(canvas: HTMLCanvasElement, store: Store, rect: () => PlotRect): () => void {
  let id: number | null = null;
  const setFrom = (e: PointerEvent) => {
    const b = canvas.getBoundingClientRect();
    const r = rect();
    store.dispatch({ type: 'setU', u: uAtLocalT(store.state.scene, (e.clientX - b.left - r.left) / r.width) });
  };
  const down = (e: PointerEvent) => {
    if (id !== null) return;
    id = e.pointerId;
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // synthetic pointers cannot be captured
    }
    setFrom(e);
  };
  const move = (e: PointerEvent) => {
    if (e.pointerId === id) setFrom(e);
  };
  const up = (e: PointerEvent) => {
    if (e.pointerId === id) id = null;
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
  };
}

/** A legend entry: its text and colour. */
export interface LegendItem {
  text: string;
  color: string;
}

/**
 * Lay `items` out left to right from (x, y) within `width`, wrapping to new rows, each slot as wide
 * as the widest item; draw them and record their boxes from `out[index]` on. Returns the index after
 * the last label and the height used (CSS px).
 */
export function drawLegend(
  c: CanvasRenderingContext2D,
  style: PlotStyle,
  out: PlotLabel[],
  index: number,
  items: readonly LegendItem[],
  x: number,
  y: number,
  width: number,
): { index: number; height: number } {
  const placed = placeLegend(style, out, index, items, x, y, width);
  for (let i = 0; i < items.length; i++) {
    const it = items[i];
    const box = out[index + i];
    if (!it || !box) continue;
    c.fillStyle = it.color;
    fillLabel(c, style, box);
  }
  return placed;
}

/** drawLegend's layout alone: the items' boxes in out[index …] (one per item, in order), nothing drawn. */
export function placeLegend(
  style: PlotStyle,
  out: PlotLabel[],
  index: number,
  items: readonly LegendItem[],
  x: number,
  y: number,
  width: number,
): { index: number; height: number } {
  let widest = 0;
  for (const it of items) widest = Math.max(widest, textWidth(it.text, style.font));
  const slot = widest + style.fontPx * 0.8;
  const cols = Math.max(1, Math.min(items.length, Math.floor((width + style.fontPx * 0.8) / slot)));
  let k = index;
  for (let i = 0; i < items.length; i++) {
    const it = items[i];
    if (!it) continue;
    k = placeLabel(style, out, k, it.text, x + (i % cols) * slot, y + Math.floor(i / cols) * style.lineH);
  }
  return { index: k, height: Math.ceil(items.length / cols) * style.lineH };
}
