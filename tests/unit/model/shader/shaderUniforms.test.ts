import { describe, expect, it } from 'vitest';
import { BEZIER_MATRIX } from '../../../../src/math/bezier';
import { HERMITE_MATRIX, LERP_MATRIX } from '../../../../src/math/hermite';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { shaderUniforms } from '../../../../src/model/shader/shaderUniforms';
import {
  defaultScene,
  drawMatrix,
  sceneRowsGeometry,
  sceneSegment,
  sceneWithEntry,
} from '../../../../src/model/state/scene';

describe('shaderUniforms', () => {
  it('is the mode’s basis matrix and the segment under u', () => {
    const scene = defaultScene();
    expect(shaderUniforms({ scene }).basis).toBe(HERMITE_MATRIX);
    expect(shaderUniforms({ scene: { ...scene, mode: 'linear' } }).basis).toBe(LERP_MATRIX);
    expect(shaderUniforms({ scene }).geometry).toBe(sceneSegment(scene));
  });

  it('returns the same object while nothing changed, a new one when G or M did', () => {
    const scene = defaultScene();
    const a = shaderUniforms({ scene });
    expect(shaderUniforms({ scene: { ...scene, u: 0.7 } })).toBe(a); // same segment, same matrix
    const moved = sceneWithEntry(scene, 'p0', [0.25, -1]);
    const b = shaderUniforms({ scene: moved });
    expect(b).not.toBe(a);
    expect(b.geometry.p0).toEqual([0.25, -1]);
  });

  it('in another basis: that basis’s M and G’s rows in it, named as that basis names them (what the renderer draws)', () => {
    const scene = { ...defaultScene(), basis: registeredChoice('bezier') };
    const u = shaderUniforms({ scene });
    expect(u.basis).toBe(drawMatrix(scene));
    expect([...u.basis]).toEqual([...BEZIER_MATRIX]);
    expect(u.geometry).toBe(sceneRowsGeometry(scene));
    expect(u.rows).toEqual(['P0', 'P1', 'P2', 'P3']);
    // P1 = p0 + p′0/3
    expect(u.geometry.p1[0]).toBeCloseTo(-1.5 + 1.5 / 3, 12);
    expect(shaderUniforms({ scene: defaultScene() }).rows).toEqual(['p0', 'p1', 'p′0', 'p′1']);
  });
});
