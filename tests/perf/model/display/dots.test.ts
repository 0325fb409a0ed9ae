/**
 * The dots cost nothing per frame that only moves t or the view (dots.ts, dotsDisplay.ts): the
 * display list holds the same memoised parameter arrays, so the GL renderer writes no uniforms
 * and nothing is allocated; a new curve or N makes new ones once.
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../../src/math/space';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 1000, 700, 1);

describe('display list dots, memoised', () => {
  it('keep their arrays while t, the view or Play moves, and make new ones for a new curve or N', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setDots', on: true, count: 40 });
    store.dispatch({ type: 'setPlayBy', by: 'arc' });
    const list = createDisplayList();
    const first = fillDisplayList(list, store.state, view).dots.params;
    expect(first).not.toBeNull();
    for (let k = 1; k <= 50; k++) {
      store.dispatch({ type: 'setU', u: k / 50 });
      const v = fitView(WORLD_FRAME, 1000 + k, 700, 1);
      expect(fillDisplayList(list, store.state, v).dots.params).toBe(first);
    }
    store.dispatch({ type: 'setEntry', key: 'dp0', value: [1, 2] });
    const moved = fillDisplayList(list, store.state, view).dots.params;
    expect(moved).not.toBe(first);
    store.dispatch({ type: 'setDots', count: 41 });
    expect(fillDisplayList(list, store.state, view).dots.params).not.toBe(moved);
  });
});
