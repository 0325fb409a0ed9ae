/**
 * The coordinate spaces, kept apart by branded types. This module owns every conversion:
 *   world   — the maths, y up, units of the grid;
 *   css     — CSS pixels relative to the canvas's top-left corner, y down (pointer events);
 *   device  — drawing-buffer pixels, y down (CSS × devicePixelRatio);
 *   clip    — WebGL clip space, [−1, 1]², y up.
 */

/** A point in world coordinates (y up). */
export type WorldPt = readonly [number, number] & { readonly __space: 'world' };
/** A point in CSS pixels from the canvas's top-left corner (y down). */
export type CssPt = readonly [number, number] & { readonly __space: 'css' };

/** Brand a tuple as a world point. */
export const worldPt = (x: number, y: number): WorldPt => [x, y] as unknown as WorldPt;
/** Brand a tuple as a CSS-pixel point. */
export const cssPt = (x: number, y: number): CssPt => [x, y] as unknown as CssPt;

/** The world rectangle that must stay visible, whatever the canvas's aspect ratio. */
export interface WorldFrame {
  readonly xMin: number;
  readonly xMax: number;
  readonly yMin: number;
  readonly yMax: number;
}

/** How world maps onto a canvas: uniform scale, frame centred. */
export interface View {
  /** Canvas size in CSS pixels. */
  readonly cssWidth: number;
  readonly cssHeight: number;
  /** Device pixels per CSS pixel. */
  readonly dpr: number;
  /** CSS pixels per world unit (same on both axes, so circles stay circles). */
  readonly cssPerUnit: number;
  /** World point at the canvas centre. */
  readonly centerX: number;
  readonly centerY: number;
}

/** The view that fits `frame` into a canvas of the given CSS size, centred. */
export function fitView(frame: WorldFrame, cssWidth: number, cssHeight: number, dpr: number): View {
  const w = Math.max(1, cssWidth);
  const h = Math.max(1, cssHeight);
  const cssPerUnit = Math.min(w / (frame.xMax - frame.xMin), h / (frame.yMax - frame.yMin));
  return {
    cssWidth: w,
    cssHeight: h,
    dpr: dpr > 0 && Number.isFinite(dpr) ? dpr : 1,
    cssPerUnit,
    centerX: (frame.xMin + frame.xMax) / 2,
    centerY: (frame.yMin + frame.yMax) / 2,
  };
}

/** World → CSS pixels. */
export const worldToCss = (v: View, p: readonly [number, number]): CssPt =>
  cssPt(v.cssWidth / 2 + (p[0] - v.centerX) * v.cssPerUnit, v.cssHeight / 2 - (p[1] - v.centerY) * v.cssPerUnit);

/** World (x, y) → CSS pixels written into `out` (per-frame callers: no allocation). */
export function worldToCssInto(v: View, x: number, y: number, out: [number, number]): [number, number] {
  out[0] = v.cssWidth / 2 + (x - v.centerX) * v.cssPerUnit;
  out[1] = v.cssHeight / 2 - (y - v.centerY) * v.cssPerUnit;
  return out;
}

/** CSS pixels → world. */
export const cssToWorld = (v: View, q: CssPt): WorldPt =>
  worldPt(v.centerX + (q[0] - v.cssWidth / 2) / v.cssPerUnit, v.centerY - (q[1] - v.cssHeight / 2) / v.cssPerUnit);

/**
 * The affine world → clip map as [sx, sy, ox, oy] with clip = world·s + o, for a `vec4` uniform.
 * Writes into `out`.
 */
export function worldToClipParams(v: View, out: Float32Array): Float32Array {
  const sx = (2 * v.cssPerUnit) / v.cssWidth;
  const sy = (2 * v.cssPerUnit) / v.cssHeight;
  out[0] = sx;
  out[1] = sy;
  out[2] = -v.centerX * sx;
  out[3] = -v.centerY * sy;
  return out;
}

/** World → device pixels with y UP from the bottom-left (readPixels' convention). */
export const worldToDeviceBottomUp = (v: View, p: readonly [number, number]): [number, number] => [
  (v.cssWidth / 2 + (p[0] - v.centerX) * v.cssPerUnit) * v.dpr,
  (v.cssHeight / 2 + (p[1] - v.centerY) * v.cssPerUnit) * v.dpr,
];

/** The world rectangle actually visible in the view (larger than the frame on one axis). */
export function visibleWorld(v: View): WorldFrame {
  const hw = v.cssWidth / 2 / v.cssPerUnit;
  const hh = v.cssHeight / 2 / v.cssPerUnit;
  return { xMin: v.centerX - hw, xMax: v.centerX + hw, yMin: v.centerY - hh, yMax: v.centerY + hh };
}

/** A CSS point pulled inside the view by `margin` px on every side (where an off-view handle shows). */
export const clampToView = (v: View, q: CssPt, margin: number): CssPt =>
  cssPt(
    Math.min(Math.max(q[0], margin), Math.max(margin, v.cssWidth - margin)),
    Math.min(Math.max(q[1], margin), Math.max(margin, v.cssHeight - margin)),
  );
