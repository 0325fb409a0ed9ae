import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX, LERP_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { gridStep } from '../../../../src/model/canvas/camera';
import { handlePosition } from '../../../../src/model/canvas/handles';
import {
  createDisplayList,
  DEFAULT_STYLE,
  type DisplayList,
  fillDisplayList,
  MARK_FLOATS,
  MAX_MARKS,
  PROJECTOR_STYLE,
} from '../../../../src/model/display/display';
import { FEATURE_MARKS } from '../../../../src/model/display/featureMarks';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from '../../../../src/model/display/palette';
import { exerciseById } from '../../../../src/model/exercises/exercises';
import { LECTURE_LENGTH } from '../../../../src/model/lessons/lecture';
import { MAX_KNOTS, segments, splineOf } from '../../../../src/model/spline/spline';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene, lectureScene, sceneSegment, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbGeometry, arbT, expectClosePoint, WAVE_KNOTS } from '../../helpers';

/** The state after the lecture's step `step` (the store decides the step's mode). */
function atStep(step: number, extra: Partial<AppState> = {}): AppState {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return { ...store.state, ...extra };
}

const mark = (list: ReturnType<typeof createDisplayList>, i: number) =>
  Array.from(list.marks.subarray(i * MARK_FLOATS, (i + 1) * MARK_FLOATS));

const view = fitView(WORLD_FRAME, 1000, 700, 1);
const fill = (list: DisplayList, state: AppState) => fillDisplayList(list, state, view);

