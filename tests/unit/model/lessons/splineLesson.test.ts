/**
 * The splines lesson (steps 9–15): it follows the seed lecture, its links name the lesson, entering
 * a step sets up its curve and rule, and every typeset number is the spline's own.
 */
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import {
  checkExercise,
  exerciseById,
  exerciseStart,
  exerciseTarget,
  selfIntersects,
} from '../../../../src/model/exercises/exercises';
import { splineDistance } from '../../../../src/model/exercises/splineExercises';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import {
  LAST_STEP,
  LECTURE_LENGTH,
  lessonOf,
  STEPS,
  stepAfter,
  stepAt,
  stepLabel,
  stepNumber,
} from '../../../../src/model/lessons/lecture';
import { lessonStepSpeech, lessonStepTex } from '../../../../src/model/lessons/lessonContent';
import { quantityKey, speechQuantities } from '../../../../src/model/lessons/speechWords';
import { lessonKnot } from '../../../../src/model/lessons/splineLesson';
import { knotTangents, type Spline, segments } from '../../../../src/model/spline/spline';
import { defaultScene } from '../../../../src/model/state/scene';
import type { SplineEdit } from '../../../../src/model/state/sceneEdit';
import { createStore, initialState } from '../../../../src/model/state/store';

const SPLINE_STEPS = [9, 10, 11, 12, 13, 14, 15];

describe('the splines lesson follows the seed lecture', () => {
  it('has seven steps after the eight, counted within their lesson', () => {
    expect(LECTURE_LENGTH).toBe(8);
    expect(LAST_STEP).toBe(22); // the bases lesson follows (steps 16–22)
    expect(STEPS.slice(9, 16).map((s) => s.title)).toEqual([
      'Joining two segments',
      'C0, G1, C1',
      'Catmull-Rom: tangents from the neighbours',
      'Cardinal splines: tension',
      'Speed: equal t is not equal distance',
      'A zero tangent makes a cusp',
      'Centripetal: no cusps, no loops',
    ]);
    expect(stepLabel(3)).toBe('3 / 8');
    expect(stepLabel(10)).toBe('Splines 2 / 7');
    expect(lessonOf(15).id).toBe('splines');
    expect(stepAfter(8, 1)).toBe(9); // the clicker goes on from the last slide
    expect(stepAfter(15, 1)).toBe(16); // and on into the bases lesson
  });

  it('links say step=<id> (old links lesson=splines&step=k still read), read back to the same step; out-of-range steps are refused', () => {
    const r = parseLink('#lesson=splines&step=2');
    expect(r.ok && r.value.step).toBe(10);
    const l = { scene: defaultScene(), step: 12, projector: false, exercise: null };
    expect(linkFor(l)).toContain('&step=tension');
    expect(linkFor(l)).not.toContain('lesson=');
    const back = parseLink(`#${linkFor(l)}`);
    expect(back.ok && back.value.step).toBe(12);
    expect(parseLink('#lesson=splines&step=6')).toEqual({
      ok: false,
      errors: ['step: 6 is outside 1 … 5 (the splines lesson has 5 steps).'],
    });
    expect(parseLink('#step=9').ok).toBe(false); // the seed lecture's steps stay 0 … 8
    expect(parseLink('#lesson=bezier').ok).toBe(false);
  });
});

describe('entering a splines step', () => {
  it('replaces the lecture’s lone segment with the step’s spline and sets the rule it teaches', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 8 });
    expect(store.state.scene.spline.knots).toHaveLength(2);
    store.dispatch({ type: 'setStep', step: 9 });
    expect(store.state.scene.spline.knots).toHaveLength(3);
    expect(store.state.scene.spline.rule.kind).toBe('manual');
    store.dispatch({ type: 'setStep', step: 11 });
    expect(store.state.scene.spline.rule).toEqual({ kind: 'catmull-rom', alpha: 0 });
    expect(store.state.scene.spline.knots).toHaveLength(5); // the step's own wave
    store.dispatch({ type: 'setStep', step: 12 });
    expect(store.state.scene.spline.rule).toEqual({ kind: 'cardinal', tension: 0.5 });
    // within the seed lecture the scene is left alone
    store.dispatch({ type: 'setStep', step: 3 });
    const before = store.state.scene;
    store.dispatch({ type: 'setStep', step: 5 });
    expect(store.state.scene.spline).toBe(before.spline);
  });

  it('the centripetal step’s curve loops under uniform Catmull-Rom and not under centripetal (what the step claims)', () => {
    const start = stepAt(stepNumber('centripetal') ?? -1).start;
    if (!start) throw new Error('the centripetal step has a start spline');
    const loops = (s: Spline) => segments(s).some((g) => selfIntersects(g, HERMITE_MATRIX));
    expect(loops({ ...start, rule: { kind: 'catmull-rom', alpha: 0 } })).toBe(true);
    expect(loops({ ...start, rule: { kind: 'catmull-rom', alpha: 0.5 } })).toBe(false);
  });
});

