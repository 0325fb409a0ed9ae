import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cssPt, fitView, worldPt, worldToCss } from '../../../src/math/space';
import { entryForHandleAt, HIT_RADIUS_CSS, handlePosition, hitTest } from '../../../src/model/handles';
import { defaultScene, type Scene, sceneSegment, sceneWithGeometry, WORLD_FRAME } from '../../../src/model/scene';
import { arbGeometry, expectClosePoint } from '../helpers';

const view = fitView(WORLD_FRAME, 1200, 800, 2);

describe('handles', () => {
  it('tangent handles sit on the Bézier control points p0 + p′0/3 and p1 − p′1/3', () => {
    const s = defaultScene();
    const g = sceneSegment(s);
    expectClosePoint(handlePosition(s, 'dp0'), [g.p0[0] + g.dp0[0] / 3, g.p0[1] + g.dp0[1] / 3], 1e-12);
    expectClosePoint(handlePosition(s, 'dp1'), [g.p1[0] - g.dp1[0] / 3, g.p1[1] - g.dp1[1] / 3], 1e-12);
  });

  it('dragging a handle to where it already is changes nothing (round trip)', () => {
    fc.assert(
      fc.property(arbGeometry, (geometry) => {
        const s: Scene = sceneWithGeometry(defaultScene(), geometry);
        for (const id of ['p0', 'p1', 'dp0', 'dp1'] as const) {
          expectClosePoint(entryForHandleAt(s, id, handlePosition(s, id)), geometry[id], 1e-9);
        }
      }),
    );
  });

  it('hit radius is at least 22 CSS px (a 44 px target); beyond it nothing is hit', () => {
    expect(HIT_RADIUS_CSS).toBeGreaterThanOrEqual(22);
    const s = defaultScene();
    const c = worldToCss(view, handlePosition(s, 'p0'));
    expect(hitTest(s, view, cssPt(c[0] + 21, c[1]))).toBe('p0');
    expect(hitTest(s, view, cssPt(c[0] + 60, c[1] + 60))).toBeNull();
  });

  it('the nearest handle wins when targets overlap', () => {
    // p′0 = (0.15, 0): its handle is 0.05 world units (≈ 9 CSS px here) right of p0.
    const s: Scene = sceneWithGeometry(defaultScene(), { ...sceneSegment(defaultScene()), dp0: [0.15, 0] });
    const p0 = worldToCss(view, handlePosition(s, 'p0'));
    const tip = worldToCss(view, handlePosition(s, 'dp0'));
    expect(hitTest(s, view, cssPt(p0[0] - 2, p0[1]))).toBe('p0');
    expect(hitTest(s, view, cssPt(tip[0] + 2, tip[1]))).toBe('dp0');
  });

  it('linear mode has no tangent handles', () => {
    const s: Scene = { ...defaultScene(), mode: 'linear' };
    const c = worldToCss(view, handlePosition(s, 'dp0'));
    expect(hitTest(s, view, cssPt(c[0], c[1]))).not.toBe('dp0');
    expect(hitTest(s, view, worldToCss(view, worldPt(sceneSegment(s).p1[0], sceneSegment(s).p1[1])))).toBe('p1');
  });
});
