import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import {
  checkExercise,
  curveDistance,
  EXERCISES,
  exerciseById,
  selfIntersects,
  slowestPoint,
} from '../../../../src/model/exercises/exercises';
import { LAST_STEP, LECTURE_LENGTH, STEPS, stepAfter, weightsSwitchShown } from '../../../../src/model/lessons/lecture';
import { emptyHistory, record, redo, undo } from '../../../../src/model/state/history';
import { PRESETS, presetById } from '../../../../src/model/state/presets';
import { defaultScene, type Scene, sceneSegment, sceneWithGeometry } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const withGeometry = (id: string): Scene =>
  sceneWithGeometry(defaultScene(), presetById(id)?.geometry ?? sceneSegment(defaultScene()));

describe('the lecture', () => {
  it('has the eight steps in the slides’ order, after explore', () => {
    expect(LECTURE_LENGTH).toBe(8);
    expect(STEPS.slice(0, LECTURE_LENGTH + 1).map((s) => s.title)).toEqual([
      'Explore',
      'Linear interpolation',
      'Hermite interpolation',
      'Coordinate functions',
      'A cubic is needed',
      'Solve for A, B, C, D',
      'Polynomial in the points',
      'Matrix form',
      'Basis functions',
    ]);
    expect(STEPS[1]?.mode).toBe('linear');
  });

  it('offers the Hᵢ(t)·Gᵢ switch in Explore and from step 8 on, never before step 8 introduces H and G', () => {
    const offered = STEPS.map((_, n) => n).filter(weightsSwitchShown);
    expect(offered).toEqual([0, ...Array.from({ length: LAST_STEP - 7 }, (_, i) => 8 + i)]);
    // a step that draws the weights always offers the switch that turns them off
    for (const [n, s] of STEPS.entries()) if (s.weights) expect(weightsSwitchShown(n), `step ${n}`).toBe(true);
  });

  it('next/previous stay within 1 … 22 (explore leads into step 1; each lesson leads into the next)', () => {
    expect(stepAfter(0, 1)).toBe(1);
    expect(stepAfter(8, 1)).toBe(9);
    expect(stepAfter(15, 1)).toBe(16);
    expect(stepAfter(22, 1)).toBe(22);
    expect(stepAfter(1, -1)).toBe(1);
    expect(stepAfter(5, -1)).toBe(4);
  });

  it('a step sets the mode; a link loads everything at once', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 1 });
    expect(store.state.scene.mode).toBe('linear');
    store.dispatch({ type: 'setStep', step: 7 });
    expect(store.state.scene.mode).toBe('hermite');
    store.dispatch({ type: 'setStep', step: 42 });
    expect(store.state.step).toBe(22); // the last step of the last lesson
  });
});

describe('presets and exercises', () => {
  it('each preset shows what its sentence says', () => {
    expect(PRESETS.length).toBeGreaterThanOrEqual(7);
    expect(selfIntersects(sceneSegment(withGeometry('loop')), HERMITE_MATRIX)).toBe(true);
    expect(selfIntersects(sceneSegment(withGeometry('s-curve')), HERMITE_MATRIX)).toBe(false);
    const cusp = slowestPoint(sceneSegment(withGeometry('cusp')), HERMITE_MATRIX);
    expect(cusp.relativeSpeed).toBeLessThan(0.01);
    expect(cusp.t).toBeCloseTo(0.5, 2);
    expect(exerciseById('linear-x')?.check(withGeometry('line'), []).pass).toBe(true);
  });

  it('exercises pass when solved and fail when not', () => {
    expect(EXERCISES.length).toBeGreaterThanOrEqual(4);
    const s = defaultScene();
    for (const e of EXERCISES) expect(checkExercise(e, sceneWithGeometry(s, e.start)).pass, e.id).toBe(false);
    const loop = exerciseById('loop');
    if (!loop) throw new Error('loop exists');
    // solved with the tangents only: passes; the loop preset moves p0 and p1 too: refused, with the reason
    const byTangents = sceneWithGeometry(s, { ...loop.start, dp0: [12, 12], dp1: [12, -12] });
    expect(checkExercise(loop, byTangents).pass).toBe(true);
    const moved = checkExercise(loop, withGeometry('loop'));
    expect(moved.pass).toBe(false);
    expect(moved.message).toContain('p0 and p1 moved');
    expect(checkExercise(exerciseById('cusp') ?? loop, withGeometry('cusp')).pass).toBe(true);
    const match = exerciseById('match');
    if (!match?.target) throw new Error('match has a target');
    expect(checkExercise(match, sceneWithGeometry(s, match.target)).pass).toBe(true);
    expect(curveDistance(match.target, HERMITE_MATRIX, match.target, HERMITE_MATRIX)).toBe(0);
  });
});

describe('history', () => {
  it('undo/redo walk back and forth; a new edit clears the future', () => {
    const a = defaultScene();
    const b = { ...a, u: 0.1 };
    const c = { ...a, u: 0.2 };
    let h = record(emptyHistory(), a); // a → b
    h = record(h, b); // b → c
    const u1 = undo(h, c);
    expect(u1?.scene).toBe(b);
    const u2 = u1 && undo(u1.history, b);
    expect(u2?.scene).toBe(a);
    expect(u2 && undo(u2.history, a)).toBeNull();
    const r1 = u2 && redo(u2.history, a);
    expect(r1?.scene).toBe(b);
    expect(r1 && record(r1.history, b).future).toEqual([]);
  });
});
