/**
 * Arc length, its inverse and the features over a spline's segments on the global parameter
 * u ∈ [0, n] (segment ⌊u⌋ at local t = u − ⌊u⌋, CURVES.md): s(u) runs over every segment.
 *
 * Allocation convention: a `SplineArc` is built once per list of segments (the model memoises it
 * by the segments' identity, and each segment's piece by that segment's); s(u), u(s) and the
 * equal-spacing fills allocate nothing.
 */
import { type ArcLength, arcLengthAt, arcLengthOf, parameterAtLength } from './arcLength';
import { type Feature, segmentFeatures } from './features';
import type { Geometry, Mat4 } from './hermite';

/** Every segment prepared for arc length, and the length before each. */
export interface SplineArc {
  readonly pieces: readonly ArcLength[];
  /** cumulative[i] = s at the start of segment i; cumulative[n] = the whole length. */
  readonly cumulative: Float64Array;
  readonly length: number;
}

/** A spline's arc length over segments `segs` in basis m. */
export function splineArcOf(segs: readonly Geometry[], m: Mat4): SplineArc {
  return splineArcFrom(segs.map((g) => arcLengthOf(g, m)));
}

/** A spline's arc length from its segments' own, in order (`pieces` is kept, not copied). */
export function splineArcFrom(pieces: readonly ArcLength[]): SplineArc {
  const cumulative = new Float64Array(pieces.length + 1);
  for (let i = 0; i < pieces.length; i++) cumulative[i + 1] = (cumulative[i] ?? 0) + (pieces[i]?.length ?? 0);
  return { pieces, cumulative, length: cumulative[pieces.length] ?? 0 };
}

/** s(u) (world units), u clamped to [0, n]. */
export function splineArcLengthAt(a: SplineArc, u: number): number {
  const n = a.pieces.length;
  if (n === 0 || !(u > 0)) return 0;
  if (u >= n) return a.length;
  const i = Math.floor(u);
  const p = a.pieces[i];
  return (a.cumulative[i] ?? 0) + (p ? arcLengthAt(p, u - i) : 0);
}

/** The u with s(u) = s (s clamped to [0, length]); a segment of length 0 is skipped over. */
export function splineParameterAtLength(a: SplineArc, s: number): number {
  const n = a.pieces.length;
  if (n === 0 || !(s > 0)) return 0;
  if (s >= a.length) return n;
  // The first segment whose end is past s (binary search over the cumulative lengths).
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((a.cumulative[mid + 1] ?? a.length) < s) lo = mid + 1;
    else hi = mid;
  }
  const p = a.pieces[lo];
  return lo + (p ? parameterAtLength(p, s - (a.cumulative[lo] ?? 0)) : 0);
}

/** N parameter values u at equal steps of u from 0 to n into `out` (N ≥ 2). */
export function equalParameterFill(a: SplineArc, count: number, out: Float32Array | Float64Array): void {
  const n = a.pieces.length;
  for (let k = 0; k < count; k++) out[k] = (n * k) / (count - 1);
  out[count - 1] = n;
}

/**
 * N parameter values u at equal steps of arc length from 0 to the length into `out` (N ≥ 2); a
 * curve of length 0 (every point the same) gets the equal steps of u.
 */
export function equalLengthFill(a: SplineArc, count: number, out: Float32Array | Float64Array): void {
  if (!(a.length > 0)) {
    equalParameterFill(a, count, out);
    return;
  }
  // In order of s, each dot warm-starts from the one before when they share a segment (the
  // quadrature then runs over the gap between them, not from the segment's start:
  // arcLength.ts parameterAtLength), and the segment is found by walking the cumulative lengths
  // on from the last one.
  const n = a.pieces.length;
  let seg = 0;
  let prevSeg = -1;
  let prevT = 0;
  let prevS = 0;
  out[0] = 0;
  for (let k = 1; k < count - 1; k++) {
    const s = (a.length * k) / (count - 1);
    while (seg < n - 1 && (a.cumulative[seg + 1] ?? a.length) < s) seg++;
    const p = a.pieces[seg];
    const local = s - (a.cumulative[seg] ?? 0);
    const t = p ? (seg === prevSeg ? parameterAtLength(p, local, prevT, prevS) : parameterAtLength(p, local)) : 0;
    out[k] = seg + t;
    prevSeg = seg;
    prevT = t;
    // s(t) as the solver left it (within its tolerance of `local`), the next dot's base.
    prevS = local;
  }
  // length·k/k need not round back to the length: the last dot is the end, exactly.
  out[count - 1] = n;
}

/** A feature of a spline: the segment (from 0) it is in and the feature in that segment's local t. */
export interface SplineFeature extends Feature {
  readonly segment: number;
}

/** Every segment's features, in order of u (each names its segment and local t). */
export function splineFeatures(segs: readonly Geometry[], m: Mat4, arc: SplineArc): readonly SplineFeature[] {
  return splineFeaturesFrom(segs.map((g, segment) => segmentFeatures(g, m, arc.pieces[segment])));
}

/** The spline's features from every segment's own (`segmentFeatures`, in order of the segments). */
export function splineFeaturesFrom(perSegment: readonly (readonly Feature[])[]): readonly SplineFeature[] {
  const out: SplineFeature[] = [];
  perSegment.forEach((list, segment) => {
    for (const f of list) out.push(Object.freeze({ ...f, segment }));
  });
  return Object.freeze(out);
}
