/**
 * The boxes drawn over the canvas that a handle must keep clear of (model/canvas/clearView.ts):
 * the view bar, the arrows note, the GPU-off note — each in canvas CSS px, when shown. Reads
 * layout, so it is called when a view is fitted (Fit, a new scene off the view), never per frame;
 * the app reads it through `cachedCanvasOverlays`.
 */
import { HANDLE_CLEAR_PX } from '../../model/canvas/clearView';
import { TOUCH_HIT_RADIUS_CSS } from '../../model/canvas/handles';
import type { Box } from '../../model/canvas/labelPlacement';

const OVERLAYS = '.viewbar, .stage__note, .stage__renderer-note';

/** The shown overlays of `canvas`'s stage, relative to the canvas's top left corner. */
export function canvasOverlays(canvas: HTMLElement): Box[] {
  const stage = canvas.closest('.stage') ?? canvas.parentElement;
  if (!stage) return [];
  const c = canvas.getBoundingClientRect();
  const out: Box[] = [];
  // While the page boots the view bar is laid out but kept out of sight (style.css, `.booting`):
  // it counts, so the opening view is clear of it from the first frame (no jump once it shows).
  const booting = canvas.ownerDocument.documentElement.classList.contains('booting');
  // Where the pointer is a finger, a handle is taken from TOUCH_HIT_RADIUS_CSS around its centre:
  // each overlay counts that much larger than the usual clearance, so a finger on a handle never
  // lands on the view bar (at 844×390 p′0 sat right beside "Snap to grid").
  const coarse = canvas.ownerDocument.defaultView?.matchMedia('(pointer: coarse)').matches === true;
  const grow = coarse ? TOUCH_HIT_RADIUS_CSS - HANDLE_CLEAR_PX : 0;
  for (const el of stage.querySelectorAll<HTMLElement>(OVERLAYS)) {
    if (el.hidden || el.getClientRects().length === 0) continue;
    if (!booting && getComputedStyle(el).visibility === 'hidden') continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    out.push({ x: r.left - c.left - grow, y: r.top - c.top - grow, w: r.width + 2 * grow, h: r.height + 2 * grow });
  }
  return out;
}

/** `canvasOverlays`, read once and kept until the boxes may have changed. */
export interface OverlayBoxes {
  /** The shown overlays' boxes (canvasOverlays), read again only when something may have moved them. */
  read(): readonly Box[];
  dispose(): void;
}

/**
 * `canvasOverlays(canvas)` cached: reading it forces a layout of whatever the frame wrote (a
 * synthetic drag dispatches a scene change per frame, and each read laid the panels out again).
 * The boxes are read again after the canvas or an overlay is resized, an overlay is shown,
 * hidden or rewritten, the root's, the body's or the stage's classes change (booting, projector
 * mode), the window is resized or anything scrolls.
 */
export function cachedCanvasOverlays(canvas: HTMLElement): OverlayBoxes {
  const doc = canvas.ownerDocument;
  const win = doc.defaultView;
  const stage = canvas.closest('.stage') ?? canvas.parentElement;
  let boxes: readonly Box[] = [];
  let dirty = true;
  const stale = () => {
    dirty = true;
  };
  const resize = new ResizeObserver(stale);
  resize.observe(canvas);
  const mutations = new MutationObserver(stale);
  const overlays = stage ? Array.from(stage.querySelectorAll<HTMLElement>(OVERLAYS)) : [];
  for (const el of overlays) {
    resize.observe(el);
    mutations.observe(el, { attributes: true, childList: true, characterData: true, subtree: true });
  }
  for (const el of [doc.documentElement, doc.body, stage])
    if (el) mutations.observe(el, { attributes: true, attributeFilter: ['class', 'style', 'hidden'] });
  win?.addEventListener('resize', stale);
  doc.addEventListener('scroll', stale, { capture: true, passive: true });
  return {
    read() {
      // Mutations made in this task are not delivered yet: take them now.
      if (mutations.takeRecords().length > 0) dirty = true;
      if (dirty) {
        boxes = canvasOverlays(canvas);
        dirty = false;
      }
      return boxes;
    },
    dispose() {
      resize.disconnect();
      mutations.disconnect();
      win?.removeEventListener('resize', stale);
      doc.removeEventListener('scroll', stale, { capture: true });
    },
  };
}
