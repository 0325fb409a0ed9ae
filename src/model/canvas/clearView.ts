/**
 * Handles never hide: a view keeps every handle inside the canvas and clear of the overlays drawn
 * over it (the view bar, the "arrows drawn at ⅓ p′" note, the GPU-off note), so a pointer can reach
 * each one. Pure: the overlays' rectangles are inputs, in canvas CSS px (y down), read by the UI
 * when it fits the view (docs/architecture.md, "The screen"). Scratch vectors are module-level;
 * nothing here allocates per handle.
 */
import { cssPt, cssToWorld, fitView, type View, visibleWorld, type WorldFrame, worldToCssInto } from '../../math/space';
import { vec2 } from '../../math/vec';
import type { Scene } from '../state/scene';
import { fitFrame } from './camera';
import { handlePositionInto, hasHandle, KNOT_ROLES } from './handles';
import type { Box } from './labelPlacement';

/** CSS px a handle's centre keeps from the canvas edge and from an overlay: its disc (9 px, 13.5 in projector mode) and a ring. */
export const HANDLE_CLEAR_PX = 16;

const w = vec2();
const c: [number, number] = [0, 0];

/** Call `f` with every handle's CSS position in `view`; false as soon as `f` says so. */
function everyHandle(scene: Scene, view: View, f: (x: number, y: number) => boolean): boolean {
  for (let k = 0; k < scene.spline.knots.length; k++)
    for (const role of KNOT_ROLES) {
      if (!hasHandle(scene, k, role)) continue;
      handlePositionInto(scene, k, role, w);
      worldToCssInto(view, w[0], w[1], c);
      if (!f(c[0], c[1])) return false;
    }
  return true;
}

/** Is CSS point (x, y) inside `view`'s canvas by `margin` and `margin` clear of every overlay? */
export function pointClear(view: View, x: number, y: number, overlays: readonly Box[], margin: number): boolean {
  if (!(x >= margin && x <= view.cssWidth - margin && y >= margin && y <= view.cssHeight - margin)) return false;
  for (const o of overlays)
    if (x > o.x - margin && x < o.x + o.w + margin && y > o.y - margin && y < o.y + o.h + margin) return false;
  return true;
}

/** Is every handle of `scene` where a pointer reaches it in `view` (see pointClear)? */
export const handlesClear = (scene: Scene, view: View, overlays: readonly Box[], margin = HANDLE_CLEAR_PX): boolean =>
  everyHandle(scene, view, (x, y) => pointClear(view, x, y, overlays, margin));

// Zoom-outs tried, smallest first (×1.12 a step, up to ×5), and pans, nearest first, in
// twelfths of the canvas (up to half of it) each way.
const ZOOMS = Array.from({ length: 15 }, (_, i) => 1.12 ** i);
const PANS: readonly (readonly [number, number])[] = (() => {
  const out: [number, number][] = [];
  for (let i = -6; i <= 6; i++) for (let j = -6; j <= 6; j++) out.push([i / 12, j / 12]);
  return out.sort((a, b) => Math.hypot(a[0], a[1]) - Math.hypot(b[0], b[1]));
})();

/**
 * The frame nearest `frame` (the least zoom-out, then the smallest pan) in which every handle of
 * `scene` is clear of `overlays` on a `cssWidth` × `cssHeight` canvas; `frame` itself when it
 * already is. The result is the canvas's visible rectangle, so fitView gives back that view.
 * When nothing tried clears them all (an overlay over most of the canvas), the curve's fit.
 */
export function clearFrame(
  scene: Scene,
  frame: WorldFrame,
  cssWidth: number,
  cssHeight: number,
  overlays: readonly Box[],
  margin = HANDLE_CLEAR_PX,
): WorldFrame {
  const base = fitView(frame, cssWidth, cssHeight, 1);
  if (handlesClear(scene, base, overlays, margin)) return frame;
  for (const z of ZOOMS)
    for (const [px, py] of PANS) {
      const centre = cssToWorld(base, cssPt(cssWidth / 2 + px * cssWidth * z, cssHeight / 2 + py * cssHeight * z));
      const view: View = { ...base, cssPerUnit: base.cssPerUnit / z, centerX: centre[0], centerY: centre[1] };
      if (handlesClear(scene, view, overlays, margin)) return visibleWorld(view);
    }
  return fitFrame(scene);
}

/** Fit: the frame showing the whole curve and its handles (fitFrame), moved clear of `overlays`. */
export const fitClearFrame = (
  scene: Scene,
  cssWidth: number,
  cssHeight: number,
  overlays: readonly Box[],
): WorldFrame => clearFrame(scene, fitFrame(scene), cssWidth, cssHeight, overlays);

/**
 * The view for a new scene (a link, a preset, a typed value, an exercise's start): `frame` if its
 * handles are all clear in it; nudged from `frame` if they are all on the canvas; else Fit.
 */
export function sceneClearFrame(
  scene: Scene,
  frame: WorldFrame,
  cssWidth: number,
  cssHeight: number,
  overlays: readonly Box[],
): WorldFrame {
  const view = fitView(frame, cssWidth, cssHeight, 1);
  if (handlesClear(scene, view, overlays)) return frame;
  return handlesClear(scene, view, [], 4)
    ? clearFrame(scene, frame, cssWidth, cssHeight, overlays)
    : fitClearFrame(scene, cssWidth, cssHeight, overlays);
}
