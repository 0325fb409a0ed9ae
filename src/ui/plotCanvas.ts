/**
 * Shared plumbing for the Canvas 2D panel plots: sizing to CSS size × devicePixelRatio, the plot
 * rectangle, t ↔ pixel, and scrubbing t by dragging.
 */
import { CANVAS_COLOR } from '../model/palette';
import type { Store } from '../model/store';

/** A plot area in CSS px inside its canvas. */
export interface PlotRect {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** A canvas sized for crisp drawing in CSS px units. */
export interface PlotSurface {
  readonly canvas: HTMLCanvasElement;
  readonly ctx: CanvasRenderingContext2D;
  /** CSS size of the canvas at the last `sync`. */
  cssWidth: number;
  cssHeight: number;
  dpr: number;
  /** Resize the backing store if the element's size or DPR changed; true when it did. */
  sync(): boolean;
}

/**
 * Wrap a canvas as a plot surface. Its CSS size comes from a ResizeObserver, so a frame never
 * forces a synchronous layout by reading clientWidth after the panels have changed text.
 */
export function createSurface(canvas: HTMLCanvasElement, onResize: () => void = () => {}): PlotSurface {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Hermite Lab: no 2D canvas context for the plots');
  let observedW = canvas.clientWidth;
  let observedH = canvas.clientHeight;
  const ro = new ResizeObserver((entries) => {
    for (const e of entries) {
      observedW = e.contentRect.width;
      observedH = e.contentRect.height;
    }
    onResize();
  });
  ro.observe(canvas);
  const s: PlotSurface = {
    canvas,
    ctx,
    cssWidth: 0,
    cssHeight: 0,
    dpr: 1,
    sync() {
      const dpr = window.devicePixelRatio || 1;
      if (observedW === s.cssWidth && observedH === s.cssHeight && dpr === s.dpr) return false;
      s.cssWidth = observedW;
      s.cssHeight = observedH;
      s.dpr = dpr;
      canvas.width = Math.max(1, Math.round(observedW * dpr));
      canvas.height = Math.max(1, Math.round(observedH * dpr));
      return true;
    },
  };
  return s;
}

/** Font for plot labels, scaled with the panel's computed font size. */
export function plotFont(canvas: HTMLElement, scale = 1): string {
  const size = Number.parseFloat(getComputedStyle(canvas).fontSize) || 14;
  return `${Math.round(size * scale)}px system-ui, "DejaVu Sans", sans-serif`;
}

/** Pixel x of parameter t inside a plot rectangle. */
export const tToX = (r: PlotRect, t: number): number => r.left + t * r.width;

/** The vertical line at the current t, in the moving point's colour. */
export function drawTLine(c: CanvasRenderingContext2D, r: PlotRect, t: number): number {
  const x = tToX(r, t);
  c.strokeStyle = CANVAS_COLOR.point;
  c.lineWidth = 2;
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
    store.dispatch({ type: 'setT', t: (e.clientX - b.left - r.left) / r.width });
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
