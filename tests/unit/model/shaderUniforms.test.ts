import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX, LERP_MATRIX } from '../../../src/math/hermite';
import { defaultScene, sceneSegment, sceneWithEntry } from '../../../src/model/scene';
import { shaderUniforms } from '../../../src/model/shaderUniforms';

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
});
