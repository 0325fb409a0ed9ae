/**
 * Each lesson keeps its own scene (lessonScenes.ts): leaving a lesson and coming back shows it as
 * it was left; a step that sets up its own curve shows it by clicker and by link alike; "Reset
 * lesson" brings the lesson back to how it starts; a step with its own curve shows the user's edits
 * of it on coming back.
 */
import { describe, expect, it } from 'vitest';
import { readSave, saveText } from '../../../../src/model/io/savedWork';
import { lessonById, stepNumber } from '../../../../src/model/lessons/lecture';
import type { Intent } from '../../../../src/model/state/intents';
import { lessonStartScene, stepOwnScene } from '../../../../src/model/state/lessonScenes';
import { defaultScene, sceneSegment } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const num = (id: string): number => {
  const n = stepNumber(id);
  if (n === undefined) throw new Error(`no step ${id}`);
  return n;
};
const LAST_LECTURE = lessonById('hermite').last;
const edit: Intent = { type: 'setEntry', key: 'p0', value: [-1.25, 0.75] };

const at = (step: number) => {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return store;
};
/** The same step opened from its bare link (`#step=…`). */
const byLink = (step: number) => {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'load', scene: defaultScene(), step, projector: false, exercise: null });
  return store.state.scene;
};

describe('each lesson keeps its own scene', () => {
  it('the lecture’s curve comes back after a visit to the splines lesson (step 8 → 9 → 8)', () => {
    const store = at(LAST_LECTURE);
    store.dispatch(edit);
    const lecture = store.state.scene;
    store.dispatch({ type: 'setStep', step: LAST_LECTURE + 1 });
    expect(store.state.scene.spline.knots.length).toBeGreaterThanOrEqual(3);
    store.dispatch({ type: 'setStep', step: LAST_LECTURE });
    expect(store.state.scene.spline).toBe(lecture.spline);
    expect(sceneSegment(store.state.scene).p0).toEqual([-1.25, 0.75]);
  });

  it('the splines lesson’s edits come back too, by clicker (step 14 → 13) and by the menu (a jump)', () => {
    const store = at(num('centripetal'));
    store.dispatch({ type: 'spline', edit: { type: 'setKnot', knot: 1, role: 'p', value: [0.3, 0.9] } });
    const left = store.state.scene.spline;
    store.dispatch({ type: 'setStep', step: num('other-bases') });
    store.dispatch({ type: 'setStep', step: num('centripetal') });
    expect(store.state.scene.spline.knots).toEqual(left.knots);
    store.dispatch({ type: 'setStep', step: 2 });
    store.dispatch({ type: 'setStep', step: num('centripetal') });
    expect(store.state.scene.spline.knots).toEqual(left.knots);
    // a step with another curve of its own shows that one
    store.dispatch({ type: 'setStep', step: 2 });
    store.dispatch({ type: 'setStep', step: num('joins') });
    expect(store.state.scene.spline).toEqual(stepOwnScene(num('joins'))?.spline);
  });

  it('a link into a lesson keeps the lesson on screen until then for coming back', () => {
    const store = at(3);
    store.dispatch(edit);
    const lecture = store.state.scene.spline;
    store.dispatch({ type: 'load', scene: defaultScene(), step: num('neighbours'), projector: false, exercise: null });
    expect(store.state.lessonScenes.hermite?.scene.spline).toBe(lecture);
    store.dispatch({ type: 'setStep', step: 3 });
    expect(store.state.scene.spline).toBe(lecture);
  });

  it('an autosave brings every lesson’s scene back', () => {
    const store = at(1);
    const splines = stepOwnScene(num('tension'));
    if (!splines) throw new Error('tension has its own scene');
    store.dispatch({
      type: 'load',
      scene: defaultScene(),
      step: 3,
      projector: false,
      exercise: null,
      lessons: { splines: { scene: splines, step: num('tension') } },
    });
    expect(store.state.lessonScenes.splines?.scene).toBe(splines);
  });
});

describe('a step with its own scene shows it by clicker and by link', () => {
  for (const id of ['joins', 'neighbours', 'tension', 'centripetal', 'other-bases', 'bezier']) {
    it(`${id}: the step before, then the clicker, equals the step’s link`, () => {
      const store = at(num(id) - 1);
      store.dispatch({ type: 'setStep', step: num(id) });
      const link = byLink(num(id));
      expect(store.state.scene.spline).toEqual(link.spline);
      expect(store.state.scene.basis.id).toBe(link.basis.id);
    });
  }

  it('centripetal by clicker has the uneven knots whose uniform curve loops', () => {
    const store = at(num('tension'));
    store.dispatch({ type: 'setStep', step: num('centripetal') });
    expect(store.state.scene.spline.knots).toHaveLength(4);
    expect(store.state.scene.spline.rule).toEqual({ kind: 'catmull-rom', alpha: 0.5 });
  });
});

