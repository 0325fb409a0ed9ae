/**
 * What a step shows of the derivative views (model/lessons/stepViews.ts): a step's record — its
 * `dots` and `overlays` — decides the dots and the comb in a lesson step, Explore's toggles decide
 * them in Explore, and the display list (both renderers, SVG, TikZ) draws exactly that answer. The
 * splines lesson's speed step uses it: equal t is not equal distance, and the comb grows at the
 * knots as the tension nears 1.
 */
import { describe, expect, it } from 'vitest';
import { BEZIER_MATRIX } from '../../../../src/math/bezier';
import { derivativeRowAt } from '../../../../src/math/derivative';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { sceneDerivatives } from '../../../../src/model/derivatives/derivativeViews';
import { DOTS_OFF } from '../../../../src/model/derivatives/dotsOptions';
import { NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { NUMBERED_STEPS } from '../../../../src/model/io/stepKey';
import { LAST_STEP, lessonOf, STEPS, stepAfter, stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import { lessonStepTex } from '../../../../src/model/lessons/lessonContent';
import { DERIVATIVE_VIEWS, type LectureStep } from '../../../../src/model/lessons/lessonStep';
import {
  ALL_DERIVATIVE_VIEWS,
  derivativeViewsShown,
  dotsShown,
  overlaysShown,
  playByShown,
  stepDerivativeViews,
  stepDots,
  stepOverlays,
  stepPlayBy,
} from '../../../../src/model/lessons/stepViews';
import { stepWorkspace } from '../../../../src/model/lessons/workspaces';
import { stepOwnScene } from '../../../../src/model/state/lessonScenes';
import { defaultScene, sceneSegment, sceneT, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 800, 500, 1);
const speed = stepNumber('slow-knots') ?? -1;

describe('a step’s record decides the dots and overlays it draws', () => {
  it('the speed step follows the tension step, shares its curve, and draws its dots and comb whatever the toggles say', () => {
    expect(stepAfter(stepNumber('tension') ?? -1, 1)).toBe(speed);
    expect(stepAfter(speed, 1)).toBe(stepNumber('zero-tangent'));
    expect(stepAt(speed).start).toBe(stepAt(stepNumber('tension') ?? -1).start);
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: speed });
    const s = store.state;
    expect(s.dots).toBe(DOTS_OFF); // the user's toggles stay as they were
    expect(s.overlays).toBe(NO_OVERLAYS);
    expect(dotsShown(s)).toEqual({ on: true, count: 17 });
    expect(overlaysShown(s)).toMatchObject({ comb: true, osc: false, bbox: false, combScale: 0.1 });
    const list = fillDisplayList(createDisplayList(), s, view);
    expect(list.dots.params?.count).toBe(17);
    expect(list.overlays.comb.on).toBe(true);
    expect(list.overlays.comb.scale).toBe(0.1);
    expect([list.overlays.osc.on, list.overlays.bbox.on]).toEqual([false, false]);
  });

  it('equal t is not equal distance on the step’s curve: the equal-t dots bunch at the knots, the equal-distance ones do not', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: speed });
    const p = fillDisplayList(createDisplayList(), store.state, view).dots.params;
    if (!p) throw new Error('no dots');
    // u of the equal-t dots is evenly spaced; the equal-distance ones' steps of u vary with 1/|p′|
    const steps = (a: Float64Array) => Array.from(a.slice(1), (v, i) => v - (a[i] ?? 0));
    const t = steps(p.equalT);
    const s = steps(p.equalS);
    expect(Math.max(...t) - Math.min(...t)).toBeLessThan(1e-9);
    expect(Math.max(...s) / Math.min(...s)).toBeGreaterThan(2);
  });

  it('every other step draws none, whatever Explore’s toggles are; Explore draws the toggles', () => {
    const on = {
      ...initialState(defaultScene()),
      dots: { on: true, count: 9 },
      overlays: withOverlays(NO_OVERLAYS, { comb: true, osc: true, bbox: true }),
    };
    expect(dotsShown(on)).toBe(on.dots);
    expect(overlaysShown(on)).toBe(on.overlays);
    for (const [n, step] of STEPS.entries()) {
      if (n === 0 || step.dots || step.overlays) continue;
      expect(dotsShown({ ...on, step: n }).on, step.id).toBe(false);
      expect(overlaysShown({ ...on, step: n }), step.id).toBe(NO_OVERLAYS);
    }
    // and the speed step draws its own, not the toggles' (9 dots, the box, the circle)
    expect(dotsShown({ ...on, step: speed }).count).toBe(17);
    expect(overlaysShown({ ...on, step: speed })).toMatchObject({ osc: false, bbox: false });
  });

  it('a step’s answer is built once (a frame allocates nothing) and a record without the fields shows nothing', () => {
    expect(stepDots(stepAt(speed))).toBe(stepDots(stepAt(speed)));
    expect(stepOverlays(stepAt(speed))).toBe(stepOverlays(stepAt(speed)));
    expect(stepDots(stepAt(1))).toBe(DOTS_OFF);
    expect(stepOverlays(stepAt(1))).toBe(NO_OVERLAYS);
  });

  it('its link names it and reads back; the old numbered splines links still open the steps they opened', () => {
    const l = { scene: defaultScene(), step: speed, projector: false, exercise: null };
    expect(linkFor(l)).toContain('step=slow-knots');
    const back = parseLink(`#${linkFor(l)}`);
    expect(back.ok && back.value.step).toBe(speed);
    expect(NUMBERED_STEPS.splines).not.toContain('slow-knots');
    NUMBERED_STEPS.splines.forEach((id, k) => {
      const r = parseLink(`#lesson=splines&step=${k + 1}`);
      expect(r.ok && stepAt(r.value.step).id).toBe(id);
    });
  });
});

