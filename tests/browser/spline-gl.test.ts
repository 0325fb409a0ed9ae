/**
 * The whole spline on the GPU: one draw per curve pass. Transform-feedback parity for every
 * segment, partial redraws of what changed, context loss, a
 * 1000-knot spline and thousands of marks (the joins are in spline-joins.test.ts; what each frame
 * uploads is in tests/perf/render/gl/renderer.browser.test.ts). Pixels are read bottom-up (readPixels).
 */

import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, curveTangent, HERMITE_MATRIX } from '../../src/math/hermite';
import { fitView, type View, worldToDeviceBottomUp } from '../../src/math/space';
import type { TangentRule } from '../../src/math/splineRules';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import type { HandleId } from '../../src/model/canvas/handleId';
import { handleId } from '../../src/model/canvas/handles';
import { createDisplayList, fillDisplayList, MARK_FLOATS, MAX_MARKS } from '../../src/model/display/display';
import { MAX_KNOTS, type Spline, segments } from '../../src/model/spline/spline';
import { withKnotMoved } from '../../src/model/spline/splineEdit';
import { initialState } from '../../src/model/state/store';
import { rendererName } from '../../src/render/gl/context';
import { CAPTURE_STRIDE, captureCurve } from '../../src/render/gl/curveCapture';
import { type CurveDrawParams, createCurveRenderer } from '../../src/render/gl/curveRenderer';
import { UNIFORM_MARKS } from '../../src/render/gl/marksRenderer';
import { createGlRenderer, DEFAULT_CURVE_SEGMENTS } from '../../src/render/gl/renderer';
import { SEGMENT_BYTES } from '../../src/render/gl/segmentBuffer';
import { drawCounters, makeCanvas, nextEvent, readAll, seededRandom, webgl2 } from './glHelpers';
import { makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];

function randomSpline(rand: () => number): Spline {
  const n = 3 + Math.floor(rand() * 10);
  const points: P[] = Array.from({ length: n }, () => [rand() * 3 - 1.5, rand() * 2 - 1]);
  const rules: TangentRule[] = [
    { kind: 'catmull-rom', alpha: 0 },
    { kind: 'catmull-rom', alpha: 0.5 },
    { kind: 'cardinal', tension: 0.3 },
    { kind: 'kb', tension: 0.2, bias: -0.3, continuity: 0.5 },
    { kind: 'natural' },
    { kind: 'manual' },
  ];
  const rule = rules[Math.floor(rand() * rules.length)] ?? { kind: 'manual' };
  const r = (): P => [rand() * 6 - 3, rand() * 6 - 3];
  return makeSpline(
    points,
    rule,
    rand() < 0.4,
    points.map(() => [r(), r()]),
  );
}

describe('GPU parity for every segment (transform feedback)', () => {
  it('p(t), p′(t) of all segments of 20 random splines × 64 t equal the CPU maths within 1e-5', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCurveRenderer(gl, 63); // up to 32 segments: 64 samples each, t = k/63
    const worldToClip = new Float32Array([0.4, 0.4, 0, 0]);
    const rand = seededRandom(1000);
    const p: P = [0, 0];
    const dp: P = [0, 0];
    let maxP = 0;
    let maxD = 0;
    let compared = 0;
    let segs = 0;
    for (let s = 0; s < 20; s++) {
      const all = segments(randomSpline(rand));
      const params: CurveDrawParams = {
        segments: all,
        basis: HERMITE_MATRIX,
        worldToClip,
        widthPx: 4,
        color: [0, 0, 0, 1],
      };
      const samples = renderer.samplesFor(all.length);
      expect(samples).toBe(63);
      const perInstance = 2 * (samples + 3);
      const out = captureCurve(gl, renderer, params);
      expect(out.length).toBe(all.length * perInstance * CAPTURE_STRIDE);
      all.forEach((g, i) => {
        for (let v = 0; v < perInstance; v++) {
          const t = Math.min(samples, Math.max(0, (v >> 1) - 1)) / samples; // first/last pairs: caps
          curvePoint(g, t, HERMITE_MATRIX, p);
          curveTangent(g, t, HERMITE_MATRIX, dp);
          const o = (i * perInstance + v) * CAPTURE_STRIDE;
          maxP = Math.max(maxP, Math.abs((out[o] ?? Number.NaN) - p[0]), Math.abs((out[o + 1] ?? Number.NaN) - p[1]));
          maxD = Math.max(
            maxD,
            Math.abs((out[o + 2] ?? Number.NaN) - dp[0]),
            Math.abs((out[o + 3] ?? Number.NaN) - dp[1]),
          );
          compared++;
        }
        segs++;
      });
    }
    console.info(
      `spline parity: ${segs} segments, ${compared} vertices, max |Δp| = ${maxP.toExponential(2)}, max |Δp′| = ${maxD.toExponential(2)}`,
    );
    expect(segs).toBeGreaterThan(100);
    expect(maxP).toBeLessThan(1e-5);
    expect(maxD).toBeLessThan(1e-5);
    renderer.dispose();
  });
});

