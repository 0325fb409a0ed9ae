import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cssPt, cssToWorld, fitView, visibleWorld } from '../../../../src/math/space';
import { MAX_HALF_HEIGHT, MIN_HALF_HEIGHT } from '../../../../src/model/canvas/camera';
import { type FingerPair, pinchFrame } from '../../../../src/model/canvas/pinch';
import { WORLD_FRAME } from '../../../../src/model/state/scene';
import { expectClosePoint } from '../../helpers';

const view = fitView(WORLD_FRAME, 390, 500, 2);
const pair = (ax: number, ay: number, bx: number, by: number): FingerPair => [cssPt(ax, ay), cssPt(bx, by)];
const pinched = (from: FingerPair, to: FingerPair) => fitView(pinchFrame(view, from, to), 390, 500, 2);
const halfHeight = (v: typeof view) => {
  const f = visibleWorld(v);
  return (f.yMax - f.yMin) / 2;
};

describe('two-finger pan and zoom', () => {
  it('the world point under the fingers’ midpoint stays under their new midpoint', () => {
    const coord = fc.integer({ min: 0, max: 390 });
    fc.assert(
      fc.property(coord, coord, coord, coord, coord, coord, coord, coord, (ax, ay, bx, by, cx, cy, dx, dy) => {
        const from = pair(ax, ay, bx, by);
        const to = pair(cx, cy, dx, dy);
        const k = Math.hypot(cx - dx, cy - dy) / Math.hypot(ax - bx, ay - by);
        fc.pre(Math.hypot(ax - bx, ay - by) >= 20 && k > 0.2 && k < 5);
        const was = cssToWorld(view, cssPt((ax + bx) / 2, (ay + by) / 2));
        const now = cssToWorld(pinched(from, to), cssPt((cx + dx) / 2, (cy + dy) / 2));
        expectClosePoint(now, was, 1e-9);
      }),
    );
  });

  it('fingers twice as far apart zoom in twice; back together zoom out again', () => {
    const v = pinched(pair(150, 250, 250, 250), pair(100, 250, 300, 250));
    expect(v.cssPerUnit / view.cssPerUnit).toBeCloseTo(2, 9);
    const back = fitView(pinchFrame(v, pair(100, 250, 300, 250), pair(150, 250, 250, 250)), 390, 500, 2);
    expect(back.cssPerUnit).toBeCloseTo(view.cssPerUnit, 9);
    expect([back.centerX, back.centerY]).toEqual([expect.closeTo(view.centerX, 9), expect.closeTo(view.centerY, 9)]);
  });

  it('both fingers moved together pan the picture with them, at the same scale', () => {
    const v = pinched(pair(100, 100, 200, 200), pair(130, 60, 230, 160));
    expect(v.cssPerUnit).toBeCloseTo(view.cssPerUnit, 9);
    expectClosePoint(cssToWorld(v, cssPt(130, 60)), cssToWorld(view, cssPt(100, 100)), 1e-9);
  });

  it('fingers on top of each other only pan (no division by a zero span)', () => {
    const v = pinched(pair(100, 100, 100, 100), pair(110, 100, 150, 100));
    expect(v.cssPerUnit).toBeCloseTo(view.cssPerUnit, 9);
    expect(Number.isFinite(v.centerX)).toBe(true);
  });

  it('keeps to the zoom limits however far the fingers spread', () => {
    expect(halfHeight(pinched(pair(195, 250, 196, 255), pair(0, 0, 390, 500)))).toBeGreaterThanOrEqual(
      MIN_HALF_HEIGHT - 1e-12,
    );
    let v = view;
    for (let i = 0; i < 40; i++)
      v = fitView(pinchFrame(v, pair(0, 0, 390, 500), pair(190, 245, 200, 255)), 390, 500, 2);
    expect(halfHeight(v)).toBeLessThanOrEqual(MAX_HALF_HEIGHT * 1.0000001);
  });
});
