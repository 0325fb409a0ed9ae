/** Join badges (splineText.ts): tallied incrementally after a knot move, they equal a full count. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { TangentRule } from '../../../../src/math/splineRules';
import type { Spline } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import {
  type JoinTally,
  joinSummary,
  joinTallyWork,
  tallyJoins,
  tallyPending,
  tallySummary,
} from '../../../../src/model/spline/splineText';
import { arbComputedRule, arbPoint, splineFrom } from './splineArbitraries';

const _arbRule: fc.Arbitrary<TangentRule> = fc.oneof(arbComputedRule, fc.constant<TangentRule>({ kind: 'bspline' }));

/** The same spline as a fresh object (no record of where it came from): computed from scratch. */
const fresh = (s: Spline): Spline => ({ ...s, knots: s.knots.map((k) => ({ ...k })) });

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

describe('join badges tallied a slice at a time', () => {
  it('equal the tally measured at once, whatever the slices (property), each slice measuring at most its budget', () => {
    fc.assert(
      fc.property(
        fc.array(arbPoint, { minLength: 2, maxLength: 40 }),
        fc.boolean(),
        fc.integer({ min: 1, max: 12 }),
        (points, closed, budget) => {
          const s = splineFrom(points, { kind: 'catmull-rom', alpha: 0.5 }, closed);
          const work = joinTallyWork(s, null);
          let tally: JoinTally | null = null;
          for (let slices = 0; !tally; slices++) {
            const before = work.measured;
            tally = work.step(budget);
            expect(work.measured - before).toBeLessThanOrEqual(budget);
            expect(slices).toBeLessThanOrEqual(points.length);
          }
          const full = tallyJoins(fresh(s), null);
          expect(tally.counts).toEqual(full.counts);
          expect(Array.from(tally.badges)).toEqual(Array.from(full.badges));
          expect(tallySummary(tally)).toBe(joinSummary(fresh(s)));
          expect(work.step(budget)).toBe(tally); // finished: no more work
        },
      ),
      { numRuns: 200 },
    );
  });

  it('re-measure only the joins a knot move changed (five of 998 at 1 000 knots)', () => {
    const pts = Array.from({ length: 1000 }, (_, i): [number, number] => [i / 100, Math.sin(i)]);
    const s = splineFrom(pts, { kind: 'catmull-rom', alpha: 0.5 });
    const fromScratch = joinTallyWork(s, null);
    expect(fromScratch.step(64)).toBeNull();
    expect(fromScratch.measured).toBe(64);
    const prev = tallyJoins(s, null);
    const moved = withKnotMoved(s, 500, [5, 0.5]); // inside the box: the spline's size stays
    const work = joinTallyWork(moved, prev);
    expect(work.step(64)).not.toBeNull();
    expect(work.measured).toBe(5);
    expect(tallyPending(moved)).toBe('998 joins: measuring…');
  });
});
