/**
 * Pointer input on the canvas → intents. Mouse, touch and pen through Pointer Events with pointer
 * capture, so a fast drag or one that leaves the canvas keeps its handle. The grab offset is kept,
 * so a handle never jumps to the pointer. Any knot's handle drags (a `setKnot` spline edit; the
 * other tangent follows the knot's join, a computed rule becomes manual) and pressing one selects
 * its knot. Off the handles: a mouse or pen drag pans, two fingers pan and zoom (model/canvas/
 * pinch.ts), the wheel zooms about the pointer; one finger on empty canvas is left to the page,
 * which scrolls (style.css: touch-action pan-y), so a phone's long page is never trapped under the
 * canvas. A double-click on the curve inserts a knot there (the shape stays), elsewhere appends one.
 */
import { type CssPt, cssPt, cssToWorld, fitView, type View, worldPt, worldToCss } from '../../math/space';
import { dragValue, gridStep, panBy, roundShown, zoomAt } from '../../model/canvas/camera';
import { curveHit } from '../../model/canvas/curveHit';
import type { HandleId } from '../../model/canvas/handleId';
import {
  type HandleRef,
  HIT_RADIUS_CSS,
  handleIntent,
  handlePosition,
  hitTest,
  parseHandle,
  TOUCH_HIT_RADIUS_CSS,
} from '../../model/canvas/handles';
import { pinchFrame } from '../../model/canvas/pinch';
import { styleFor } from '../../model/display/display';
import { lessonOf } from '../../model/lessons/lecture';
import type { SplineEdit } from '../../model/state/sceneEdit';
import { sceneEdit } from '../../model/state/sceneEdit';
import type { Store } from '../../model/state/store';
import { pageNotice } from '../kit/dom';
import type { Notice } from '../kit/notice';

/** Callbacks around a drag (the app records one undo step per drag), and where refusals are said. */
export interface DragHooks {
  onDragStart?(handle: HandleId): void;
  onDragEnd?(handle: HandleId): void;
  /** Where a refused edit's sentence goes (default: the page's #notice). */
  notice?: Notice;
}

