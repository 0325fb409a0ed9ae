import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cssPt, cssToWorld, fitView, visibleWorld } from '../../../../src/math/space';
import {
  dragValue,
  fitFrame,
  gridStep,
  handlesInView,
  MIN_HALF_HEIGHT,
  panBy,
  roundShown,
  zoomAt,
} from '../../../../src/model/canvas/camera';
import { handlePosition } from '../../../../src/model/canvas/handles';
import { presetById } from '../../../../src/model/state/presets';
import { defaultScene, sceneSegment, sceneWithGeometry, WORLD_FRAME } from '../../../../src/model/state/scene';
import { expectClosePoint } from '../../helpers';

const view = fitView(WORLD_FRAME, 900, 600, 1);

describe('view control', () => {
  it('zooming keeps the world point under the cursor in place, and zooming back undoes it', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 900 }),
        fc.integer({ min: 0, max: 600 }),
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        (x, y, f) => {
          const at = cssPt(x, y);
          const before = cssToWorld(view, at);
          const zoomed = fitView(zoomAt(view, at, f), 900, 600, 1);
          expectClosePoint(cssToWorld(zoomed, at), before, 1e-9);
          expect(zoomed.cssPerUnit / view.cssPerUnit).toBeCloseTo(f, 9);
          const back = fitView(zoomAt(zoomed, at, 1 / f), 900, 600, 1);
          expect(back.cssPerUnit).toBeCloseTo(view.cssPerUnit, 9);
        },
      ),
    );
  });

  it('zoom stops at its limits', () => {
    let v = view;
    for (let i = 0; i < 60; i++) v = fitView(zoomAt(v, cssPt(450, 300), 2), 900, 600, 1);
    const vis = visibleWorld(v);
    expect((vis.yMax - vis.yMin) / 2).toBeGreaterThanOrEqual(MIN_HALF_HEIGHT - 1e-12);
  });

  it('panning moves the picture with the pointer', () => {
    const moved = fitView(panBy(view, 90, -30), 900, 600, 1);
    expectClosePoint(cssToWorld(moved, cssPt(540, 270)), cssToWorld(view, cssPt(450, 300)), 1e-9);
  });

  it('fit brings every handle on screen: a 1000-long tangent, the loop preset', () => {
    const big = sceneWithGeometry(defaultScene(), { ...sceneSegment(defaultScene()), dp0: [1000, 0] as const });
    expect(handlesInView(big, view)).toBe(false);
    for (const s of [
      big,
      sceneWithGeometry(defaultScene(), presetById('loop')?.geometry ?? sceneSegment(defaultScene())),
    ]) {
      const fitted = fitView(fitFrame(s), 900, 600, 1);
      expect(handlesInView(s, fitted, 20)).toBe(true);
      expect(handlePosition(s, 'k0.out')[0]).toBeLessThanOrEqual(visibleWorld(fitted).xMax);
    }
  });

  it('grid steps are 0.25, 0.5, 1.25 × 10ⁿ with lines ≥ 12 px apart, and the default view keeps 0.25', () => {
    for (const [w, h] of [
      [900, 600],
      [1300, 650],
      [553, 420],
      [1100, 800],
    ] as const)
      expect(gridStep(fitView(WORLD_FRAME, w, h, 1)), `${w}×${h}`).toBe(0.25);
    fc.assert(
      fc.property(fc.double({ min: 1e-4, max: 1e5, noNaN: true }), fc.integer({ min: 50, max: 3000 }), (ppu, h) => {
        const v = { ...view, cssHeight: h, cssPerUnit: ppu };
        const s = gridStep(v);
        const mantissa = s / 10 ** Math.floor(Math.log10(s));
        const lines = h / ppu / s;
        return (
          s * ppu >= 12 * (1 - 1e-9) &&
          (lines <= 14 + 1e-9 || s * ppu < 12 * 2.5 + 1e-6) &&
          [1.25, 2.5, 5].some((k) => Math.abs(mantissa - k) < 1e-9)
        );
      }),
    );
  });

  it('a drag writes what the table shows (2 decimals), or snaps the handle to the grid', () => {
    const s = defaultScene();
    const at = cssToWorld(view, cssPt(123.4567, 321.987));
    const v = dragValue(s, 'k0', at, null);
    expect(v).toEqual([roundShown(at[0]), roundShown(at[1])]);
    expect(v.every((x) => Math.abs(x * 100 - Math.round(x * 100)) < 1e-9)).toBe(true);
    const snapped = dragValue(s, 'k0', at, 0.25);
    expect(snapped.map((x) => x / 0.25).every((k) => Number.isInteger(Math.round(k * 1e9) / 1e9))).toBe(true);
    // a tangent snaps its tip (the Bézier control point) to the grid
    const tip = dragValue(s, 'k0.out', at, 0.25);
    const after = sceneWithGeometry(s, { ...sceneSegment(s), dp0: tip });
    const h = handlePosition(after, 'k0.out');
    expect(Math.abs(h[0] / 0.25 - Math.round(h[0] / 0.25))).toBeLessThan(0.02);
  });
});
