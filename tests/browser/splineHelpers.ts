/** Splines for the renderer tests: made through the model's own constructor, plus CPU references. */
import { curvePoint, type Geometry, type Mat4 } from '../../src/math/hermite';
import type { TangentRule } from '../../src/math/splineRules';
import type { Knot, Spline } from '../../src/model/spline/spline';
import { splineOf } from '../../src/model/spline/spline';

type P = [number, number];

/** A spline through `points` with manual tangents `tangents[i] = [in, out]` (default zero) or a rule. */
export function makeSpline(
  points: readonly P[],
  rule: TangentRule = { kind: 'catmull-rom', alpha: 0 },
  closed = false,
  tangents: readonly (readonly [P, P])[] = [],
): Spline {
  const knots: Knot[] = points.map((p, i) => ({
    p,
    in: tangents[i]?.[0] ?? [0, 0],
    out: tangents[i]?.[1] ?? [0, 0],
    join: 'C0',
  }));
  const made = splineOf(knots, rule, closed);
  if (!made.ok) throw new Error(made.errors.join(' '));
  return made.value;
}

/** Rotate v by `deg` degrees. */
export const rotate = (v: P, deg: number): P => {
  const a = (deg * Math.PI) / 180;
  return [v[0] * Math.cos(a) - v[1] * Math.sin(a), v[0] * Math.sin(a) + v[1] * Math.cos(a)];
};

/**
 * A manual spline with sharp C0 corners at every knot: each segment leaves at +bend° from its
 * chord and arrives at −bend°, so the tangent turns by 2·bend plus the chord's turn at each knot.
 */
export function cornerSpline(points: readonly P[], closed: boolean, bend = 35): Spline {
  const n = points.length;
  const tangents: [P, P][] = points.map(() => [
    [0, 0],
    [0, 0],
  ]);
  const count = closed ? n : n - 1;
  for (let i = 0; i < count; i++) {
    const a = points[i] as P;
    const b = points[(i + 1) % n] as P;
    const chord: P = [b[0] - a[0], b[1] - a[1]];
    (tangents[i] as [P, P])[1] = rotate(chord, bend);
    (tangents[(i + 1) % n] as [P, P])[0] = rotate(chord, -bend);
  }
  return makeSpline(points, { kind: 'manual' }, closed, tangents);
}

/** The whole chain as a dense polyline through `map` (e.g. world → device px), flat [x, y, …]. */
export function chainPolyline(
  segs: readonly Geometry[],
  basis: Mat4,
  map: (p: readonly [number, number]) => readonly [number, number],
  perSegment = 600,
): Float64Array {
  const out = new Float64Array(2 * (segs.length * perSegment + 1));
  let o = 0;
  segs.forEach((g, i) => {
    for (let k = i === 0 ? 0 : 1; k <= perSegment; k++) {
      const [x, y] = map(curvePoint(g, k / perSegment, basis));
      out[o++] = x;
      out[o++] = y;
    }
  });
  return out.subarray(0, o);
}
