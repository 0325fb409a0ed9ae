/** One curve, four forms: exact conversion matrices and rows that draw the same curve. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint } from '../../../../src/math/hermite';
import { RAT_ONE, RAT_ZERO, type RatMat4, ratMatMul, ratOf } from '../../../../src/math/rational';
import { choiceExact, REGISTERED_CHOICES, registeredChoice } from '../../../../src/model/bases/basisChoice';
import { curveForms, exactConversion, FORM_IDS } from '../../../../src/model/bases/basisForms';
import { geometryOfRows, hermiteRows } from '../../../../src/model/bases/basisGeometry';
import { arbGeometry, arbT } from '../../helpers';

const r = (n: number, d = 1) => ratOf(n, d) ?? RAT_ZERO;
const identity: RatMat4 = [0, 1, 2, 3].flatMap((i) => [0, 1, 2, 3].map((j) => (i === j ? RAT_ONE : RAT_ZERO)));

describe('exact conversions', () => {
  it('Hermite → Bézier is [[1,0,0,0],[1,0,1/3,0],[0,1,0,−1/3],[0,1,0,0]]', () => {
    const c = exactConversion(choiceExact(registeredChoice('hermite')), choiceExact(registeredChoice('bezier')));
    // biome-ignore format: keep the 4×4 layout
    expect(c).toEqual([
      r(1), r(0), r(0), r(0),
      r(1), r(0), r(1, 3), r(0),
      r(0), r(1), r(0), r(-1, 3),
      r(0), r(1), r(0), r(0),
    ]);
  });

  it('from and back is exactly the identity, between every pair of bases', () => {
    for (const a of REGISTERED_CHOICES)
      for (const b of REGISTERED_CHOICES) {
        const ab = exactConversion(choiceExact(a), choiceExact(b));
        const ba = exactConversion(choiceExact(b), choiceExact(a));
        expect(ab && ba && ratMatMul(ba, ab), `${a.id} ↔ ${b.id}`).toEqual(identity);
      }
  });
});

describe('the four forms', () => {
  it('are Hermite, Bézier, monomial and B-spline, with the conversion typeset exactly', () => {
    const forms = curveForms(
      hermiteRows({ p0: [0, 0], p1: [3, 0], dp0: [3, 3], dp1: [3, -3] }),
      registeredChoice('hermite'),
    );
    expect(forms.map((f) => f.id)).toEqual([...FORM_IDS]);
    const bez = forms.find((f) => f.id === 'bezier');
    expect(bez?.values).toEqual([
      [0, 0],
      [1, 1],
      [2, 1],
      [3, 0],
    ]);
    expect(bez?.tex).toBe(
      "\\begin{bmatrix} P_{0} \\\\ P_{1} \\\\ P_{2} \\\\ P_{3} \\end{bmatrix} = \\tfrac{1}{3}\\begin{bmatrix} 3 & 0 & 0 & 0 \\\\ 3 & 0 & 1 & 0 \\\\ 0 & 3 & 0 & -1 \\\\ 0 & 3 & 0 & 0 \\end{bmatrix} \\begin{bmatrix} p_{0} \\\\ p_{1} \\\\ p'_{0} \\\\ p'_{1} \\end{bmatrix}",
    );
    const mono = forms.find((f) => f.id === 'monomial');
    expect(mono?.rows).toEqual(['A', 'B', 'C', 'D']);
  });

  it('all draw the active basis’s curve, from any active basis (property)', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, fc.constantFrom(...REGISTERED_CHOICES), (g, t, active) => {
        const rows = hermiteRows(g); // read as the active basis's rows
        const p = curvePoint(g, t, active.matrix);
        for (const f of curveForms(rows, active)) {
          const q = curvePoint(geometryOfRows(f.values), t, registeredChoice(f.id).matrix);
          expect(Math.abs(q[0] - p[0]) + Math.abs(q[1] - p[1]), `${active.id} → ${f.id}`).toBeLessThan(1e-6);
        }
      }),
      { numRuns: 200 },
    );
  });
});
