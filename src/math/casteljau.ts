/**
 * De Casteljau's construction at t: the lecture's first slide, (1 − t)a + t b, applied to the four
 * Bézier points, then to the three results, then to the two; the last point is p(t). Any basis
 * reaches it through its Bézier points (bezier.ts: G_bezier = M_bezier⁻¹ · M · G; CURVES.md), so
 * the construction is the same picture for Hermite (P1 = p0 + p′0/3, P2 = p1 − p′1/3), B-spline,
 * Catmull-Rom or a typed matrix. The outer points are also the two halves' control polygons
 * (the split at t is exact: docs/bases.md).
 *
 * Layout of a construction (CASTELJAU_FLOATS floats, world units, x then y per point):
 *   level 0  P0 P1 P2 P3   floats 0 … 7   (the Bézier control polygon)
 *   level 1  Q0 Q1 Q2      floats 8 … 13  (Qi = lerp(Pi, Pi+1, t))
 *   level 2  R0 R1         floats 14 … 17 (Ri = lerp(Qi, Qi+1, t))
 *   level 3  S = p(t)      floats 18, 19
 *
 * Allocation convention: every function writes into a caller's Float64Array and returns it;
 * nothing here allocates after module load.
 */
import { bezierFromBasis } from './bezier';
import type { Geometry, Mat4 } from './hermite';

/** Floats in a construction (10 points). */
export const CASTELJAU_FLOATS = 20;
/** Points per level, level 0 (the control polygon) to level 3 (p(t)). */
export const CASTELJAU_LEVEL_SIZES: readonly [4, 3, 2, 1] = [4, 3, 2, 1];
/** Where each level's first point starts in a construction (float index). */
export const CASTELJAU_LEVEL_START: readonly [0, 8, 14, 18] = [0, 8, 14, 18];

/**
 * The construction at `t` of the cubic Bézier `ctrl` (8 floats: P0 … P3), into `out`
 * (CASTELJAU_FLOATS floats; may not alias `ctrl`).
 */
export function casteljauOfBezier(ctrl: ArrayLike<number>, t: number, out: Float64Array): Float64Array {
  for (let i = 0; i < 8; i++) out[i] = ctrl[i] ?? 0;
  let from = 0;
  let to = 8;
  // Each level lerps neighbours of the one before: 3, then 2, then 1 point.
  for (let count = 3; count >= 1; count--) {
    for (let i = 0; i < count; i++) {
      for (let k = 0; k < 2; k++) {
        const a = out[from + 2 * i + k] ?? 0;
        const b = out[from + 2 * i + 2 + k] ?? 0;
        out[to + 2 * i + k] = a + t * (b - a);
      }
    }
    from = to;
    to += 2 * count;
  }
  return out;
}

const bez = new Float64Array(8);

/** The construction at `t` of the segment [t³ t² t 1] · M · G, through its Bézier points, into `out`. */
export function casteljauOfBasis(g: Geometry, m: Mat4, t: number, out: Float64Array): Float64Array {
  return casteljauOfBezier(bezierFromBasis(g, m, bez), t, out);
}

/** Point `i` of level `level` of a construction, into `out` ([x, y]). */
export function casteljauPoint(c: ArrayLike<number>, level: 0 | 1 | 2 | 3, i: number, out: [number, number]) {
  const o = CASTELJAU_LEVEL_START[level] + 2 * i;
  out[0] = c[o] ?? 0;
  out[1] = c[o + 1] ?? 0;
  return out;
}

/** The outer points' float indices: the left half P0, Q0, R0, S and the right half S, R1, Q2, P3. */
const LEFT = [0, 8, 14, 18] as const;
const RIGHT = [18, 16, 12, 6] as const;

/**
 * The two halves' Bézier control polygons (8 floats each): over t ∈ [0, t] and [t, 1] of the
 * construction's curve, exactly (each reparametrised to its own 0 … 1).
 */
export function casteljauHalves(c: ArrayLike<number>, left: Float64Array, right: Float64Array): void {
  for (let j = 0; j < 4; j++) {
    left[2 * j] = c[LEFT[j] ?? 0] ?? 0;
    left[2 * j + 1] = c[(LEFT[j] ?? 0) + 1] ?? 0;
    right[2 * j] = c[RIGHT[j] ?? 0] ?? 0;
    right[2 * j + 1] = c[(RIGHT[j] ?? 0) + 1] ?? 0;
  }
}

/**
 * How near an end of its segment t must be for the construction to count as collapsed there
 * (a tolerance on t, which runs 0 … 1).
 */
export const CASTELJAU_KNOT_EPS = 1e-9;

/** Which end of its segment t is on: −1 the start (t = 0), 1 the end (t = 1), 0 neither. */
export type KnotSide = -1 | 0 | 1;

/**
 * The end of its segment the construction at `t` has collapsed onto: at t = 0 every level is P0,
 * at t = 1 every level is P3, so the construction is one point, the knot (Split at t leaves t
 * there). 0 when t is inside the segment.
 */
export const casteljauKnotSide = (t: number): KnotSide =>
  t <= CASTELJAU_KNOT_EPS ? -1 : t >= 1 - CASTELJAU_KNOT_EPS ? 1 : 0;

/**
 * At a knot, the two halves of the construction are the two segments meeting there: the one
 * before the knot is the left half, the one after it the right. Which half is the segment under
 * t, on `side` of it (its start: the right half; its end: the left)?
 */
export const casteljauKnotHalf = (side: -1 | 1): 'left' | 'right' => (side < 0 ? 'right' : 'left');

/**
 * The other segment meeting segment `index` (of `count`) at the knot on `side`: the one before it
 * at its start, the one after it at its end, round the ends of a closed spline. Null inside the
 * segment, at an open spline's end, or when there is one segment.
 */
export function casteljauNeighbourIndex(index: number, count: number, closed: boolean, side: KnotSide): number | null {
  if (side === 0 || count < 2) return null;
  const i = index + side;
  if (closed) return (i + count) % count;
  return i >= 0 && i < count ? i : null;
}
