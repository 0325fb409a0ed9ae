/**
 * A long list's first picture split across frames (render/gl/renderer.ts `marksPerFrame`): the
 * grid and the curve's first slice of segments, the curve's other slices (the coverage mask kept
 * across frames, coverageMask.ts), then the marks MARKS_PER_FRAME a frame, each frame within the
 * budget of MARKS_PER_FRAME marks' vertices and the last picture equal to one whole draw — also
 * when the scene changes (Play, a hover halo, a knot drag) while slices of the curve or marks are
 * still to come. Each "frame" here is what the stage does: one draw of the current list, and
 * another while the renderer says work is pending. Vertices are counted by wrapping the context's
 * drawArrays from outside; pixels are compared by the count that differ.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { fitView } from '../../src/math/space';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import type { HandleId } from '../../src/model/canvas/handleId';
import { handleId } from '../../src/model/canvas/handles';
import { createDisplayList, type DisplayList, fillDisplayList, MARK_FLOATS } from '../../src/model/display/display';
import type { Spline } from '../../src/model/spline/spline';
import { withKnotMoved } from '../../src/model/spline/splineEdit';
import { initialState } from '../../src/model/state/store';
import { MARK_VERTICES } from '../../src/render/gl/marksRenderer';
import { createGlRenderer, DEFAULT_CURVE_SEGMENTS, MARKS_PER_FRAME } from '../../src/render/gl/renderer';
import type { Renderer } from '../../src/render/renderer';
import { makeCanvas, readAll, webgl2 } from './glHelpers';
import { makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];
const W = 480;
const H = 320;
const view = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, W, H, 1);
/** The bench's imported file: 1 000 manual knots on a wave, every tangent (1, 0). */
const KNOTS = 1000;
const wave: Spline = makeSpline(
  Array.from({ length: KNOTS }, (_, i): P => [-2 + (4 * i) / (KNOTS - 1), 0.5 * Math.sin(i * 0.9)]),
  { kind: 'manual' },
  false,
  Array.from({ length: KNOTS }, (): [P, P] => [
    [1, 0],
    [1, 0],
  ]),
);
const base = initialState({ spline: wave, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });

/** Pixels (RGBA) with any channel differing by more than 1 (out of 255). */
const differingPixels = (a: Uint8Array, b: Uint8Array): number => {
  let d = 0;
  for (let i = 0; i < a.length; i += 4) {
    let off = false;
    for (let k = 0; k < 4; k++) if (Math.abs((a[i + k] ?? 0) - (b[i + k] ?? 0)) > 1) off = true;
    if (off) d++;
  }
  return d;
};
/** The vertices a split frame may queue: MARKS_PER_FRAME marks' (the app's budget, app/stage.ts). */
const FRAME_VERTICES = MARKS_PER_FRAME * MARK_VERTICES;

/** Count the vertices every drawArrays of `gl` queues (an own property over the prototype's). */
function countVertices(gl: WebGL2RenderingContext): { take(): number } {
  const draw = gl.drawArrays.bind(gl);
  let vertices = 0;
  gl.drawArrays = (mode: GLenum, first: GLint, count: GLsizei) => {
    vertices += count;
    draw(mode, first, count);
  };
  return {
    take() {
      const v = vertices;
      vertices = 0;
      return v;
    },
  };
}

/** The canvas after a renderer that never splits draws `list` once (the reference). */
function wholeDraw(gl: WebGL2RenderingContext, list: DisplayList): Uint8Array {
  const whole = createGlRenderer(gl);
  whole.draw(list, view);
  expect(whole.pending?.() ?? false).toBe(false);
  const pixels = readAll(gl);
  whole.dispose();
  return pixels;
}

/** Draw `list` again while `r` has work left (the stage's next frames); the vertices of each. */
function finish(r: Renderer, list: DisplayList, view0 = view, count?: { take(): number }): number[] {
  const perFrame: number[] = [];
  for (let i = 0; i < 100 && r.pending?.(); i++) {
    r.draw(list, view0);
    if (count) perFrame.push(count.take());
  }
  expect(r.pending?.()).toBe(false);
  return perFrame;
}