describe('display list', () => {
  // Per step: weights (4 Hermite / 2 linear) + tangent arrows (2) + p′(t) arrow (1, with the moving
  // point) + handles (4 Hermite / 2 linear) + p(t) (1).
  const expected: Record<number, number> = { 0: 8, 1: 3, 2: 6, 3: 8, 4: 8, 5: 6, 6: 8, 7: 8, 8: 12 };
  for (let step = 0; step <= LECTURE_LENGTH; step++) {
    it(`step ${step} draws exactly ${expected[step]} marks and one solid curve`, () => {
      const list = fill(createDisplayList(), atStep(step));
      expect(list.markCount).toBe(expected[step]);
      expect(list.curveCount).toBe(1);
      expect(list.curves[0]?.dashes).toBe(0);
      expect(list.curves[0]?.basis).toBe(step === 1 ? LERP_MATRIX : HERMITE_MATRIX);
    });
  }

  it('weights in linear mode are two vectors; a hover or drag adds one halo', () => {
    const linear = atStep(1, { showWeights: true });
    expect(fill(createDisplayList(), linear).markCount).toBe(3 + 2);
    expect(fill(createDisplayList(), { ...linear, hover: 'k1' }).markCount).toBe(3 + 2 + 1);
    // a tangent handle has no halo where tangents are hidden
    expect(fill(createDisplayList(), { ...linear, hover: 'k0.out' }).markCount).toBe(3 + 2);
    const all = atStep(0, { showWeights: true, active: 'k1.in' });
    expect(fill(createDisplayList(), all).markCount).toBe(13);
  });

  it('the active halo is stronger than the hover halo and sits on the handle', () => {
    const list = createDisplayList();
    const s = atStep(0, { hover: 'k0' });
    fill(list, s);
    // after the three arrows: the halo
    const halo = mark(list, 3);
    expectClosePoint([halo[0] ?? 0, halo[1] ?? 0], handlePosition(s.scene, 'k0'));
    expect(halo[7]).toBeCloseTo(0.22);
    expect(halo[8]).toBe(20);
    fill(list, { ...s, active: 'k0' });
    expect(mark(list, 3)[7]).toBeCloseTo(0.35);
  });

  it('overflowing the preallocated marks is an error, not a silent drop', () => {
    const s = atStep(0, { showWeights: true, hover: 'k0' }); // 13 marks
    expect(() => fill(createDisplayList(12), s)).toThrow(/more than 12 marks/);
    expect(fill(createDisplayList(13), s).markCount).toBe(13);
  });

  it('projector mode: wider curve (CSS px), bigger marks, strong grid', () => {
    const list = createDisplayList();
    fill(list, atStep(0));
    expect(list.grid.strong).toBe(false);
    expect(list.curves[0]?.widthCss).toBe(DEFAULT_STYLE.curveWidthCss);
    const handle = mark(list, 3)[8] ?? 0; // p0's disc radius
    fill(list, atStep(0, { projector: true }));
    expect(list.grid.strong).toBe(true);
    expect(list.curves[0]?.widthCss).toBe(PROJECTOR_STYLE.curveWidthCss);
    expect(mark(list, 3)[8]).toBeCloseTo(handle * PROJECTOR_STYLE.scale);
  });

  it('the dashed target is a neutral grey, far from every entry colour (p0’s blue above all)', () => {
    const list = fill(createDisplayList(), atStep(0, { exercise: 'match' }));
    const c = list.curves[0]?.color ?? [0, 0, 0, 0];
    const bg = rgb(CANVAS_COLOR.background);
    // as it lands on the canvas: translucent over the background, in 0…255
    const seen = [0, 1, 2].map((i) => 255 * ((c[i] ?? 0) * (c[3] ?? 1) + (bg[i] ?? 0) * (1 - (c[3] ?? 1))));
    expect(Math.max(...seen) - Math.min(...seen), 'no hue').toBeLessThan(8);
    for (const [key, hex] of Object.entries(ENTRY_COLOR)) {
      const e = rgb(hex).map((x) => 255 * x);
      const d = Math.hypot(...seen.map((x, i) => x - (e[i] ?? 0)));
      expect(d, key).toBeGreaterThan(100);
    }
  });

  it('an exercise adds its dashed, wider, translucent target under the curve', () => {
    const list = fill(createDisplayList(), atStep(0, { exercise: 'match' }));
    expect(list.curveCount).toBe(2);
    const [target, curve] = list.curves;
    expect(target?.segments).toEqual([exerciseById('match')?.target]);
    expect(target?.segments[0]).toBe(exerciseById('match')?.target);
    // The same one-segment array every frame (made once per target, not per fill).
    const again = fill(createDisplayList(), atStep(0, { exercise: 'match' }));
    expect(again.curves[0]?.segments).toBe(target?.segments);
    expect(target?.dashes).toBeGreaterThan(0);
    expect(target?.color[3]).toBeLessThan(1);
    expect(target?.widthCss).toBeGreaterThan(curve?.widthCss ?? Number.POSITIVE_INFINITY);
  });

  it('the curve is the whole spline: its segments, its closure and mode', () => {
    const knots = WAVE_KNOTS;
    for (const closed of [false, true])
      for (const mode of ['hermite', 'linear'] as const) {
        const made = splineOf(knots, { kind: 'catmull-rom', alpha: 0 }, closed);
        if (!made.ok) throw new Error(made.errors.join());
        const state = initialState({ spline: made.value, u: 1.5, mode, basis: HERMITE_CHOICE });
        const list = fill(createDisplayList(), state);
        const curve = list.curves[list.curveCount - 1];
        expect(curve?.segments).toEqual(segments(made.value));
        expect(curve?.segments).toHaveLength(closed ? 4 : 3);
        expect(curve?.closed).toBe(closed);
        expect(curve?.basis).toBe(mode === 'linear' ? LERP_MATRIX : HERMITE_MATRIX);
      }
  });

  it("a spline exercise's dashed target is its whole target spline", () => {
    const ex = exerciseById('match-spline');
    const target = ex?.spline?.target;
    if (!target) throw new Error('match-spline has no target spline');
    const list = fill(createDisplayList(), atStep(0, { exercise: 'match-spline' }));
    expect(list.curveCount).toBe(2);
    expect(list.curves[0]?.segments).toEqual(segments(target));
    expect(list.curves[0]?.segments.length).toBeGreaterThan(1);
    expect(list.curves[0]?.closed).toBe(target.closed);
    expect(list.curves[0]?.dashes).toBeGreaterThan(0);
  });

  it('holds marks for the largest spline: 3 per knot plus extras, plus the features', () => {
    expect(MAX_MARKS).toBe(3 * MAX_KNOTS + 64 + FEATURE_MARKS);
    expect(createDisplayList().marks.length).toBe(MAX_MARKS * MARK_FLOATS);
  });

  it('the grid step follows the view (zoomed in: finer)', () => {
    const list = fill(createDisplayList(), atStep(0));
    expect(list.grid.step).toBe(gridStep(view));
    const zoomed = fitView({ xMin: -0.22, xMax: 0.22, yMin: -0.14, yMax: 0.14 }, 1000, 700, 1);
    fillDisplayList(list, list.source ?? atStep(0), zoomed);
    expect(list.grid.step).toBeLessThan(gridStep(view));
  });

  it('refilling from the same state object is skipped; a new state refills', () => {
    const list = createDisplayList();
    const s = atStep(0);
    fill(list, s);
    list.markCount = -1; // poison: a refill would overwrite it
    fill(list, s);
    expect(list.markCount).toBe(-1);
    fill(list, { ...s });
    expect(list.markCount).toBe(8);
  });

  it('never writes NaN and fits the GL uniform array, for any geometry and t', () => {
    const list = createDisplayList();
    fc.assert(
      fc.property(arbGeometry, arbT, fc.boolean(), fc.boolean(), (geometry, t, showWeights, linear) => {
        const state = {
          ...initialState(lectureScene(geometry, t, linear ? 'linear' : 'hermite')),
          showWeights,
          hover: 'k1.in' as const,
        };
        fill(list, state);
        expect(list.markCount).toBeLessThanOrEqual(MAX_MARKS);
        for (let i = 0; i < list.markCount * MARK_FLOATS; i++) expect(Number.isFinite(list.marks[i])).toBe(true);
      }),
    );
  });

  it('the weighted vectors H0·p0 + H1·p1 + H2·p′0 + H3·p′1 laid tip to tail end at p(t)', () => {
    const scene = { ...defaultScene(), u: 0.3 };
    const list = fill(createDisplayList(), { ...initialState(scene), showWeights: true });
    expect(list.markCount).toBe(12);
    expectClosePoint([list.marks[0] ?? 1, list.marks[1] ?? 1], [0, 0], 1e-12);
    for (let i = 1; i < 4; i++) {
      const start: [number, number] = [mark(list, i)[0] ?? 0, mark(list, i)[1] ?? 0];
      const prevEnd: [number, number] = [mark(list, i - 1)[2] ?? 0, mark(list, i - 1)[3] ?? 0];
      expectClosePoint(start, prevEnd, 1e-12);
    }
    expectClosePoint(
      [mark(list, 3)[2] ?? 0, mark(list, 3)[3] ?? 0],
      curvePoint(sceneSegment(scene), 0.3, HERMITE_MATRIX),
      1e-12,
    );
  });
});
