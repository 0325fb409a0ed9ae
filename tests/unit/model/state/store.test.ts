/**
 * The intent store (store.ts): intents apply and notify; nothing contradicts the step — whatever
 * happens, a lecture step's scene is in the step's mode.
 */
import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { EXERCISES, exerciseById } from '../../../../src/model/exercises/exercises';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import type { Intent } from '../../../../src/model/state/intents';
import { defaultScene, lectureScene, sceneSegment, sceneT, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

describe('store', () => {
  it('applies intents and notifies once per change', () => {
    const store = createStore(initialState(defaultScene()));
    const listener = vi.fn();
    store.subscribe(listener);
    store.dispatch({ type: 'setEntry', key: 'p0', value: [0.5, 0.25] });
    expect(sceneSegment(store.state.scene).p0).toEqual([0.5, 0.25]);
    expect(listener).toHaveBeenCalledTimes(1);
    store.dispatch({ type: 'setEntry', key: 'p0', value: [0.5, 0.25] });
    expect(listener).toHaveBeenCalledTimes(1);
  });

  it('rejects non-finite values and clamps t', () => {
    const store = createStore(initialState(defaultScene()));
    const before = store.state;
    store.dispatch({ type: 'setEntry', key: 'dp1', value: [Number.NaN, 1] });
    store.dispatch({ type: 'setU', u: Number.POSITIVE_INFINITY });
    expect(store.state).toBe(before);
    store.dispatch({ type: 'setU', u: 2 });
    expect(sceneT(store.state.scene)).toBe(1);
  });
});

describe('steps', () => {
  const fresh = (step = 0) => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step });
    return store;
  };

  describe('a lecture step owns the mode', () => {
    it('a preset (any scene) in step 1 stays linear', () => {
      const store = fresh(1);
      store.dispatch({ type: 'setScene', scene: { ...defaultScene(), mode: 'hermite' } });
      expect(store.state.scene.mode).toBe('linear');
      expect(store.state.step).toBe(1);
    });

    it('asking for the other mode moves to the step that teaches it', () => {
      const store = fresh(5);
      store.dispatch({ type: 'setMode', mode: 'linear' });
      expect([store.state.step, store.state.scene.mode]).toEqual([1, 'linear']);
      store.dispatch({ type: 'setMode', mode: 'hermite' });
      expect([store.state.step, store.state.scene.mode]).toEqual([2, 'hermite']);
      const explore = fresh(0);
      explore.dispatch({ type: 'setMode', mode: 'linear' });
      expect([explore.state.step, explore.state.scene.mode]).toEqual([0, 'linear']);
    });

    it('a link with step 1 and mode hermite opens linear', () => {
      const store = fresh(0);
      store.dispatch({ type: 'load', scene: defaultScene(), step: 1, projector: false, exercise: null });
      expect(store.state.scene.mode).toBe('linear');
    });

    it('an exercise opened in step 1 goes to its own (Hermite) step; in explore it stays', () => {
      const store = fresh(1);
      store.dispatch({ type: 'setExercise', id: 'linear-x' });
      expect([store.state.step, store.state.scene.mode]).toEqual([exerciseById('linear-x')?.step, 'hermite']);
      const explore = fresh(0);
      explore.dispatch({ type: 'setExercise', id: 'loop' });
      expect(explore.state.step).toBe(0);
    });

    it('the weights diagram follows the step (step 8 shows it, step 7 not); explore keeps the choice', () => {
      const store = fresh(8);
      expect(store.state.showWeights).toBe(true);
      store.dispatch({ type: 'setStep', step: 7 });
      expect(store.state.showWeights).toBe(false);
      store.dispatch({ type: 'showWeights', on: true });
      store.dispatch({ type: 'setStep', step: 0 });
      expect(store.state.showWeights).toBe(true);
    });

    it('property: after any sequence of intents, a lecture step shows its own mode', () => {
      const scene = fc
        .record({
          t: fc.double({ min: 0, max: 1, noNaN: true }),
          mode: fc.constantFrom('linear' as const, 'hermite' as const),
        })
        .map((r) => lectureScene(sceneSegment(defaultScene()), r.t, r.mode));
      const intent: fc.Arbitrary<Intent> = fc.oneof(
        fc.record({ type: fc.constant('setStep' as const), step: fc.integer({ min: -2, max: 10 }) }),
        fc.record({
          type: fc.constant('setMode' as const),
          mode: fc.constantFrom('linear' as const, 'hermite' as const),
        }),
        fc.record({ type: fc.constant('setScene' as const), scene }),
        fc.record({
          type: fc.constant('setExercise' as const),
          id: fc.constantFrom(null, ...EXERCISES.map((e) => e.id)),
        }),
        fc.record({
          type: fc.constant('load' as const),
          scene,
          step: fc.integer({ min: 0, max: 8 }),
          projector: fc.boolean(),
          exercise: fc.constant(null),
        }),
      );
      fc.assert(
        fc.property(fc.array(intent, { maxLength: 30 }), (intents) => {
          const store = fresh(0);
          for (const i of intents) {
            store.dispatch(i);
            const s = store.state;
            if (s.step > 0 && s.scene.mode !== stepAt(s.step).mode) return false;
          }
          return true;
        }),
        { numRuns: 2000 },
      );
    });
  });
});

