import { describe, expect, it } from 'vitest';
import { formatNumber } from '../../../../src/model/core/format';
import { plotsNowSpeech, readoutsSpeech } from '../../../../src/model/derivatives/derivativeSpeech';
import { emptyReadouts, kappaText, readoutsInto } from '../../../../src/model/derivatives/derivativeViews';
import { presetById } from '../../../../src/model/state/presets';
import { lectureScene } from '../../../../src/model/state/scene';

const scene = (id: string, t: number) => {
  const g = presetById(id)?.geometry;
  if (!g) throw new Error(`no preset ${id}`);
  return lectureScene(g, t, 'hermite');
};

describe('the Derivatives workspace’s spoken twins', () => {
  it('say the very numbers the outputs show, minus as a word', () => {
    const s = scene('s-curve', 0.3);
    const r = readoutsInto(s, emptyReadouts());
    const words = readoutsSpeech(s, r);
    expect(words).toContain(`speed |p′| ${formatNumber(r.speed, 3)}`);
    expect(words).toContain(`of length ${formatNumber(r.length, 3)}`);
    expect(words.startsWith('At t = 0.300:')).toBe(true);
    const k = kappaText(r.kappa);
    expect(words).toContain(k.startsWith('−') ? `minus ${k.slice(1)}` : k);
    expect(words).not.toContain('−');
  });

  it('say where κ is undefined, and each plot’s value at t', () => {
    const s = scene('cusp', 0.5);
    expect(readoutsSpeech(s, readoutsInto(s, emptyReadouts()))).toContain('κ undefined, because p′ is 0 there');
    const now = plotsNowSpeech(s);
    expect(now.hodograph).toBe('Now, at t = 0.500, the arrow p′ is (0.000, 0.000).');
    expect(now.speed).toBe('Now, at t = 0.500, the speed is 0.000.');
    expect(now.kappa).toContain('undefined');
  });
});
