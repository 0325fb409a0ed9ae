/**
 * What a knot drag with the curvature comb on costs the Canvas 2D renderer (canvas2d/comb.ts):
 * after the drag's first frame, each frame samples and strokes the teeth of the segments that
 * really changed and no others; a frame that only moves t strokes none. Counts of segments
 * stroked, no timings; the pixels of the same frames are checked in tests/browser/combLong.test.ts.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import type { Spline } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { createCombDrawer } from '../../../../src/render/canvas2d/comb';
import {
  denseCombWaves,
  COMB_H as H,
  combState as stateOf,
  COMB_VIEW as view,
  COMB_W as W,
} from '../../../browser/combHelpers';
import { makeCanvas } from '../../../browser/glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const { manual, catmullRom } = denseCombWaves();

function context(): CanvasRenderingContext2D {
  const ctx = makeCanvas(W, H).getContext('2d', { alpha: false });
  if (!ctx) throw new Error('no Canvas 2D');
  return ctx;
}

/** Segments stroked by each of `frames` drag frames of knot `k` (after the comb was drawn whole once), and by that first draw. */
function dragStrokes(start: Spline, k: number, frames: number): { whole: number; each: [number, number][] } {
  const comb = createCombDrawer(context());
  const list = createDisplayList();
  comb.draw(fillDisplayList(list, stateOf(start), view).overlays.comb, view);
  const whole = comb.strokedSegments;
  let spline = start;
  const each: [number, number][] = [];
  for (let i = 1; i <= frames; i++) {
    const p = spline.knots[k]?.p ?? [0, 0];
    spline = withKnotMoved(spline, k, [p[0] + 0.004 * Math.cos(i), p[1] + 0.01 * Math.sin(i)]);
    comb.draw(fillDisplayList(list, stateOf(spline), view).overlays.comb, view);
    each.push([comb.strokedSegments, comb.hotSegments]);
  }
  return { whole, each };
}

describe('a knot drag with the comb on, Canvas 2D', () => {
  it('under the manual rule strokes only the two segments the knot joins, after the first frame', () => {
    const { whole, each } = dragStrokes(manual, 50, 5);
    const [first = [0, 0], ...rest] = each;
    console.info(
      `Canvas 2D manual-rule drag: whole ${whole}, first frame ${first[0]}, then ${rest.map((r) => r[0]).join(', ')}`,
    );
    expect(whole).toBe(100);
    // The first frame strokes the layer again round their places (every comb reaching there), and them.
    expect(first[0]).toBeGreaterThan(4);
    expect(first[1]).toBe(2);
    for (const [stroked, hot] of rest) {
      expect(stroked).toBe(2);
      expect(hot).toBe(2);
    }
  });

  it('under Catmull-Rom strokes only the four segments that move', () => {
    const { each } = dragStrokes(catmullRom, 50, 5);
    for (const [stroked] of each.slice(1)) expect(stroked).toBe(4);
  });

  it('Play (only u changes) strokes no segment', () => {
    const comb = createCombDrawer(context());
    const list = createDisplayList();
    comb.draw(fillDisplayList(list, stateOf(catmullRom, 0.5), view).overlays.comb, view);
    for (const u of [0.6, 12.3, 50.5, 99.9]) {
      comb.draw(fillDisplayList(list, stateOf(catmullRom, u), view).overlays.comb, view);
      expect(comb.strokedSegments, `u = ${u}`).toBe(0);
    }
  });
});
