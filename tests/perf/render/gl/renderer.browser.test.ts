/**
 * What the GL renderer uploads per frame (renderer.ts, segmentBuffer.ts, marksRenderer.ts): only
 * the segments and marks that changed, so a drag costs bytes in proportion to what moved. The
 * pixels the same renderer draws are checked in tests/browser/spline-gl.test.ts.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { fitView, type View } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { handleId } from '../../../../src/model/canvas/handles';
import { createDisplayList, fillDisplayList, MARK_FLOATS, MAX_MARKS } from '../../../../src/model/display/display';
import { type Spline, segments } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { defaultScene, sceneWithEntry } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { UNIFORM_MARKS } from '../../../../src/render/gl/marksRenderer';
import { createGlRenderer, DEFAULT_CURVE_SEGMENTS } from '../../../../src/render/gl/renderer';
import { SEGMENT_BYTES } from '../../../../src/render/gl/segmentBuffer';
import { drawCounters, makeCanvas, webgl2 } from '../../../browser/glHelpers';
import { makeSpline } from '../../../browser/splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];

const W = 320;
const H = 240;
const view: View = fitView({ xMin: -2, xMax: 2, yMin: -1.5, yMax: 1.5 }, W, H, 1);

/** A 101-knot (100-segment) open Catmull-Rom spline. */
const wave = makeSpline(Array.from({ length: 101 }, (_, i): P => [-1.8 + (3.6 * i) / 100, 0.6 * Math.sin(i * 0.7)]));

/** Segments whose values differ between two splines of the same count. */
function changedSegments(a: Spline, b: Spline): number {
  const sa = segments(a);
  const sb = segments(b);
  let n = 0;
  sa.forEach((g, i) => {
    const h = sb[i];
    const same =
      !!h &&
      [g.p0, g.p1, g.dp0, g.dp1].every((v, k) => {
        const w = [h.p0, h.p1, h.dp0, h.dp1][k] ?? [Number.NaN, Number.NaN];
        return Math.fround(v[0]) === Math.fround(w[0]) && Math.fround(v[1]) === Math.fround(w[1]);
      });
    if (!same) n++;
  });
  return n;
}

