import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { combToothInto, OSCULATING_FLAT, osculatingCircleInto } from '../../../src/math/comb';
import { curvatureAt, derivativeOf, pointAt, velocityAt } from '../../../src/math/derivative';
import { HERMITE_MATRIX } from '../../../src/math/hermite';
import { vec2 } from '../../../src/math/vec';
import { arbGeometry, arbT, expectClosePoint } from '../helpers';

// p(t) = (t, t²): κ(0) = 2, the osculating circle at 0 has centre (0, ½) and radius ½.
const parabola = derivativeOf({ p0: [0, 0], p1: [1, 1], dp0: [1, 0], dp1: [1, 2] }, HERMITE_MATRIX);
const line = derivativeOf({ p0: [0, 0], p1: [3, 1], dp0: [3, 1], dp1: [3, 1] }, HERMITE_MATRIX);
// A zero start tangent: p′(0) = 0.
const cusp = derivativeOf({ p0: [0, 0], p1: [1, 0], dp0: [0, 0], dp1: [0, 3] }, HERMITE_MATRIX);

describe('the curvature comb tooth', () => {
  it('is n · κ · scale on the side the curve turns (a parabola: (0, 2) at t = 0, scale 1)', () => {
    expectClosePoint(combToothInto(parabola, 0, 1, 10, vec2()), [0, 2], 1e-12);
    expectClosePoint(combToothInto(parabola, 0, 0.25, 10, vec2()), [0, 0.5], 1e-12);
  });

  it('is clamped to the longest tooth', () => {
    expectClosePoint(combToothInto(parabola, 0, 1, 0.5, vec2()), [0, 0.5], 1e-12);
  });

  it('is zero on a straight line and where p′ = 0 (no NaN)', () => {
    expectClosePoint(combToothInto(line, 0.3, 1, 10, vec2()), [0, 0], 1e-12);
    const out = combToothInto(cusp, 0, 1, 10, vec2());
    expect(out).toEqual([0, 0]);
  });

  it('fast-check: perpendicular to p′, |tooth| = min(|κ|·scale, max), turned toward p″', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, fc.double({ min: 0.01, max: 10, noNaN: true }), (g, t, scale) => {
        const d = derivativeOf(g, HERMITE_MATRIX);
        const v = velocityAt(d, t);
        const speed = Math.hypot(v[0], v[1]);
        fc.pre(speed > 1e-3);
        const kappa = curvatureAt(d, t);
        const max = 5;
        const tooth = combToothInto(d, t, scale, max, vec2());
        const len = Math.hypot(tooth[0], tooth[1]);
        expect(Math.abs(len - Math.min(Math.abs(kappa) * scale, max))).toBeLessThanOrEqual(1e-9 * (1 + len));
        expect(Math.abs(tooth[0] * v[0] + tooth[1] * v[1])).toBeLessThanOrEqual(1e-9 * speed * (1 + len));
        // Left of p′ where κ > 0.
        const side = v[0] * tooth[1] - v[1] * tooth[0];
        if (len > 1e-9) expect(Math.sign(side)).toBe(Math.sign(kappa));
      }),
    );
  });
});

describe('the osculating circle', () => {
  it('of a parabola at its vertex: centre (0, ½), radius ½', () => {
    const c = new Float64Array(3);
    expect(osculatingCircleInto(parabola, 0, 1, c)).toBe(true);
    expectClosePoint([c[0] ?? 0, c[1] ?? 0], [0, 0.5], 1e-12);
    expect(c[2]).toBeCloseTo(0.5, 12);
  });

  it('is hidden where κ ≈ 0 and where p′ = 0', () => {
    const c = new Float64Array(3);
    expect(osculatingCircleInto(line, 0.5, 1, c)).toBe(false);
    expect(osculatingCircleInto(cusp, 0, 1, c)).toBe(false);
    // κ = 2: radius ½ is within OSCULATING_FLAT · size for size > 1/2000, not below.
    expect(osculatingCircleInto(parabola, 0, 1.2 / (2 * OSCULATING_FLAT), c)).toBe(true);
    expect(osculatingCircleInto(parabola, 0, 0.8 / (2 * OSCULATING_FLAT), c)).toBe(false);
  });

  it('fast-check: it touches the curve to second order (|p(t ± h) − c| − r is O(h³))', () => {
    fc.assert(
      fc.property(arbGeometry, fc.double({ min: 0.1, max: 0.9, noNaN: true }), (g, t) => {
        const d = derivativeOf(g, HERMITE_MATRIX);
        const v = velocityAt(d, t);
        const speed = Math.hypot(v[0], v[1]);
        fc.pre(speed > 1);
        const c = new Float64Array(3);
        fc.pre(osculatingCircleInto(d, t, 1, c));
        const r = c[2] ?? 0;
        fc.pre(r > 0.1 && r < 100);
        const p = pointAt(d, t);
        expect(Math.abs(Math.hypot(p[0] - (c[0] ?? 0), p[1] - (c[1] ?? 0)) - r)).toBeLessThan(1e-9 * (1 + r));
        // Halving h shrinks the gap ~8× (third order), where a wrong radius shrinks it only 4×.
        const gap = (h: number) => {
          const q = pointAt(d, t + h);
          return Math.abs(Math.hypot(q[0] - (c[0] ?? 0), q[1] - (c[1] ?? 0)) - r);
        };
        const h = (1e-3 * r) / speed;
        const g1 = gap(h);
        const g2 = gap(h / 2);
        fc.pre(g1 > 1e-11 * (1 + r));
        expect(g2 / g1).toBeLessThan(0.2);
      }),
    );
  });
});
