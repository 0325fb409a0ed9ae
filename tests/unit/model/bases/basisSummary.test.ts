/** The property panel's sentences, exact, read from the matrix. */
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { ratMatrix, ratOf } from '../../../../src/math/rational';
import { customChoice, registeredChoice } from '../../../../src/model/bases/basisChoice';
import { basisSummary, weightedSumText } from '../../../../src/model/bases/basisSummary';

describe('basis summaries', () => {
  it('Hermite: interpolates, affine, p(0) = p0 … p′(1) = p′1', () => {
    const s = basisSummary(registeredChoice('hermite'));
    expect(s.ends).toEqual(['p(0) = p0', 'p(1) = p1', 'p′(0) = p′0', 'p′(1) = p′1']);
    expect(s.interpolation).toBe('The curve starts at p0 and ends at p1: it interpolates its end points.');
    expect(s.affine).toBe(
      'Affine invariant: the weights of the points p0 and p1 sum to 1 and those of the vectors p′0 and p′1 to 0 at every t, so moving or turning the points moves the curve with them.',
    );
    expect(s.convexHull).toMatch(/some rows are vectors/);
  });

  it('B-spline: approximating, with exact sixths', () => {
    const s = basisSummary(registeredChoice('bspline'));
    expect(s.ends).toEqual([
      'p(0) = (1/6)P0 + (2/3)P1 + (1/6)P2',
      'p(1) = (1/6)P1 + (2/3)P2 + (1/6)P3',
      'p′(0) = −(1/2)P0 + (1/2)P2',
      'p′(1) = −(1/2)P1 + (1/2)P3',
    ]);
    expect(s.interpolation).toMatch(/^The curve passes through none of its geometry rows/);
    expect(s.convexHull).toMatch(/convex hull of its points/);
  });

  it('Bézier: p′(0) = 3(P1 − P0) written as −3P0 + 3P1', () => {
    const s = basisSummary(registeredChoice('bezier'));
    expect(s.ends[2]).toBe('p′(0) = −3P0 + 3P1');
    expect(s.ends[3]).toBe('p′(1) = −3P2 + 3P3');
  });

  it('a typed matrix: rows G0 … G3, roles from M, and a non-affine one says so', () => {
    const h = customChoice(ratMatrix(HERMITE_MATRIX, 1));
    expect(h.ok && basisSummary(h.value).ends[0]).toBe('p(0) = G0');
    const doubled = customChoice(
      ratMatrix(
        HERMITE_MATRIX.map((v, i) => (i % 4 === 0 ? 2 * v : v)),
        1,
      ),
    );
    if (!doubled.ok) throw new Error('invertible');
    const s = basisSummary(doubled.value);
    expect(s.affine).toMatch(/^Not affine invariant: no choice of point and vector rows/);
    expect(s.ends[0]).toBe('p(0) = 2G0');
    expect(s.interpolation).toBe('The curve ends at G1 but starts on no geometry row: p(0) is a blend of them.');
  });

  it('weighted sums: units, integers, fractions, zero', () => {
    const w = [ratOf(1), ratOf(-1), ratOf(0), ratOf(-3, 4)].map((x) => x ?? { num: 0n, den: 1n });
    expect(weightedSumText(w, ['A', 'B', 'C', 'D'])).toBe('A − B − (3/4)D');
    expect(weightedSumText([], ['A'])).toBe('0');
  });
});
