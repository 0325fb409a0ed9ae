/** The shader panel's uniforms are one object while G and M stay: nothing is re-sent (shaderUniforms.ts). */
import { describe, expect, it } from 'vitest';
import { shaderUniforms } from '../../../../src/model/shader/shaderUniforms';
import { defaultScene, sceneWithEntry } from '../../../../src/model/state/scene';

describe('shaderUniforms, memoised', () => {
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