/** Attach pointer input; returns a function that detaches it. */
export function attachCanvasInput(
  canvas: HTMLCanvasElement,
  store: Store,
  view: () => View,
  hooks: DragHooks = {},
): () => void {
  let drag: { id: number; handle: HandleId; ref: HandleRef; dx: number; dy: number } | null = null;
  // Pointers down on empty canvas (pan with one, pinch with two), at their last CSS position.
  const loose = new Map<number, CssPt>();
  // The view for the store's current frame (the app's view is a frame old while events stream in).
  const current = (): View => {
    const v = view();
    return fitView(store.state.frame, v.cssWidth, v.cssHeight, v.dpr);
  };

  const local = (e: MouseEvent): CssPt => {
    const r = canvas.getBoundingClientRect();
    return cssPt(e.clientX - r.left, e.clientY - r.top);
  };
  const radius = (e: PointerEvent) => (e.pointerType === 'touch' ? TOUCH_HIT_RADIUS_CSS : HIT_RADIUS_CSS);
  // The handles' size as drawn (projector mode's are larger): a derived tangent folds into its
  // knot by the same rule on screen and under the pointer (tangentFolded).
  const handleScale = () => styleFor(store.state).scale;

  const setCursor = (c: string) => {
    if (canvas.style.cursor !== c) canvas.style.cursor = c;
  };

  const onDown = (e: PointerEvent) => {
    if (drag || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const q = local(e);
    const v = view();
    const handle = loose.size === 0 ? hitTest(store.state.scene, v, q, radius(e), handleScale()) : null;
    if (!handle) {
      // empty canvas: pan (or, with a second finger, pinch)
      e.preventDefault();
      loose.set(e.pointerId, q);
      try {
        canvas.setPointerCapture(e.pointerId);
      } catch {
        // synthetic pointers cannot be captured
      }
      setCursor('move');
      return;
    }
    e.preventDefault();
    const ref = parseHandle(handle);
    if (!ref) return;
    const at = worldToCss(v, handlePosition(store.state.scene, handle));
    drag = { id: e.pointerId, handle, ref, dx: at[0] - q[0], dy: at[1] - q[1] };
    store.dispatch({ type: 'selectKnot', knot: ref.knot });
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // a synthetic or already-released pointer cannot be captured; the drag still works
    }
    hooks.onDragStart?.(handle);
    store.dispatch({ type: 'activate', handle });
    setCursor('grabbing');
  };

  const onMove = (e: PointerEvent) => {
    const q = local(e);
    const v = view();
    if (drag && e.pointerId === drag.id && store.state.active !== drag.handle) {
      // The drag was ended elsewhere (Undo, Redo, a link opened: the session settles it first),
      // so the button still held moves nothing until it is pressed again.
      if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
      drag = null;
      setCursor('default');
      return;
    }
    if (drag && e.pointerId === drag.id) {
      const target = cssToWorld(v, cssPt(q[0] + drag.dx, q[1] + drag.dy));
      const snap = store.state.snap ? gridStep(v) : null;
      const value = dragValue(store.state.scene, drag.handle, target, snap);
      store.dispatch(handleIntent(store.state.scene, drag.ref.knot, drag.ref.role, value));
      return;
    }
    const was = loose.get(e.pointerId);
    if (was) {
      if (loose.size === 1) {
        // one finger is the page's scroll (the browser takes it); a mouse or a pen pans
        if (e.pointerType !== 'touch')
          store.dispatch({ type: 'setFrame', frame: panBy(current(), q[0] - was[0], q[1] - was[1]) });
      } else {
        const other = [...loose.entries()].find(([id]) => id !== e.pointerId)?.[1];
        if (other) store.dispatch({ type: 'setFrame', frame: pinchFrame(current(), [was, other], [q, other]) });
      }
      loose.set(e.pointerId, q);
      return;
    }
    if (drag || e.pointerType !== 'mouse') return;
    const hover = hitTest(store.state.scene, v, q, HIT_RADIUS_CSS, handleScale());
    store.dispatch({ type: 'hover', handle: hover });
    setCursor(hover ? 'grab' : 'default');
  };

  const end = (e: PointerEvent) => {
    if (loose.delete(e.pointerId)) {
      if (loose.size === 0) setCursor('default');
      return;
    }
    if (!drag || e.pointerId !== drag.id) return;
    const { handle } = drag;
    drag = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    store.dispatch({ type: 'activate', handle: null });
    hooks.onDragEnd?.(handle);
    setCursor(e.pointerType === 'mouse' ? 'grab' : 'default');
  };

  const onLeave = () => {
    if (!drag) {
      store.dispatch({ type: 'hover', handle: null });
      setCursor('default');
    }
  };

  // The wheel zooms about the pointer (a trackpad's pinch arrives as a wheel with ctrlKey).
  const onWheel = (e: WheelEvent) => {
    e.preventDefault();
    const px = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const factor = Math.exp(-Math.max(-200, Math.min(200, e.deltaY * px)) * (e.ctrlKey ? 0.01 : 0.002));
    store.dispatch({ type: 'setFrame', frame: zoomAt(current(), local(e), factor) });
  };
  canvas.addEventListener('wheel', onWheel, { passive: false });

  // Double-click: on a handle nothing more (the press selected its knot); on the curve (within the
  // hit radius of the CPU curve) a knot inserted there; on empty canvas a knot appended there.
  const apply = (edit: SplineEdit) => {
    const r = sceneEdit(store.state.scene, edit);
    if (!r.ok) {
      (hooks.notice ?? pageNotice(canvas.ownerDocument))?.show(r.errors.join(' '), 'error');
      return;
    }
    store.dispatch({ type: 'spline', edit });
  };
  const onDoubleClick = (e: MouseEvent) => {
    if (e.button !== 0) return;
    // The seed lecture (steps 1–8) teaches one segment: a stray double-click on the projector
    // must not split it. Explore and the splines lesson add and insert knots.
    const step = store.state.step;
    if (step > 0 && lessonOf(step).id !== 'splines') return;
    const q = local(e);
    const v = current();
    const scene = store.state.scene;
    if (hitTest(scene, v, q, HIT_RADIUS_CSS, handleScale())) return;
    e.preventDefault();
    const on = curveHit(scene, v, q);
    if (on && on.t > 1e-6 && on.t < 1 - 1e-6) {
      apply({ type: 'insertKnot', segment: on.segment, t: on.t });
      return;
    }
    if (on) return; // on a knot's end of the curve: that knot's handle is the thing there
    const w = cssToWorld(v, q);
    const snap = store.state.snap ? gridStep(v) : null;
    const at = snap ? worldPt(Math.round(w[0] / snap) * snap, Math.round(w[1] / snap) * snap) : w;
    apply({ type: 'addKnot', at: [roundShown(at[0]), roundShown(at[1])] });
  };
  canvas.addEventListener('dblclick', onDoubleClick);

  // A finger on a handle drags it, two fingers pinch: neither may start the page's scroll, which
  // touch-action pan-y would otherwise begin (and cancel the pointers with). Touch events are
  // the only ones whose default is the scroll, so these two listeners are not passive.
  const onTouch = (e: TouchEvent) => {
    if ((drag || loose.size >= 2 || e.touches.length >= 2) && e.cancelable) e.preventDefault();
  };
  canvas.addEventListener('touchstart', onTouch, { passive: false });
  canvas.addEventListener('touchmove', onTouch, { passive: false });

  const listeners: [string, (e: PointerEvent) => void][] = [
    ['pointerdown', onDown],
    ['pointermove', onMove],
    ['pointerup', end],
    ['pointercancel', end],
    ['lostpointercapture', end],
    ['pointerleave', onLeave],
  ];
  for (const [type, f] of listeners) canvas.addEventListener(type, f as EventListener);
  return () => {
    for (const [type, f] of listeners) canvas.removeEventListener(type, f as EventListener);
    canvas.removeEventListener('wheel', onWheel);
    canvas.removeEventListener('touchstart', onTouch);
    canvas.removeEventListener('touchmove', onTouch);
    canvas.removeEventListener('dblclick', onDoubleClick);
  };
}