describe('the splines lesson’s equations', () => {
  it('every step typesets live numbers that are also spoken, with unique slots', () => {
    for (const n of SPLINE_STEPS) {
      const tex = lessonStepTex(n);
      expect(tex.slots.length, `step ${n}`).toBeGreaterThan(3);
      expect(new Set(tex.slots.map((s) => s.id)).size).toBe(tex.slots.length);
      for (const s of tex.slots) expect(tex.tex).toContain(`\\htmlId{${s.id}}`);
      const spoken = speechQuantities(lessonStepSpeech(n));
      for (const s of tex.slots) expect(spoken.has(quantityKey(s.value, s.digits)), `step ${n} ${s.id}`).toBe(true);
    }
  });

  it('the numbers are the spline’s: Catmull-Rom’s m is the rule’s tangent; the join numbers are measured', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 11 });
    store.dispatch({ type: 'selectKnot', knot: 1 });
    const st = store.state;
    const j = lessonKnot(st);
    expect(j).toBe(1);
    const read = (name: string) => {
      const slot = lessonStepTex(11).slots.find((s) => s.value.kind === 'live' && s.value.name === name);
      if (slot?.value.kind !== 'live') throw new Error(name);
      return slot.value.read(st);
    };
    const out = knotTangents(st.scene.spline).outs[1];
    expect(read('out.0')).toBeCloseTo(out?.[0] ?? Number.NaN, 12);
    expect(read('out.1')).toBeCloseTo(out?.[1] ?? Number.NaN, 12);
    const k = st.scene.spline.knots;
    expect(read('out.0')).toBeCloseTo(((k[2]?.p[0] ?? 0) - (k[0]?.p[0] ?? 0)) / 2, 12);
    // step 10 on the C0 start: a real jump and a real angle
    store.dispatch({ type: 'setStep', step: 10 });
    store.dispatch({ type: 'setStep', step: 0 });
    const c0 = createStore(initialState(defaultScene()));
    c0.dispatch({ type: 'setStep', step: 10 });
    const slot = lessonStepTex(10).slots.find((s) => s.value.kind === 'live' && s.value.name === 'c1');
    if (slot?.value.kind !== 'live') throw new Error('c1');
    const kn = c0.state.scene.spline.knots[1];
    const jump = Math.hypot((kn?.out[0] ?? 0) - (kn?.in[0] ?? 0), (kn?.out[1] ?? 0) - (kn?.in[1] ?? 0));
    expect(slot.value.read(c0.state)).toBeCloseTo(jump, 9);
    expect(jump).toBeGreaterThan(0.5);
  });
});

describe('the splines exercises check themselves', () => {
  const ex = (id: string) => {
    const e = exerciseById(id);
    if (!e?.spline) throw new Error(id);
    return e;
  };
  const run = (id: string, edits: SplineEdit[]) => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 3 });
    store.dispatch({ type: 'setExercise', id: ex(id).id });
    expect(lessonOf(store.state.step).id).toBe('splines'); // opened during the lecture: goes to its lesson
    store.dispatch({ type: 'setScene', scene: exerciseStart(ex(id), store.state.scene) });
    expect(checkExercise(ex(id), store.state.scene).pass).toBe(false);
    for (const edit of edits) store.dispatch({ type: 'spline', edit });
    return checkExercise(ex(id), store.state.scene);
  };

  it('G1 but not C1: the join menu then a longer tangent passes; C1 does not', () => {
    const v = run('g1-join', [
      { type: 'setJoin', knot: 1, join: 'G1' },
      { type: 'setKnot', knot: 1, role: 'out', value: [4, 1] },
    ]);
    expect(v).toMatchObject({ pass: true });
    expect(v.message).toMatch(/^G1 but not C1: the angle is 0\.0° and \|Δp′\| = /);
    const c1 = run('g1-join', [{ type: 'setJoin', knot: 1, join: 'C1' }]);
    expect(c1.pass).toBe(false);
    expect(c1.message).toMatch(/That join is C1/);
  });

  it('closed C1: closing alone fails and says where; uniform Catmull-Rom on the closed loop passes', () => {
    const open = run('closed-c1', [{ type: 'setClosed', closed: true }]);
    expect(open.pass).toBe(false);
    expect(open.message).toMatch(/^Not C1 at knots /);
    const v = run('closed-c1', [
      { type: 'setClosed', closed: true },
      { type: 'setRule', rule: { kind: 'catmull-rom', alpha: 0 } },
    ]);
    expect(v.pass).toBe(true);
    const centripetal = run('closed-c1', [
      { type: 'setClosed', closed: true },
      { type: 'setRule', rule: { kind: 'catmull-rom', alpha: 0.5 } },
    ]);
    expect(centripetal.pass).toBe(false); // G1 only: d/du jumps at the knots
  });

  it('match the dashed spline: moving the four knots onto the target’s passes', () => {
    const target = ex('match-spline').spline?.target;
    if (!target) throw new Error('target');
    expect(splineDistance(target, target)).toBe(0);
    const moves: SplineEdit[] = target.knots.map((k, i) => ({ type: 'setKnot', knot: i, role: 'p', value: k.p }));
    expect(run('match-spline', moves).pass).toBe(true);
    expect(run('match-spline', moves.slice(0, 3)).message).toMatch(/^Not yet: the splines are up to /);
    expect(exerciseTarget(ex('match-spline'))).toHaveLength(3); // three dashed segments
  });
});
