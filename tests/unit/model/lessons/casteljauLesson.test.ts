/**
 * The bases lesson's "Bézier as repeated lerp" step: after "Bézier: why p0 + p′0/3", reached by
 * the clicker and by its link, drawing the construction and its halves, with live numbers that
 * are the construction's; every older numbered bases link still opens the step it opened.
 */
import { describe, expect, it } from 'vitest';
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../../../src/math/casteljau';
import { casteljauHalvesShown, casteljauShown } from '../../../../src/model/display/casteljauMarks';
import { exerciseById } from '../../../../src/model/exercises/exercises';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { NUMBERED_STEPS } from '../../../../src/model/io/stepKey';
import { stepAfter, stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import { lessonStepTex } from '../../../../src/model/lessons/lessonContent';
import { defaultScene, drawMatrix, sceneRowsGeometry, sceneT } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const n = stepNumber('repeated-lerp') ?? -1;

describe('Bézier as repeated lerp', () => {
  it('follows “Bézier: why p0 + p′0/3”, and the clicker goes through it', () => {
    const bezier = stepNumber('bezier') ?? -1;
    expect(n).toBe(bezier + 1);
    expect(stepAt(n).title).toBe('Bézier as repeated lerp');
    expect(stepAfter(bezier, 1)).toBe(n);
    expect(stepAfter(n, 1)).toBe(stepNumber('b-spline'));
    expect(stepAfter(n, -1)).toBe(bezier);
  });

  it('its link opens it, and every older numbered bases link opens the step it always did', () => {
    const r = parseLink('#step=repeated-lerp');
    expect(r.ok && r.value.step).toBe(n);
    NUMBERED_STEPS.bases.forEach((id, i) => {
      const old = parseLink(`#lesson=bases&step=${i + 1}`);
      expect(old.ok && stepAt(old.value.step).id, `lesson=bases&step=${i + 1}`).toBe(id);
    });
    expect(NUMBERED_STEPS.bases).not.toContain('repeated-lerp');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: n });
    const s = store.state;
    expect(linkFor({ scene: s.scene, step: s.step, projector: false, exercise: null })).toContain('step=repeated-lerp');
  });

  it('shows the construction and its two halves, in the Bézier basis', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: n });
    expect(store.state.scene.basis.id).toBe('bezier');
    expect(casteljauShown(store.state)).toBe(true);
    expect(casteljauHalvesShown(store.state)).toBe(true);
    store.dispatch({ type: 'setStep', step: n + 1 });
    expect(casteljauShown(store.state)).toBe(false);
  });

  it('its live numbers are the construction’s, and it names step 1’s lerp', () => {
    const store = createStore(initialState({ ...defaultScene(), u: 0.37 }));
    store.dispatch({ type: 'setStep', step: n });
    const s = store.state;
    const tex = lessonStepTex(n);
    expect(tex.tex).toContain('\\text{step 1:}');
    const c = casteljauOfBasis(
      sceneRowsGeometry(s.scene),
      drawMatrix(s.scene),
      sceneT(s.scene),
      new Float64Array(CASTELJAU_FLOATS),
    );
    const value = (name: string) => {
      const slot = tex.slots.find((x) => x.value.kind === 'live' && x.value.name === `casteljau.${name}`);
      if (slot?.value.kind !== 'live') throw new Error(`no slot ${name}`);
      return slot.value.read(s);
    };
    expect(value('Q1.x')).toBeCloseTo(c[10] ?? Number.NaN, 12);
    expect(value('R0.y')).toBeCloseTo(c[15] ?? Number.NaN, 12);
    expect(value('p.x')).toBeCloseTo(c[18] ?? Number.NaN, 12);
  });

  it('the exercises still open the steps they were written for', () => {
    expect(stepAt(exerciseById('bezier-points')?.step ?? -1).id).toBe('bezier');
    expect(stepAt(exerciseById('type-matrix')?.step ?? -1).id).toBe('custom-matrix');
  });
});
