import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BASES, cardinalBasis } from '../../../src/math/basis';
import { BEZIER_MATRIX, bezierAsGeometry, bezierFromBasis } from '../../../src/math/bezier';
import {
  CASTELJAU_FLOATS,
  CASTELJAU_KNOT_EPS,
  casteljauHalves,
  casteljauKnotHalf,
  casteljauKnotSide,
  casteljauNeighbourIndex,
  casteljauOfBasis,
  casteljauOfBezier,
  casteljauPoint,
} from '../../../src/math/casteljau';
import { curvePoint, curveTangent, type Geometry, type Mat4 } from '../../../src/math/hermite';
import type { Vec2 } from '../../../src/math/vec';
import { arbGeometry, arbT, expectClosePoint } from '../helpers';

// fast-check's doubles lean towards 0, 1 and tiny values, where a wrong lerp still lands within
// 1e-9; points a grid step apart and t inside (0, 1) make every level's error visible.
const spread = fc.integer({ min: -2000, max: 2000 }).map((n) => n / 20);
const spreadPoint = fc.tuple(spread, spread);
const arbSpreadGeometry: fc.Arbitrary<Geometry> = fc.record({
  p0: spreadPoint,
  p1: spreadPoint,
  dp0: spreadPoint,
  dp1: spreadPoint,
});
const arbInnerT = fc.integer({ min: 1, max: 999 }).map((n) => n / 1000);
const arbAnyGeometry = fc.oneof(arbGeometry, arbSpreadGeometry);
const arbAnyT = fc.oneof(arbT, arbInnerT);

/** A second de Casteljau, written independently: recursive lerps over point tuples. */
function levelsByRecursion(points: readonly Vec2[], t: number): Vec2[][] {
  if (points.length === 1) return [points.slice()];
  const next: Vec2[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i] as Vec2;
    const b = points[i + 1] as Vec2;
    next.push([(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1]]);
  }
  return [points.slice(), ...levelsByRecursion(next, t)];
}

const pointsOf = (c: Float64Array): Vec2[] => [0, 1, 2, 3].map((i) => [c[2 * i] ?? 0, c[2 * i + 1] ?? 0] as const);
const arbBasis = fc.constantFrom<Mat4>(
  ...BASES.map((b) => b.matrix),
  cardinalBasis(1, 3).matrix,
  cardinalBasis(3, 2).matrix,
);

describe('de Casteljau at t', () => {
  it('the last point is p(t) from the matrix form, in every basis', () => {
    fc.assert(
      fc.property(arbAnyGeometry, arbAnyT, arbBasis, (g: Geometry, t, m) => {
        const c = casteljauOfBasis(g, m, t, new Float64Array(CASTELJAU_FLOATS));
        expectClosePoint(casteljauPoint(c, 3, 0, [0, 0]), curvePoint(g, t, m), 1e-9);
      }),
    );
  });

  it('its levels are the lerps of lerps an independent construction makes', () => {
    fc.assert(
      fc.property(arbAnyGeometry, arbAnyT, arbBasis, (g, t, m) => {
        const ctrl = bezierFromBasis(g, m);
        const c = casteljauOfBezier(ctrl, t, new Float64Array(CASTELJAU_FLOATS));
        const levels = levelsByRecursion(pointsOf(ctrl), t);
        expect(levels.map((l) => l.length)).toEqual([4, 3, 2, 1]);
        levels.forEach((level, k) => {
          level.forEach((q, i) => {
            expectClosePoint(casteljauPoint(c, k as 0 | 1 | 2 | 3, i, [0, 0]), q, 1e-9);
          });
        });
      }),
    );
  });

  it('level 2 is the tangent at p(t): R1 − R0 = p′(t)/3, in every basis (the list says so)', () => {
    fc.assert(
      fc.property(arbAnyGeometry, arbAnyT, arbBasis, (g, t, m) => {
        const c = casteljauOfBasis(g, m, t, new Float64Array(CASTELJAU_FLOATS));
        const r0 = casteljauPoint(c, 2, 0, [0, 0]);
        const r1 = casteljauPoint(c, 2, 1, [0, 0]);
        const d = curveTangent(g, t, m);
        expectClosePoint([3 * (r1[0] - r0[0]), 3 * (r1[1] - r0[1])], d, 1e-9 * Math.max(1, Math.hypot(d[0], d[1])));
      }),
    );
  });

  it('the two halves draw the original curve over [0, t] and [t, 1]', () => {
    fc.assert(
      fc.property(arbAnyGeometry, arbAnyT, arbBasis, arbAnyT, (g, t, m, s) => {
        const c = casteljauOfBasis(g, m, t, new Float64Array(CASTELJAU_FLOATS));
        const left = new Float64Array(8);
        const right = new Float64Array(8);
        casteljauHalves(c, left, right);
        expectClosePoint(curvePoint(bezierAsGeometry(left), s, BEZIER_MATRIX), curvePoint(g, s * t, m), 1e-9);
        expectClosePoint(
          curvePoint(bezierAsGeometry(right), s, BEZIER_MATRIX),
          curvePoint(g, t + s * (1 - t), m),
          1e-9,
        );
      }),
    );
  });

  it('at t = 0 and t = 1 the construction collapses onto the end points', () => {
    const g: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [0, 3], dp1: [0, -3] };
    const m = BASES[0]?.matrix ?? [];
    const c0 = casteljauOfBasis(g, m, 0, new Float64Array(CASTELJAU_FLOATS));
    const c1 = casteljauOfBasis(g, m, 1, new Float64Array(CASTELJAU_FLOATS));
    for (const [level, i] of [
      [1, 0],
      [2, 0],
      [3, 0],
    ] as const)
      expectClosePoint(casteljauPoint(c0, level, i, [0, 0]), [-1, 0]);
    expectClosePoint(casteljauPoint(c1, 3, 0, [0, 0]), [1, 0]);
    expectClosePoint(casteljauPoint(c1, 1, 2, [0, 0]), [1, 0]);
  });
});