describe('a long list first drawn over several frames', () => {
  it('1 000 knots: the curve in slices, then the marks MARKS_PER_FRAME a frame, each frame within the budget, the last equal to one whole draw', () => {
    const gl = webgl2(makeCanvas(W, H));
    const list = fillDisplayList(createDisplayList(), base, view);
    const marks = list.markCount;
    expect(marks).toBeGreaterThan(2 * MARKS_PER_FRAME);
    const reference = wholeDraw(gl, list);
    const count = countVertices(gl);
    const whole = createGlRenderer(gl);
    whole.draw(list, view);
    const wholeVertices = count.take();
    whole.dispose();

    // The curve alone queues several frames' budget: the case this split is for.
    expect(wholeVertices - marks * MARK_VERTICES).toBeGreaterThan(4 * FRAME_VERTICES);

    const r = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    r.draw(list, view);
    const first = count.take();
    expect(r.pending?.(), 'the first draw leaves the rest for later frames').toBe(true);
    // The first frame queues the grid and the curve's first slice, within the budget.
    expect(first, 'vertices of the first frame').toBeLessThanOrEqual(FRAME_VERTICES);
    const later = finish(r, list, view, count);
    // The curve's other slices, then the marks' frames.
    expect(later.length).toBeGreaterThan(Math.ceil(marks / MARKS_PER_FRAME) + 3);
    for (const v of later) expect(v, 'vertices of a later frame').toBeLessThanOrEqual(FRAME_VERTICES);
    // Every vertex of one whole draw queued once; each slice after the first adds its paint's triangle.
    const sum = later.reduce((a, b) => a + b, 0) + first;
    expect(sum).toBeGreaterThanOrEqual(wholeVertices);
    expect(sum).toBeLessThanOrEqual(wholeVertices + 3 * later.length);
    const last = readAll(gl);
    expect(differingPixels(last, reference), 'pixels differing from one whole draw').toBe(0);
    // Drawn whole now: the same list again draws nothing, and a redraw of the same marks is not split.
    r.draw(list, view);
    expect(count.take()).toBe(0);
    expect(r.pending?.()).toBe(false);
    r.dispose();

    // Settled after its first frame (drawNow, Save PNG): the whole picture at once.
    const settled = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    settled.draw(list, view);
    expect(settled.pending?.()).toBe(true);
    settled.settle?.();
    expect(settled.pending?.()).toBe(false);
    expect(differingPixels(readAll(gl), reference), 'pixels differing after settle').toBe(0);
    settled.dispose();
  });

  it('a self-crossing 1 000-knot curve, and knot drags between its slices: where slices cross, the last picture equals one whole draw', () => {
    // A Lissajous figure: segments of the first slice are crossed by later ones, so anti-aliased
    // fringes of different slices meet. No marks (the knot discs would cover the fringes).
    const dt = (2 * Math.PI) / (KNOTS - 1);
    const at = (i: number): P => [2 * Math.sin(7 * i * dt), 1.2 * Math.sin(6 * i * dt)];
    // Tangents 8 × the figure's: each segment bulges, so it needs more samples (more slices).
    const tangent = (i: number): P => [112 * dt * Math.cos(7 * i * dt), 57.6 * dt * Math.cos(6 * i * dt)];
    let figure = makeSpline(
      Array.from({ length: KNOTS }, (_, i) => at(i)),
      { kind: 'manual' },
      false,
      Array.from({ length: KNOTS }, (_, i): [P, P] => [tangent(i), tangent(i)]),
    );
    const bare = (spline: Spline): DisplayList => {
      const l = fillDisplayList(createDisplayList(), { ...base, scene: { ...base.scene, spline } }, view);
      l.markCount = 0;
      return l;
    };
    const gl = webgl2(makeCanvas(W, H));
    const count = countVertices(gl);
    const r = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    r.draw(bare(figure), view);
    expect(count.take(), 'vertices of the first frame').toBeLessThanOrEqual(FRAME_VERTICES);
    const later = finish(r, bare(figure), view, count);
    expect(later.length, 'frames after the first: the curve came in three slices or more').toBeGreaterThan(1);
    expect(differingPixels(readAll(gl), wholeDraw(gl, bare(figure))), 'pixels differing from one whole draw').toBe(0);
    r.dispose();

    // Again, a knot of the first slice and then one of the last dragged while slices are to come.
    const again = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    again.draw(bare(figure), view);
    for (const k of [30, 980]) {
      expect(again.pending?.(), 'a drag while slices of the curve are still to come').toBe(true);
      const p = figure.knots[k]?.p ?? [0, 0];
      figure = withKnotMoved(figure, k, [p[0] + 0.1, p[1] - 0.15]);
      again.draw(bare(figure), view);
    }
    finish(again, bare(figure), view);
    expect(differingPixels(readAll(gl), wholeDraw(gl, bare(figure))), 'pixels differing after the drags').toBe(0);
    again.dispose();
  });

  it.each([
    ['slices of the curve', false],
    ['marks', true],
  ])(
    'Play, a hover halo and a knot drag while %s are still to come end equal to one whole draw',
    (_what, marksPhase) => {
      const gl = webgl2(makeCanvas(W, H));
      const list = createDisplayList();
      let spline = wave;
      let hover: HandleId | null = null;
      let u = 0.5;
      const state = () => ({ ...base, scene: { ...base.scene, spline, u }, hover });
      // How many frames the curve's slices take (a first pass, vertices counted): all but the marks' last ones.
      const count = countVertices(gl);
      const scout = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
      scout.draw(fillDisplayList(list, state(), view), view);
      const curveFrames = 1 + finish(scout, list, view, count).length - Math.ceil(list.markCount / MARKS_PER_FRAME);
      scout.dispose();
      expect(curveFrames, 'frames of the curve').toBeGreaterThan(4);

      const r = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
      r.draw(fillDisplayList(list, state(), view), view);
      // Four frames, each while curve slices are still to come (the first with the grid drawn, the
      // second to fifth slices) or each while marks are (3 003 marks, MARKS_PER_FRAME a frame: 0,
      // 1 000, 2 000 and 3 000 shown before them).
      if (marksPhase) for (let f = 1; f < curveFrames; f++) r.draw(list, view);
      const steps: (() => void)[] = [
        () => {
          u = 700.4; // p(u) moves far, among marks not drawn yet
        },
        () => {
          const p = spline.knots[20]?.p ?? [0, 0];
          spline = withKnotMoved(spline, 20, [p[0], p[1] - 0.2]); // a knot whose marks are shown
        },
        () => {
          const p = spline.knots[900]?.p ?? [0, 0];
          spline = withKnotMoved(spline, 900, [p[0], p[1] + 0.2]); // a knot whose marks are still to come
        },
        () => {
          hover = handleId(3, 'p'); // a halo among the marks shown: every mark after it one place on
        },
      ];
      // Where the halo goes in the list: among the 3 000 marks shown when it comes.
      const plain = fillDisplayList(createDisplayList(), state(), view);
      const halo = fillDisplayList(createDisplayList(), { ...state(), hover: handleId(3, 'p') }, view);
      let at = 0;
      const same = (m: number) =>
        plain.marks
          .subarray(m * MARK_FLOATS, (m + 1) * MARK_FLOATS)
          .every((v, k) => v === halo.marks[m * MARK_FLOATS + k]);
      while (at < plain.markCount && same(at)) at++;
      expect(at).toBeLessThan(3 * MARKS_PER_FRAME);
      for (const step of steps) {
        expect(r.pending?.(), 'a change while part of the picture is still to come').toBe(true);
        step();
        r.draw(fillDisplayList(list, state(), view), view);
      }
      finish(r, list);
      const sliced = readAll(gl);
      const whole = wholeDraw(gl, fillDisplayList(createDisplayList(), state(), view));
      expect(differingPixels(sliced, whole), 'pixels differing').toBe(0);
      r.dispose();
    },
  );
});
