/**
 * The basis registry: exact entries that match the one copy of each matrix, conversions that keep
 * the curve, and properties read from the matrix that agree with CURVES.md.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BASES, basisById, cardinalBasis, conversionMatrix, matrixProperties } from '../../../src/math/basis';
import { BEZIER_MATRIX } from '../../../src/math/bezier';
import { entry, HERMITE_MATRIX, type Mat4 } from '../../../src/math/hermite';

/** p(t) for G given as four 2D rows, through [t³ t² t 1] · M · G. */
function at(m: Mat4, g: readonly (readonly [number, number])[], t: number): [number, number] {
  const row = [t * t * t, t * t, t, 1];
  const w = [0, 1, 2, 3].map((c) => row.reduce((s, r, k) => s + r * entry(m, k, c), 0));
  return [0, 1].map((a) => w.reduce((s, wi, i) => s + wi * (g[i]?.[a] ?? 0), 0)) as [number, number];
}
const apply = (c: Mat4, g: readonly (readonly [number, number])[]) =>
  [0, 1, 2, 3].map((r) =>
    [0, 1].map((a) => [0, 1, 2, 3].reduce((s, k) => s + entry(c, r, k) * (g[k]?.[a] ?? 0), 0)),
  ) as [number, number][];

describe('the registry', () => {
  it('lists Hermite first and holds the one copy of the Hermite and Bézier matrices', () => {
    expect(BASES[0]?.id).toBe('hermite');
    expect(basisById('hermite').matrix).toEqual(HERMITE_MATRIX);
    expect(basisById('bezier').matrix).toEqual(BEZIER_MATRIX);
    expect(basisById('bspline').denominator).toBe(6);
    expect(basisById('bspline').numerators).toEqual([-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0]);
    expect(basisById('catmull-rom').denominator).toBe(2);
  });

  it('cardinal with s = ½ is Catmull-Rom, entry for entry', () => {
    expect(cardinalBasis(1, 2).matrix).toEqual(basisById('catmull-rom').matrix);
    // s = 0 gives zero tangents: p(t) runs from P1 to P2 with p′(0) = p′(1) = 0
    const p = matrixProperties(cardinalBasis(0, 1).matrix, cardinalBasis(0, 1).roles);
    expect(p.dp0.every((x) => x === 0) && p.dp1.every((x) => x === 0)).toBe(true);
  });

  it('properties from the matrix agree with CURVES.md', () => {
    const props = Object.fromEntries(BASES.map((b) => [b.id, matrixProperties(b.matrix, b.roles)]));
    expect(props.hermite?.interpolates).toEqual({ start: 0, end: 1 });
    expect(props.bezier?.interpolates).toEqual({ start: 0, end: 3 });
    expect(props['catmull-rom']?.interpolates).toEqual({ start: 1, end: 2 });
    expect(props.bspline?.interpolates).toEqual({ start: null, end: null }); // approximating
    expect(props.bspline?.p0).toEqual([1 / 6, 4 / 6, 1 / 6, 0]);
    for (const b of BASES) expect(props[b.id]?.affine, b.id).toBe(true);
    expect(props.bezier?.convexHull).toBe(true);
    expect(props.bspline?.convexHull).toBe(true);
    expect(props['catmull-rom']?.convexHull).toBe(false); // its basis dips below 0
    expect(props.hermite?.convexHull).toBe(false); // tangent rows are vectors
    // a matrix that is not affine: Hermite with a doubled first column
    const bad = HERMITE_MATRIX.map((v, i) => (i % 4 === 0 ? 2 * v : v));
    expect(matrixProperties(bad, basisById('hermite').roles).affine).toBe(false);
  });

  it('p′(0) and p′(1) read from Hermite’s M are the tangent rows', () => {
    const p = matrixProperties(HERMITE_MATRIX, basisById('hermite').roles);
    expect(p.dp0).toEqual([0, 0, 1, 0]);
    expect(p.dp1).toEqual([0, 0, 0, 1]);
  });
});

describe('conversions M_to⁻¹ · M_from keep the curve', () => {
  const coord = fc.double({ min: -10, max: 10, noNaN: true });
  const g = fc.array(fc.tuple(coord, coord), { minLength: 4, maxLength: 4 });
  const invertible = BASES.filter((b) => b.id !== 'linear');
  it('between every pair of invertible bases (property, 200 cases × pairs)', () => {
    fc.assert(
      fc.property(g, fc.double({ min: 0, max: 1, noNaN: true }), (G, t) => {
        for (const from of invertible)
          for (const to of invertible) {
            const c = conversionMatrix(from.matrix, to.matrix);
            expect(c, `${from.id} → ${to.id}`).not.toBeNull();
            if (!c) continue;
            const a = at(from.matrix, G, t);
            const b = at(to.matrix, apply(c, G), t);
            expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1])).toBeLessThan(1e-8);
          }
      }),
      { numRuns: 200 },
    );
  });

  it('Hermite → Bézier is P1 = p0 + p′0/3, P2 = p1 − p′1/3 (CURVES.md)', () => {
    const c = conversionMatrix(HERMITE_MATRIX, BEZIER_MATRIX);
    expect(c).toEqual([1, 0, 0, 0, 1, 0, 1 / 3, 0, 0, 1, 0, -1 / 3, 0, 1, 0, 0]);
    expect(conversionMatrix(HERMITE_MATRIX, basisById('linear').matrix)).toBeNull(); // linear is singular
  });
});
