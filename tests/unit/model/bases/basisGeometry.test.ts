/**
 * Converting the segment between bases keeps every point; "keep the numbers" reads the same rows
 * in the new basis; sliding-window splines: B-spline is C2 everywhere, Catmull-Rom equals the
 * spline rules' uniform Catmull-Rom.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  basisSecondDerivativeAt,
  combine,
  curvePoint,
  curveTangent,
  type Geometry,
  HERMITE_MATRIX,
  type Mat4,
} from '../../../../src/math/hermite';
import { ruleTangents } from '../../../../src/math/splineRules';
import type { Vec2 } from '../../../../src/math/vec';
import { REGISTERED_CHOICES, registeredChoice } from '../../../../src/model/bases/basisChoice';
import {
  convertRows,
  geometryOfRows,
  hermiteKeepingNumbers,
  hermiteOfRows,
  hermiteRows,
  type Rows,
  rowsInBasis,
  slidingRows,
  slidingSegmentCount,
  slidingSegments,
} from '../../../../src/model/bases/basisGeometry';
import { arbGeometry, arbPoint, arbT } from '../../helpers';

/** p(t) of rows read in basis M (through the registry's matrix, independent of the conversion code). */
const pointIn = (rows: Rows, m: Mat4, t: number): Vec2 => curvePoint(geometryOfRows(rows), t, m);
const size = (g: Geometry): number => Math.max(1, ...hermiteRows(g).flatMap((p) => p.map(Math.abs)));
const close = (a: Vec2, b: Vec2, tol: number): boolean => Math.abs(a[0] - b[0]) <= tol && Math.abs(a[1] - b[1]) <= tol;

describe('converting the segment', () => {
  it('keeps p(t) in every registered basis and converts back to the same G (property, 1e-9 relative)', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        const tol = 1e-9 * size(g);
        const p = curvePoint(g, t, HERMITE_MATRIX);
        for (const b of REGISTERED_CHOICES) {
          const rows = rowsInBasis(g, b.matrix);
          expect(rows, b.id).not.toBeNull();
          if (!rows) continue;
          expect(close(pointIn(rows, b.matrix, t), p, tol), `${b.id} at t = ${t}`).toBe(true);
          const back = hermiteRows(hermiteOfRows(rows, b.matrix));
          hermiteRows(g).forEach((r, i) => {
            expect(close(back[i] ?? [0, 0], r, tol), b.id).toBe(true);
          });
        }
      }),
      { numRuns: 300 },
    );
  });

  it('between any two bases, and back (property)', () => {
    const pick = fc.constantFrom(...REGISTERED_CHOICES);
    fc.assert(
      fc.property(arbGeometry, pick, pick, arbT, (g, a, b, t) => {
        const tol = 1e-9 * size(g) * 100; // two conversions, each ‖C‖ ≤ 101
        const rowsA = hermiteRows(g);
        const rowsB = convertRows(rowsA, a.matrix, b.matrix);
        expect(rowsB).not.toBeNull();
        if (!rowsB) return;
        expect(close(pointIn(rowsB, b.matrix, t), pointIn(rowsA, a.matrix, t), tol)).toBe(true);
        const again = convertRows(rowsB, b.matrix, a.matrix);
        rowsA.forEach((r, i) => {
          expect(close(again?.[i] ?? [0, 0], r, tol)).toBe(true);
        });
      }),
      { numRuns: 300 },
    );
  });

  it('Hermite → Bézier is the lecture’s p0, p0 + p′0/3, p1 − p′1/3, p1', () => {
    const g: Geometry = { p0: [0, 0], p1: [3, 0], dp0: [3, 3], dp1: [3, -3] };
    expect(rowsInBasis(g, registeredChoice('bezier').matrix)).toEqual([
      [0, 0],
      [1, 1],
      [2, 1],
      [3, 0],
    ]);
  });

  it('a singular basis cannot hold the segment', () => {
    const linear = [0, 0, 0, 0, 0, 0, 0, 0, -1, 1, 0, 0, 1, 0, 0, 0];
    expect(rowsInBasis({ p0: [0, 0], p1: [1, 0], dp0: [1, 1], dp1: [1, 1] }, linear)).toBeNull();
  });

  it('keeping the numbers draws the same four rows in the new basis (property)', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        for (const b of REGISTERED_CHOICES) {
          const h = hermiteKeepingNumbers(g, b.matrix);
          const expected = pointIn(hermiteRows(g), b.matrix, t);
          expect(close(curvePoint(h, t, HERMITE_MATRIX), expected, 1e-9 * size(g) * 10), b.id).toBe(true);
        }
      }),
      { numRuns: 100 },
    );
    const bez = registeredChoice('bezier').matrix;
    const g: Geometry = { p0: [0, 0], p1: [1, 0], dp0: [1, 1], dp1: [2, 0] };
    expect(curvePoint(hermiteKeepingNumbers(g, bez), 1, HERMITE_MATRIX)).toEqual([2, 0]); // ends at the 4th row
  });
});

