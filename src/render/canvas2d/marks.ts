/**
 * The display list's marks (handles, arrows, points, halos) in Canvas 2D, shaped as marks.frag
 * draws them: a capsule of half-width `radius` from a to b (a disc when a == b), or an arrow (a
 * capsule shaft to len − 0.8·head plus a triangular head with its tip at b, half-width
 * max(0.55·head, 1.8·radius)), under a white outline `ring` px wide. Device px, y down.
 */
import { MARK_FLOATS } from '../../model/display/display';

const TAU = Math.PI * 2;
const colorCache = new Map<number, string>();

/** A CSS colour for straight RGBA 0..1, cached (marks reuse a handful of colours). */
export function cssColor(r: number, g: number, b: number, a: number): string {
  const R = Math.round(r * 255);
  const G = Math.round(g * 255);
  const B = Math.round(b * 255);
  const A = Math.round(a * 1000);
  const key = ((R * 256 + G) * 256 + B) * 1001 + A;
  let s = colorCache.get(key);
  if (!s) {
    s = `rgba(${R}, ${G}, ${B}, ${A / 1000})`;
    colorCache.set(key, s);
  }
  return s;
}

/** Fill a capsule along the local x axis from 0 to `len` with half-width `r` (a disc when len = 0). */
function capsule(ctx: CanvasRenderingContext2D, len: number, r: number): void {
  ctx.beginPath();
  if (len < 1e-6) {
    ctx.arc(0, 0, r, 0, TAU);
  } else {
    ctx.arc(0, 0, r, Math.PI / 2, (3 * Math.PI) / 2);
    ctx.arc(len, 0, r, -Math.PI / 2, Math.PI / 2);
    ctx.closePath();
  }
  ctx.fill();
}

/** The arrow head: tip at (len, 0), base at len − head, grown outward by `grow` px (mitred). */
function head(ctx: CanvasRenderingContext2D, len: number, h: number, hw: number, grow: number): void {
  ctx.beginPath();
  ctx.moveTo(len, 0);
  ctx.lineTo(len - h, hw);
  ctx.lineTo(len - h, -hw);
  ctx.closePath();
  ctx.fill();
  if (grow > 0) {
    // The SDF's max of half-planes, dilated, is the mitred offset of the triangle.
    ctx.lineJoin = 'miter';
    ctx.miterLimit = 10;
    ctx.lineWidth = 2 * grow;
    ctx.stroke();
  }
}

/**
 * Draw `count` marks from `marks` (world positions, CSS-px sizes) with `toDevice` mapping world →
 * device px (y down) and sizes scaled by `dpr`. Leaves the transform at identity.
 */
export function drawMarks(
  ctx: CanvasRenderingContext2D,
  marks: Float64Array,
  count: number,
  toDeviceX: (x: number) => number,
  toDeviceY: (y: number) => number,
  dpr: number,
): void {
  for (let i = 0; i < count; i++) {
    const o = i * MARK_FLOATS;
    const m = (k: number) => marks[o + k] ?? 0;
    const ax = toDeviceX(m(0));
    const ay = toDeviceY(m(1));
    const dx = toDeviceX(m(2)) - ax;
    const dy = toDeviceY(m(3)) - ay;
    let len = Math.hypot(dx, dy);
    const ux = len > 1e-3 ? dx / len : 1;
    const uy = len > 1e-3 ? dy / len : 0;
    const r = m(8) * dpr;
    const ring = m(10) * dpr;
    len = Math.max(len - m(11) * dpr, 0);
    const h = Math.min(m(9) * dpr, len);
    const hw = Math.max(h * 0.55, r * 1.8);
    const shaft = h > 0 ? Math.max(len - h * 0.8, 0) : len;
    const alpha = m(7);
    // Local frame: x along a→b, y across (a rotation: widths stay in device px).
    ctx.setTransform(ux, uy, -uy, ux, ax, ay);
    // White outline first, then the colour over it (all ringed marks are opaque, so painting the
    // two in turn equals marks.frag's premultiplied "colour over its outline").
    if (ring > 0) {
      ctx.fillStyle = ctx.strokeStyle = cssColor(1, 1, 1, alpha);
      capsule(ctx, shaft, r + ring);
      if (h > 0) head(ctx, len, h, hw, ring);
    }
    ctx.fillStyle = cssColor(m(4), m(5), m(6), alpha);
    capsule(ctx, shaft, r);
    if (h > 0) head(ctx, len, h, hw, 0);
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
}
