/**
 * De Casteljau's construction in the display list: its points are marks at the CPU construction's
 * points, in their level's colour, under every other mark; it never needs more than
 * CASTELJAU_MARKS, in any basis, size or zoom, and a full spline still fits beside it.
 */
import { describe, expect, it } from 'vitest';
import { BASES } from '../../../../src/math/basis';
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../../../src/math/casteljau';
import { curvePoint } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { casteljauFigureAnchors } from '../../../../src/model/display/casteljauLabels';
import { CASTELJAU_COLOR, CASTELJAU_MARKS } from '../../../../src/model/display/casteljauMarks';
import { createDisplayList, fillDisplayList, MARK_FLOATS } from '../../../../src/model/display/display';
import { createMark, markAt } from '../../../../src/model/display/displayMarks';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from '../../../../src/model/display/palette';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import { MAX_KNOTS, splineOf } from '../../../../src/model/spline/spline';
import { splitAtT } from '../../../../src/model/state/casteljauSplit';
import type { AppState } from '../../../../src/model/state/intents';
import {
  defaultScene,
  drawMatrix,
  sceneRowsGeometry,
  sceneSegmentCount,
  sceneT,
  WORLD_FRAME,
} from '../../../../src/model/state/scene';
import { withBasis } from '../../../../src/model/state/sceneBasis';
import { createStore, initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';

const view = fitView(WORLD_FRAME, 1000, 700, 1);
const on = (s: AppState, halves = false): AppState => ({ ...s, casteljau: true, casteljauHalves: halves });

/** The disc marks (a == b) of `list` with colour `hex`, as world points. */
function discs(list: ReturnType<typeof createDisplayList>, hex: string): [number, number][] {
  const [r, g, b] = rgb(hex);
  const m = createMark();
  const out: [number, number][] = [];
  for (let i = 0; i < list.markCount; i++) {
    markAt(list.marks, i, m);
    if (m.ax === m.bx && m.ay === m.by && m.r === r && m.g === g && m.b === b) out.push([m.ax, m.ay]);
  }
  return out;
}

describe('de Casteljau’s marks', () => {
  it('draws nothing while off, and comes first (under the handles) while on', () => {
    const s = initialState(defaultScene());
    const off = fillDisplayList(createDisplayList(), s, view).markCount;
    const list = fillDisplayList(createDisplayList(), on(s), view);
    const added = list.markCount - off;
    expect(added).toBeGreaterThan(9);
    expect(added).toBeLessThanOrEqual(CASTELJAU_MARKS);
    // the last mark is still the moving point, on top of the construction's ring
    const last = markAt(list.marks, list.markCount - 1, createMark());
    expectClosePoint([last.ax, last.ay], curvePoint(sceneRowsGeometry(s.scene), sceneT(s.scene), drawMatrix(s.scene)));
    const first = markAt(list.marks, 0, createMark());
    expect([first.r, first.g, first.b]).toEqual(rgb(CASTELJAU_COLOR.level0));
  });

  it('a toggle left on in Explore draws nothing over a lecture step that does not show it; a step that does shows it', () => {
    const s = on(initialState(defaultScene()), true);
    const count = (state: AppState) => fillDisplayList(createDisplayList(), state, view).markCount;
    const bare = (step: number) => count({ ...s, step, casteljau: false, casteljauHalves: false });
    for (const id of ['linear', 'matrix-form', 'joins', 'bezier'])
      expect(count({ ...s, step: stepNumber(id) ?? -1 }), id).toBe(bare(stepNumber(id) ?? -1));
    const lerps = stepNumber('repeated-lerp') ?? -1;
    expect(count({ ...s, step: lerps, casteljau: false })).toBeGreaterThan(bare(0) + 9);
  });

  // Every basis a scene can be shown in, and the lecture's linear mode (a lerp is a cubic too).
  for (const b of [...BASES.flatMap((x) => (x.id === 'linear' ? [] : [x.id])), 'linear mode'] as const) {
    it(`in ${b} the level discs sit on the CPU construction`, () => {
      const lecture = defaultScene();
      const r =
        b === 'linear mode'
          ? { ok: true as const, value: { ...lecture, mode: 'linear' as const } }
          : withBasis(lecture, registeredChoice(b), 'curve');
      if (!r.ok) throw new Error(r.errors.join(' '));
      const scene = r.value;
      const s = on(initialState(scene));
      const list = fillDisplayList(createDisplayList(), s, view);
      const c = casteljauOfBasis(
        sceneRowsGeometry(scene),
        drawMatrix(scene),
        sceneT(scene),
        new Float64Array(CASTELJAU_FLOATS),
      );
      const want = (from: number, count: number) =>
        Array.from({ length: count }, (_, i) => [c[from + 2 * i] ?? 0, c[from + 2 * i + 1] ?? 0] as [number, number]);
      for (const [hex, from, count] of [
        [CASTELJAU_COLOR.level0, 0, 4],
        [CASTELJAU_COLOR.level1, 8, 3],
        [CASTELJAU_COLOR.level3, 18, 1],
      ] as const) {
        const got = discs(list, hex);
        expect(got.length, hex).toBeGreaterThanOrEqual(count);
        for (const p of want(from, count))
          expect(
            got.some((q) => Math.hypot(q[0] - p[0], q[1] - p[1]) < 1e-12),
            hex,
          ).toBe(true);
      }
      // level 2's two points are discs among its dots (the dotted segment's ends)
      const dots = discs(list, CASTELJAU_COLOR.level2);
      for (const p of want(14, 2)) expect(dots.some((q) => Math.hypot(q[0] - p[0], q[1] - p[1]) < 1e-12)).toBe(true);
    });
  }

  it('leaves out the p′(t) arrow while on: level 2 draws that line, and the arrow over it hid R₁', () => {
    const [r, g, b] = rgb(CANVAS_COLOR.point);
    const arrows = (state: AppState) => {
      const list = fillDisplayList(createDisplayList(), state, view);
      const m = createMark();
      let k = 0;
      for (let i = 0; i < list.markCount; i++) {
        markAt(list.marks, i, m);
        if ((m.ax !== m.bx || m.ay !== m.by) && m.r === r && m.g === g && m.b === b) k++;
      }
      return k;
    };
    const bezier = withBasis(defaultScene(), registeredChoice('bezier'), 'curve');
    if (!bezier.ok) throw new Error(bezier.errors.join(' '));
    for (const s of [initialState(defaultScene()), initialState(bezier.value)]) {
      expect(arrows(s), s.scene.basis.id).toBe(1);
      expect(arrows(on(s)), s.scene.basis.id).toBe(0);
    }
    expect(arrows({ ...initialState(defaultScene()), step: stepNumber('repeated-lerp') ?? -1 })).toBe(0);
  });

  it('after Split at t it shows the two new segments as the halves, with no collapsed levels or their names', () => {
    const store = createStore(on(initialState(defaultScene()), true));
    const predicted = fillDisplayList(createDisplayList(), store.state, view);
    const wide = (list: ReturnType<typeof createDisplayList>, hex: string) => {
      const [r, g, b] = rgb(hex);
      const m = createMark();
      const out: [number, number][] = [];
      for (let i = 0; i < list.markCount; i++) {
        markAt(list.marks, i, m);
        if (m.r === r && m.g === g && m.b === b && m.alpha < 0.5 && (m.ax !== m.bx || m.ay !== m.by))
          out.push([m.ax, m.ay], [m.bx, m.by]);
      }
      return out;
    };
    const halves = (list: ReturnType<typeof createDisplayList>) =>
      [ENTRY_COLOR.p0, ENTRY_COLOR.p1].map((hex) => wide(list, hex));
    const before = halves(predicted);
    const edit = splitAtT(store.state);
    if (!edit.ok) throw new Error(edit.errors.join(' '));
    store.dispatch({ type: 'spline', edit: edit.value });
    expect(sceneSegmentCount(store.state.scene)).toBe(2);
    expect(sceneT(store.state.scene)).toBe(0);
    const after = fillDisplayList(createDisplayList(), store.state, view);
    // the same two polygons, each of the six points matched (the halves predicted the segments)
    halves(after).forEach((points, side) => {
      expect(points.length, `side ${side}`).toBe(6);
      for (const q of before[side] ?? [])
        expect(
          points.some((p) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-9),
          `side ${side}`,
        ).toBe(true);
    });
    expect(discs(after, CASTELJAU_COLOR.level1)).toEqual([]);
    expect(discs(after, CASTELJAU_COLOR.level2)).toEqual([]);
    expect(casteljauFigureAnchors(store.state, view, 1, () => 20, 16)).toEqual([]);
    // t back inside a segment: the construction is whole again
    store.dispatch({ type: 'setU', u: 0.5 });
    expect(discs(fillDisplayList(createDisplayList(), store.state, view), CASTELJAU_COLOR.level1)).toHaveLength(3);
  });

  it('stays within CASTELJAU_MARKS at any zoom and size, with the halves', () => {
    for (const scale of [0.01, 1, 30, 1e4]) {
      const v = fitView(WORLD_FRAME, 1000 * scale, 700 * scale, 1);
      for (const projector of [false, true]) {
        const s = { ...on(initialState(defaultScene()), true), projector };
        const bare = fillDisplayList(createDisplayList(), { ...s, casteljau: false }, v).markCount;
        const n = fillDisplayList(createDisplayList(), s, v).markCount - bare;
        expect(n).toBeLessThanOrEqual(CASTELJAU_MARKS);
      }
    }
  });

  it('the halves add their two polygons (six segments) only with the construction', () => {
    const s = initialState(defaultScene());
    const a = fillDisplayList(createDisplayList(), on(s), view).markCount;
    const b = fillDisplayList(createDisplayList(), on(s, true), view).markCount;
    expect(b - a).toBe(6);
    const c = fillDisplayList(createDisplayList(), { ...s, casteljauHalves: true }, view).markCount;
    expect(c).toBe(fillDisplayList(createDisplayList(), s, view).markCount);
  });

  it('a spline of the most knots still fills the list beside it', () => {
    const knots = Array.from({ length: MAX_KNOTS }, (_, i) => ({
      p: [i / 100, Math.sin(i)] as const,
      in: [0.1, 0] as const,
      out: [0.1, 0] as const,
      join: 'C1' as const,
    }));
    const sp = splineOf(knots, { kind: 'manual' }, false);
    if (!sp.ok) throw new Error(sp.errors.join(' '));
    const s = on({ ...initialState({ ...defaultScene(), spline: sp.value }) }, true);
    const list = fillDisplayList(createDisplayList(), s, view);
    expect(list.markCount * MARK_FLOATS).toBeLessThanOrEqual(list.marks.length);
  });
});
