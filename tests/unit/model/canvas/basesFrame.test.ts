/**
 * A bases step's view (camera.ts basesFrame, entered through the store as the clicker does): the
 * curve stays legible when a row of G lies far out (the B-spline's and Catmull-Rom's rows of the
 * lecture's curve reach y = ±8), and rows near the curve are all in view.
 */
import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView, visibleWorld, type WorldFrame } from '../../../../src/math/space';
import { fitFrame, handlesInFrame } from '../../../../src/model/canvas/camera';
import { STEPS } from '../../../../src/model/lessons/lecture';
import { defaultScene, type Scene, sceneSegment } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

/** The scene and frame of the step `id`, reached by the clicker from the bases lesson's first step. */
function enter(id: string): { scene: Scene; frame: WorldFrame } {
  const store = createStore(initialState(defaultScene()));
  const to = STEPS.findIndex((s) => s.id === id);
  for (let step = STEPS.findIndex((s) => s.id === 'other-bases'); step <= to; step++)
    store.dispatch({ type: 'setStep', step });
  return { scene: store.state.scene, frame: store.state.frame };
}

/** The curve's box and the fraction of a 900×600 (and a 4:3 projector's 553×401) canvas it spans, its larger share. */
function curveShare(scene: Scene, frame: WorldFrame, w: number, h: number): number {
  const vis = visibleWorld(fitView(frame, w, h, 1));
  const g = sceneSegment(scene);
  const box = [Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY];
  for (let k = 0; k <= 100; k++) {
    const p = curvePoint(g, k / 100, HERMITE_MATRIX);
    box[0] = Math.min(box[0] ?? 0, p[0]);
    box[1] = Math.max(box[1] ?? 0, p[0]);
    box[2] = Math.min(box[2] ?? 0, p[1]);
    box[3] = Math.max(box[3] ?? 0, p[1]);
  }
  const [x0 = 0, x1 = 0, y0 = 0, y1 = 0] = box;
  expect(x0).toBeGreaterThan(vis.xMin);
  expect(x1).toBeLessThan(vis.xMax);
  expect(y0).toBeGreaterThan(vis.yMin);
  expect(y1).toBeLessThan(vis.yMax);
  return Math.max((x1 - x0) / (vis.xMax - vis.xMin), (y1 - y0) / (vis.yMax - vis.yMin));
}

describe('a bases step’s view', () => {
  for (const id of ['b-spline', 'catmull-rom', 'custom-matrix', 'vertex-shader'])
    it(`${id}: the whole curve is in view and spans ≥ 40 % of the canvas, though its rows lie far out`, () => {
      const { scene, frame } = enter(id);
      // fitting every row would leave the curve a sliver (the audit's ~40 px)
      expect(curveShare(scene, fitFrame(scene), 553, 401)).toBeLessThan(0.25);
      expect(curveShare(scene, frame, 553, 401)).toBeGreaterThanOrEqual(0.4);
      expect(curveShare(scene, frame, 900, 600)).toBeGreaterThanOrEqual(0.4);
    });

  it('Bézier: rows near the curve are all in view', () => {
    const { scene, frame } = enter('bezier');
    expect(handlesInFrame(scene, frame)).toBe(true);
  });
});
