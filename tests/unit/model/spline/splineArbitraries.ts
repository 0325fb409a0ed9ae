/** Shared fast-check arbitraries and samplers for the spline tests (not a test file itself). */
import fc from 'fast-check';
import type { ComputedRule, TangentRule } from '../../../../src/math/splineRules';
import type { Vec2 } from '../../../../src/math/vec';
import {
  type JoinKind,
  type Knot,
  type Spline,
  segmentCount,
  splinePoint,
  splineSize,
} from '../../../../src/model/spline/spline';

/** A coordinate in [−100, 100] without −0 (links write −0 as 0). */
export const arbCoord = fc.double({ min: -100, max: 100, noNaN: true }).map((v) => v + 0);
/** A point with coordinates in [−100, 100]. */
export const arbPoint: fc.Arbitrary<Vec2> = fc.tuple(arbCoord, arbCoord);
/** 2 … 12 knot points. */
export const arbPoints = fc.array(arbPoint, { minLength: 2, maxLength: 12 });
/** A join kind. */
export const arbJoin: fc.Arbitrary<JoinKind> = fc.constantFrom('C0', 'G1', 'C1');
/** A value in [lo, hi] without −0. */
const inRange = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true }).map((v) => v + 0);

/** Every computed rule with parameters inside the link's ranges. */
export const arbComputedRule: fc.Arbitrary<ComputedRule> = fc.oneof(
  inRange(0, 1).map((alpha): ComputedRule => ({ kind: 'catmull-rom', alpha })),
  inRange(-1, 1).map((tension): ComputedRule => ({ kind: 'cardinal', tension })),
  fc
    .tuple(inRange(-1, 1), inRange(-1, 1), inRange(-1, 1))
    .map(([tension, bias, continuity]): ComputedRule => ({ kind: 'kb', tension, bias, continuity })),
  fc.constant<ComputedRule>({ kind: 'natural' }),
);

/** A manual spline with arbitrary tangents and joins (the joins are not enforced). */
export const arbManualSpline: fc.Arbitrary<Spline> = fc
  .tuple(fc.array(fc.tuple(arbPoint, arbPoint, arbPoint, arbJoin), { minLength: 2, maxLength: 10 }), fc.boolean())
  .map(([entries, closed]) => ({
    closed,
    rule: { kind: 'manual' } as TangentRule,
    knots: entries.map(([p, inT, out, join]): Knot => ({ p, in: inT, out, join })),
  }));

/** A spline under a computed rule; its knots' own tangents are zero, as a link reads them. */
export const arbComputedSpline: fc.Arbitrary<Spline> = fc
  .tuple(arbPoints, arbComputedRule, fc.boolean())
  .map(([points, rule, closed]) => ({
    closed,
    rule,
    knots: points.map((p): Knot => ({ p, in: [0, 0], out: [0, 0], join: 'C1' })),
  }));

/** A spline from points under a rule (zero manual tangents). */
export const splineFrom = (points: readonly Vec2[], rule: TangentRule, closed = false): Spline => ({
  closed,
  rule,
  knots: points.map((p): Knot => ({ p, in: [0, 0], out: [0, 0], join: 'C1' })),
});

/** The tolerance CURVES.md asks for: 1e-9 relative to the curve's size (at least 1 world unit). */
export const relTol = (s: Spline): number => 1e-9 * Math.max(1, splineSize(s));

/** The largest distance between two splines sampled at the same u (`samples` per segment). */
export function maxGap(a: Spline, b: Spline, samples = 16): number {
  let gap = 0;
  const n = segmentCount(a);
  for (let k = 0; k <= n * samples; k++) {
    const u = k / samples;
    const p = splinePoint(a, u);
    const q = splinePoint(b, u);
    gap = Math.max(gap, Math.hypot(p[0] - q[0], p[1] - q[1]));
  }
  return gap;
}
