/**
 * The bases lesson (steps 16–22): it follows the splines lesson, its links name the lesson,
 * entering a step shows the curve in the step's basis (the curve stays), asking for another basis
 * moves to the step that teaches it, and every typeset number is computed from the curve.
 */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { curvePoint, curveTangent, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { choiceExact, customChoice, registeredChoice } from '../../../../src/model/bases/basisChoice';
import { handlesInFrame } from '../../../../src/model/canvas/camera';
import { basisSwitchRefusal } from '../../../../src/model/exercises/basesExercises';
import { checkExercise, exerciseById, exerciseStart } from '../../../../src/model/exercises/exercises';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import {
  basisStep,
  LAST_STEP,
  lessonById,
  lessonOf,
  stepAfter,
  stepLabel,
} from '../../../../src/model/lessons/lecture';
import { lessonStepSpeech, lessonStepTex } from '../../../../src/model/lessons/lessonContent';
import { quantityKey, speechQuantities } from '../../../../src/model/lessons/speechWords';
import type { AppState } from '../../../../src/model/state/intents';
import { lessonStartScene } from '../../../../src/model/state/lessonScenes';
import { defaultScene, lectureScene, sceneRows, sceneSegment, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';

const BASES_STEPS = [16, 17, 18, 19, 20, 21, 22];

const at = (step: number): AppState => {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return store.state;
};

/** The live value of the slot named `name` in step n's TeX. */
const read = (n: number, name: string, st: AppState): number => {
  const slot = lessonStepTex(n).slots.find((s) => s.value.kind === 'live' && s.value.name === name);
  if (slot?.value.kind !== 'live') throw new Error(`step ${n} has no slot ${name}`);
  return slot.value.read(st);
};

describe('the bases lesson follows the splines lesson', () => {
  it('has seven steps, counted within their lesson, each showing its basis', () => {
    expect(LAST_STEP).toBe(22);
    expect(lessonOf(16).id).toBe('bases');
    expect(stepLabel(17)).toBe('Other bases 2 / 7');
    expect(stepAfter(15, 1)).toBe(16);
    expect(BASES_STEPS.map((n) => at(n).scene.basis.id)).toEqual([
      'hermite',
      'bezier',
      'bezier', // Bézier as repeated lerp: the construction through the Bézier points
      'bspline',
      'catmull-rom',
      'custom', // the current matrix, typed: the same curve
      'hermite', // the shader step keeps the basis on screen (here the default scene's)
    ]);
  });

  it('every step that shows a basis plots its basis functions, the typed matrix included', () => {
    const plotted = lessonById('bases')
      .steps.filter((s) => s.basis !== 'any')
      .map((s) => [s.id, s.focus.includes('basis')]);
    expect(plotted).toEqual(plotted.map(([id]) => [id, true]));
    expect(plotted.map(([id]) => id)).toContain('custom-matrix');
  });

  it('every step shows the lesson’s one curve, in its basis (the curve stays)', () => {
    const g = sceneSegment(lessonStartScene('bases'));
    for (const n of BASES_STEPS) {
      const st = at(n);
      for (const t of [0, 0.3, 1])
        expectClosePoint(curvePoint(sceneSegment(st.scene), t, HERMITE_MATRIX), curvePoint(g, t, HERMITE_MATRIX), 1e-9);
    }
  });

  it('links say step=<id> (old links lesson=bases&step=k still read) and read back to the step and its basis', () => {
    const r = parseLink('#lesson=bases&step=3');
    expect(r.ok && r.value.step).toBe(19); // b-spline, after the inserted repeated-lerp step
    const store = createStore(initialState(defaultScene()));
    if (r.ok) store.dispatch({ type: 'load', ...r.value });
    expect(store.state.scene.basis.id).toBe('bspline');
    const hash = linkFor({ scene: store.state.scene, step: store.state.step, projector: false, exercise: null });
    expect(hash).toContain('basis=bspline');
    expect(hash).toContain('&step=b-spline');
  });

  it('a bare link opens the lesson’s arch, as the clicker shows it; a link with its own curve keeps it', () => {
    const open = (hash: string) => {
      const r = parseLink(hash);
      const store = createStore(initialState(defaultScene()));
      if (r.ok) store.dispatch({ type: 'load', ...r.value });
      return sceneSegment(store.state.scene);
    };
    const arch = sceneSegment(lessonStartScene('bases'));
    expectClosePoint(open('#step=b-spline').p0, arch.p0, 1e-12);
    // at the step's own t, as the clicker opens it
    const linked = createStore(initialState(defaultScene()));
    const r = parseLink('#step=vertex-shader');
    if (r.ok) linked.dispatch({ type: 'load', ...r.value });
    expect(linked.state.scene.u).toBe(0.3);
    expectClosePoint(open('#lesson=bases&step=1').dp0, arch.dp0, 1e-12);
    expectClosePoint(open('#p0=-1,0&p1=1,0.5&dp0=1,1&dp1=1,-1&step=b-spline').p0, [-1, 0], 1e-12);
    // the lecture's steps keep the lecture's curve
    expectClosePoint(open('#step=matrix-form').p0, sceneSegment(defaultScene()).p0, 0);
  });

  it('asking for another basis in a lesson step moves to the step that teaches it (or to Explore)', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 7 });
    store.dispatch({ type: 'setBasis', basis: registeredChoice('bezier'), keep: 'curve' });
    expect(store.state.step).toBe(17);
    store.dispatch({ type: 'setBasis', basis: registeredChoice('monomial'), keep: 'curve' });
    expect(store.state.step).toBe(0);
    expect(store.state.scene.basis.id).toBe('monomial');
    expect(basisStep('catmull-rom')).toBe(20);
  });
});

