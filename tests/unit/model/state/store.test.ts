/**
 * The intent store (store.ts): intents apply and notify; nothing contradicts the step — whatever
 * happens, a lecture step's scene is in the step's mode.
 */
import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import { EXERCISES, exerciseById } from '../../../../src/model/exercises/exercises';
import { stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import type { Intent } from '../../../../src/model/state/intents';
import { defaultScene, lectureScene, sceneSegment, sceneT } from '../../../../src/model/state/scene';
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
