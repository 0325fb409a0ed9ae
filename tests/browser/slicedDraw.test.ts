/**
 * A long list's first picture split across frames (render/gl/renderer.ts `marksPerFrame`): the
 * frame with the grid and curves, then the marks MARKS_PER_FRAME a frame, the last picture equal
 * to one whole draw — also when the scene changes (Play, a hover halo, a knot drag) while marks
 * are still to come. Each "frame" here is what the stage does: one draw of the current list, and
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

/** Bytes that differ by more than 1 (out of 255). */
const differing = (a: Uint8Array, b: Uint8Array): number => {
  let d = 0;
  for (let i = 0; i < a.length; i++) if (Math.abs((a[i] ?? 0) - (b[i] ?? 0)) > 1) d++;
  return d;
};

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
  it('1 000 knots: the marks come MARKS_PER_FRAME a frame after the curve, and the last frame equals one whole draw', () => {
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

    const r = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    r.draw(list, view);
    const first = count.take();
    expect(r.pending?.(), 'the first draw leaves marks for later frames').toBe(true);
    // The first frame queues the grid and curves, none of the marks.
    expect(first).toBeLessThanOrEqual(wholeVertices - marks * MARK_VERTICES);
    const later = finish(r, list, view, count);
    expect(later.length).toBe(Math.ceil(marks / MARKS_PER_FRAME));
    for (const v of later) expect(v).toBeLessThanOrEqual(MARKS_PER_FRAME * MARK_VERTICES);
    expect(later.reduce((a, b) => a + b, 0) + first).toBe(wholeVertices);
    expect(differing(readAll(gl), reference), 'bytes differing from one whole draw').toBe(0);
    // Drawn whole now: the same list again draws nothing, and a redraw of the same marks is not split.
    r.draw(list, view);
    expect(count.take()).toBe(0);
    expect(r.pending?.()).toBe(false);
    r.dispose();
  });

  it('Play, a hover halo and a knot drag while marks are still to come end equal to one whole draw', () => {
    const gl = webgl2(makeCanvas(W, H));
    const list = createDisplayList();
    let spline = wave;
    let hover: HandleId | null = null;
    let u = 0.5;
    const state = () => ({ ...base, scene: { ...base.scene, spline, u }, hover });
    const r = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    r.draw(fillDisplayList(list, state(), view), view);
    // Four frames, each while marks are still to come (3 003 marks, MARKS_PER_FRAME a frame: 0,
    // 1 000, 2 000 and 3 000 shown before them).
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
      expect(r.pending?.(), 'a change while marks are still to come').toBe(true);
      step();
      r.draw(fillDisplayList(list, state(), view), view);
    }
    finish(r, list);
    const sliced = readAll(gl);
    expect(
      differing(sliced, wholeDraw(gl, fillDisplayList(createDisplayList(), state(), view))),
      'bytes differing',
    ).toBe(0);
    r.dispose();
  });
});
