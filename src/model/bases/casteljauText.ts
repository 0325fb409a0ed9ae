/**
 * De Casteljau's construction as text, for the panel's list "de Casteljau construction" (one item
 * per level, in reading order: the four control points, the three of level 1, the two of level 2,
 * then p(t)) and for the canvas labels' names. Points are written "(x, y)" with the panels' two
 * decimals and U+2212 (format.ts). Level 1's points are Q0 … Q2, level 2's R0, R1 (docs/bases.md).
 *
 * Allocation convention: fresh strings every call (the panel calls it at most twice a second).
 */
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../math/casteljau';
import { formatNumber, formatPoint } from '../core/format';
import type { Scene } from '../state/scene';
import { drawMatrix, sceneRowsGeometry, sceneT } from '../state/scene';

/** The names of each level's points, level 0 (the Bézier control points) to level 3. */
export const CASTELJAU_NAMES: readonly (readonly string[])[] = [
  ['P0', 'P1', 'P2', 'P3'],
  ['Q0', 'Q1', 'Q2'],
  ['R0', 'R1'],
  ['p(t)'],
];

/** What the two halves are, in the construction's names (shown beside their toggle). */
export const CASTELJAU_HALVES_TEXT =
  'Left half: P0, Q0, R0, p(t) (in p0’s colour); right half: p(t), R1, Q2, P3 (in p1’s colour). Each is a Bézier of its own that draws exactly its part of the curve.';

const c = new Float64Array(CASTELJAU_FLOATS);
const START = [0, 8, 14, 18] as const;

/** The construction of the scene's segment under u at its t: CASTELJAU_FLOATS floats (a fresh copy). */
export function sceneCasteljau(scene: Scene): Float64Array {
  return casteljauOfBasis(sceneRowsGeometry(scene), drawMatrix(scene), sceneT(scene), c).slice();
}

/** The list's four items for `scene`, in reading order. */
export function casteljauItems(scene: Scene): readonly string[] {
  const k = sceneCasteljau(scene);
  const t = formatNumber(sceneT(scene), 2);
  const points = (level: number) =>
    (CASTELJAU_NAMES[level] ?? [])
      .map((name, i) => {
        const o = (START[level] ?? 0) + 2 * i;
        return `${name} ${formatPoint([k[o] ?? 0, k[o + 1] ?? 0])}`;
      })
      .join(', ');
  return [
    `Control points (Bézier): ${points(0)}`,
    `Level 1, lerps at t = ${t} of neighbouring control points: ${points(1)}`,
    `Level 2, lerps at t = ${t} of level 1 (R0 to R1 is the tangent at p(t): R1 − R0 = p′(t)/3): ${points(2)}`,
    `Level 3, the lerp at t = ${t} of level 2, on the curve: p(t) = ${formatPoint([k[18] ?? 0, k[19] ?? 0])}`,
  ];
}
