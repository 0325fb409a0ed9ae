/**
 * The display list shares the spline's memoised segments instead of copying them, so a renderer
 * can tell "nothing changed" by identity and upload nothing (display.ts; the values are checked in
 * tests/unit/model/display).
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { exerciseById } from '../../../../src/model/exercises/exercises';
import { segments, splineOf } from '../../../../src/model/spline/spline';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 1000, 700, 1);

describe('display list curves, shared', () => {
  it('hold the memoised segments array itself, and keep it when refilled with the same spline', () => {
    const knots = (
      [
        [-1.5, 0],
        [-0.5, 0.8],
        [0.5, -0.8],
        [1.5, 0],
      ] as const
    ).map((p) => ({ p, in: [0, 0] as const, out: [0, 0] as const, join: 'C1' as const }));
    for (const closed of [false, true])
      for (const mode of ['hermite', 'linear'] as const) {
        const made = splineOf(knots, { kind: 'catmull-rom', alpha: 0 }, closed);
        if (!made.ok) throw new Error(made.errors.join());
        const state = initialState({ spline: made.value, u: 1.5, mode, basis: HERMITE_CHOICE });
        const list = fillDisplayList(createDisplayList(), state, view);
        const before = list.curves[list.curveCount - 1]?.segments;
        expect(before).toBe(segments(made.value)); // shared, not copied
        fillDisplayList(list, { ...state, scene: { ...state.scene, u: 0.25 } }, view);
        expect(list.curves[list.curveCount - 1]?.segments).toBe(before);
      }
  });

  it("a spline exercise's dashed target is the target spline's memoised segments", () => {
    const target = exerciseById('match-spline')?.spline?.target;
    if (!target) throw new Error('match-spline has no target spline');
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setStep', step: 0 });
    const list = fillDisplayList(createDisplayList(), { ...store.state, exercise: 'match-spline' }, view);
    expect(list.curves[0]?.segments).toBe(segments(target));
  });
});
