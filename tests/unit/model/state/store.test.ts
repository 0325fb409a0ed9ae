import { describe, expect, it, vi } from 'vitest';
import { defaultScene, sceneSegment, sceneT } from '../../../../src/model/state/scene';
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
