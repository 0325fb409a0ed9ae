import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  basisAt,
  basisDerivativeAt,
  basisPolynomial,
  bezierControlPoints,
  coefficients,
  curvePoint,
  curveTangent,
  entry,
  HERMITE_MATRIX,
  polynomialAt,
} from '../../../src/math/hermite';
import { lerp } from '../../../src/math/vec';
import { arbGeometry, arbPoint, arbT, expectClosePoint } from '../helpers';

// Tolerance for coordinates up to 100: a few ulps of the largest intermediate.
const TOL = 1e-9;

describe('the Hermite matrix', () => {
  it('is the lecture matrix, row-major', () => {
    // Written out again here on purpose: the test is the independent check of the one copy in src.
    const slide = [
      [2, -2, 1, 1],
      [-3, 3, -2, -1],
      [0, 0, 1, 0],
      [1, 0, 0, 0],
    ];
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) expect(entry(HERMITE_MATRIX, r, c)).toBe(slide[r]?.[c]);
    expect(Object.isFrozen(HERMITE_MATRIX)).toBe(true);
  });

  it('has columns that are the lecture basis polynomials', () => {
    // (2t³−3t²+1), (−2t³+3t²), (t³−2t²+t), (t³−t²) as [t³ t² t 1] weights
    expect(basisPolynomial(0, HERMITE_MATRIX)).toEqual([2, -3, 0, 1]);
    expect(basisPolynomial(1, HERMITE_MATRIX)).toEqual([-2, 3, 0, 0]);
    expect(basisPolynomial(2, HERMITE_MATRIX)).toEqual([1, -2, 1, 0]);
    expect(basisPolynomial(3, HERMITE_MATRIX)).toEqual([1, -1, 0, 0]);
  });
});

describe('the basis functions', () => {
  it('H0 + H1 = 1 for every t', () => {
    fc.assert(
      fc.property(arbT, (t) => {
        const [h0, h1] = basisAt(t, HERMITE_MATRIX);
        expect(h0 + h1).toBeCloseTo(1, 12);
      }),
    );
  });

  it('interpolate the ends: H0(0)=1, H1(1)=1, and H2, H3 vanish at both ends', () => {
    expect(basisAt(0, HERMITE_MATRIX)).toEqual([1, 0, 0, 0]);
    expect(basisAt(1, HERMITE_MATRIX)).toEqual([0, 1, 0, 0]);
  });

  it('have derivative 1 at the right end for the tangents: H2′(0)=1, H3′(1)=1, others 0', () => {
    expect(basisDerivativeAt(0, HERMITE_MATRIX)).toEqual([0, 0, 1, 0]);
    expect(basisDerivativeAt(1, HERMITE_MATRIX)).toEqual([0, 0, 0, 1]);
  });

  it('equal the lecture basis form (2t³−3t²+1, −2t³+3t², t³−2t²+t, t³−t²)', () => {
    fc.assert(
      fc.property(arbT, (t) => {
        const [h0, h1, h2, h3] = basisAt(t, HERMITE_MATRIX);
        expect(h0).toBeCloseTo(2 * t ** 3 - 3 * t ** 2 + 1, 12);
        expect(h1).toBeCloseTo(-2 * t ** 3 + 3 * t ** 2, 12);
        expect(h2).toBeCloseTo(t ** 3 - 2 * t ** 2 + t, 12);
        expect(h3).toBeCloseTo(t ** 3 - t ** 2, 12);
      }),
    );
  });
});

