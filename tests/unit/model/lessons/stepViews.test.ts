/**
 * What a step shows of the derivative views (model/lessons/stepViews.ts): a step's record — its
 * `dots` and `overlays` — decides the dots and the comb in a lesson step, Explore's toggles decide
 * them in Explore, and the display list (both renderers, SVG, TikZ) draws exactly that answer. The
 * splines lesson's speed step uses it: equal t is not equal distance, and the comb grows at the
 * knots as the tension nears 1.
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../../src/math/space';
import { DOTS_OFF } from '../../../../src/model/derivatives/dotsOptions';
import { NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { NUMBERED_STEPS } from '../../../../src/model/io/stepKey';
import { STEPS, stepAfter, stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import { dotsShown, overlaysShown, stepDots, stepOverlays } from '../../../../src/model/lessons/stepViews';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 800, 500, 1);
const speed = stepNumber('slow-knots') ?? -1;

describe('a step’s record decides the dots and overlays it draws', () => {
  it('the speed step follows the tension step, shares its curve, and draws its dots and comb whatever the toggles say', () => {
    expect(stepAfter(stepNumber('tension') ?? -1, 1)).toBe(speed);
    expect(stepAfter(speed, 1)).toBe(stepNumber('centripetal'));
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
