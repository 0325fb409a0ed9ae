/**
 * How the display list's marks and curve ends are shaped, once for the three 2D outputs (Canvas
 * 2D, SVG, TikZ), as marks.frag and curve.vert shape them on the GPU. A mark is a capsule of
 * half-width `radius` from a to b (a disc when a == b), or an arrow: a capsule shaft to
 * len − 0.8·head plus a triangular head with its tip at b, half-width max(0.55·head, 1.8·radius),
 * all under a white outline `ring` wide. An open curve ends in half-disc caps facing away from it.
 *
 * Each output maps world → its own px (`toX`, `toY`: device px y down, CSS px y down, or CSS px
 * y up) and scales the CSS-px sizes by `scale` (the device pixel ratio, or 1).
 *
 * Allocation convention: callers pass the records and arrays to fill (one per output, reused
 * for every mark and every frame); nothing here allocates.
 */
import { bezierFromBasis } from '../../math/bezier';
import type { DisplayCurve } from './display';
import { createMark, type Mark, markAt } from './displayMarks';

/** Of a dashed curve, the part of each 1/dashes of t that is drawn (curve.frag keeps fract(t·dashes) ≤ 0.6). */
export const CURVE_DASH_ON = 0.6;
/** Grid line widths in CSS px for minor, major and axis lines (twice grid.vert's half-widths). */
export const GRID_LINE_WIDTH = [1, 1.5, 2] as const;
/** A grid of more lines than this in view is left out (as the renderers do). */
export const MAX_GRID_LINES = 4096;

/**
 * Which kind of grid line the k-th is (it stands k grid steps from an axis): 2 the axis, 1 a major
 * line (every fourth), 0 a minor one — the index into GRID_COLORS and GRID_LINE_WIDTH.
 */
export function gridLineKind(k: number): 0 | 1 | 2 {
  const ki = Math.round(Math.abs(k));
  return ki === 0 ? 2 : ki % 4 === 0 ? 1 : 0;
}

/** A mark as an output draws it, in that output's px (see the module note). */
export interface MarkShape {
  /** The mark's fields as stored (colour and alpha are read from here). */
  readonly mark: Mark;
  /** a, in output px. */
  ax: number;
  ay: number;
  /** The unit direction a → b in output px (the x axis for a disc). */
  ux: number;
  uy: number;
  /** From a to the tip: |b − a| less the inset, ≥ 0. */
  len: number;
  /** Half-width, outline width, arrow-head length (0: no head) and the head's half-width. */
  radius: number;
  ring: number;
  head: number;
  headHalfWidth: number;
  /** Length of the capsule from a (to the head's base for an arrow). */
  shaft: number;
  /** Neither a head nor a shaft: a disc at a (a handle, the moving point, a halo). */
  disc: boolean;
}

/** A record for `markShapeAt` to fill (one per output). */
export const createMarkShape = (): MarkShape => ({
  mark: createMark(),
  ax: 0,
  ay: 0,
  ux: 1,
  uy: 0,
  len: 0,
  radius: 0,
  ring: 0,
  head: 0,
  headHalfWidth: 0,
  shaft: 0,
  disc: true,
});

/** Mark `i` of `marks` shaped in the output whose px are `toX`, `toY` (sizes × `scale`), into `out`. */
export function markShapeAt(
  marks: ArrayLike<number>,
  i: number,
  toX: (x: number) => number,
  toY: (y: number) => number,
  scale: number,
  out: MarkShape,
): MarkShape {
  const m = markAt(marks, i, out.mark);
  const ax = toX(m.ax);
  const ay = toY(m.ay);
  const dx = toX(m.bx) - ax;
  const dy = toY(m.by) - ay;
  const d = Math.hypot(dx, dy);
  out.ax = ax;
  out.ay = ay;
  out.ux = d > 1e-3 ? dx / d : 1;
  out.uy = d > 1e-3 ? dy / d : 0;
  const r = m.radius * scale;
  const len = Math.max(d - m.inset * scale, 0);
  const h = Math.min(m.head * scale, len);
  out.len = len;
  out.radius = r;
  out.ring = m.ring * scale;
  out.head = h;
  out.headHalfWidth = Math.max(h * 0.55, r * 1.8);
  out.shaft = h > 0 ? Math.max(len - h * 0.8, 0) : len;
  out.disc = h <= 0 && out.shaft < 1e-6;
  return out;
}

/**
 * One end of a curve's chain, for its round cap: `out` = [x, y, dx, dy], the end point in world
 * units and the outward direction (world, y up; not normalised): away from the nearest control
 * point of the end segment's Bézier more than 1e-6 output px away at `pxPerUnit` (the last one
 * tried when all coincide). `ctrl` (8 floats) is scratch. False when the curve has no segments.
 */
export function curveEndInto(
  c: DisplayCurve,
  end: 'start' | 'end',
  pxPerUnit: number,
  ctrl: Float64Array,
  out: Float64Array,
): boolean {
  const g = end === 'start' ? c.segments[0] : c.segments[c.segments.length - 1];
  if (!g) return false;
  bezierFromBasis(g, c.basis, ctrl);
  const k0 = end === 'start' ? 0 : 3;
  const px = ctrl[2 * k0] ?? 0;
  const py = ctrl[2 * k0 + 1] ?? 0;
  let dx = 0;
  let dy = 0;
  for (let j = 1; j <= 3; j++) {
    const k = end === 'start' ? j : 3 - j;
    dx = px - (ctrl[2 * k] ?? 0);
    dy = py - (ctrl[2 * k + 1] ?? 0);
    if (Math.hypot(dx, dy) * pxPerUnit > 1e-6) break;
  }
  out[0] = px;
  out[1] = py;
  out[2] = dx;
  out[3] = dy;
  return true;
}