describe('the Spline workspace opens when the user asks for a spline, never because of a step', () => {
  it('stepping from the lecture into the splines lesson and back leaves Explore in its workspace', () => {
    const store = createStore(initialState(defaultScene()));
    const last = stepNumber('basis-functions');
    expect(last).toBeDefined();
    store.dispatch({ type: 'setStep', step: last ?? 0 });
    store.dispatch({ type: 'setStep', step: (last ?? 0) + 1 });
    // the step after the lecture's last is a spline's (more than two knots)
    expect(store.state.scene.spline.knots.length).toBeGreaterThan(2);
    store.dispatch({ type: 'setStep', step: last ?? 0 });
    store.dispatch({ type: 'setStep', step: 0 });
    expect(store.state.workspace).toBe(initialState(defaultScene()).workspace);
  });

  it('a knot added in Explore still opens it', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'spline', edit: { type: 'insertKnot', segment: 0, t: 0.5 } });
    expect(store.state.scene.spline.knots.length).toBe(3);
    expect(store.state.workspace).toBe('spline');
  });
});

// A step with its own t and view (LectureStep.t, .view: the basis functions step, 8): it opens at
// t = 0.6 in the lecture's view however it is reached — clicker, link by number or by id, the
// embed API's setStep — and every time; leaving it for another step gives back the t and view the
// lesson had; Explore keeps what is on screen; a link that gives t keeps it (round trip).
const basis = stepNumber('basis-functions') ?? -1;
const zoomed = { xMin: -1, xMax: 0.5, yMin: -0.6, yMax: 0.4 };

function lectureAt(step: number, u: number) {
  const store = createStore(initialState(defaultScene()));
  const go = (intent: Intent) => store.dispatch(intent);
  go({ type: 'setStep', step });
  go({ type: 'setU', u });
  go({ type: 'setFrame', frame: zoomed });
  return { store, go };
}

describe('the basis functions step opens at its own t and view', () => {
  it('is step 8 and asks for t = 0.6 in the lecture’s view', () => {
    expect(basis).toBe(8);
    expect(stepAt(basis).t).toBe(0.6);
    expect(stepAt(basis).view).toEqual(WORLD_FRAME);
  });

  it('by the clicker, every time; going back gives step 7 the t and view it was left with', () => {
    const { store, go } = lectureAt(7, 0.25);
    go({ type: 'setStep', step: 8 });
    expect(store.state.scene.u).toBe(0.6);
    expect(store.state.frame).toEqual(WORLD_FRAME);
    go({ type: 'setU', u: 0.45 }); // the lecturer scrubs in step 8
    go({ type: 'setStep', step: 7 });
    expect(store.state.scene.u).toBe(0.25);
    expect(store.state.frame).toEqual(zoomed);
    go({ type: 'setStep', step: 8 }); // back again: the slide as prepared, not the scrubbed 0.45
    expect(store.state.scene.u).toBe(0.6);
  });

  it('on to the next lesson and back: the lecture keeps the user’s t for its other steps', () => {
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setStep', step: 9 }); // Next: Splines
    expect(store.state.step).toBe(9);
    go({ type: 'setStep', step: 8 }); // Previous
    expect(store.state.scene.u).toBe(0.6);
    go({ type: 'setStep', step: 3 }); // a jump (menu, embed API)
    expect(store.state.scene.u).toBe(0.2);
  });

  it('Explore keeps what is on screen, as it always has', () => {
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setStep', step: 0 });
    expect(store.state.scene.u).toBe(0.6);
    expect(store.state.beforeStepT).toBeNull();
  });

  it('by its link, numbered or by id, without t: 0.6; with t: the link’s; the link written there round-trips t', () => {
    for (const hash of ['#step=8', '#step=basis-functions', '#p0=-1.5,-0.2&step=basis-functions']) {
      const r = parseLink(hash);
      expect(r.ok && r.value.scene.u, hash).toBe(0.6);
    }
    const given = parseLink('#t=0.35&step=8');
    expect(given.ok && given.value.scene.u).toBe(0.35);
    expect(parseLink('#step=7').ok && (parseLink('#step=7') as { value: { scene: { u: number } } }).value.scene.u).toBe(
      0.3,
    );
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setU', u: 0.45 });
    const link = linkFor({ scene: store.state.scene, step: store.state.step, projector: false, exercise: null });
    expect(link).toContain('t=0.45');
    const back = parseLink(`#${link}`);
    expect(back.ok && [back.value.step, back.value.scene.u]).toEqual([8, 0.45]);
  });

  it('a link loaded into step 8 opens in its view (and a zoomed view elsewhere stays)', () => {
    const { store, go } = lectureAt(7, 0.2);
    const r = parseLink('#step=8');
    if (!r.ok) throw new Error('link');
    go({ type: 'load', scene: r.value.scene, step: r.value.step, projector: false, exercise: null });
    expect(store.state.frame).toEqual(WORLD_FRAME);
    expect(store.state.scene.u).toBe(0.6);
    const seven = parseLink('#step=7');
    if (!seven.ok) throw new Error('link');
    go({ type: 'setFrame', frame: zoomed });
    go({ type: 'load', scene: seven.value.scene, step: seven.value.step, projector: false, exercise: null });
    expect(store.state.frame).toEqual(zoomed);
  });
});