describe('the construction at a knot', () => {
  it('collapses at either end of its segment and nowhere inside', () => {
    expect(casteljauKnotSide(0)).toBe(-1);
    expect(casteljauKnotSide(CASTELJAU_KNOT_EPS / 2)).toBe(-1);
    expect(casteljauKnotSide(1)).toBe(1);
    expect(casteljauKnotSide(1 - CASTELJAU_KNOT_EPS / 2)).toBe(1);
    fc.assert(fc.property(arbInnerT, (t) => casteljauKnotSide(t) === 0));
    // a millionth of the way in is a real construction, not a collapsed one
    expect(casteljauKnotSide(1e-6)).toBe(0);
    expect(casteljauKnotSide(1 - 1e-6)).toBe(0);
  });

  it('where it collapses, every level is the knot it names', () => {
    fc.assert(
      fc.property(arbAnyGeometry, arbBasis, fc.constantFrom(0, 1), (g, m, t) => {
        const c = casteljauOfBasis(g, m, t, new Float64Array(CASTELJAU_FLOATS));
        const side = casteljauKnotSide(t);
        const knot = casteljauPoint(c, 0, side < 0 ? 0 : 3, [0, 0]);
        for (const [level, count] of [
          [1, 3],
          [2, 2],
          [3, 1],
        ] as const) {
          // the end of each level on the knot's side is the knot itself
          expectClosePoint(casteljauPoint(c, level, side < 0 ? 0 : count - 1, [0, 0]), knot, 1e-9);
        }
        expectClosePoint(casteljauPoint(c, 3, 0, [0, 0]), curvePoint(g, t, m), 1e-9);
      }),
    );
  });

  it('names the segment before the knot the left half and the one after it the right', () => {
    expect(casteljauKnotHalf(-1)).toBe('right');
    expect(casteljauKnotHalf(1)).toBe('left');
  });

  it('finds the other segment at the knot, round a closed spline and not past an open end', () => {
    expect(casteljauNeighbourIndex(2, 5, false, -1)).toBe(1);
    expect(casteljauNeighbourIndex(2, 5, false, 1)).toBe(3);
    expect(casteljauNeighbourIndex(0, 5, false, -1)).toBeNull();
    expect(casteljauNeighbourIndex(4, 5, false, 1)).toBeNull();
    expect(casteljauNeighbourIndex(0, 5, true, -1)).toBe(4);
    expect(casteljauNeighbourIndex(4, 5, true, 1)).toBe(0);
    expect(casteljauNeighbourIndex(2, 5, true, 0)).toBeNull();
    expect(casteljauNeighbourIndex(0, 1, true, 1)).toBeNull();
    expect(casteljauNeighbourIndex(0, 1, false, -1)).toBeNull();
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 50 }),
        fc.boolean(),
        fc.nat(),
        fc.constantFrom(-1, 1),
        (n, closed, j, side) => {
          const i = j % n;
          const k = casteljauNeighbourIndex(i, n, closed, side as -1 | 1);
          if (k === null) return !closed && (i + side < 0 || i + side >= n);
          // the neighbour's far end is this segment's knot: it sits one step along, modulo n when closed
          return k >= 0 && k < n && k !== i && (closed ? (i + side + n) % n === k : i + side === k);
        },
      ),
    );
  });
});