describe('p(t) and p′(t)', () => {
  it('meet the four Hermite conditions for random geometry', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        expectClosePoint(curvePoint(g, 0, HERMITE_MATRIX), g.p0, TOL);
        expectClosePoint(curvePoint(g, 1, HERMITE_MATRIX), g.p1, TOL);
        expectClosePoint(curveTangent(g, 0, HERMITE_MATRIX), g.dp0, TOL);
        expectClosePoint(curveTangent(g, 1, HERMITE_MATRIX), g.dp1, TOL);
      }),
    );
  });

  it('matrix form = basis form = polynomial in the lecture A–D', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        const p = curvePoint(g, t, HERMITE_MATRIX);
        const basisForm = [0, 1].map(
          (k) =>
            (2 * t ** 3 - 3 * t ** 2 + 1) * g.p0[k]! +
            (-2 * t ** 3 + 3 * t ** 2) * g.p1[k]! +
            (t ** 3 - 2 * t ** 2 + t) * g.dp0[k]! +
            (t ** 3 - t ** 2) * g.dp1[k]!,
        ) as [number, number];
        expectClosePoint(p, basisForm, 1e-8);
        const c = coefficients(g, HERMITE_MATRIX);
        expectClosePoint(p, [polynomialAt(c.x, t), polynomialAt(c.y, t)], 1e-8);
      }),
    );
  });

  it('coefficients are the lecture solve formulas A = 2x0 − 2x1 + x′0 + x′1 …', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        const c = coefficients(g, HERMITE_MATRIX);
        for (const [k, co] of [
          [0, c.x],
          [1, c.y],
        ] as const) {
          const [x0, x1, dx0, dx1] = [g.p0[k], g.p1[k], g.dp0[k], g.dp1[k]];
          expect(co[0]).toBeCloseTo(2 * x0 - 2 * x1 + dx0 + dx1, 9);
          expect(co[1]).toBeCloseTo(-3 * x0 + 3 * x1 - 2 * dx0 - dx1, 9);
          expect(co[2]).toBeCloseTo(dx0, 12);
          expect(co[3]).toBeCloseTo(x0, 12);
        }
      }),
    );
  });

  it('p′ matches a central finite difference of p', () => {
    fc.assert(
      fc.property(arbGeometry, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (g, t) => {
        const h = 1e-5;
        const a = curvePoint(g, t - h, HERMITE_MATRIX);
        const b = curvePoint(g, t + h, HERMITE_MATRIX);
        const fd: [number, number] = [(b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h)];
        // Truncation error is h²·p‴/6 ≈ 1e-8·|p‴|; rounding ≈ 1e-16·100/1e-5 = 1e-9.
        expectClosePoint(curveTangent(g, t, HERMITE_MATRIX), fd, 1e-4);
      }),
    );
  });

  it('the Bézier conversion draws the same curve', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        const [b0, b1, b2, b3] = bezierControlPoints(g);
        // de Casteljau, independent of the matrix
        const q0 = lerp(b0, b1, t);
        const q1 = lerp(b1, b2, t);
        const q2 = lerp(b2, b3, t);
        const r0 = lerp(q0, q1, t);
        const r1 = lerp(q1, q2, t);
        expectClosePoint(lerp(r0, r1, t), curvePoint(g, t, HERMITE_MATRIX), 1e-8);
      }),
    );
  });
});

describe('lerp', () => {
  it('p0 + t(p1 − p0) = (1 − t)p0 + t p1, with p(0) = p0 and p(1) = p1', () => {
    fc.assert(
      fc.property(arbPoint, arbPoint, arbT, (p0, p1, t) => {
        const p = lerp(p0, p1, t);
        expectClosePoint(p, [(1 - t) * p0[0] + t * p1[0], (1 - t) * p0[1] + t * p1[1]], 1e-9);
        expectClosePoint(lerp(p0, p1, 0), p0, 0);
        expectClosePoint(lerp(p0, p1, 1), p1, 1e-12);
      }),
    );
  });
});

describe('M is the inverse of the conditions system (lecture step 5 → step 7)', () => {
  it('C is the four conditions: x(0) = D, x(1) = A + B + C + D, x′(0) = C, x′(1) = 3A + 2B + C', async () => {
    const { hermiteConditions } = await import('../../../src/math/hermite');
    // biome-ignore format: the 4×4 layout
    expect(hermiteConditions()).toEqual([
      0, 0, 0, 1,
      1, 1, 1, 1,
      0, 0, 1, 0,
      3, 2, 1, 0,
    ]);
  });
  it('inverting C gives the lecture’s M exactly, and M · C = I', async () => {
    const { hermiteConditions, invert4, matMul, HERMITE_MATRIX } = await import('../../../src/math/hermite');
    expect(invert4(hermiteConditions())).toEqual([...HERMITE_MATRIX]);
    expect(matMul(HERMITE_MATRIX, hermiteConditions())).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });
  it('a singular matrix has no inverse; random invertible ones round-trip', async () => {
    const { invert4, matMul } = await import('../../../src/math/hermite');
    expect(invert4([1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1])).toBeNull();
    const fc = (await import('fast-check')).default;
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -9, max: 9 }), { minLength: 16, maxLength: 16 }), (m) => {
        const inv = invert4(m);
        if (!inv) return true;
        const id = matMul(m, inv);
        return id.every((v, i) => Math.abs(v - (i % 5 === 0 ? 1 : 0)) < 1e-6);
      }),
      { numRuns: 500 },
    );
  });
});