describe('uploads only what changed', () => {
  it('dragging one knot of a 100-segment Catmull-Rom spline uploads ≤ 64 bytes per changed segment', () => {
    const gl = webgl2(makeCanvas(W, H));
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    const base = initialState({ spline: wave, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    renderer.draw(fillDisplayList(list, base, view), view);
    expect(counts.curveBytes).toBe(100 * SEGMENT_BYTES); // the first frame uploads everything
    renderer.draw(list, view);
    expect(counts.curveBytes).toBe(0); // the same list: nothing
    let spline = wave;
    const report: string[] = [];
    for (const [k, frames] of [
      [50, 10],
      [0, 3],
      [100, 3],
      [7, 3],
    ] as const) {
      for (let f = 1; f <= frames; f++) {
        const knot = spline.knots[k];
        if (!knot) throw new Error('no knot');
        const moved = withKnotMoved(spline, k, [knot.p[0] + 0.01, knot.p[1] - 0.02 * f]);
        const changed = changedSegments(spline, moved);
        spline = moved;
        renderer.draw(fillDisplayList(list, { ...base, scene: { ...base.scene, spline } }, view), view);
        report.push(`knot ${k}: ${changed} segments, ${counts.curveBytes} B`);
        expect(changed).toBeGreaterThan(0);
        expect(changed).toBeLessThanOrEqual(4);
        expect(counts.curveBytes, `knot ${k}`).toBeLessThanOrEqual(64 * changed);
        expect(counts.curveBytes).toBeGreaterThan(0);
      }
    }
    // A new state with the same spline (u moved): segments unchanged, nothing uploaded.
    renderer.draw(fillDisplayList(list, { ...base, scene: { ...base.scene, spline, u: 3.2 } }, view), view);
    expect(counts.curveBytes).toBe(0);
    console.info(`drag frames: ${[...new Set(report)].join('; ')}`);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });
});

describe('mark uploads', () => {
  for (const count of [13, UNIFORM_MARKS, UNIFORM_MARKS + 1, MAX_MARKS])
    it(`${count} marks: all once (data textures beyond ${UNIFORM_MARKS}), then only the texel that changed`, () => {
      const gl = webgl2(makeCanvas(W, H));
      const counts = drawCounters();
      const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
      const list = fillDisplayList(
        createDisplayList(),
        initialState({ spline: wave, u: 0, mode: 'hermite', basis: HERMITE_CHOICE }),
        view,
      );
      list.curveCount = 0;
      for (let m = 0; m < count; m++) {
        const x = -1.9 + (3.8 * (m % 60)) / 59;
        const y = -1.4 + (2.8 * Math.floor(m / 60)) / 52;
        list.marks.set([x, y, x, y, 0.9, 0.1, 0.1, 1, 1.5, 0, 0, 0], m * MARK_FLOATS);
      }
      list.markCount = count;
      renderer.draw(list, view);
      expect(counts.markBytes).toBe(count > UNIFORM_MARKS ? count * MARK_FLOATS * 4 : 0);
      // Unchanged marks are not re-sent; recolouring one re-sends its colour texel (16 B),
      // moving one end of one re-sends that end's texel (8 B).
      renderer.draw(list, view);
      expect(counts.markBytes).toBe(0);
      list.marks[(count - 1) * MARK_FLOATS + 4] = 0.8; // the last mark's red
      renderer.draw(list, view);
      expect(counts.markBytes).toBe(count > UNIFORM_MARKS ? 16 : 0);
      const bx = (count - 1) * MARK_FLOATS + 2; // the last mark's b.x
      list.marks[bx] = (list.marks[bx] ?? 0) + 0.01;
      renderer.draw(list, view);
      expect(counts.markBytes).toBe(count > UNIFORM_MARKS ? 8 : 0);
      expect(gl.getError()).toBe(gl.NO_ERROR);
      renderer.dispose();
    });
});

describe('lecture uploads', () => {
  it('a lecture drag frame uploads at most one segment (16 of its 32 B: p0 and p1) and no mark bytes', () => {
    const gl = webgl2(makeCanvas(W, H));
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    let state = initialState(defaultScene());
    renderer.draw(fillDisplayList(list, state, view), view);
    for (let f = 1; f <= 5; f++) {
      state = { ...state, scene: sceneWithEntry(state.scene, 'p0', [-1.5 + 0.05 * f, -0.2]) };
      renderer.draw(fillDisplayList(list, state, view), view);
      // Only p0 moved: the segment's points texel (p0, p1: 16 B) goes up, its tangents texel not.
      expect([counts.curveBytes, counts.markBytes]).toEqual([SEGMENT_BYTES / 2, 0]);
    }
    renderer.dispose();
  });
});

describe('a mark that comes or goes', () => {
  it('the hover halo of a 1 000-knot spline (drawn under 999 knot discs) redraws its own place, not the canvas', () => {
    const w = 960;
    const h = 540;
    const wide: View = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, w, h, 1);
    const gl = webgl2(makeCanvas(w, h));
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    const long = makeSpline(Array.from({ length: 1000 }, (_, i): P => [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)]));
    const base = initialState({ spline: long, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    renderer.draw(fillDisplayList(list, base, wide), wide);
    const marks = list.markCount;
    const sizes: string[] = [];
    for (const hover of [handleId(0, 'p'), null, handleId(700, 'p'), null] as const) {
      renderer.draw(fillDisplayList(list, { ...base, hover }, wide), wide);
      expect(list.markCount).toBe(hover ? marks + 1 : marks);
      sizes.push(`${hover ?? 'none'}: ${counts.drawnPixels} px`);
      // the halo is 20 px in radius: its box, the padding and the rounding, nowhere near the canvas
      expect(counts.drawnPixels, sizes.join('; ')).toBeGreaterThan(0);
      expect(counts.drawnPixels, sizes.join('; ')).toBeLessThanOrEqual(60 * 60);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });
});

describe('vertices per frame', () => {
  it('a 1 000-segment curve runs its strip once: the paint pass covers the box instead of running ~70 000 vertices again', () => {
    const w = 960;
    const h = 540;
    const wide: View = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, w, h, 1);
    const gl = webgl2(makeCanvas(w, h));
    const draws: number[] = [];
    const drawArrays = gl.drawArrays.bind(gl);
    gl.drawArrays = (mode, first, count) => {
      draws.push(count);
      drawArrays(mode, first, count);
    };
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS);
    const list = createDisplayList();
    const long = makeSpline(Array.from({ length: 1000 }, (_, i): P => [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)]));
    const state = initialState({ spline: long, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    const curveOnly = fillDisplayList(list, state, wide);
    curveOnly.markCount = 0;
    renderer.draw(curveOnly, wide);
    const strip = Math.max(...draws);
    expect(strip).toBeGreaterThan(999 * 10);
    expect(
      draws.filter((c) => c === strip),
      `draw calls' vertices: ${draws.join(', ')}`,
    ).toHaveLength(1);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });

  it("a curve painted through its box clears no stencil (only the strips' paint uses it)", () => {
    const w = 960;
    const h = 540;
    const wide: View = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, w, h, 1);
    const gl = webgl2(makeCanvas(w, h));
    let stencilClears = 0;
    let stencilTests = 0;
    const clear = gl.clear.bind(gl);
    gl.clear = (mask) => {
      if (mask & gl.STENCIL_BUFFER_BIT) stencilClears++;
      clear(mask);
    };
    const enable = gl.enable.bind(gl);
    gl.enable = (cap) => {
      if (cap === gl.STENCIL_TEST) stencilTests++;
      enable(cap);
    };
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS);
    const list = createDisplayList();
    // 1 000 segments: the box paint (the test above); a 5-segment spline: the strips'.
    const long = makeSpline(Array.from({ length: 1000 }, (_, i): P => [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)]));
    const short = makeSpline(Array.from({ length: 6 }, (_, i): P => [-2 + (4 * i) / 5, 0.5 * Math.sin(i * 0.9)]));
    const drawOf = (spline: Spline) => {
      const l = fillDisplayList(list, initialState({ spline, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE }), wide);
      l.markCount = 0;
      stencilClears = 0;
      stencilTests = 0;
      renderer.draw(l, wide);
      return { stencilClears, stencilTests };
    };
    expect(drawOf(long), 'the box paint').toEqual({ stencilClears: 0, stencilTests: 0 });
    expect(drawOf(short), "the strips' paint").toEqual({ stencilClears: 1, stencilTests: 1 });
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });
});
