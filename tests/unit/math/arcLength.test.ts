import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthAt, arcLengthOf, parameterAtLength } from '../../../src/math/arcLength';
import { BEZIER_MATRIX, bezierAsGeometry, bezierFromBasis } from '../../../src/math/bezier';
import { curvatureAt, derivativeOf, derivativeRowAt, speedAt, velocityAt } from '../../../src/math/derivative';
import { type Geometry, HERMITE_MATRIX } from '../../../src/math/hermite';
import { arbGeometry, arbT, expectClosePoint } from '../helpers';
import { cuspAt, phCubic, refSpeed, simpson, within } from './derivativeRefs';

const line: Geometry = { p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [3, 1], dp1: [3, 1] };
const eased: Geometry = { p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [0, 0], dp1: [0, 0] };
const cusp: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] };

describe('the derivative', () => {
  it('is the derivative row times M · G', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        const d = derivativeOf(g, HERMITE_MATRIX);
        expectClosePoint(velocityAt(d, t), derivativeRowAt(g, HERMITE_MATRIX, t), 1e-9);
        expect(within(speedAt(d, t), refSpeed(g)(t), 1e-9)).toBe(true);
      }),
    );
  });

  it('κ of a straight line is 0 and of a Pythagorean-hodograph cubic its closed form', () => {
    const d = derivativeOf(line, HERMITE_MATRIX);
    for (const t of [0, 0.3, 1]) expect(Math.abs(curvatureAt(d, t))).toBeLessThan(1e-12);
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 3, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        arbT,
        (u0, u1, v0, v1, t) => {
          fc.pre(Math.hypot(u0 + u1 * t, v0 + v1 * t) > 0.1);
          const ph = phCubic(u0, u1, v0, v1, [0.3, -0.2]);
          expect(within(curvatureAt(derivativeOf(ph.g, HERMITE_MATRIX), t), ph.kappa(t))).toBe(true);
        },
      ),
    );
  });

  it('κ is undefined (NaN) where p′ = 0', () => {
    expect(curvatureAt(derivativeOf(cusp, HERMITE_MATRIX), 0.5)).toBeNaN();
  });
});

describe('arc length', () => {
  it('of a straight line is the chord, s(t) linear; eased, s = (3t² − 2t³)·chord', () => {
    const a = arcLengthOf(line, HERMITE_MATRIX);
    expect(within(a.length, Math.sqrt(10))).toBe(true);
    const e = arcLengthOf(eased, HERMITE_MATRIX);
    for (const t of [0.1, 0.25, 0.5, 0.9]) {
      expect(within(arcLengthAt(a, t), Math.sqrt(10) * t)).toBe(true);
      expect(within(arcLengthAt(e, t), (3 * t * t - 2 * t ** 3) * Math.sqrt(10))).toBe(true);
    }
  });

  it('of a Pythagorean-hodograph cubic is its closed form s(t)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        arbT,
        (u0, u1, v0, v1, t) => {
          const ph = phCubic(u0, u1, v0, v1, [1, 2]);
          const a = arcLengthOf(ph.g, HERMITE_MATRIX);
          expect(within(a.length, ph.s(1))).toBe(true);
          expect(within(arcLengthAt(a, t), ph.s(t))).toBe(true);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('agrees with an adaptive Simpson reference within 1e-6 of the length, cusps included', () => {
    const check = (g: Geometry, t: number) => {
      const a = arcLengthOf(g, HERMITE_MATRIX);
      const ref = simpson(refSpeed(g), 0, t, 1e-11 * (1 + a.length));
      const full = simpson(refSpeed(g), 0, 1, 1e-11 * (1 + a.length));
      expect(Math.abs(arcLengthAt(a, t) - ref)).toBeLessThanOrEqual(1e-6 * Math.max(1, full));
    };
    fc.assert(fc.property(arbGeometry, arbT, check), { numRuns: 150 });
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        fc.tuple(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true })),
        fc.tuple(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true })),
        arbT,
        (t0, a, b, t) => check(cuspAt(t0, a, b), t),
      ),
      { numRuns: 150 },
    );
    check(cusp, 0.7);
  });

  it('is the same curve’s length in the Bézier basis', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        const h = arcLengthOf(g, HERMITE_MATRIX).length;
        const b = arcLengthOf(bezierAsGeometry(bezierFromBasis(g, HERMITE_MATRIX)), BEZIER_MATRIX).length;
        expect(within(b, h, 1e-9)).toBe(true);
      }),
    );
  });

  it('inverts: s(t(s)) = s, by Newton on the quadrature', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, f) => {
        const a = arcLengthOf(g, HERMITE_MATRIX);
        const t = parameterAtLength(a, f * a.length);
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThanOrEqual(1);
        expect(Math.abs(arcLengthAt(a, t) - f * a.length)).toBeLessThanOrEqual(1e-9 * Math.max(1, a.length));
      }),
    );
    const c = arcLengthOf(cusp, HERMITE_MATRIX);
    expect(parameterAtLength(c, c.length / 2)).toBeCloseTo(0.5, 9);
  });
});
