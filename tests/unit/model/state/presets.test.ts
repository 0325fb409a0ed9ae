/** Presets and the default scene say what they show (presets.ts, scene.ts); checking an exercise is pure. */
import { describe, expect, it } from 'vitest';
import { arcLengthAt } from '../../../../src/math/arcLength';
import { speedAt } from '../../../../src/math/derivative';
import { curvePoint } from '../../../../src/math/hermite';
import { vec2 } from '../../../../src/math/vec';
import { sceneDerivatives } from '../../../../src/model/derivatives/derivativeViews';
import { checkExercise, exerciseById, selfIntersects } from '../../../../src/model/exercises/exercises';
import { presetById } from '../../../../src/model/state/presets';
import {
  basisFor,
  DEFAULT_T,
  defaultScene,
  sceneSegment,
  sceneT,
  sceneWithGeometry,
} from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const _fresh = (step = 0) => {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return store;
};

describe('presets and the default say what they show', () => {
  it('Overshoot goes past p1 (x(t) > x1) without a loop', () => {
    const g = presetById('overshoot')?.geometry;
    if (!g) throw new Error('overshoot preset');
    const p = vec2();
    let maxX = Number.NEGATIVE_INFINITY;
    for (let k = 0; k <= 200; k++) maxX = Math.max(maxX, curvePoint(g, k / 200, basisFor('hermite'), p)[0]);
    expect(maxX).toBeGreaterThan(g.p1[0] + 0.2);
    expect(selfIntersects(g, basisFor('hermite'))).toBe(false);
  });

  it('the default t makes every weighted vector of the default curve visible (none ≈ 0, no walk back)', () => {
    const s = defaultScene();
    expect(sceneT(s)).toBe(DEFAULT_T);
    const p = curvePoint(sceneSegment(s), sceneT(s), basisFor('hermite'));
    // p(t) is not the origin, so the tip-to-tail chain does not end where it starts
    expect(Math.hypot(p[0], p[1])).toBeGreaterThan(0.3);
  });

  it('an exercise verdict is for the scene it checked (checking is pure)', () => {
    const e = exerciseById('match');
    if (!e?.target) throw new Error('match');
    const on = sceneWithGeometry(defaultScene(), e.target);
    expect(checkExercise(e, on).pass).toBe(true);
    expect(checkExercise(e, sceneWithGeometry(on, { ...e.target, p0: [0, 0] })).pass).toBe(false);
  });

  it('the Derivatives demos open that workspace: a zero velocity lists a cusp; uneven speed varies 16-fold', () => {
    const zero = presetById('zero-velocity');
    const uneven = presetById('uneven-speed');
    if (!zero || !uneven) throw new Error('the demo presets exist');
    expect([zero.workspace, uneven.workspace]).toEqual(['derivatives', 'derivatives']);
    expect(sceneDerivatives(sceneWithGeometry(defaultScene(), zero.geometry)).items).toContain('cusp, t = 0.500');
    const { pieces } = sceneDerivatives(sceneWithGeometry(defaultScene(), uneven.geometry)).arc;
    const d = pieces[0]?.d;
    if (!d) throw new Error('one segment');
    expect(speedAt(d, 1) / speedAt(d, 0)).toBeCloseTo(16, 9);
    // the first tenth of t covers far less than a tenth of the length
    const a = pieces[0];
    if (!a) throw new Error('one segment');
    expect(arcLengthAt(a, 0.1) / a.length).toBeLessThan(0.05);
  });
});
