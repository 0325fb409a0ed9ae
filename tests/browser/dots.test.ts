/**
 * The equal-t and equal-distance dots on the GPU and in Canvas 2D (docs/derivatives.md): the GPU
 * evaluates the curve at the parameter values of one uniform array, so the pixels at the
 * equal-distance dots' places — computed here by the CPU maths — are the equal-distance colour,
 * and the equal-t dots' places the equal-t colour; transform feedback captures the points the
 * vertex shader computed; Canvas 2D draws the same; the uniform array is written only when the
 * curve or N changes. readPixels is bottom-up; everything here is compared top-down.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../src/math/hermite';
import { fitView, type View, worldToClipParams, worldToCss } from '../../src/math/space';
import { dotParameters } from '../../src/model/derivatives/dots';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../src/model/display/display';
import { DOT_COLOR_S, DOT_COLOR_T } from '../../src/model/display/dotsDisplay';
import { segments } from '../../src/model/spline/spline';
import type { AppState } from '../../src/model/state/intents';
import { lectureScene, WORLD_FRAME } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { createDotsRenderer } from '../../src/render/gl/dotsRenderer';
import { captureFeedback } from '../../src/render/gl/feedback';
import { createGlRenderer, type GlDrawObserver } from '../../src/render/gl/renderer';
import { createSegmentBuffer } from '../../src/render/gl/segmentBuffer';
import { makeCanvas, webgl2 } from './glHelpers';
import { farPixels } from './renderHelpers';
import { makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const W = 480;
const H = 320;
const view: View = fitView(WORLD_FRAME, W, H, 1);

/** Slow at both ends, fast in the middle: equal t and equal distance fall far apart. */
const eased: Geometry = { p0: [-1.7, -0.8], p1: [1.6, 0.6], dp0: [0.3, 0.6], dp1: [0.3, 0.6] };

/** A list of `state` with the dots on (count N) and no marks (the handles would cover dots). */
function dotsList(state: AppState, count: number): DisplayList {
  const list = fillDisplayList(createDisplayList(), { ...state, dots: { on: true, count } }, view);
  list.markCount = 0;
  return list;
}
const lecture = (g: Geometry) => initialState(lectureScene(g, 0.5, 'hermite'));

type Kind = 'gl' | '2d';
/** Draw `list` with one renderer on a fresh W×H canvas; RGBA rows top-down. */
function render(kind: Kind, list: DisplayList, observer: GlDrawObserver | null = null): Uint8ClampedArray {
  const canvas = makeCanvas(W, H);
  if (kind === 'gl') {
    const gl = webgl2(canvas);
    const r = createGlRenderer(gl, undefined, observer);
    r.draw(list, view);
    const bottomUp = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
    r.dispose();
    const out = new Uint8ClampedArray(W * H * 4);
    for (let j = 0; j < H; j++) out.set(bottomUp.subarray((H - 1 - j) * W * 4, (H - j) * W * 4), j * W * 4);
    return out;
  }
  const ctx = canvas.getContext('2d', { alpha: false });
  if (!ctx) throw new Error('no Canvas 2D');
  const r = createCanvas2dRenderer(ctx);
  r.draw(list, view);
  const px = ctx.getImageData(0, 0, W, H).data;
  r.dispose();
  return px;
}

/** The dots' centres in CSS px (= device px, dpr 1), top-down, from the CPU maths (not the renderers'). */
function cpuCentres(segs: readonly Geometry[], us: Float64Array): [number, number][] {
  return Array.from(us, (u) => {
    const i = Math.max(0, Math.min(segs.length - 1, Math.floor(u)));
    const g = segs[i];
    if (!g) throw new Error('no segment');
    const p = curvePoint(g, u - i, HERMITE_MATRIX);
    const [x, y] = worldToCss(view, [p[0], p[1]]);
    return [x, y];
  });
}

const pixel = (px: Uint8ClampedArray, x: number, y: number) => {
  const o = (Math.round(y - 0.5) * W + Math.round(x - 0.5)) * 4;
  return [px[o] ?? 0, px[o + 1] ?? 0, px[o + 2] ?? 0];
};
const near = (rgb: number[], c: readonly number[], tol = 24) =>
  rgb.every((v, i) => Math.abs(v - Math.round((c[i] ?? 0) * 255)) <= tol);

/** Check both sets' colours at their CPU centres; equal-t dots hidden under an equal-distance one are skipped. */
function expectDotsAt(px: Uint8ClampedArray, segs: readonly Geometry[], count: number, what: string) {
  const d = dotParameters(segs, HERMITE_MATRIX, count);
  const s = cpuCentres(segs, d.equalS);
  const t = cpuCentres(segs, d.equalT);
  for (const [k, [x, y]] of s.entries())
    expect(
      near(pixel(px, x, y), DOT_COLOR_S),
      `${what}: equal-distance dot ${k} at (${x}, ${y}): ${pixel(px, x, y)}`,
    ).toBe(true);
  let seen = 0;
  for (const [k, [x, y]] of t.entries()) {
    // (an equal-distance dot covers 4.5 px around its centre, its fringe 5)
    if (s.some(([sx, sy]) => Math.hypot(sx - x, sy - y) < 6)) continue;
    seen++;
    expect(near(pixel(px, x, y), DOT_COLOR_T), `${what}: equal-t dot ${k} at (${x}, ${y}): ${pixel(px, x, y)}`).toBe(
      true,
    );
  }
  // the case is one where equal-t dots stand apart from the equal-distance ones (some coincide)
  if (count > 2) expect(seen).toBeGreaterThanOrEqual(3);
}

