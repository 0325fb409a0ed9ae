/**
 * What the vertex shader is given for the segment under u, for the shader panel to print: the basis
 * matrix (uniform mat4 u_basis, row-major as the lecture writes M) and the geometry G of the
 * segment under u, in the active basis (the display list's `drawMatrix` and `sceneRowsGeometry`:
 * the very pair the renderer draws with). The ONE place the panel and the shader exercise get
 * these from.
 *
 * Allocation convention: the result is memoised on the identity of the matrix and the segment (the
 * scene's segments are shared frozen objects), so a frame with no change returns the same object
 * and a caller can skip its work on `===`.
 */
import type { Geometry, Mat4 } from '../../math/hermite';
import { drawMatrix, ENTRY_LABEL, otherBasis, type Scene, sceneRowsGeometry } from '../state/scene';

/** The values the curve shader draws the segment under u with. */
export interface ShaderUniforms {
  /** u_basis: M, row-major (entry (row i, column j) at 4i + j), exactly as the lecture writes it. */
  readonly basis: Mat4;
  /** G of the segment under u, its rows in the fields p0, p1, dp0, dp1 (world units; Hermite: p′ per unit t). */
  readonly geometry: Geometry;
  /** The names of G's rows in this basis: p0, p1, p′0, p′1 for the lecture's; P0 … P3, A … D for others. */
  readonly rows: readonly [string, string, string, string];
}

const HERMITE_ROWS = Object.freeze([ENTRY_LABEL.p0, ENTRY_LABEL.p1, ENTRY_LABEL.dp0, ENTRY_LABEL.dp1] as const);

let last: ShaderUniforms | null = null;

/** The curve shader's basis and the segment under u's geometry (the same object while neither changed). */
export function shaderUniforms(state: { readonly scene: Scene }): ShaderUniforms {
  const scene = state.scene;
  const basis = drawMatrix(scene);
  const geometry = sceneRowsGeometry(scene);
  const rows = otherBasis(scene) ? scene.basis.rows : HERMITE_ROWS;
  if (last === null || basis !== last.basis || geometry !== last.geometry || rows !== last.rows)
    last = { basis, geometry, rows };
  return last;
}
