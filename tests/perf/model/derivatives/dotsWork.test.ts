/**
 * The equal-distance dots' work for a new curve (math/splineArc.ts equalLengthFill, math/arcLength.ts
 * parameterAtLength): each dot warm-starts from the one before it, so a drag frame's 64 dots take
 * fewer Newton steps and far fewer quadrature rules than solving each from its segment's start.
 * Counts of work (arcSolverWork), no timings; the dots' exactness is tests/unit/math/splineArc.test.ts.
 */
import { describe, expect, it } from 'vitest';
import { arcSolverWork, parameterAtLength } from '../../../../src/math/arcLength';
import { type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { equalLengthFill, type SplineArc, splineArcOf } from '../../../../src/math/splineArc';

const N = 64;
/** The lecture's curve with a slow start and a loop-ish bend, and a 5-segment wave. */
// [name, segments, how many times fewer rules the warm start takes at least]
const curves: [string, readonly Geometry[], number][] = [
  ['one segment', [{ p0: [-1.5, 0], p1: [1.5, 0], dp0: [0.3, 4], dp1: [6, -3] }], 3],
  [
    'five segments',
    Array.from(
      { length: 5 },
      (_, i): Geometry => ({
        p0: [i * 0.5, Math.sin(i)],
        p1: [(i + 1) * 0.5, Math.sin(i + 1)],
        dp0: [0.5, Math.cos(i)],
        dp1: [0.5, Math.cos(i + 1)],
      }),
    ),
    1.3,
  ],
];

/** Work of the N dots solved each from its segment's start (no warm start), as a reference. */
function coldFill(a: SplineArc, out: Float64Array): void {
  for (let k = 0; k < N; k++) {
    const s = (a.length * k) / (N - 1);
    let seg = 0;
    while (seg < a.pieces.length - 1 && (a.cumulative[seg + 1] ?? a.length) < s) seg++;
    const p = a.pieces[seg];
    out[k] = seg + (p ? parameterAtLength(p, s - (a.cumulative[seg] ?? 0)) : 0);
  }
}

describe('equal-distance dots for a new curve', () => {
  for (const [name, segs, fewer] of curves) {
    it(`${name}: the warm start takes fewer Newton steps and quadrature rules, to the same dots`, () => {
      const arc = splineArcOf(segs, HERMITE_MATRIX);
      const cold = new Float64Array(N);
      const warm = new Float64Array(N);
      const at = { ...arcSolverWork };
      coldFill(arc, cold);
      const coldWork = { steps: arcSolverWork.steps - at.steps, rules: arcSolverWork.rules - at.rules };
      const mid = { ...arcSolverWork };
      equalLengthFill(arc, N, warm);
      const warmWork = { steps: arcSolverWork.steps - mid.steps, rules: arcSolverWork.rules - mid.rules };
      console.info(
        `${name}, N = ${N}: Newton steps ${coldWork.steps} → ${warmWork.steps}, 8-point rules ${coldWork.rules} → ${warmWork.rules}`,
      );
      expect(warmWork.steps).toBeLessThan(coldWork.steps);
      expect(warmWork.rules).toBeLessThan(coldWork.rules / fewer);
      for (let k = 0; k < N; k++) expect(Math.abs((warm[k] ?? 0) - (cold[k] ?? 0))).toBeLessThan(1e-9);
    });
  }
});