describe('the view in the bases lesson', () => {
  it('a step whose rows lie outside the view fits them; back in the lecture the lecture’s view returns', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 16 });
    expect(store.state.frame).toEqual(WORLD_FRAME); // Hermite's handles fit the lecture's view
    store.dispatch({ type: 'setStep', step: 20 }); // Catmull-Rom's P0 = p1 − 2p′0 is far below
    expect(handlesInFrame(store.state.scene, WORLD_FRAME)).toBe(false);
    expect(handlesInFrame(store.state.scene, store.state.frame)).toBe(true);
    store.dispatch({ type: 'setStep', step: 7 });
    expect(store.state.frame).toEqual(WORLD_FRAME);
  });
});

describe('the bases lesson’s equations', () => {
  it('every step typesets (KaTeX, errors thrown) live numbers that are also spoken, with unique slots', () => {
    for (const n of BASES_STEPS) {
      const tex = lessonStepTex(n);
      expect(
        () => katex.renderToString(tex.tex, { trust: true, strict: 'ignore', throwOnError: true }),
        `step ${n}`,
      ).not.toThrow();
      expect(tex.slots.length, `step ${n}`).toBeGreaterThanOrEqual(4);
      expect(new Set(tex.slots.map((s) => s.id)).size).toBe(tex.slots.length);
      const spoken = speechQuantities(lessonStepSpeech(n));
      for (const s of tex.slots) expect(spoken.has(quantityKey(s.value, s.digits)), `step ${n} ${s.id}`).toBe(true);
    }
  });

  it('the matrices are exact: ⅙ and ½ outside, never 0.1666…', () => {
    expect(lessonStepTex(19).tex).toContain('\\tfrac{1}{6}\\begin{bmatrix}');
    expect(lessonStepTex(20).tex).toContain('\\tfrac{1}{2}\\begin{bmatrix}');
    for (const n of BASES_STEPS) expect(lessonStepTex(n).tex).not.toMatch(/0\.16|0\.33|0\.5\b/);
  });

  it('the lecture’s p0, p1, p′0, p′1 are bold in every step, as the lecture and step 17 write them (step 16’s G column had them italic)', () => {
    for (const n of BASES_STEPS) expect(lessonStepTex(n).tex).not.toMatch(/(^|[^{a-z])p'?_\{?[01]\b/);
    expect(lessonStepTex(16).tex).toContain("\\mathbf{p}'_{0}");
  });

  it('the geometry vector G is bold in every step of the course, as the lecture writes it (the bases lesson had an italic G, G_b, G_0…G_3, the splines lesson G_i)', () => {
    for (let n = 1; n <= LAST_STEP; n++)
      expect(lessonStepTex(n).tex, `step ${n}`).not.toMatch(/(^|[^{a-zA-Z\\])G(_|\b)/);
    expect(lessonStepTex(9).tex).toContain('\\mathbf{G}_i');
    expect(lessonStepTex(16).tex).toContain('\\mathbf{G}_b');
    expect(lessonStepTex(22).tex).toContain('\\mathbf{G}_0');
  });

  it('the numbers are the curve’s: Bézier P1 = p0 + p′0/3, B-spline p(0) ≠ P1, Catmull-Rom p(0) = P1', () => {
    const g = sceneSegment(lessonStartScene('bases'));
    const bz = at(17);
    expect(read(17, 'bezier.1.0', bz)).toBeCloseTo(g.p0[0] + g.dp0[0] / 3, 12);
    expect(read(17, 'bezier.1.1', bz)).toBeCloseTo(g.p0[1] + g.dp0[1] / 3, 12);
    const bs = at(19);
    const p0 = curvePoint(g, 0, HERMITE_MATRIX);
    expect(read(19, 'end0.0', bs)).toBeCloseTo(p0[0], 9);
    expect(read(19, 'end0.1', bs)).toBeCloseTo(p0[1], 9);
    expect(Math.abs(read(19, 'bspline.1.0', bs) - p0[0])).toBeGreaterThan(0.1);
    const cr = at(20);
    expect(read(20, 'catmull-rom.1.0', cr)).toBeCloseTo(p0[0], 9);
    const d1 = curveTangent(g, 1, HERMITE_MATRIX);
    expect(read(20, 'end3.0', cr)).toBeCloseTo(d1[0], 9);
    expect(read(20, 'end3.1', cr)).toBeCloseTo(d1[1], 9);
    const sh = at(22);
    expect(read(22, 'active.0.0', sh)).toBeCloseTo(sceneRows(sh.scene)[0][0], 12);
  });
});

describe('the bases exercises check themselves', () => {
  const ex = (id: string) => {
    const e = exerciseById(id);
    if (!e) throw new Error(id);
    return e;
  };

  it('find the Bézier points: refused until each P is where M_B⁻¹ M_H G_H puts it, then passed', () => {
    const e = ex('bezier-points');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 3 }); // opened from the lecture: it goes to its own step
    store.dispatch({ type: 'setScene', scene: exerciseStart(e, store.state.scene) });
    store.dispatch({ type: 'setExercise', id: 'bezier-points' });
    expect(store.state.step).toBe(17);
    expect(store.state.scene.basis.id).toBe('bezier');
    const first = checkExercise(e, store.state.scene);
    expect(first.pass).toBe(false);
    expect(first.message).toMatch(/P0 .*P0 = p0/);
    const t = e.target;
    if (!t) throw new Error('target');
    const want = [
      t.p0,
      [t.p0[0] + t.dp0[0] / 3, t.p0[1] + t.dp0[1] / 3],
      [t.p1[0] - t.dp1[0] / 3, t.p1[1] - t.dp1[1] / 3],
      t.p1,
    ];
    want.slice(0, 3).forEach((v, row) => {
      store.dispatch({ type: 'setBasisRow', row, value: [v[0] ?? 0, v[1] ?? 0] });
    });
    expect(checkExercise(e, store.state.scene).message).toMatch(/P3/);
    const last = want[3] ?? [0, 0];
    store.dispatch({ type: 'setBasisRow', row: 3, value: [last[0] ?? 0, last[1] ?? 0] });
    expect(checkExercise(e, store.state.scene, store.state.placedRows)).toEqual({
      pass: true,
      message: expect.stringMatching(/^Found/),
    });
    // Undo and Redo of the student's own rows keep them the student's
    const solved = store.state.scene;
    store.dispatch({ type: 'setBasisRow', row: 1, value: [0, 0] });
    store.dispatch({ type: 'setScene', scene: solved });
    expect(checkExercise(e, store.state.scene, store.state.placedRows).pass).toBe(true);
  });

  it('find the Bézier points: the Hermite numbers typed in a Hermite step, then the exercise step again, do not pass', () => {
    const e = ex('bezier-points');
    const t = e.target;
    if (!t) throw new Error('target');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 17 });
    store.dispatch({ type: 'setExercise', id: 'bezier-points' });
    store.dispatch({ type: 'setScene', scene: exerciseStart(e, store.state.scene) });
    // one row placed honestly, the rest converted
    const p0 = t.p0;
    store.dispatch({ type: 'setBasisRow', row: 0, value: [p0[0], p0[1]] });
    store.dispatch({ type: 'setStep', step: 16 }); // a Hermite step: the curve is shown in Hermite
    expect(store.state.scene.basis.id).toBe('hermite');
    for (const key of ['p0', 'p1', 'dp0', 'dp1'] as const)
      store.dispatch({ type: 'setEntry', key, value: [t[key][0], t[key][1]] });
    store.dispatch({ type: 'setStep', step: 17 }); // converted back to Bézier, not by setBasis
    expect(store.state.exercise).toBe('bezier-points');
    expect(store.state.scene.basis.id).toBe('bezier');
    const v = checkExercise(e, store.state.scene, store.state.placedRows);
    expect(v.pass).toBe(false);
    expect(v.message).toMatch(/P1 is right, but it was converted/);
    // a scene in another basis put there by undo, a link or an import is converted too
    store.dispatch({ type: 'setScene', scene: lectureScene(t, 0.5, 'hermite') });
    expect(store.state.scene.basis.id).toBe('bezier');
    expect(checkExercise(e, store.state.scene, store.state.placedRows).pass).toBe(false);
    // placing each point in the Bézier basis passes
    for (const [row, v] of sceneRows(store.state.scene).entries())
      store.dispatch({ type: 'setBasisRow', row, value: [v[0], v[1]] });
    expect(checkExercise(e, store.state.scene, store.state.placedRows).pass).toBe(true);
  });

  it('find the Bézier points: the Hermite numbers typed and then converted to Bézier do not pass (the basis stays Bézier)', () => {
    const e = ex('bezier-points');
    const t = e.target;
    if (!t) throw new Error('target');
    // Explore, the exercise open: the Hermite numbers typed in the Hermite basis, then Bézier asked for
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setExercise', id: 'bezier-points' });
    store.dispatch({ type: 'setScene', scene: lectureScene(t, 0.5, 'hermite') });
    store.dispatch({ type: 'setBasis', basis: registeredChoice('bezier'), keep: 'curve' });
    expect(store.state.scene.basis.id).toBe('hermite');
    expect(checkExercise(e, store.state.scene).pass).toBe(false);
    // and from the exercise's own start, the basis cannot be left for Hermite and back
    store.dispatch({ type: 'setScene', scene: exerciseStart(e, store.state.scene) });
    expect(store.state.scene.basis.id).toBe('bezier');
    store.dispatch({ type: 'setBasis', basis: registeredChoice('hermite'), keep: 'curve' });
    expect(store.state.scene.basis.id).toBe('bezier');
    expect(basisSwitchRefusal('bezier-points', 'hermite', 'curve')).toMatch(/stays in the Bézier basis/);
    expect(basisSwitchRefusal(null, 'hermite', 'curve')).toBeNull();
    // closed, the basis is free again
    store.dispatch({ type: 'setExercise', id: null });
    store.dispatch({ type: 'setBasis', basis: registeredChoice('hermite'), keep: 'curve' });
    expect(store.state.scene.basis.id).toBe('hermite');
  });

  it('type the matrix: the Bernstein matrix with the rows kept passes; moving a row or another M does not', () => {
    const e = ex('type-matrix');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 3 });
    store.dispatch({ type: 'setScene', scene: exerciseStart(e, store.state.scene) });
    store.dispatch({ type: 'setExercise', id: 'type-matrix' });
    expect(store.state.step).toBe(21);
    expect(store.state.scene.basis.id).toBe('custom');
    expect(checkExercise(e, store.state.scene).pass).toBe(false); // Hermite's M typed: another curve
    const bernstein = customChoice(choiceExact(registeredChoice('bezier')));
    if (!bernstein.ok) throw new Error('bernstein');
    const kept = createStore(store.state);
    kept.dispatch({ type: 'setBasis', basis: bernstein.value, keep: 'numbers' });
    expect(checkExercise(e, kept.state.scene).pass).toBe(true);
    const converted = createStore(store.state);
    converted.dispatch({ type: 'setBasis', basis: bernstein.value, keep: 'curve' });
    expect(checkExercise(e, converted.state.scene).message).toMatch(/Keep: the numbers/);
  });
});
