/**
 * The moving marks' layer over the WebGL canvas (docs/performance.md, "Where a t-scrub update
 * goes"): a small Canvas 2D canvas, moved with a CSS transform over the box of the marks that
 * move on their own (render/markSplit.ts decides which, and when), drawn by the Canvas 2D mark
 * painter. While it shows, the WebGL canvas holds the rest of the picture and is not drawn into,
 * so software compositing does not read the whole canvas back each frame.
 *
 * Once the marks stop moving for SETTLE_MS the next frame draws the list whole into the WebGL
 * canvas again and the layer goes, so the canvas on its own is the whole picture (Save PNG reads
 * it; `whole` in stage.ts does the same at once). One timer per pause, not one per frame.
 *
 * Allocation convention: the layer canvas grows to the largest box seen (in 64 px steps), then
 * is reused; a frame allocates only the transform's text when the box moved.
 */
import type { View } from '../../math/space';
import type { DisplayList } from '../../model/display/display';
import { createMovingMarksPainter } from '../../render/canvas2d/movingMarks';
import { createMarkSplit } from '../../render/markSplit';
import { setHidden } from '../kit/dom';

/** Milliseconds without moving marks after which the WebGL canvas is drawn whole again. */
export const SETTLE_MS = 300;
/** The layer canvas grows in steps of this many device px (fewer reallocations). */
const GROW_PX = 64;

/** The layer of one WebGL canvas. */
export interface MarkLayer {
  /** The list the WebGL renderer draws this frame: `list` itself, or the base while the layer shows the moving marks. */
  split(list: DisplayList, view: View): DisplayList;
  /** After the WebGL renderer drew what `split` returned: show this frame's moving marks, or hide the layer. */
  show(list: DisplayList, view: View): void;
  /** Is the layer showing marks the WebGL canvas does not hold? */
  readonly on: boolean;
  /** The next split draws whole (the layer hides at the next `show`). */
  reset(): void;
  /** Reset and hide the layer now (nothing draws the canvas: the context is lost). */
  hide(): void;
  /** The layer canvas (null until first used); tests read its pixels. */
  readonly element: HTMLCanvasElement | null;
  dispose(): void;
}

/** Create the layer for `canvas` (the WebGL one); `invalidate` asks for a frame. */
export function createMarkLayer(canvas: HTMLCanvasElement, invalidate: () => void): MarkLayer {
  const split = createMarkSplit();
  let layer: HTMLCanvasElement | null = null;
  let paint: ReturnType<typeof createMovingMarksPainter> | null = null;
  let left = Number.NaN;
  let top = Number.NaN;
  let cssDpr = Number.NaN;
  let lastOnAt = 0;
  let timer = 0;

  const settle = () => {
    timer = 0;
    const rest = SETTLE_MS - (performance.now() - lastOnAt);
    if (rest > 1) {
      timer = window.setTimeout(settle, rest);
      return;
    }
    split.reset();
    invalidate();
  };

  const create = (): HTMLCanvasElement | null => {
    const el = canvas.ownerDocument.createElement('canvas');
    const ctx = el.getContext('2d');
    if (!ctx) return null;
    el.setAttribute('aria-hidden', 'true');
    el.className = 'stage__marks';
    // Inline, so the layer needs no stylesheet: over the WebGL canvas's top left corner, never
    // taking a pointer event, moved by its transform only (no layout).
    const s = el.style;
    s.position = 'absolute';
    s.left = '0';
    s.top = '0';
    s.pointerEvents = 'none';
    s.transformOrigin = '0 0';
    el.width = 0;
    el.height = 0;
    canvas.after(el);
    paint = createMovingMarksPainter(ctx);
    return el;
  };

  const hide = () => {
    if (layer) setHidden(layer, true);
  };

  return {
    split(list, view) {
      return split.split(list, view);
    },
    show(list, view) {
      if (!split.on) {
        hide();
        return;
      }
      lastOnAt = performance.now();
      if (!timer) timer = window.setTimeout(settle, SETTLE_MS);
      const dpr = view.dpr;
      const b = split.box;
      const x0 = Math.max(0, Math.floor((b[0] ?? 0) * dpr));
      const y0 = Math.max(0, Math.floor((b[1] ?? 0) * dpr));
      const x1 = Math.min(canvas.width, Math.ceil((b[2] ?? 0) * dpr));
      const y1 = Math.min(canvas.height, Math.ceil((b[3] ?? 0) * dpr));
      if (!layer) layer = create();
      if (!layer || !paint) {
        split.reset(); // no 2D context: draw whole from the next frame
        invalidate();
        return;
      }
      if (x1 <= x0 || y1 <= y0) {
        hide(); // every moving mark is off the canvas
        return;
      }
      const w = x1 - x0;
      const h = y1 - y0;
      if (layer.width < w || layer.height < h || cssDpr !== dpr) {
        // One device px of the layer on one of the canvas's: its CSS size is its size / dpr.
        if (layer.width < w) layer.width = Math.ceil(w / GROW_PX) * GROW_PX;
        if (layer.height < h) layer.height = Math.ceil(h / GROW_PX) * GROW_PX;
        layer.style.width = `${layer.width / dpr}px`;
        layer.style.height = `${layer.height / dpr}px`;
        cssDpr = dpr;
      }
      if (x0 !== left || y0 !== top) {
        left = x0;
        top = y0;
        layer.style.transform = `translate(${x0 / dpr}px, ${y0 / dpr}px)`;
      }
      paint(list, split.moving, split.count, view, x0, y0, split.circle);
      setHidden(layer, false);
    },
    get on() {
      return split.on;
    },
    reset() {
      split.reset();
    },
    hide() {
      split.reset();
      hide();
    },
    get element() {
      return layer;
    },
    dispose() {
      clearTimeout(timer);
      timer = 0;
      layer?.remove();
      layer = null;
      paint = null;
    },
  };
}
