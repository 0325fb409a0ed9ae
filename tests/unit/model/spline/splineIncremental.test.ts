/**
 * A drag moves one knot: under a local rule the tangents and segments of the new spline are
 * patched from the old one's (spline.ts), never recomputed for every knot. They must equal a
 * full computation exactly, for every rule, open or closed, over a chain of moves.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { TangentRule } from '../../../../src/math/splineRules';
import { knotTangents, type Spline, segments, splineSize } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { type JoinTally, joinSummary, tallyJoins } from '../../../../src/model/spline/splineText';
import { arbComputedRule, arbPoint, arbPoints, splineFrom } from './splineArbitraries';

const arbRule: fc.Arbitrary<TangentRule> = fc.oneof(arbComputedRule, fc.constant<TangentRule>({ kind: 'bspline' }));

/** The same spline as a fresh object (no record of where it came from): computed from scratch. */
const fresh = (s: Spline): Spline => ({ ...s, knots: s.knots.map((k) => ({ ...k })) });

describe('patched tangents and segments after a knot move', () => {
  it('equal a full computation for every rule, open or closed, over a chain of moves (property)', () => {
    fc.assert(
      fc.property(
        arbPoints,
        arbRule,
        fc.boolean(),
        fc.array(fc.tuple(fc.nat(), arbPoint), { minLength: 1, maxLength: 6 }),
        (points, rule, closed, moves) => {
          let s = splineFrom(points, rule, closed);
          segments(s); // the first spline's results are memoised, as in the app
          for (const [k, p] of moves) {
            s = withKnotMoved(s, k % points.length, p);
            const full = fresh(s);
            expect(knotTangents(s)).toEqual(knotTangents(full));
            expect(segments(s)).toEqual(segments(full));
            expect(splineSize(s)).toBe(splineSize(full));
          }
        },
      ),
      { numRuns: 500 },
    );
  });
});

describe('join badges tallied after a knot move', () => {
  it('equal a full count over a chain of moves on and off a line (C2 joins become C1 and back; property)', () => {
    // Evenly spaced collinear knots under uniform Catmull-Rom: every join is C2 (the curve is the
    // line); a knot moved off it breaks C2 at the joins of the segments it changes.
    const line = Array.from({ length: 24 }, (_, i): [number, number] => [i / 4, i / 8]);
    fc.assert(
      fc.property(
        fc.boolean(),
        fc.array(fc.tuple(fc.nat(), fc.boolean(), arbPoint), { minLength: 1, maxLength: 12 }),
        (closed, moves) => {
          let s = splineFrom(line, { kind: 'catmull-rom', alpha: 0 }, closed);
          let tally: JoinTally | null = tallyJoins(s, null);
          joinSummary(s);
          for (const [k, back, p] of moves) {
            const i = k % line.length;
            s = withKnotMoved(s, i, back ? (line[i] ?? p) : p);
            tally = tallyJoins(s, tally);
            const full = tallyJoins(fresh(s), null);
            expect(tally.counts).toEqual(full.counts);
            expect(Array.from(tally.badges)).toEqual(Array.from(full.badges));
            expect(joinSummary(s)).toBe(joinSummary(fresh(s)));
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});
