import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fitView, visibleWorld } from '../../../../src/math/space';
import { fitFrame } from '../../../../src/model/canvas/camera';
import {
  clearFrame,
  fitClearFrame,
  HANDLE_CLEAR_PX,
  handlesClear,
  pointClear,
  sceneClearFrame,
} from '../../../../src/model/canvas/clearView';
import { allHandles, handlePosition } from '../../../../src/model/canvas/handles';
import type { Box } from '../../../../src/model/canvas/labelPlacement';
import { DEFAULT_GEOMETRY, defaultScene, sceneWithGeometry, WORLD_FRAME } from '../../../../src/model/state/scene';
import { arbGeometry } from '../../helpers';

// A 1366×768 window's canvas, its view bar (top left) and the arrows note (bottom right), CSS px.
const W = 900;
const H = 440;
const BAR: Box = { x: 6, y: 6, w: 560, h: 52 };
const NOTE: Box = { x: 650, y: 380, w: 240, h: 26 };
const OVERLAYS = [BAR, NOTE];

const farOut = sceneWithGeometry(defaultScene(), { ...DEFAULT_GEOMETRY, dp1: [6, -3] });

/** Every handle's centre in `frame`'s view, CSS px. */
const centres = (scene: typeof farOut, frame: ReturnType<typeof fitFrame>) => {
  const v = fitView(frame, W, H, 1);
  return allHandles(scene).map((id) => {
    const p = handlePosition(scene, id);
    return [(p[0] - v.centerX) * v.cssPerUnit + W / 2, H / 2 - (p[1] - v.centerY) * v.cssPerUnit] as const;
  });
};

describe('handles never hide under an overlay', () => {
  it('a point is clear when inside the canvas by the margin and outside every overlay grown by it', () => {
    const v = fitView(WORLD_FRAME, W, H, 1);
    expect(pointClear(v, 450, 220, OVERLAYS, 16)).toBe(true);
    expect(pointClear(v, 100, 30, OVERLAYS, 16)).toBe(false); // under the bar
    expect(pointClear(v, 100, 70, OVERLAYS, 16)).toBe(false); // within 16 px of it
    expect(pointClear(v, 100, 75, OVERLAYS, 16)).toBe(true);
    expect(pointClear(v, 8, 220, OVERLAYS, 16)).toBe(false); // at the edge
  });

  it('Fit of #dp1=6,-3 leaves p′1 under the view bar; the clear fit moves it out, every handle clear', () => {
    const plain = fitView(fitFrame(farOut), W, H, 1);
    expect(handlesClear(farOut, plain, OVERLAYS)).toBe(false);
    const frame = fitClearFrame(farOut, W, H, OVERLAYS);
    expect(handlesClear(farOut, fitView(frame, W, H, 1), OVERLAYS)).toBe(true);
    for (const [x, y] of centres(farOut, frame)) {
      for (const o of OVERLAYS) {
        const inside = x > o.x - HANDLE_CLEAR_PX && x < o.x + o.w + HANDLE_CLEAR_PX;
        expect(inside && y > o.y - HANDLE_CLEAR_PX && y < o.y + o.h + HANDLE_CLEAR_PX).toBe(false);
      }
    }
  });

  it('a frame whose handles are clear is kept as it is; the result is the canvas’s visible rectangle', () => {
    const scene = defaultScene();
    expect(clearFrame(scene, WORLD_FRAME, W, H, OVERLAYS)).toBe(WORLD_FRAME);
    expect(sceneClearFrame(scene, WORLD_FRAME, W, H, OVERLAYS)).toBe(WORLD_FRAME);
    const f = fitClearFrame(farOut, W, H, OVERLAYS);
    const back = visibleWorld(fitView(f, W, H, 1));
    expect(back.xMin).toBeCloseTo(f.xMin, 9);
    expect(back.yMax).toBeCloseTo(f.yMax, 9);
  });

  it('a handle on the canvas but under the bar is nudged from the current view, not refitted', () => {
    // p1 moved to where the bar is in the lecture's view
    const v = fitView(WORLD_FRAME, W, H, 1);
    const under: [number, number] = [(100 - W / 2) / v.cssPerUnit, (H / 2 - 30) / v.cssPerUnit];
    const scene = sceneWithGeometry(defaultScene(), { ...DEFAULT_GEOMETRY, p1: under });
    const f = sceneClearFrame(scene, WORLD_FRAME, W, H, OVERLAYS);
    expect(handlesClear(scene, fitView(f, W, H, 1), OVERLAYS)).toBe(true);
    // at most ×5 out from the lecture's view (the search's limit)
    expect(f.yMax - f.yMin).toBeLessThanOrEqual(5 * (WORLD_FRAME.yMax - WORLD_FRAME.yMin) * 1.01);
  });

  it('for any curve, the clear fit leaves every handle clear of the bar and the note', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        const scene = sceneWithGeometry(defaultScene(), g);
        const f = fitClearFrame(scene, W, H, OVERLAYS);
        expect(handlesClear(scene, fitView(f, W, H, 1), OVERLAYS)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
