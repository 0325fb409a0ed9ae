import { describe, expect, it } from 'vitest';
import { BEZIER_MATRIX } from '../../../../src/math/bezier';
import { HERMITE_MATRIX, LERP_MATRIX } from '../../../../src/math/hermite';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { shaderUniforms } from '../../../../src/model/shader/shaderUniforms';
import { defaultScene, drawMatrix, sceneRowsGeometry, sceneSegment } from '../../../../src/model/state/scene';

describe('shaderUniforms', () => {
  it('is the mode’s basis matrix and the segment under u', () => {
    const scene = defaultScene();
    expect(shaderUniforms({ scene }).basis).toBe(HERMITE_MATRIX);
    expect(shaderUniforms({ scene: { ...scene, mode: 'linear' } }).basis).toBe(LERP_MATRIX);
    expect(shaderUniforms({ scene }).geometry).toBe(sceneSegment(scene));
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
