/**
 * Pointer input on the canvas → intents. Mouse, touch and pen through Pointer Events with pointer
 * capture, so a fast drag or one that leaves the canvas keeps its handle. The grab offset is kept,
 * so a handle never jumps to the pointer.
 */
import { type CssPt, cssPt, cssToWorld, type View, worldToCss } from '../math/space';
import { entryForHandleAt, type HandleId, HIT_RADIUS_CSS, handlePosition, hitTest } from '../model/handles';
import type { Store } from '../model/store';

/** Callbacks around a drag (the app records one undo step per drag). */
export interface DragHooks {
  onDragStart?(handle: HandleId): void;
  onDragEnd?(handle: HandleId): void;
}

/** Attach pointer input; returns a function that detaches it. */
export function attachCanvasInput(
  canvas: HTMLCanvasElement,
  store: Store,
  view: () => View,
  hooks: DragHooks = {},
): () => void {
  let drag: { id: number; handle: HandleId; dx: number; dy: number } | null = null;

  const local = (e: PointerEvent): CssPt => {
    const r = canvas.getBoundingClientRect();
    return cssPt(e.clientX - r.left, e.clientY - r.top);
  };
  // Touch gets a slightly larger target than the 44 px minimum.
  const radius = (e: PointerEvent) => (e.pointerType === 'touch' ? HIT_RADIUS_CSS + 8 : HIT_RADIUS_CSS);

  const setCursor = (c: string) => {
    if (canvas.style.cursor !== c) canvas.style.cursor = c;
  };

  const onDown = (e: PointerEvent) => {
    if (drag || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const q = local(e);
    const v = view();
    const handle = hitTest(store.state.scene, v, q, radius(e));
    if (!handle) return;
    e.preventDefault();
    const at = worldToCss(v, handlePosition(store.state.scene, handle));
    drag = { id: e.pointerId, handle, dx: at[0] - q[0], dy: at[1] - q[1] };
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
    if (drag && e.pointerId === drag.id) {
      const target = cssToWorld(v, cssPt(q[0] + drag.dx, q[1] + drag.dy));
      store.dispatch({
        type: 'setEntry',
        key: drag.handle,
        value: entryForHandleAt(store.state.scene, drag.handle, target),
      });
      return;
    }
    if (drag || e.pointerType !== 'mouse') return;
    const hover = hitTest(store.state.scene, v, q);
    store.dispatch({ type: 'hover', handle: hover });
    setCursor(hover ? 'grab' : 'default');
  };

  const end = (e: PointerEvent) => {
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
  };
}