const points = fc.array(arbPoint, { minLength: 2, maxLength: 8 });
const splineSize = (ps: readonly Vec2[]): number => Math.max(1, ...ps.flatMap((p) => p.map(Math.abs)));

/** p, p′, p″ jumps at every join of a list of Hermite segments (closed: the last meets the first). */
function joinJumps(segs: readonly Geometry[], closed: boolean): { c0: number; c1: number; c2: number }[] {
  const out: { c0: number; c1: number; c2: number }[] = [];
  const n = segs.length;
  for (let i = closed ? 0 : 1; i < n; i++) {
    const a = segs[(i - 1 + n) % n];
    const b = segs[i];
    if (!a || !b) continue;
    const d = (u: Vec2, v: Vec2) => Math.hypot(u[0] - v[0], u[1] - v[1]);
    out.push({
      c0: d(curvePoint(a, 1, HERMITE_MATRIX), curvePoint(b, 0, HERMITE_MATRIX)),
      c1: d(curveTangent(a, 1, HERMITE_MATRIX), curveTangent(b, 0, HERMITE_MATRIX)),
      c2: d(
        combine(a, basisSecondDerivativeAt(1, HERMITE_MATRIX)),
        combine(b, basisSecondDerivativeAt(0, HERMITE_MATRIX)),
      ),
    });
  }
  return out;
}

describe('sliding-window splines', () => {
  it('take P = pᵢ₋₁ … pᵢ₊₂ with reflected ends (open) or wrapped (closed)', () => {
    const ps: Vec2[] = [
      [0, 0],
      [1, 0],
      [2, 1],
    ];
    expect(slidingRows(ps, false, 0)).toEqual([
      [-1, 0],
      [0, 0],
      [1, 0],
      [2, 1],
    ]);
    expect(slidingRows(ps, false, 1)).toEqual([
      [0, 0],
      [1, 0],
      [2, 1],
      [3, 2],
    ]);
    expect(slidingRows(ps, true, 2)).toEqual([
      [1, 0],
      [2, 1],
      [0, 0],
      [1, 0],
    ]);
    expect(slidingSegmentCount(3, false)).toBe(2);
    expect(slidingSegmentCount(3, true)).toBe(3);
    expect(slidingSegments(ps, true, registeredChoice('bspline').matrix)).toHaveLength(3);
  });

  it('the B-spline spline is C2 at every join, open and closed (property)', () => {
    const m = registeredChoice('bspline').matrix;
    fc.assert(
      fc.property(points, fc.boolean(), (ps, closed) => {
        const tol = 1e-9 * splineSize(ps) * 10;
        for (const j of joinJumps(slidingSegments(ps, closed, m), closed)) {
          expect(j.c0).toBeLessThanOrEqual(tol);
          expect(j.c1).toBeLessThanOrEqual(tol);
          expect(j.c2).toBeLessThanOrEqual(tol);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('the Catmull-Rom spline is C1, not C2, and passes through its knots', () => {
    const m = registeredChoice('catmull-rom').matrix;
    const ps: Vec2[] = [
      [0, 0],
      [1, 2],
      [3, -1],
      [4, 0],
    ];
    const segs = slidingSegments(ps, false, m);
    segs.forEach((g, i) => {
      expect(g.p0).toEqual(ps[i]);
    });
    const jumps = joinJumps(segs, false);
    expect(jumps.every((j) => j.c1 < 1e-12)).toBe(true);
    expect(jumps.some((j) => j.c2 > 1)).toBe(true);
  });

  it('Catmull-Rom through the window equals the rules’ uniform Catmull-Rom as Hermite segments (property)', () => {
    const m = registeredChoice('catmull-rom').matrix;
    fc.assert(
      fc.property(points, fc.boolean(), (ps, closed) => {
        const tol = 1e-9 * splineSize(ps) * 10;
        const { ins, outs } = ruleTangents(ps, closed, { kind: 'catmull-rom', alpha: 0 });
        slidingSegments(ps, closed, m).forEach((g, i) => {
          const j = (i + 1) % ps.length;
          const expected: Geometry = {
            p0: ps[i] ?? [0, 0],
            p1: ps[j] ?? [0, 0],
            dp0: outs[i] ?? [0, 0],
            dp1: ins[j] ?? [0, 0],
          };
          hermiteRows(expected).forEach((r, k) => {
            expect(close(hermiteRows(g)[k] ?? [0, 0], r, tol), `${i}.${k}`).toBe(true);
          });
        });
      }),
      { numRuns: 300 },
    );
  });
});
