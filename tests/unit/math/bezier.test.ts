import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  BEZIER_MATRIX,
  bezierAsGeometry,
  bezierFromBasis,
  bezierPiece,
  toBezierMatrix,
} from '../../../src/math/bezier';
import {
  bezierControlPoints,
  curvePoint,
  HERMITE_MATRIX,
  invert4,
  LERP_MATRIX,
  matMul,
} from '../../../src/math/hermite';
import { arbGeometry, arbT, expectClosePoint } from '../helpers';

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

describe('basis → Bézier through the matrices', () => {
  it('M_bezier⁻¹ · M_bezier is the identity', () => {
    const p = matMul(invert4(BEZIER_MATRIX) ?? [], BEZIER_MATRIX);
    for (const [i, v] of p.entries()) expect(v).toBeCloseTo(identity[i] ?? Number.NaN, 12);
    // Bézier to Bézier is the identity conversion
    for (const [i, v] of toBezierMatrix(BEZIER_MATRIX).entries()) expect(v).toBeCloseTo(identity[i] ?? Number.NaN, 12);
  });

  it('Hermite → Bézier gives p0, p0 + p′0/3, p1 − p′1/3, p1 (CURVES.md)', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        const c = bezierFromBasis(g, HERMITE_MATRIX);
        for (const [i, q] of bezierControlPoints(g).entries())
          expectClosePoint([c[2 * i] ?? 0, c[2 * i + 1] ?? 0], q, 1e-9);
      }),
    );
  });

  for (const [name, m] of [
    ['Hermite', HERMITE_MATRIX],
    ['linear', LERP_MATRIX],
  ] as const) {
    it(`the ${name} curve and its Bézier agree at every t`, () => {
      fc.assert(
        fc.property(arbGeometry, arbT, (g, t) => {
          const b = bezierAsGeometry(bezierFromBasis(g, m));
          expectClosePoint(curvePoint(b, t, BEZIER_MATRIX), curvePoint(g, t, m), 1e-9);
        }),
      );
    });
  }

  it('a piece [t0, t1] is the same curve reparametrised', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, arbT, arbT, (g, a, b, s) => {
        const [t0, t1] = a < b ? [a, b] : [b, a];
        const whole = bezierFromBasis(g, HERMITE_MATRIX);
        const piece = bezierAsGeometry(bezierPiece(whole, t0, t1, new Float64Array(8)));
        expectClosePoint(curvePoint(piece, s, BEZIER_MATRIX), curvePoint(g, t0 + s * (t1 - t0), HERMITE_MATRIX), 1e-7);
      }),
    );
  });
});