const cusp = stepNumber('zero-tangent') ?? -1;

describe('a step’s record decides the Derivatives panel’s views and Play’s pace', () => {
  it('each step names its views: the speed step the speed plot, the cusp step the features and the hodograph; Explore all', () => {
    const shownOf = (n: number) =>
      Object.entries(derivativeViewsShown({ step: n }))
        .filter(([, on]) => on)
        .map(([v]) => v);
    expect(shownOf(0)).toEqual([...DERIVATIVE_VIEWS]);
    expect(derivativeViewsShown({ step: 0 })).toBe(ALL_DERIVATIVE_VIEWS);
    expect(shownOf(speed)).toEqual(['speed']);
    expect(shownOf(cusp)).toEqual(['features', 'hodograph']);
    // a step that lists views shows the panel (its workspace is Derivatives); one without shows none of it
    for (const [n, step] of STEPS.entries()) {
      if (n === 0) continue;
      expect(step.derivatives !== undefined, step.id).toBe(step.focus.includes('derivatives'));
      if (step.derivatives) expect(stepWorkspace(lessonOf(n).id, step.focus), step.id).toBe('derivatives');
    }
    expect(stepDerivativeViews(stepAt(cusp))).toBe(stepDerivativeViews(stepAt(cusp))); // built once
  });

  it('Play goes by t in a step unless its dots say arc, whatever Explore’s option says; Explore keeps the option', () => {
    const arc = { ...initialState(defaultScene()), playBy: 'arc' as const };
    expect(playByShown(arc)).toBe('arc');
    for (const [n, step] of STEPS.entries())
      if (n > 0) expect(playByShown({ ...arc, step: n }), step.id).toBe(step.dots?.arc ? 'arc' : 't');
    const record: LectureStep = { ...stepAt(speed), dots: { n: 9, arc: true } };
    expect(stepPlayBy(record)).toBe('arc');
    expect(stepDots(record)).toEqual({ on: true, count: 9 });
    expect(stepPlayBy(stepAt(speed))).toBe('t'); // its point slows at the knots: that is the lesson
  });

  it('the cusp step follows the speed step and opens on its one segment at the cusp: p′(½) = 0, the hodograph through the origin, the list says so', () => {
    expect(stepAfter(speed, 1)).toBe(cusp);
    expect(stepAfter(cusp, 1)).toBe(stepNumber('centripetal'));
    expect(lessonOf(cusp).id).toBe('splines');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: speed });
    store.dispatch({ type: 'setStep', step: cusp }); // by the clicker, from the speed step's wave
    const s = store.state;
    expect(s.scene.spline.knots.length).toBe(2);
    expect(sceneT(s.scene)).toBe(0.5);
    const g = sceneSegment(s.scene);
    expect(g.dp0[0] + g.dp1[0]).toBeCloseTo(6 * (g.p1[0] - g.p0[0]), 12);
    expect(g.dp0[1] + g.dp1[1]).toBeCloseTo(6 * (g.p1[1] - g.p0[1]), 12);
    const v = derivativeRowAt(g, HERMITE_MATRIX, 0.5);
    expect(Math.hypot(v[0], v[1])).toBeLessThan(1e-12);
    expect(sceneDerivatives(s.scene).items).toContain('cusp, t = 0.500');
    expect(stepAt(cusp).features).toBe(true); // named on the canvas too
    expect(dotsShown(s).on).toBe(false);
    // its live numbers: p′(½) is zero, and p′0 + p′1 equals 6(p1 − p0)
    const tex = lessonStepTex(cusp);
    const read = (name: string) => {
      const slot = tex.slots.find((x) => x.value.kind === 'live' && x.value.name === `cusp.${name}`);
      if (slot?.value.kind !== 'live') throw new Error(`no slot ${name}`);
      return slot.value.read(s);
    };
    expect(Math.abs(read('v.0')) + Math.abs(read('v.1'))).toBeLessThan(1e-12);
    expect(read('speed')).toBeLessThan(1e-12);
    expect(read('tangents.0')).toBeCloseTo(read('chord.0'), 12);
    expect(read('tangents.1')).toBeCloseTo(read('chord.1'), 12);
  });

  it('its equations come from M: the Hermite weights at ½ and the factor 6; another matrix gives other words', () => {
    const tex = stepAt(cusp).tex(HERMITE_MATRIX, 'x').tex;
    expect(tex).toContain(
      "-\\tfrac{3}{2}\\,\\mathbf{p}_0 + \\tfrac{3}{2}\\,\\mathbf{p}_1 - \\tfrac{1}{4}\\,\\mathbf{p}'_0 - \\tfrac{1}{4}\\,\\mathbf{p}'_1",
    );
    expect(tex).toContain("\\mathbf{p}'_0 + \\mathbf{p}'_1 = 6\\,(\\mathbf{p}_1 - \\mathbf{p}_0)");
    const words = stepAt(cusp)
      .speech(HERMITE_MATRIX)
      .lines.map((l) => l.filter((p) => typeof p === 'string').join(''));
    expect(words.join(' ')).toContain(
      'minus 3 halves p zero, plus 3 halves p one, minus one quarter p prime zero, minus one quarter p prime one',
    );
    expect(words.join(' ')).toContain('equals 6 times p one minus p zero');
    const bezier = stepAt(cusp).tex(BEZIER_MATRIX, 'x').tex;
    expect(bezier).not.toContain('6\\,(');
    expect(bezier).toContain('\\tfrac{3}{4}\\,\\mathbf{p}_1'); // Bernstein at ½: 3/4 (P2 − P0)
  });

  it('its link names it and reads back, at the cusp; the clicker goes through it', () => {
    const store = createStore(initialState(defaultScene()));
    const path: string[] = [];
    for (let n = 1; n <= LAST_STEP; n = stepAfter(n, 1)) {
      store.dispatch({ type: 'setStep', step: n });
      path.push(stepAt(store.state.step).id);
      if (n === LAST_STEP) break;
    }
    expect(path).toContain('zero-tangent');
    const l = { scene: stepOwnScene(cusp) ?? defaultScene(), step: cusp, projector: false, exercise: null };
    const hash = linkFor(l);
    expect(hash.split('&')).toContain('step=zero-tangent');
    const back = parseLink(`#${hash}`);
    expect(back.ok && back.value.step).toBe(cusp);
    expect(back.ok && back.value.scene.spline).toEqual(l.scene.spline);
    expect(parseLink('#step=zero-tangent').ok).toBe(true);
    expect(NUMBERED_STEPS.splines).not.toContain('zero-tangent');
  });
});