describe('a step with its own scene shows the user’s edits of it on coming back', () => {
  const moveKnot = (value: [number, number]): Intent => ({
    type: 'spline',
    edit: { type: 'setKnot', knot: 1, role: 'p', value },
  });

  it('within the lesson (joins → neighbours → joins, and the step sharing its curve), and across lessons', () => {
    const store = at(num('joins'));
    store.dispatch(moveKnot([0.3, 0.9]));
    const joins = store.state.scene.spline.knots;
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    expect(store.state.scene.spline).toEqual(stepOwnScene(num('neighbours'))?.spline); // its own, fresh
    store.dispatch(moveKnot([-0.4, -0.8]));
    const neighbours = store.state.scene.spline.knots;
    store.dispatch({ type: 'setStep', step: num('joins') + 1 }); // C0, G1, C1 shares the joins curve
    expect(store.state.scene.spline.knots).toEqual(joins);
    store.dispatch({ type: 'setStep', step: num('joins') });
    expect(store.state.scene.spline.knots).toEqual(joins);
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    expect(store.state.scene.spline.knots).toEqual(neighbours);
    // out of the lesson at neighbours, back in by the menu at joins: both kept
    store.dispatch({ type: 'setStep', step: 2 });
    store.dispatch({ type: 'setStep', step: num('joins') });
    expect(store.state.scene.spline.knots).toEqual(joins);
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    expect(store.state.scene.spline.knots).toEqual(neighbours);
  });

  it('after a reload: the autosave keeps each step’s edits', () => {
    const store = at(num('joins'));
    store.dispatch(moveKnot([0.3, 0.9]));
    const joins = store.state.scene.spline.knots;
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    const s = store.state;
    const text = saveText({ scene: s.scene, step: s.step, projector: false, exercise: null, lessons: s.lessonScenes });
    // by the step's id, never its number: a step inserted later moves nothing
    expect(text).toContain('kept-step-joins=');
    expect(text).not.toMatch(/kept-step-\d/);
    const saved = readSave(text);
    if (saved.kind !== 'ok') throw new Error('unreadable');
    const fresh = createStore(initialState(defaultScene()));
    fresh.dispatch({ type: 'load', ...saved.value });
    fresh.dispatch({ type: 'setStep', step: num('joins') });
    expect(fresh.state.scene.spline.knots).toEqual(joins);
    // an unknown or non-first step key is not read
    const odd = readSave(`${text}&kept-step-continuity=x&kept-step-999=y&kept-step-nowhere=z`);
    const steps = odd.kind === 'ok' ? Object.keys(odd.value.lessons ?? {}).filter((k) => k.startsWith('step-')) : [];
    expect(steps).toEqual(['step-joins']);
  });

  it('reads the numbered step keys the build before step ids wrote, through the kept link’s own step', () => {
    const store = at(num('joins'));
    store.dispatch(moveKnot([0.3, 0.9]));
    const joins = store.state.scene.spline.knots;
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    const s = store.state;
    const text = saveText({ scene: s.scene, step: s.step, projector: false, exercise: null, lessons: s.lessonScenes });
    // as that build wrote it: the global number of the step, the kept link naming its step by id
    const old = text.replace('kept-step-joins=', `kept-step-${num('joins')}=`);
    expect(old).not.toBe(text);
    const saved = readSave(old);
    if (saved.kind !== 'ok') throw new Error('unreadable');
    expect(Object.keys(saved.value.lessons ?? {}).filter((k) => k.startsWith('step-'))).toEqual(['step-joins']);
    const fresh = createStore(initialState(defaultScene()));
    fresh.dispatch({ type: 'load', ...saved.value });
    fresh.dispatch({ type: 'setStep', step: num('joins') });
    expect(fresh.state.scene.spline.knots).toEqual(joins);
  });

  it('Reset lesson forgets every step’s edits of the lesson', () => {
    const store = at(num('joins'));
    store.dispatch(moveKnot([0.3, 0.9]));
    store.dispatch({ type: 'setStep', step: num('neighbours') });
    store.dispatch({ type: 'resetLesson' });
    store.dispatch({ type: 'setStep', step: num('joins') });
    expect(store.state.scene.spline).toEqual(stepOwnScene(num('joins'))?.spline);
  });
});

describe('Reset lesson', () => {
  it('brings the step back to how the lesson starts', () => {
    const store = at(3);
    store.dispatch(edit);
    store.dispatch({ type: 'resetLesson' });
    expect(store.state.scene.spline).toEqual(defaultScene().spline);
    const sp = at(num('tension'));
    sp.dispatch({ type: 'spline', edit: { type: 'setKnot', knot: 2, role: 'p', value: [0.2, 1.1] } });
    sp.dispatch({ type: 'resetLesson' });
    expect(sp.state.scene.spline).toEqual(stepOwnScene(num('tension'))?.spline);
  });

  it('the splines and bases lessons start from their first step’s curve; the lecture from its own', () => {
    expect(lessonStartScene('splines').spline).toEqual(stepOwnScene(num('joins'))?.spline);
    expect(lessonStartScene('bases').spline).toEqual(stepOwnScene(num('other-bases'))?.spline);
    expect(lessonStartScene('bases').spline).not.toEqual(defaultScene().spline);
    expect(lessonStartScene('hermite').spline).toEqual(defaultScene().spline);
  });
});
