/**
 * What a knot drag with the curvature comb on costs the GPU (combRenderer.ts, combLayers.ts):
 * after the drag's first frame, each frame runs the comb vertices of the segments that really
 * changed and no others, however many other combs reach into their places. Counts of vertices,
 * no timings; the pixels of the same frames are checked in tests/browser/combLong.test.ts.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { worldToClipParams } from '../../../../src/math/space';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import type { Spline } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { combIndices, combVertices, createCombRenderer } from '../../../../src/render/gl/combRenderer';
import { createRect, isEmpty } from '../../../../src/render/gl/damage';
import {
  denseCombWaves,
  COMB_H as H,
  combState as stateOf,
  COMB_VIEW as view,
  COMB_W as W,
} from '../../../browser/combHelpers';
import { makeCanvas, webgl2 } from '../../../browser/glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const { manual, catmullRom } = denseCombWaves();

/** Comb vertices run by each of `frames` drag frames of knot `k` (after the comb was drawn whole once). */
function dragVertices(start: Spline, k: number, frames: number): number[] {
  const gl = webgl2(makeCanvas(W, H));
  const renderer = createCombRenderer(gl);
  const list = createDisplayList();
  const m = worldToClipParams(view, new Float32Array(4));
  renderer.draw(fillDisplayList(list, stateOf(start), view).overlays.comb, m, 1);
  let spline = start;
  const out: number[] = [];
  for (let i = 1; i <= frames; i++) {
    const p = spline.knots[k]?.p ?? [0, 0];
    spline = withKnotMoved(spline, k, [p[0] + 0.004 * Math.cos(i), p[1] + 0.01 * Math.sin(i)]);
    const comb = fillDisplayList(list, stateOf(spline), view).overlays.comb;
    const damage = createRect();
    expect(renderer.damage(comb, m, 1, damage)).toBe(true);
    renderer.draw(comb, m, 1, damage);
    out.push(renderer.drawnVertices);
  }
  expect(gl.getError()).toBe(gl.NO_ERROR);
  renderer.dispose();
  return out;
}

describe('a knot drag with the comb on', () => {
  const S = fillDisplayList(createDisplayList(), stateOf(manual), view).overlays.comb.samples;
  const per = combVertices(1, S);

  it('under the manual rule redraws only the two segments the knot joins, after the first frame', () => {
    const [first = 0, ...rest] = dragVertices(manual, 50, 6);
    console.info(
      `manual-rule drag: first frame ${first / per} segments' combs, then ${rest.map((v) => v / per).join(', ')}`,
    );
    // The first frame rebuilds the layer without them round their places (every comb reaching there).
    expect(first).toBeGreaterThan(4 * per);
    for (const v of rest) expect(v).toBe(2 * per);
  });

  it('under Catmull-Rom redraws only the four segments that move', () => {
    const [, ...rest] = dragVertices(catmullRom, 50, 6);
    for (const v of rest) expect(v).toBe(4 * per);
  });

  it('dragging another knot next moves the hot set: again only the changed segments after its first frame', () => {
    const gl = webgl2(makeCanvas(W, H));
    const renderer = createCombRenderer(gl);
    const list = createDisplayList();
    const m = worldToClipParams(view, new Float32Array(4));
    let spline = manual;
    renderer.draw(fillDisplayList(list, stateOf(spline), view).overlays.comb, m, 1);
    const seen: number[] = [];
    for (const k of [50, 50, 50, 20, 20, 20]) {
      const p = spline.knots[k]?.p ?? [0, 0];
      spline = withKnotMoved(spline, k, [p[0], p[1] + 0.01]);
      const comb = fillDisplayList(list, stateOf(spline), view).overlays.comb;
      renderer.damage(comb, m, 1, createRect());
      renderer.draw(comb, m, 1, null);
      seen.push(renderer.drawnVertices / per);
    }
    expect(seen[1]).toBe(2);
    expect(seen[2]).toBe(2);
    expect(seen[4]).toBe(2);
    expect(seen[5]).toBe(2);
    renderer.dispose();
  });

  it('runs four vertices a tooth (the index buffer names two corners of its quad twice) and three an outline piece (one triangle)', () => {
    expect(per).toBe(4 * (S + 1) + 3 * S);
    expect(combIndices(S)).toBe(6 * (S + 1) + 3 * S);
    const gl = webgl2(makeCanvas(W, H));
    const renderer = createCombRenderer(gl);
    const m = worldToClipParams(view, new Float32Array(4));
    const calls = { drawArrays: 0, instances: 0 };
    const instanced = gl.drawElementsInstanced.bind(gl);
    gl.drawElementsInstanced = (mode, count, type, offset, n) => {
      expect(count).toBe(combIndices(S));
      calls.instances += n;
      instanced(mode, count, type, offset, n);
    };
    const arrays = gl.drawArrays.bind(gl);
    gl.drawArrays = (mode, first, count) => {
      calls.drawArrays += count;
      arrays(mode, first, count);
    };
    renderer.draw(fillDisplayList(createDisplayList(), stateOf(manual), view).overlays.comb, m, 1);
    expect(calls.instances, 'one instance a segment').toBe(100);
    expect(renderer.drawnVertices).toBe(100 * per);
    // The only unindexed draw is the layer's paint (a triangle).
    expect(calls.drawArrays).toBe(3);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });
});

describe('Play with the comb on', () => {
  it('redraws no comb: the comb does not depend on t, so a new u damages nothing and runs no comb vertex', () => {
    const gl = webgl2(makeCanvas(W, H));
    const renderer = createCombRenderer(gl);
    const list = createDisplayList();
    const m = worldToClipParams(view, new Float32Array(4));
    const atU = (u: number) => fillDisplayList(list, stateOf(catmullRom, u), view).overlays.comb;
    renderer.draw(atU(0.5), m, 1);
    for (const u of [0.6, 12.3, 50.5, 99.9]) {
      const comb = atU(u);
      const damage = createRect();
      expect(renderer.damage(comb, m, 1, damage)).toBe(true);
      expect(isEmpty(damage), `u = ${u} damages nothing of the comb`).toBe(true);
      renderer.draw(comb, m, 1, damage);
      expect(renderer.drawnVertices, `u = ${u}`).toBe(0);
    }
    renderer.dispose();
  });
});
