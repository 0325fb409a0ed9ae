/**
 * View control, pure: which world rectangle the canvas shows (the "frame"; the view fits it into
 * the canvas with a uniform scale, so all of it is visible), zoom about a point, pan, fit the
 * curve, the grid step for a scale, and the values a drag writes (rounded as displayed, or
 * snapped to the grid). World units throughout, except where a name says css.
 */
import { type CssPt, cssToWorld, type View, visibleWorld, type WorldFrame, type WorldPt } from '../../math/space';
import { type MutVec2, vec2 } from '../../math/vec';
import { COORD_LIMIT, type Scene, WORLD_FRAME } from '../state/scene';
import type { HandleId } from './handleId';
import { entryForHandleAt, handlePositionInto, hasHandle, KNOT_ROLES } from './handles';

/** Smallest and largest frame half-height the zoom allows (world units). */
export const MIN_HALF_HEIGHT = 0.05;
export const MAX_HALF_HEIGHT = 4 * COORD_LIMIT;

/** A frame of the given centre and half-size, the zoom limits applied (keeping its aspect). */
function frameAround(cx: number, cy: number, hw: number, hh: number): WorldFrame {
  const k = hh < MIN_HALF_HEIGHT ? MIN_HALF_HEIGHT / hh : hh > MAX_HALF_HEIGHT ? MAX_HALF_HEIGHT / hh : 1;
  return { xMin: cx - hw * k, xMax: cx + hw * k, yMin: cy - hh * k, yMax: cy + hh * k };
}

/**
 * The frame after zooming by `factor` (> 1 zooms in) about CSS point `at`: the world point under
 * `at` stays under it. The result is the visible rectangle, so fitView gives back the same scale.
 */
export function zoomAt(view: View, at: CssPt, factor: number): WorldFrame {
  const vis = visibleWorld(view);
  const p = cssToWorld(view, at);
  const f = Number.isFinite(factor) && factor > 0 ? factor : 1;
  const hw = (vis.xMax - vis.xMin) / 2 / f;
  const hh = (vis.yMax - vis.yMin) / 2 / f;
  const fr = frameAround(0, 0, hw, hh);
  const k = (fr.yMax - fr.yMin) / 2 / hh; // 1 unless a limit applied
  // keep p fixed: new centre = p − (p − old centre) / (f / k)
  const cx = p[0] - (p[0] - view.centerX) * (k / f);
  const cy = p[1] - (p[1] - view.centerY) * (k / f);
  return frameAround(cx, cy, hw * k, hh * k);
}

/** The frame after dragging the picture by (dx, dy) CSS px (content follows the pointer). */
export function panBy(view: View, dx: number, dy: number): WorldFrame {
  const vis = visibleWorld(view);
  const ux = dx / view.cssPerUnit;
  const uy = dy / view.cssPerUnit;
  return { xMin: vis.xMin - ux, xMax: vis.xMax - ux, yMin: vis.yMin + uy, yMax: vis.yMax + uy };
}

const p = vec2();

/** Call `f` with the world position of every handle of `scene` (scratch: copy what you keep). */
function eachHandle(scene: Scene, f: (h: MutVec2) => boolean | undefined): boolean {
  for (let k = 0; k < scene.spline.knots.length; k++)
    for (const role of KNOT_ROLES) {
      if (!hasHandle(scene, k, role)) continue;
      if (f(handlePositionInto(scene, k, role, p)) === false) return false;
    }
  return true;
}

/**
 * The frame that shows the whole curve and every handle of `scene`, with a margin (15 % and at
 * least the default frame's shape around small curves), so a large tangent or a loop is on screen.
 * The handles' box holds the curve: each Hermite segment lies in the hull of its Bézier control
 * points, which are its four handles (p0, p0 + p′0/3, p1 − p′1/3, p1); a lerp, in its two points.
 */