const W = 320;
const H = 240;
const view: View = fitView({ xMin: -2, xMax: 2, yMin: -1.5, yMax: 1.5 }, W, H, 1);

/** A 101-knot (100-segment) open Catmull-Rom spline. */
const wave = makeSpline(Array.from({ length: 101 }, (_, i): P => [-1.8 + (3.6 * i) / 100, 0.6 * Math.sin(i * 0.7)]));

describe('partial redraws (damage.ts): only the pixels that changed', () => {
  /** Bytes of `a` that differ from `b` by more than 1 (out of 255). */
  const differing = (a: Uint8Array, b: Uint8Array): number => {
    let d = 0;
    for (let i = 0; i < a.length; i++) if (Math.abs((a[i] ?? 0) - (b[i] ?? 0)) > 1) d++;
    return d;
  };
  /** The canvas after a fresh renderer draws `list` whole (the reference for a partial frame). */
  const fullDraw = (gl: WebGL2RenderingContext, list: ReturnType<typeof createDisplayList>): Uint8Array => {
    const fresh = createGlRenderer(gl);
    fresh.draw(list, view);
    const pixels = readAll(gl);
    fresh.dispose();
    return pixels;
  };

  it('Play, a knot drag, a drag into a far segment and the marks moving redraw a rectangle that matches a whole frame pixel for pixel', async () => {
    const gl = webgl2(makeCanvas(W, H));
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    const base = initialState({ spline: wave, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    let spline = wave;
    let hover: HandleId | null = null;
    const at = (u: number) => ({ ...base, scene: { ...base.scene, spline, u }, hover });
    renderer.draw(fillDisplayList(list, at(0.5), view), view); // first frame: whole
    expect(counts.drawnPixels).toBe(W * H);
    const frames: [string, () => void][] = [
      // Play: u moves within a segment, then into another (whose knots' handles are coloured)
      ...[0.52, 0.56, 3.2, 3.25].map((u): [string, () => void] => [
        `u = ${u}`,
        () => renderer.draw(fillDisplayList(list, at(u), view), view),
      ]),
      // a knot drag under Catmull-Rom (a pointer's steps, ~2 px): four segments and the knot's marks move
      ...[1, 2, 3].map((i): [string, () => void] => [
        `knot 50 drag ${i}`,
        () => {
          const p = spline.knots[50]?.p ?? [0, 0];
          spline = withKnotMoved(spline, 50, [p[0] + 0.02 * (i % 2 ? 1 : -1), p[1] + 0.01]);
          renderer.draw(fillDisplayList(list, at(3.25), view), view);
        },
      ]),
      // a drag of a knot at the far end, away from u's segment
      [
        'knot 98 drag',
        () => {
          const p = spline.knots[98]?.p ?? [0, 0];
          spline = withKnotMoved(spline, 98, [p[0] - 0.01, p[1] + 0.02]);
          renderer.draw(fillDisplayList(list, at(3.25), view), view);
        },
      ],
      // a hover halo comes and goes: one mark more or fewer, drawn under the 100 other knots' discs
      // (the marks after it move up or down one place in the list, their pixels do not)
      ...(
        [
          ['hover knot 3', handleId(3, 'p')],
          ['hover knot 60', handleId(60, 'p')],
          ['hover gone', null],
        ] as const
      ).map(([name, id]): [string, () => void] => [
        name,
        () => {
          hover = id;
          renderer.draw(fillDisplayList(list, at(3.25), view), view);
        },
      ]),
      // the halo comes while a knot moves (both in one frame), then goes while another moves
      ...[
        [handleId(4, 'p'), 6],
        [null, 8],
      ].map(([id, k]): [string, () => void] => [
        `hover ${id} with knot ${k} moving`,
        () => {
          hover = id as HandleId | null;
          const knot = Number(k);
          const p = spline.knots[knot]?.p ?? [0, 0];
          spline = withKnotMoved(spline, knot, [p[0] + 0.01, p[1] - 0.02]);
          renderer.draw(fillDisplayList(list, at(3.25), view), view);
        },
      ]),
    ];
    let partial = 0;
    for (const [name, draw] of frames) {
      const before = counts.partialFrames;
      draw();
      const drawnPx = counts.drawnPixels;
      const wasPartial = counts.partialFrames > before;
      // a real frame boundary: the canvas is composited and must keep its pixels
      await new Promise((r) => requestAnimationFrame(r));
      const kept = readAll(gl);
      expect(differing(kept, fullDraw(gl, list)), `${name}: bytes that differ from a whole frame`).toBe(0);
      if (wasPartial) {
        partial++;
        expect(drawnPx, `${name}: a partial frame redraws less than half the canvas`).toBeLessThanOrEqual(0.5 * W * H);
        expect(drawnPx).toBeGreaterThan(0);
      }
    }
    expect(partial, 'Play and a local drag are partial frames').toBe(frames.length);
    // The same list again: nothing changed, nothing drawn.
    renderer.draw(list, view);
    expect(counts.drawnPixels).toBe(0);
    // A zoom (another view) draws everything.
    const zoomed: View = { ...view, cssPerUnit: view.cssPerUnit * 1.1 };
    renderer.draw(fillDisplayList(list, at(3.25), zoomed), zoomed);
    expect(counts.drawnPixels).toBe(W * H);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });
});

describe('context loss', () => {
  it('a renderer built on the restored context re-uploads every segment and draws the same pixels', async () => {
    const canvas = makeCanvas(W, H);
    const gl = webgl2(canvas);
    const lose = gl.getExtension('WEBGL_lose_context');
    if (!lose) throw new Error('WEBGL_lose_context is missing');
    canvas.addEventListener('webglcontextlost', (e) => e.preventDefault()); // allow the restore
    const list = fillDisplayList(
      createDisplayList(),
      initialState({ spline: wave, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE }),
      view,
    );
    const first = createGlRenderer(gl);
    first.draw(list, view);
    const before = readAll(gl);
    const lost = nextEvent(canvas, 'webglcontextlost');
    lose.loseContext();
    await lost;
    // restoreContext() fails if called before the lost event has finished dispatching
    await new Promise((r) => setTimeout(r, 0));
    const restored = nextEvent(canvas, 'webglcontextrestored');
    lose.restoreContext();
    await restored;
    const counts = drawCounters();
    const second = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts); // the stage does this on webglcontextrestored
    second.draw(list, view);
    expect(counts.curveBytes).toBe(100 * SEGMENT_BYTES);
    const after = readAll(gl);
    let differ = 0;
    for (let i = 0; i < before.length; i++) if (before[i] !== after[i]) differ++;
    expect(differ).toBe(0);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    second.dispose();
  });
});

describe('large splines', () => {
  it(`a ${MAX_KNOTS}-knot spline draws in one draw a pass without error on SwiftShader`, () => {
    const gl = webgl2(makeCanvas(480, 320));
    expect(rendererName(gl)).toMatch(/SwiftShader/i);
    const big = fitView({ xMin: -1.6, xMax: 1.6, yMin: -1.1, yMax: 1.1 }, 480, 320, 1);
    const spiral = makeSpline(
      Array.from({ length: MAX_KNOTS }, (_, i): P => {
        const a = i * 0.045;
        const r = 0.1 + (0.9 * i) / MAX_KNOTS;
        return [r * Math.cos(a), r * Math.sin(a)];
      }),
    );
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    // Grow from 3 knots to MAX_KNOTS on the same renderer: the segment texture grows.
    renderer.draw(
      fillDisplayList(
        list,
        initialState({
          spline: makeSpline([
            [-1, 0],
            [0, 0.5],
            [1, 0],
          ]),
          u: 0,
          mode: 'hermite',
          basis: HERMITE_CHOICE,
        }),
        big,
      ),
      big,
    );
    const state = initialState({ spline: spiral, u: 0, mode: 'hermite', basis: HERMITE_CHOICE });
    // The curve alone: every knot's disc (3 000 marks) would cover the pixels sampled below.
    const curveOnly = fillDisplayList(list, state, big);
    curveOnly.markCount = 0;
    renderer.draw(curveOnly, big);
    expect(counts.curveBytes).toBe((MAX_KNOTS - 1) * SEGMENT_BYTES);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    const px = readAll(gl);
    let inked = 0;
    let checked = 0;
    for (let i = 20; i < MAX_KNOTS; i += 20) {
      const knot = spiral.knots[i];
      if (!knot) continue;
      const [x, y] = worldToDeviceBottomUp(big, knot.p);
      checked++;
      if ((px[4 * (Math.floor(y) * 480 + Math.floor(x))] ?? 255) < 80) inked++;
    }
    expect(inked).toBe(checked);
    // Nothing is painted off the curve: every pixel that differs from the grid alone lies within
    // the stroke's half-width (and its 1 px fringe, and a pixel of rounding) of the CPU curve —
    // whichever way the paint pass covers the strokes (the strips again, or the box: coverageMask.ts).
    const gridOnly = fillDisplayList(createDisplayList(), state, big);
    gridOnly.markCount = 0;
    gridOnly.curveCount = 0;
    const fresh = createGlRenderer(gl);
    fresh.draw(gridOnly, big);
    const grid = readAll(gl);
    fresh.dispose();
    const near = new Uint8Array(480 * 320);
    const reach = (curveOnly.curves[0]?.widthCss ?? 5) / 2 + 2;
    const pt: [number, number] = [0, 0];
    for (const g of segments(spiral))
      for (let k = 0; k <= 32; k++) {
        curvePoint(g, k / 32, HERMITE_MATRIX, pt);
        const [cx, cy] = worldToDeviceBottomUp(big, pt);
        for (let y = Math.floor(cy - reach); y <= Math.ceil(cy + reach); y++)
          for (let x = Math.floor(cx - reach); x <= Math.ceil(cx + reach); x++)
            if (x >= 0 && x < 480 && y >= 0 && y < 320 && Math.hypot(x + 0.5 - cx, y + 0.5 - cy) <= reach)
              near[y * 480 + x] = 1;
      }
    let stray = 0;
    for (let i = 0; i < 480 * 320; i++) if (!near[i] && Math.abs((px[4 * i] ?? 0) - (grid[4 * i] ?? 0)) > 2) stray++;
    expect(stray, 'pixels painted away from the curve').toBe(0);
    // Draw time with the pixels read back (a forced sync), median of 10 frames, every segment changed.
    const ms: number[] = [];
    const one = new Uint8Array(4);
    for (let f = 0; f < 10; f++) {
      const s = initialState({
        spline: withKnotMoved(spiral, 500, [0.01 * f, 0]),
        u: 0,
        mode: 'hermite',
        basis: HERMITE_CHOICE,
      });
      const t0 = performance.now();
      renderer.draw(fillDisplayList(list, s, big), big);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      ms.push(performance.now() - t0);
    }
    ms.sort((a, b) => a - b);
    console.info(
      `${MAX_KNOTS - 1} segments, 480×320: median draw ${ms[5]?.toFixed(2)} ms (SwiftShader, incl. readPixels sync)`,
    );
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });

  for (const count of [13, UNIFORM_MARKS, UNIFORM_MARKS + 1, MAX_MARKS])
    it(`draws all ${count} marks (uniform array up to ${UNIFORM_MARKS}, data textures beyond; MAX_MARKS = ${MAX_MARKS})`, () => {
      const gl = webgl2(makeCanvas(W, H));
      const counts = drawCounters();
      const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
      const list = fillDisplayList(createDisplayList(), initialState(makeSceneFor(wave)), view);
      list.curveCount = 0;
      // A 60 × 52 lattice of small red discs (MAX_MARKS = 3064 fits), spread over the count.
      const cols = 60;
      const stride = Math.max(1, Math.floor(MAX_MARKS / count));
      const at = (m: number): P => {
        const q = m * stride;
        return [-1.9 + (3.8 * (q % cols)) / (cols - 1), -1.4 + (2.8 * Math.floor(q / cols)) / 52];
      };
      for (let m = 0; m < count; m++) {
        const [x, y] = at(m);
        list.marks.set([x, y, x, y, 0.9, 0.1, 0.1, 1, 1.5, 0, 0, 0], m * MARK_FLOATS);
      }
      list.markCount = count;
      renderer.draw(list, view);
      expect(gl.getError()).toBe(gl.NO_ERROR);
      const px = readAll(gl);
      let red = 0;
      for (let m = 0; m < count; m++) {
        const [x, y] = worldToDeviceBottomUp(view, at(m));
        const o = 4 * (Math.floor(y) * W + Math.floor(x));
        if ((px[o] ?? 0) > 150 && (px[o + 1] ?? 255) < 100) red++;
      }
      expect(red).toBe(count);
      renderer.dispose();
    });
});

function makeSceneFor(spline: Spline) {
  return { spline, u: 0, mode: 'hermite' as const, basis: HERMITE_CHOICE };
}
