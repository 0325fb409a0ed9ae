/**
 * The display list's marks (handles, arrows, points, halos) in Canvas 2D, shaped as marks.frag
 * draws them (the shapes are model/display/shapes.ts's). Device px, y down.
 */
import { createMarkShape, markShapeAt } from '../../model/display/shapes';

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

const shape = createMarkShape();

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
    const s = markShapeAt(marks, i, toDeviceX, toDeviceY, dpr, shape);
    const m = s.mark;
    // Local frame: x along a→b, y across (a rotation: widths stay in device px).
    ctx.setTransform(s.ux, s.uy, -s.uy, s.ux, s.ax, s.ay);
    // White outline first, then the colour over it (all ringed marks are opaque, so painting the
    // two in turn equals marks.frag's premultiplied "colour over its outline").
    if (s.ring > 0) {
      ctx.fillStyle = ctx.strokeStyle = cssColor(1, 1, 1, m.alpha);
      capsule(ctx, s.shaft, s.radius + s.ring);
      if (s.head > 0) head(ctx, s.len, s.head, s.headHalfWidth, s.ring);
    }
    ctx.fillStyle = cssColor(m.r, m.g, m.b, m.alpha);
    capsule(ctx, s.shaft, s.radius);
    if (s.head > 0) head(ctx, s.len, s.head, s.headHalfWidth, 0);
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
}
