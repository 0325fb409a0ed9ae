import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  cssPt,
  cssToWorld,
  fitView,
  visibleWorld,
  worldPt,
  worldToClipParams,
  worldToCss,
} from '../../../src/math/space';
import { expectClosePoint } from '../helpers';

const frame = { xMin: -2, xMax: 2, yMin: -1, yMax: 1 };

describe('coordinate spaces', () => {
  it('world ↔ CSS round-trips for any canvas size', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 10, max: 4000 }),
        fc.integer({ min: 10, max: 4000 }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        (w, h, x, y) => {
          const v = fitView(frame, w, h, 2);
          expectClosePoint(cssToWorld(v, worldToCss(v, worldPt(x, y))), [x, y], 1e-9);
        },
      ),
    );
  });

  it('y points up in world and down in CSS; the frame is always visible', () => {
    const v = fitView(frame, 800, 800, 1);
    expect(worldToCss(v, worldPt(0, 1))[1]).toBeLessThan(worldToCss(v, worldPt(0, 0))[1]);
    const vis = visibleWorld(v);
    expect(vis.xMin).toBeLessThanOrEqual(frame.xMin);
    expect(vis.yMax).toBeGreaterThanOrEqual(frame.yMax);
    expectClosePoint(cssToWorld(v, cssPt(400, 400)), [0, 0], 1e-12);
  });

  it('the clip map agrees with the CSS map', () => {
    const v = fitView(frame, 1000, 600, 1.5);
    const clip = worldToClipParams(v, new Float32Array(4));
    const p = worldPt(1.25, -0.5);
    const css = worldToCss(v, p);
    const cx = p[0] * clip[0]! + clip[2]!;
    const cy = p[1] * clip[1]! + clip[3]!;
    expect(cx).toBeCloseTo((css[0] / v.cssWidth) * 2 - 1, 6);
    expect(cy).toBeCloseTo(1 - (css[1] / v.cssHeight) * 2, 6);
  });
});
