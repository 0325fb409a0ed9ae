import { describe, expect, it } from 'vitest';
import {
  emptyReadouts,
  featureItem,
  readoutsInto,
  sceneDerivatives,
} from '../../../../src/model/derivatives/derivativeViews';
import { presetById } from '../../../../src/model/state/presets';
import { defaultScene, lectureScene, sceneSegment, sceneWithGeometry } from '../../../../src/model/state/scene';

const preset = (id: string) =>
  sceneWithGeometry(defaultScene(), presetById(id)?.geometry ?? sceneSegment(defaultScene()));

describe('the Derivatives workspace’s numbers', () => {
  it('list the features as the issue words them', () => {
    expect(sceneDerivatives(preset('cusp')).items).toContain('cusp, t = 0.500');
    const loop = sceneDerivatives(preset('loop')).items.filter((s) => s.startsWith('loop'));
    expect(loop).toHaveLength(1);
    expect(loop[0]).toMatch(/^loop, t = 0\.\d{3} and 0\.\d{3}$/);
    expect(featureItem({ kind: 'inflection', t: 0.5191, segment: 2 }, true)).toBe('inflection, segment 2, t = 0.519');
  });

  it('read speed, s, length and κ at t, and say where κ is undefined', () => {
    const line = lectureScene({ p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [3, 1], dp1: [3, 1] }, 0.25, 'hermite');
    const r = readoutsInto(line, emptyReadouts());
    expect(r.param).toBe('t');
    expect(r.speed).toBeCloseTo(Math.sqrt(10), 12);
    expect(r.s).toBeCloseTo(Math.sqrt(10) / 4, 9);
    expect(r.length).toBeCloseTo(Math.sqrt(10), 9);
    expect(r.kappa).toBeCloseTo(0, 12);
    const cusp = lectureScene(presetById('cusp')?.geometry ?? sceneSegment(defaultScene()), 0.5, 'hermite');
    expect(readoutsInto(cusp, emptyReadouts()).kappa).toBeNaN();
  });

  it('are memoised: the same curve gives the same object', () => {
    const s = preset('loop');
    expect(sceneDerivatives(s)).toBe(sceneDerivatives({ ...s, u: 0.9 }));
  });
});
