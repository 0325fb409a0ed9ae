/**
 * TeX with exact fractions, and the three conventions as pure rewriting: each convention's
 * emitted matrix, evaluated the way that convention writes the product, gives the same p(t).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { entry, type Mat4 } from '../../../../src/math/hermite';
import { type RatMat4, ratMatToNumbers } from '../../../../src/math/rational';
import type { Vec2 } from '../../../../src/math/vec';
import { choiceExact, REGISTERED_CHOICES, registeredChoice } from '../../../../src/model/bases/basisChoice';
import {
  basisPolynomialsTex,
  CONVENTIONS,
  type Convention,
  conventionMatrix,
  curveFormulaTex,
  geometryTex,
  matrixTex,
  powerTex,
  ratTex,
  rowNameTex,
} from '../../../../src/model/bases/basisTex';
import { arbPoint, arbT } from '../../helpers';

/** p(t) as each convention writes it, from the matrix that convention typesets. */
function evaluate(convention: Convention, shown: Mat4, g: readonly Vec2[], t: number): Vec2 {
  const powers = [t ** 3, t ** 2, t, 1];
  const out = [0, 0];
  for (let a = 0; a < 2; a++) {
    let sum = 0;
    if (convention === 'column') {
      // Gᵀ · Mᵀ · [t³ t² t 1]ᵀ: the row of geometry times the matrix times the power column
      for (let i = 0; i < 4; i++)
        for (let k = 0; k < 4; k++) sum += (g[i]?.[a] ?? 0) * entry(shown, i, k) * (powers[k] ?? 0);
    } else {
      const row = convention === 'reversed' ? [...powers].reverse() : powers;
      for (let k = 0; k < 4; k++)
        for (let i = 0; i < 4; i++) sum += (row[k] ?? 0) * entry(shown, k, i) * (g[i]?.[a] ?? 0);
    }
    out[a] = sum;
  }
  return [out[0] ?? 0, out[1] ?? 0];
}

describe('matrix TeX', () => {
  it('puts the common factor outside: \\tfrac{1}{6} for the B-spline, nothing for Hermite', () => {
    expect(matrixTex(choiceExact(registeredChoice('bspline')))).toBe(
      '\\tfrac{1}{6}\\begin{bmatrix} -1 & 3 & -3 & 1 \\\\ 3 & -6 & 3 & 0 \\\\ -3 & 0 & 3 & 0 \\\\ 1 & 4 & 1 & 0 \\end{bmatrix}',
    );
    expect(matrixTex(choiceExact(registeredChoice('hermite')))).toBe(
      '\\begin{bmatrix} 2 & -2 & 1 & 1 \\\\ -3 & 3 & -2 & -1 \\\\ 0 & 0 & 1 & 0 \\\\ 1 & 0 & 0 & 0 \\end{bmatrix}',
    );
    expect(ratTex({ num: -1n, den: 6n })).toBe('-\\tfrac{1}{6}');
  });

  it('names G’s rows in the basis’s notation', () => {
    expect(['p0', 'p′1', 'P2', 'A', 'G3'].map(rowNameTex)).toEqual(['p_{0}', "p'_{1}", 'P_{2}', 'A', 'G_{3}']);
    expect(geometryTex(registeredChoice('hermite').rows, 'lecture')).toBe(
      "\\begin{bmatrix} p_{0} \\\\ p_{1} \\\\ p'_{0} \\\\ p'_{1} \\end{bmatrix}",
    );
    expect(geometryTex(['A', 'B', 'C', 'D'], 'column')).toBe('\\begin{bmatrix} A & B & C & D \\end{bmatrix}');
  });

  it('writes the basis polynomials as exact fractions', () => {
    expect(basisPolynomialsTex('hermite', choiceExact(registeredChoice('hermite')), 'lecture')).toEqual([
      'H_{0}(t) = 2t^3 - 3t^2 + 1',
      'H_{1}(t) = -2t^3 + 3t^2',
      'H_{2}(t) = t^3 - 2t^2 + t',
      'H_{3}(t) = t^3 - t^2',
    ]);
    const [b0] = basisPolynomialsTex('bspline', choiceExact(registeredChoice('bspline')), 'lecture');
    expect(b0).toBe('b_{0}(t) = -\\tfrac{1}{6}t^3 + \\tfrac{1}{2}t^2 - \\tfrac{1}{2}t + \\tfrac{1}{6}');
    const [r0] = basisPolynomialsTex('bspline', choiceExact(registeredChoice('bspline')), 'reversed');
    expect(r0).toBe('b_{0}(t) = \\tfrac{1}{6} - \\tfrac{1}{2}t + \\tfrac{1}{2}t^2 - \\tfrac{1}{6}t^3');
  });
});

describe('conventions', () => {
  const g = fc.tuple(arbPoint, arbPoint, arbPoint, arbPoint);
  it('each emitted matrix, evaluated in its own convention, gives the lecture’s p(t) (property)', () => {
    fc.assert(
      fc.property(fc.constantFrom(...REGISTERED_CHOICES), g, arbT, (choice, rows, t) => {
        const exact = choiceExact(choice);
        const lecture = evaluate('lecture', choice.matrix, rows, t);
        for (const c of CONVENTIONS) {
          const p = evaluate(c, ratMatToNumbers(conventionMatrix(exact, c)), rows, t);
          expect(Math.abs(p[0] - lecture[0]) + Math.abs(p[1] - lecture[1]), `${choice.id} ${c}`).toBeLessThan(
            1e-9 * 400,
          );
        }
      }),
      { numRuns: 200 },
    );
  });

  it('reversed is M with its rows reversed and column is Mᵀ (not the same matrix)', () => {
    const m: RatMat4 = choiceExact(registeredChoice('bezier'));
    const rev = conventionMatrix(m, 'reversed').map((x) => Number(x.num) / Number(x.den));
    expect(rev.slice(0, 4)).toEqual([1, 0, 0, 0]);
    expect(rev.slice(12)).toEqual([-1, 3, -3, 1]);
    const hermite = choiceExact(registeredChoice('hermite'));
    expect(conventionMatrix(hermite, 'column')).not.toEqual(hermite);
  });

  it('the TeX holds the convention’s matrix, power vector and geometry in the right order', () => {
    for (const choice of REGISTERED_CHOICES) {
      const exact = choiceExact(choice);
      for (const c of CONVENTIONS) {
        const tex = curveFormulaTex(choice, exact, c);
        const parts = [powerTex(c), matrixTex(conventionMatrix(exact, c)), geometryTex(choice.rows, c)];
        const order = c === 'column' ? [parts[2], parts[1], parts[0]] : parts;
        expect(tex, `${choice.id} ${c}`).toBe(`p(t) = ${order.join(' ')}`);
      }
    }
    expect(powerTex('reversed')).toBe('\\begin{bmatrix} 1 & t & t^2 & t^3 \\end{bmatrix}');
  });
});
