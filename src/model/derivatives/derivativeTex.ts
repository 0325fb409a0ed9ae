/**
 * The derivative's matrix form in the lecture's notation (docs/derivatives.md):
 * p′(t) = [3t² 2t 1 0] · M · G and p″(t) = [6t 2 0 0] · M · G, from the same M the matrix panel
 * prints, with live slots for the row entries and the results. Typeset once; the panel patches
 * the slots (texPanel.ts), never re-typesets per frame.
 *
 * Allocation convention: the slot readers share one scratch vector and allocate nothing.
 */
import { derivativeRowAt, secondDerivativeRowAt } from '../../math/derivative';
import type { Mat4 } from '../../math/hermite';
import { vec2 } from '../../math/vec';
import { type LectureTex, matrixTex, slotter } from '../lessons/lectureTex';
import type { AppState } from '../state/intents';
import { basisFor, type Mode, sceneSegment, sceneT } from '../state/scene';

const scratch = vec2();
const first = (axis: 0 | 1) => (s: AppState) =>
  derivativeRowAt(sceneSegment(s.scene), basisFor(s.scene.mode), sceneT(s.scene), scratch)[axis];
const second = (axis: 0 | 1) => (s: AppState) =>
  secondDerivativeRowAt(sceneSegment(s.scene), basisFor(s.scene.mode), sceneT(s.scene), scratch)[axis];
const tOf = (k: number) => (s: AppState) => k * sceneT(s.scene);

/** The two derivative rows times M · G, with live numbers (slot ids `dv-…`). */
export function derivativeTex(m: Mat4): LectureTex {
  const { slots, slot } = slotter('dv');
  const live = (name: string, read: (s: AppState) => number, digits = 2, width: 'n' | 't' | 'i' = 'i') =>
    slot({ kind: 'live', name, read }, digits, width);
  const row1 = `\\begin{bmatrix}${live('3t²', (s) => 3 * sceneT(s.scene) ** 2, 3, 't')} & ${live('2t', tOf(2), 3, 't')} & 1 & 0\\end{bmatrix}`;
  const row2 = `\\begin{bmatrix}${live('6t', tOf(6), 3, 't')} & 2 & 0 & 0\\end{bmatrix}`;
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}'(t) &= \\begin{bmatrix}3t^2 & 2t & 1 & 0\\end{bmatrix} \\underbrace{${matrixTex(m)}}_{M} \\, \\mathbf{G} \\\\[4pt]`,
    `&= ${row1}\\, M \\, \\mathbf{G} = (${live("x'", first(0))},\\ ${live("y'", first(1))}) \\\\[6pt]`,
    `\\mathbf{p}''(t) &= \\begin{bmatrix}6t & 2 & 0 & 0\\end{bmatrix} M \\, \\mathbf{G} \\\\[4pt]`,
    `&= ${row2}\\, M \\, \\mathbf{G} = (${live("x''", second(0))},\\ ${live("y''", second(1))})`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/**
 * The derivatives in linear mode, as the matrix panel shows linear interpolation (lerpTex): the
 * curve is the line p0 + t(p1 − p0), so p′(t) = p1 − p0 for every t and p″(t) = 0 (slot ids
 * `dl-…`). The live numbers are the same rows times the lerp matrix (`basisFor('linear')`).
 */
export function derivativeLinearTex(): LectureTex {
  const { slots, slot } = slotter('dl');
  const live = (name: string, read: (s: AppState) => number) => slot({ kind: 'live', name, read }, 2, 'i');
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}'(t) &= \\mathbf{p}_1 - \\mathbf{p}_0 = (${live("x'", first(0))},\\ ${live("y'", first(1))}) \\\\[6pt]`,
    `\\mathbf{p}''(t) &= \\mathbf{0}`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/** The derivative's matrix form as the spoken twin says it, for the scene's mode (index.html's #derivatives-text). */
export const derivativeWords = (mode: Mode): string =>
  mode === 'linear'
    ? 'Linear interpolation: the curve is the line from p0 to p1, so p′(t) is p1 minus p0 at every t and p″(t) is 0.'
    : 'p′(t) is the row 3t², 2t, 1, 0 times M times G; p″(t) is the row 6t, 2, 0, 0 times M times G: the derivatives come from the same matrix as the curve.';