describe('the dots, drawn by the GPU from a uniform array of parameter values', () => {
  for (const kind of ['gl', '2d'] as const) {
    it(`${kind}: the equal-distance colour at every equal-distance dot the maths places, the equal-t colour at the equal-t ones`, () => {
      for (const count of [2, 9, 16]) {
        const px = render(kind, dotsList(lecture(eased), count));
        expectDotsAt(px, [eased], count, `${kind}, N = ${count}`);
      }
    });

    it(`${kind}: over every segment of a spline, on u`, () => {
      const spline = makeSpline([
        [-1.8, -0.8],
        [-0.6, 0.9],
        [0.2, -0.3],
        [1.7, 0.8],
      ]);
      const state: AppState = { ...initialState(lectureScene(eased, 0.5, 'hermite')) };
      const s: AppState = { ...state, scene: { ...state.scene, spline, u: 1.5 } };
      const px = render(kind, dotsList(s, 24));
      const d = dotParameters(segments(spline), HERMITE_MATRIX, 24);
      for (const [k, [x, y]] of cpuCentres(segments(spline), d.equalS).entries())
        expect(near(pixel(px, x, y), DOT_COLOR_S), `${kind}: spline dot ${k}: ${pixel(px, x, y)}`).toBe(true);
    });
  }

  it('GL and Canvas 2D agree up to anti-aliasing, in projector mode too', () => {
    for (const projector of [false, true]) {
      const list = dotsList({ ...lecture(eased), projector }, 20);
      const a = render('gl', list);
      const b = render('2d', list);
      const far = farPixels(a, b);
      expect(far, `projector ${projector}`).toBeLessThan(W * H * 0.002);
    }
  });

  it('transform feedback: the vertex shader puts each dot where the CPU maths does (float32)', () => {
    const canvas = makeCanvas(W, H);
    const gl = webgl2(canvas);
    const dots = createDotsRenderer(gl);
    const buffer = createSegmentBuffer(gl);
    const spline = makeSpline([
      [-1.8, -0.8],
      [-0.6, 0.9],
      [0.2, -0.3],
      [1.7, 0.8],
    ]);
    const base = initialState(lectureScene(eased, 0.5, 'hermite'));
    const list = dotsList({ ...base, scene: { ...base.scene, spline } }, 33);
    const segs = segments(spline);
    gl.activeTexture(gl.TEXTURE1);
    buffer.sync(segs);
    gl.activeTexture(gl.TEXTURE0);
    const m = worldToClipParams(view, new Float32Array(4));
    const count = dots.bindPoints(list, view, m, buffer.texture);
    expect(count).toBe(6 * 2 * 33);
    const out = captureFeedback(gl, count, 2);
    gl.bindVertexArray(null);
    if (!out) throw new Error('no transform feedback');
    const d = dotParameters(segs, HERMITE_MATRIX, 33);
    const all = [...d.equalT, ...d.equalS];
    all.forEach((u, k) => {
      const i = Math.max(0, Math.min(segs.length - 1, Math.floor(u)));
      const g = segs[i];
      if (!g) throw new Error('no segment');
      const p = curvePoint(g, u - i, HERMITE_MATRIX);
      for (let v = 0; v < 6; v++) {
        expect(Math.abs((out[2 * (6 * k + v)] ?? 0) - p[0]), `dot ${k} x`).toBeLessThan(2e-5 * 4);
        expect(Math.abs((out[2 * (6 * k + v) + 1] ?? 0) - p[1]), `dot ${k} y`).toBeLessThan(2e-5 * 4);
      }
    });
    dots.dispose();
    buffer.dispose();
  });

  it('writes the uniform array only when the curve or N changes, and draws the frame whole then', () => {
    const canvas = makeCanvas(W, H);
    const gl = webgl2(canvas);
    let dotBytes = 0;
    let pixels = 0;
    const r = createGlRenderer(gl, undefined, {
      uploaded(kind, bytes) {
        if (kind === 'dots') dotBytes += bytes;
      },
      drawn(p) {
        pixels = p;
      },
    });
    const state = { ...lecture(eased), dots: { on: true, count: 12 } };
    const list = createDisplayList();
    const draw = (s: AppState) => {
      dotBytes = 0;
      r.draw(fillDisplayList(list, s, view), view);
      return dotBytes;
    };
    expect(draw(state)).toBe(2 * 64 * 4);
    // t moves (Play): the same parameter values, nothing written, a partial redraw
    expect(draw({ ...state, scene: { ...state.scene, u: 0.7 } })).toBe(0);
    expect(pixels).toBeLessThan(W * H);
    // N changes: written once, the whole frame drawn
    const more = { ...state, scene: { ...state.scene, u: 0.7 }, dots: { on: true, count: 13 } };
    expect(draw(more)).toBe(2 * 64 * 4);
    expect(pixels).toBe(W * H);
    expect(draw({ ...more, scene: { ...more.scene, u: 0.8 } })).toBe(0);
    // the curve changes: written again
    const moved = lectureScene({ ...eased, dp0: [0.5, 0.2] }, 0.8, 'hermite');
    expect(draw({ ...more, scene: moved })).toBe(2 * 64 * 4);
    // off: nothing to write, and the frame drawn whole (the old dots go)
    expect(draw({ ...more, scene: moved, dots: { on: false, count: 13 } })).toBe(0);
    expect(pixels).toBe(W * H);
    r.dispose();
  });
});