export function fitFrame(scene: Scene): WorldFrame {
  let xMin = Number.POSITIVE_INFINITY;
  let xMax = Number.NEGATIVE_INFINITY;
  let yMin = Number.POSITIVE_INFINITY;
  let yMax = Number.NEGATIVE_INFINITY;
  eachHandle(scene, (h) => {
    xMin = Math.min(xMin, h[0]);
    xMax = Math.max(xMax, h[0]);
    yMin = Math.min(yMin, h[1]);
    yMax = Math.max(yMax, h[1]);
    return true;
  });
  if (!Number.isFinite(xMin)) return WORLD_FRAME;
  const cx = (xMin + xMax) / 2;
  const cy = (yMin + yMax) / 2;
  // never tighter than a tenth of the default frame: a tiny curve still has room around it
  const hw = Math.max((xMax - xMin) / 2, (WORLD_FRAME.xMax - WORLD_FRAME.xMin) / 20) * 1.15 + 0.05;
  const hh = Math.max((yMax - yMin) / 2, (WORLD_FRAME.yMax - WORLD_FRAME.yMin) / 20) * 1.15 + 0.05;
  return frameAround(cx, cy, hw, hh);
}

/** Is every handle of `scene` inside the world rectangle `frame`? */
export const handlesInFrame = (scene: Scene, frame: WorldFrame): boolean =>
  eachHandle(scene, (h) => h[0] >= frame.xMin && h[0] <= frame.xMax && h[1] >= frame.yMin && h[1] <= frame.yMax);

/**
 * The frame for a step of another lesson: a bases step shows all four rows of G (a Catmull-Rom
 * or B-spline control point can lie far outside the lecture's view), so it fits them when one is
 * outside `frame`; back in a Hermite lesson whose handles fit the lecture's view, that view.
 */
export function lessonFrame(scene: Scene, frame: WorldFrame, bases: boolean): WorldFrame {
  if (bases) return handlesInFrame(scene, frame) ? frame : fitFrame(scene);
  return handlesInFrame(scene, WORLD_FRAME) ? WORLD_FRAME : frame;
}

/** Is every handle of `scene` (every knot's) inside `view` (with `marginCss` px to spare)? */
export function handlesInView(scene: Scene, view: View, marginCss = 0): boolean {
  const vis = visibleWorld(view);
  const m = marginCss / view.cssPerUnit;
  return eachHandle(
    scene,
    (h) => h[0] >= vis.xMin + m && h[0] <= vis.xMax - m && h[1] >= vis.yMin + m && h[1] <= vis.yMax - m,
  );
}

/**
 * The minor grid step for a view: the smallest of 0.25, 0.5, 1.25 times a power of ten that gives
 * at most ~14 lines across the view's height and keeps lines ≥ 12 CSS px apart. Every 4th line is
 * major, so majors fall on 1, 2 or 5 times a power of ten (the default view: 0.25, majors at whole
 * units, as the lecture's grid has always been).
 */
export function gridStep(view: View): number {
  const height = view.cssHeight / Math.max(1e-12, view.cssPerUnit);
  const target = Math.max(12 / Math.max(1e-12, view.cssPerUnit), height / 14);
  for (let n = Math.floor(Math.log10(target)) - 1; ; n++)
    for (const k of [0.25, 0.5, 1.25]) {
      const s = k * 10 ** n;
      if (s >= target * (1 - 1e-9)) return s;
    }
}

/** Round to the decimals the panels display (2), so a drag writes what the table then shows. */
export const roundShown = (v: number): number => Math.round(v * 100) / 100 + 0;

/**
 * The value a drag of handle `id` to world point `at` writes (a knot's point or tangent, for a
 * `setKnot` edit): the handle's position snapped to the grid (`snap` = the grid step) or not, then
 * the value rounded as displayed.
 */
export function dragValue(scene: Scene, id: HandleId, at: WorldPt, snap: number | null): [number, number] {
  const target = snap ? ([Math.round(at[0] / snap) * snap, Math.round(at[1] / snap) * snap] as unknown as WorldPt) : at;
  const v = entryForHandleAt(scene, id, target);
  const clamp = (x: number) => Math.max(-COORD_LIMIT, Math.min(COORD_LIMIT, roundShown(x)));
  return [clamp(v[0]), clamp(v[1])];
}

/** The default frame for a canvas (what Reset view returns to). */
export const defaultFrame = (): WorldFrame => WORLD_FRAME;
