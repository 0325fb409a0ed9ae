/**
 * What a basis matrix says about its curve, as the sentences a property panel shows (docs/bases.md):
 * whether the curve interpolates its end points, whether the point rows' weights sum to 1
 * (affine invariance), and p(0), p(1), p′(0), p′(1) in terms of G — exactly, from the rational
 * entries: "p(0) = (1/6)P0 + (2/3)P1 + (1/6)P2". The flags come from basis.ts's matrixProperties
 * (the same analysis the registry gets); the weights are the same rows, [0 0 0 1]·M, [1 1 1 1]·M,
 * [0 0 1 0]·M and [3 2 1 0]·M, computed in rationals. Text uses U+2212 and the basis's row names.
 *
 * Allocation convention: fresh values every call.
 */
import { matrixProperties } from '../../math/basis';
import {
  RAT_ONE,
  RAT_ZERO,
  type Rational,
  type RatMat4,
  ratFractionText,
  ratInt,
  ratNeg,
  ratRowTimes,
} from '../../math/rational';
import { MINUS } from '../core/format';
import { type BasisChoice, choiceExact, impliedRoles } from './basisChoice';

/** The panel's sentences for one basis. */
export interface BasisSummary {
  /** Does the curve start and end on geometry rows (which), or is it approximating? */
  readonly interpolation: string;
  /** Affine invariance, with the point and vector rows named. */
  readonly affine: string;
  /** Convex hull property (only meaningful when every row is a point). */
  readonly convexHull: string;
  /** p(0) = …, p(1) = …, p′(0) = …, p′(1) = … in terms of G's rows. */
  readonly ends: readonly [string, string, string, string];
  /** The exact weights of G's rows in p(0), p(1), p′(0), p′(1). */
  readonly weights: readonly [Rational[], Rational[], Rational[], Rational[]];
}

/** Σ wᵢ Gᵢ as text: "G1", "(1/6)G0 + (2/3)G1", "−(1/2)P0 + (1/2)P2", "0". */
export function weightedSumText(weights: readonly Rational[], names: readonly string[]): string {
  let out = '';
  weights.forEach((w, i) => {
    if (w.num === 0n) return;
    const negative = w.num < 0n;
    const size = negative ? ratNeg(w) : w;
    const factor =
      size.num === 1n && size.den === 1n ? '' : size.den === 1n ? `${size.num}` : `(${ratFractionText(size)})`;
    const term = `${factor}${names[i] ?? `G${i}`}`;
    out += out === '' ? `${negative ? MINUS : ''}${term}` : ` ${negative ? MINUS : '+'} ${term}`;
  });
  return out === '' ? '0' : out;
}

const list = (names: readonly string[]): string =>
  names.length <= 1 ? (names[0] ?? '') : `${names.slice(0, -1).join(', ')} and ${names[names.length - 1]}`;

/** The property sentences for a choice (registered or typed). */
export function basisSummary(choice: BasisChoice): BasisSummary {
  const m: RatMat4 = choiceExact(choice);
  const names = choice.rows;
  const props = matrixProperties(choice.matrix, choice.roles);
  const weights: BasisSummary['weights'] = [
    ratRowTimes([RAT_ZERO, RAT_ZERO, RAT_ZERO, RAT_ONE], m),
    ratRowTimes([RAT_ONE, RAT_ONE, RAT_ONE, RAT_ONE], m),
    ratRowTimes([RAT_ZERO, RAT_ZERO, RAT_ONE, RAT_ZERO], m),
    ratRowTimes([ratInt(3), ratInt(2), RAT_ONE, RAT_ZERO], m),
  ];
  const { start, end } = props.interpolates;
  const startName = start === null ? null : (names[start] ?? null);
  const endName = end === null ? null : (names[end] ?? null);
  const interpolation =
    startName && endName
      ? `The curve starts at ${startName} and ends at ${endName}: it interpolates its end points.`
      : startName
        ? `The curve starts at ${startName} but ends on no geometry row: p(1) is a blend of them.`
        : endName
          ? `The curve ends at ${endName} but starts on no geometry row: p(0) is a blend of them.`
          : 'The curve passes through none of its geometry rows at t = 0 or t = 1: p(0) and p(1) are blends (it approximates).';
  const points = names.filter((_, i) => choice.roles[i] === 'point');
  const vectors = names.filter((_, i) => choice.roles[i] === 'vector');
  const implied = impliedRoles(m);
  const affine = props.affine
    ? `Affine invariant: the weights of the points ${list(points)} sum to 1${
        vectors.length > 0 ? ` and those of the vectors ${list(vectors)} to 0` : ''
      } at every t, so moving or turning the points moves the curve with them.`
    : `Not affine invariant: ${
        implied && !implied.affine
          ? 'no choice of point and vector rows makes the weights sum to 1 at every t'
          : 'the point rows’ weights do not sum to 1 at every t'
      }, so translating the geometry does not translate the curve the same way.`;
  const convexHull = props.convexHull
    ? 'Every basis function is at least 0 on 0 ≤ t ≤ 1 and they sum to 1: the curve stays inside the convex hull of its points.'
    : vectors.length > 0
      ? 'No convex hull property: some rows are vectors, not points.'
      : 'No convex hull property: some basis function is negative somewhere on 0 ≤ t ≤ 1, so the curve can leave its points’ hull.';
  const ends: BasisSummary['ends'] = [
    `p(0) = ${weightedSumText(weights[0], names)}`,
    `p(1) = ${weightedSumText(weights[1], names)}`,
    `p′(0) = ${weightedSumText(weights[2], names)}`,
    `p′(1) = ${weightedSumText(weights[3], names)}`,
  ];
  return { interpolation, affine, convexHull, ends, weights };
}
