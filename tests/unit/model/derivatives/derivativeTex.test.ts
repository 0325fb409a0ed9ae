import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { derivativeLinearTex, derivativeTex, derivativeWords } from '../../../../src/model/derivatives/derivativeTex';
import type { SlotValue } from '../../../../src/model/lessons/lectureTex';
import { lectureScene } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

const G = { p0: [-1.5, -0.5], p1: [1.5, 0.25], dp0: [4, 3], dp1: [2, -3] } as const;
const read = (v: SlotValue, mode: 'hermite' | 'linear', t: number): number => {
  if (v.kind !== 'live') throw new Error('a derivative slot is live');
  return v.read(initialState(lectureScene(G, t, mode)));
};

describe('the derivative’s matrix form in linear mode', () => {
  it('is p′ = p1 − p0 at every t and p″ = 0, as the matrix panel shows the lerp', () => {
    const tex = derivativeLinearTex();
    expect(tex.tex).toContain("\\mathbf{p}''(t) &= \\mathbf{0}");
    expect(tex.tex).not.toContain('3t^2'); // no cubic row: the curve is a line
    const [x, y] = tex.slots;
    for (const t of [0, 0.3, 1]) {
      expect(read(x?.value ?? { kind: 't' }, 'linear', t)).toBeCloseTo(G.p1[0] - G.p0[0], 12);
      expect(read(y?.value ?? { kind: 't' }, 'linear', t)).toBeCloseTo(G.p1[1] - G.p0[1], 12);
    }
    expect(derivativeWords('linear')).toContain('p1 minus p0');
    expect(derivativeWords('hermite')).toContain('times M times G');
  });

  it('the cubic form reads p′0 at t = 0 in Hermite mode (its slots are the rows times M · G)', () => {
    const slots = derivativeTex(HERMITE_MATRIX).slots.filter((s) => s.value.kind === 'live');
    const xp = slots.find((s) => s.value.kind === 'live' && s.value.name === "x'");
    expect(read(xp?.value ?? { kind: 't' }, 'hermite', 0)).toBeCloseTo(G.dp0[0], 12);
  });
});
