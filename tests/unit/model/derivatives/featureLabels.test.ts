import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { overlapArea } from '../../../../src/model/canvas/labelPlacement';
import { sceneDerivatives } from '../../../../src/model/derivatives/derivativeViews';
import { curveFeaturePoints, featurePoints, featuresShown } from '../../../../src/model/derivatives/featureLabels';
import { createDisplayList, fillDisplayList, MARK_FLOATS } from '../../../../src/model/display/display';
import { figureTexts } from '../../../../src/model/figures/figureText';
import type { AppState } from '../../../../src/model/state/intents';
import { presetById } from '../../../../src/model/state/presets';
import { lectureScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 1000, 640, 1);
const preset = (id: string, workspace: AppState['workspace'] = 'derivatives', projector = false): AppState => {
  const g = presetById(id)?.geometry;
  if (!g) throw new Error(`no preset ${id}`);
  return { ...initialState(lectureScene(g, 0.3, 'hermite')), workspace, projector };
};

describe('features on the canvas', () => {
  it('are shown with the Derivatives workspace, not with the others', () => {
    expect(featuresShown(preset('cusp'))).toBe(true);
    expect(featuresShown(preset('cusp', 'hermite'))).toBe(false);
    expect(featurePoints(preset('cusp', 'hermite'))).toEqual([]);
  });

  it('mark the cusp at p(½) and the loop where the curve crosses itself', () => {
    const cusp = featurePoints(preset('cusp')).find((f) => f.kind === 'cusp');
    expect(cusp?.text).toBe('cusp');
    const g = presetById('cusp')?.geometry;
    if (!g) throw new Error('no cusp preset');
    const half = curvePoint(g, 0.5, HERMITE_MATRIX);
    expect(cusp?.x).toBeCloseTo(half[0], 9);
    expect(cusp?.y).toBeCloseTo(half[1], 9);
    const state = preset('loop');
    const loop = sceneDerivatives(state.scene).features.find((f) => f.kind === 'loop');
    const mark = featurePoints(state).find((f) => f.kind === 'loop');
    if (!loop || loop.t2 === undefined || !mark) throw new Error('the Loop preset has a loop');
    const lg = presetById('loop')?.geometry;
    if (!lg) throw new Error('no loop preset');
    const [a, b] = [curvePoint(lg, loop.t, HERMITE_MATRIX), curvePoint(lg, loop.t2, HERMITE_MATRIX)];
    expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThan(1e-9);
    expect(Math.hypot(mark.x - a[0], mark.y - a[1])).toBeLessThan(1e-9);
    // one mark per feature of the list, in its order, and memoised per curve
    const d = sceneDerivatives(state.scene);
    expect(curveFeaturePoints(d).map((f) => f.kind)).toEqual(d.features.map((f) => f.kind));
    // at the Cusp preset's cusp x′ = y′ = 0: the list names the cusp alone there, one mark
    const c = sceneDerivatives(preset('cusp').scene);
    expect(c.features.filter((f) => Math.abs(f.t - 0.5) < 1e-6).map((f) => f.kind)).toEqual(['cusp']);
    expect(
      curveFeaturePoints(c)
        .filter((f) => Math.abs(f.x - half[0]) < 1e-9 && Math.abs(f.y - half[1]) < 1e-9)
        .map((f) => f.kind),
    ).toEqual(['cusp']);
    expect(curveFeaturePoints(d)).toBe(curveFeaturePoints(d));
  });

  it('are named in figures beside their marks, clear of every other label', () => {
    for (const projector of [false, true]) {
      const texts = figureTexts(preset('cusp', 'derivatives', projector), view);
      const named = texts.filter((t) => t.kind === 'feature');
      const points = featurePoints(preset('cusp'));
      expect(named.map((t) => t.text)).toEqual(points.map((f) => f.text));
      const labels = texts.filter((t) => t.kind !== 'axis');
      named.forEach((t, i) => {
        const f = points[i];
        if (!f) return;
        const cx = view.cssWidth / 2 + (f.x - view.centerX) * view.cssPerUnit;
        const cy = view.cssHeight / 2 - (f.y - view.centerY) * view.cssPerUnit;
        // beside its point: the box's nearest edge within a few px of the mark's disc
        const dx = Math.max(t.x - cx, 0, cx - (t.x + t.w));
        const dy = Math.max(t.y - cy, 0, cy - (t.y + t.h));
        expect(Math.hypot(dx, dy)).toBeLessThan(5 * (projector ? 1.5 : 1) + 8);
        for (const o of labels) if (o !== t) expect(overlapArea(t, o), `${t.text} over ${o.text}`).toBe(0);
      });
      expect(named.every((t) => t.size === (projector ? 1.5 : 1) * 16.8)).toBe(true);
    }
    expect(figureTexts(preset('cusp', 'hermite'), view).some((t) => t.kind === 'feature')).toBe(false);
  });

  it('are beads in the display list, larger in projector mode, none outside the workspace', () => {
    const beads = (state: AppState) => {
      const list = fillDisplayList(createDisplayList(), state, view);
      const cusp = featurePoints(preset('cusp'))[0];
      const radii: number[] = [];
      for (let i = 0; i < list.markCount; i++) {
        const o = i * MARK_FLOATS;
        if (list.marks[o] === cusp?.x && list.marks[o + 1] === cusp?.y) radii.push(list.marks[o + 8] ?? 0);
      }
      return radii;
    };
    expect(beads(preset('cusp'))).toEqual([5, 2]);
    expect(beads(preset('cusp', 'derivatives', true))).toEqual([7.5, 3]);
    expect(beads(preset('cusp', 'hermite'))).toEqual([]);
  });
});
