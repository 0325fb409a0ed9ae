/**
 * What the vertex shader is given for the segment under u, for the shader panel to print: the basis
 * matrix (uniform mat4 u_basis, row-major as the lecture writes M) and the geometry G of the
 * segment under u. The ONE place the panel gets these from: when the basis becomes a Scene field
 * (`scene.basis.matrix`), only this function changes.
 *
 * Allocation convention: the result is memoised on the identity of the matrix and the segment (the
 * scene's segments are shared frozen objects), so a frame with no change returns the same object
 * and a caller can skip its work on `===`.
 */
import type { Geometry, Mat4 } from '../math/hermite';
import { basisFor, type Scene, sceneSegment } from './scene';

/** The values the curve shader draws the segment under u with. */
export interface ShaderUniforms {
  /** u_basis: M, row-major (entry (row i, column j) at 4i + j), exactly as the lecture writes it. */
  readonly basis: Mat4;
  /** G = [p0 p1 p′0 p′1]ᵀ of the segment under u (world units; p′ per unit t). */
  readonly geometry: Geometry;
}

let last: ShaderUniforms | null = null;

/** The curve shader's basis and the segment under u's geometry (the same object while neither changed). */
export function shaderUniforms(state: { readonly scene: Scene }): ShaderUniforms {
  const basis = basisFor(state.scene.mode);
  const geometry = sceneSegment(state.scene);
  if (last === null || basis !== last.basis || geometry !== last.geometry) last = { basis, geometry };
  return last;
}
