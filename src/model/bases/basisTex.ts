/**
 * TeX for the active basis with exact fractions (docs/bases.md): M with its common factor
 * outside (\tfrac{1}{6}\begin{bmatrix}…\end{bmatrix}), G's rows in that basis's notation, the basis
 * polynomials, and the whole p(t) in one of three conventions — pure rewriting, the stored maths
 * stays in the lecture's form:
 *
 * - lecture:  p(t) = [t³ t² t 1] · M · G                  (CS 418; this app's layout everywhere)
 * - reversed: p(t) = [1 t t² t³] · M′ · G, M′ = M with its rows reversed   (Pomax, Mathfs)
 * - column:   p(t) = Gᵀ · Mᵀ · [t³ t² t 1]ᵀ                (Foley–van Dam: geometry on the left)
 *
 * `conventionMatrix` is the matrix each form typesets, so a test can check that form evaluates to
 * the same p(t) without parsing TeX. Minus is TeX's "-" (KaTeX sets it as U+2212).
 *
 * Allocation convention: fresh strings and arrays every call; typeset once, not per frame.
 */
import type { Rational, RatMat4 } from '../../math/rational';
import { ratCommonDenominator, ratIsZero, ratNeg, ratTranspose } from '../../math/rational';
import type { BasisChoice, ChoiceId } from './basisChoice';

/** How the product is written. */
export type Convention = 'lecture' | 'reversed' | 'column';
/** The conventions, in the order a toggle offers them (the lecture's first). */
export const CONVENTIONS: readonly Convention[] = Object.freeze(['lecture', 'reversed', 'column']);

/** One sentence per convention for the toggle's description. */
export const CONVENTION_NOTE: Readonly<Record<Convention, string>> = {
  lecture: 'The lecture’s form: the power row [t³ t² t 1] on the left, M, then the geometry column G.',
  reversed:
    'Pomax and Mathfs write the powers upwards, [1 t t² t³]; the same curve then needs M with its rows reversed.',
  column:
    'Foley–van Dam put the geometry on the left: p(t) = Gᵀ · Mᵀ · [t³ t² t 1]ᵀ, the transpose of the lecture’s product.',
};

/** A rational in TeX: 3, -3, \tfrac{1}{6}, -\tfrac{1}{6}. */
export function ratTex(r: Rational): string {
  if (r.den === 1n) return `${r.num}`;
  const sign = r.num < 0n ? '-' : '';
  return `${sign}\\tfrac{${r.num < 0n ? -r.num : r.num}}{${r.den}}`;
}

/** The matrix each convention typesets: M, M with its rows reversed, or Mᵀ. */
export function conventionMatrix(m: RatMat4, convention: Convention): RatMat4 {
  if (convention === 'lecture') return m;
  if (convention === 'column') return ratTranspose(m);
  return Object.freeze([...m.slice(12, 16), ...m.slice(8, 12), ...m.slice(4, 8), ...m.slice(0, 4)]);
}

const bmatrix = (rows: readonly (readonly string[])[]): string =>
  `\\begin{bmatrix} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;

/** A 4×4 rational matrix, its common denominator written outside when it is not 1: \tfrac{1}{6}\begin{bmatrix}…. */
export function matrixTex(m: RatMat4): string {
  const { numerators, denominator } = ratCommonDenominator(m);
  const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => `${numerators[r * 4 + c] ?? 0n}`));
  return denominator === 1n ? bmatrix(rows) : `\\tfrac{1}{${denominator}}${bmatrix(rows)}`;
}

/** A row name in TeX: p0 → p_0, p′1 → p'_1, P2 → P_2, G3 → G_3, A → A. */
export const rowNameTex = (name: string): string =>
  name.replace(/′/g, "'").replace(/^([A-Za-z]'?)([0-9]+)$/, '$1_{$2}');

const POWERS = ['t^3', 't^2', 't', '1'] as const;

/** The power row or column of a convention in TeX. */
export function powerTex(convention: Convention): string {
  if (convention === 'reversed') return bmatrix([[...POWERS].reverse()]);
  if (convention === 'column') return bmatrix(POWERS.map((p) => [p]));
  return bmatrix([[...POWERS]]);
}

/** G in TeX: a column of row names (a row, Gᵀ, in the column form). */
export function geometryTex(rows: readonly string[], convention: Convention): string {
  const names = rows.map(rowNameTex);
  return convention === 'column' ? bmatrix([names]) : bmatrix(names.map((n) => [n]));
}

/** p(t) in the chosen convention with the choice's exact matrix. */
export function curveFormulaTex(choice: BasisChoice, exact: RatMat4, convention: Convention): string {
  const m = matrixTex(conventionMatrix(exact, convention));
  if (convention === 'column') return `p(t) = ${geometryTex(choice.rows, convention)} ${m} ${powerTex(convention)}`;
  return `p(t) = ${powerTex(convention)} ${m} ${geometryTex(choice.rows, convention)}`;
}

/** The letter a basis names its functions with: the lecture's H for Hermite, B (Bernstein) for Bézier, b otherwise. */
export const functionLetter = (id: ChoiceId): string => (id === 'hermite' ? 'H' : id === 'bezier' ? 'B' : 'b');

/** A cubic given by its [t³ t² t 1] weights in TeX, descending powers (ascending when `ascending`). */
export function polynomialTex(weights: readonly Rational[], ascending: boolean): string {
  const order = ascending ? [3, 2, 1, 0] : [0, 1, 2, 3];
  let out = '';
  for (const k of order) {
    const w = weights[k];
    if (!w || ratIsZero(w)) continue;
    const negative = w.num < 0n;
    const size = negative ? ratNeg(w) : w;
    const power = POWERS[k] ?? '1';
    const unit = size.num === 1n && size.den === 1n;
    const body = power === '1' ? ratTex(size) : unit ? power : `${ratTex(size)}${power}`;
    out += out === '' ? `${negative ? '-' : ''}${body}` : ` ${negative ? '-' : '+'} ${body}`;
  }
  return out === '' ? '0' : out;
}

/** The basis functions as exact polynomials, one TeX line each: column j of M (reversed convention: ascending powers). */
export function basisPolynomialsTex(id: ChoiceId, exact: RatMat4, convention: Convention): string[] {
  const letter = functionLetter(id);
  return [0, 1, 2, 3].map((j) => {
    const column = [0, 1, 2, 3].map((r) => exact[r * 4 + j]).filter((x): x is Rational => x !== undefined);
    return `${letter}_{${j}}(t) = ${polynomialTex(column, convention === 'reversed')}`;
  });
}
