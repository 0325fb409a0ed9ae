/**
 * Seamless joins of a spline drawn by the GL curve renderer (all segments in one draw a pass
 * through the max-coverage mask): no gap and no double-blended overlap at sharp C0 corners, in
 * linear mode's polyline and at C1 joins. A translucent stroke makes a double blend visible on
 * the centre line (alpha(2 − alpha) instead of alpha); an opaque one shows any gap. Pixels are
 * read bottom-up (readPixels); the CPU reference is mapped the same way.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, type Geometry, HERMITE_MATRIX, LERP_MATRIX, type Mat4 } from '../../src/math/hermite';
import { fitView, type View, worldToClipParams, worldToDeviceBottomUp } from '../../src/math/space';
import { segments } from '../../src/model/spline/spline';
import { createCurveRenderer } from '../../src/render/gl/curveRenderer';
import { distanceToPolyline, makeCanvas, readAll, webgl2 } from './glHelpers';
import { chainPolyline, cornerSpline, makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];

const W = 320;
const H = 240;
const view: View = fitView({ xMin: -2, xMax: 2, yMin: -1.5, yMax: 1.5 }, W, H, 1);
const toDevice = (p: readonly [number, number]) => worldToDeviceBottomUp(view, p);

/** Draw one curve (all its segments) on white with the curve renderer; bottom-up RGBA. */
function drawChain(segs: readonly Geometry[], basis: Mat4, widthPx: number, alpha: number): Uint8Array {
  const gl = webgl2(makeCanvas(W, H));
  const renderer = createCurveRenderer(gl);
  gl.viewport(0, 0, W, H);
  gl.clearColor(1, 1, 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.enable(gl.BLEND);
  gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  const worldToClip = worldToClipParams(view, new Float32Array(4));
  renderer.draw({ segments: segs, basis, worldToClip, widthPx, color: [0, 0, 0, alpha] });
  const px = readAll(gl);
  renderer.dispose();
  return px;
}

/** 0..1 darkness of pixel (i, j) on white. */
const ink = (px: Uint8Array, i: number, j: number) => 1 - (px[4 * (j * W + i)] ?? 255) / 255;

interface JoinCase {
  readonly name: string;
  readonly segs: readonly Geometry[];
  readonly basis: Mat4;
}

const zigzag: P[] = [
  [-1.6, -0.6],
  [-0.8, 0.7],
  [0, -0.7],
  [0.8, 0.7],
  [1.6, -0.6],
];
const cases: JoinCase[] = [
  {
    name: 'closed manual spline with three sharp C0 corners',
    segs: segments(
      cornerSpline(
        [
          [-1.3, -0.9],
          [0, 1],
          [1.3, -0.9],
        ],
        true,
      ),
    ),
    basis: HERMITE_MATRIX,
  },
  {
    name: 'linear mode: the polyline through 5 knots (C0 corners)',
    segs: segments(makeSpline(zigzag)),
    basis: LERP_MATRIX,
  },
  { name: 'open Catmull-Rom through 5 knots (C1 joins)', segs: segments(makeSpline(zigzag)), basis: HERMITE_MATRIX },
];

describe('seamless joins', () => {
  for (const c of cases) {
    it(`${c.name}: translucent stroke is as dark at joins as mid-segment, everywhere as its distance says`, () => {
      const widthPx = 12;
      const hw = widthPx / 2;
      const alpha = 0.5;
      const px = drawChain(c.segs, c.basis, widthPx, alpha);
      const poly = chainPolyline(c.segs, c.basis, toDevice, 200);
      // 1. Every pixel: darkness = alpha × coverage of its distance to the CPU curve, within 0.08
      //    (a double-blended overlap would read alpha(2 − alpha) = 0.75; a gap would read 0).
      let worstDarker = 0;
      let worstLighter = 0;
      for (let j = 0; j < H; j++)
        for (let i = 0; i < W; i++) {
          const d = distanceToPolyline(i + 0.5, j + 0.5, poly);
          if (d > hw + 3) {
            worstDarker = Math.max(worstDarker, ink(px, i, j));
            continue;
          }
          const expected = alpha * Math.min(1, Math.max(0, hw + 0.5 - d));
          worstDarker = Math.max(worstDarker, ink(px, i, j) - expected);
          worstLighter = Math.max(worstLighter, expected - ink(px, i, j));
        }
      // 2. Along the centre line: near a knot vs mid-segment.
      const near: number[] = [];
      const mid: number[] = [];
      c.segs.forEach((g, s) => {
        const a = toDevice(curvePoint(g, 0, c.basis));
        const b = toDevice(curvePoint(g, 1, c.basis));
        for (let k = 0; k <= 400; k++) {
          const [x, y] = toDevice(curvePoint(g, k / 400, c.basis));
          const v = ink(px, Math.floor(x), Math.floor(y));
          const toKnot = Math.min(Math.hypot(x - a[0], y - a[1]), Math.hypot(x - b[0], y - b[1]));
          if (toKnot < 2 * widthPx && (s > 0 || k > 200) && (s < c.segs.length - 1 || k < 200)) near.push(v);
          else if (toKnot > 3 * widthPx) mid.push(v);
        }
      });
      mid.sort((x, y) => x - y);
      const median = mid[Math.floor(mid.length / 2)] ?? Number.NaN;
      const nearMax = Math.max(...near);
      const nearMin = Math.min(...near);
      console.info(
        `${c.name}: mid-segment centre ink ${median.toFixed(3)}, near joins ${nearMin.toFixed(3)}…${nearMax.toFixed(3)}; worst pixel darker ${worstDarker.toFixed(3)} / lighter ${worstLighter.toFixed(3)} than its distance says`,
      );
      expect(near.length).toBeGreaterThan(20);
      expect(median).toBeCloseTo(alpha, 1);
      expect(nearMax - median, 'join pixels darker than mid-segment').toBeLessThanOrEqual(0.03);
      expect(median - nearMin, 'join pixels lighter than mid-segment (a gap)').toBeLessThanOrEqual(0.03);
      expect(worstDarker, 'a pixel darker than its distance to the curve allows (double blend)').toBeLessThanOrEqual(
        0.08,
      );
      expect(worstLighter, 'a pixel lighter than its distance to the curve needs (a gap)').toBeLessThanOrEqual(0.08);
    });

    it(`${c.name}: opaque stroke has no gap: every pixel within half-width − 1 of the curve is fully inked`, () => {
      for (const widthPx of [5, 12]) {
        const px = drawChain(c.segs, c.basis, widthPx, 1);
        const poly = chainPolyline(c.segs, c.basis, toDevice, 200);
        let inside = 0;
        let gaps = 0;
        for (let j = 0; j < H; j++)
          for (let i = 0; i < W; i++) {
            if (distanceToPolyline(i + 0.5, j + 0.5, poly) > widthPx / 2 - 1) continue;
            inside++;
            if (ink(px, i, j) < 0.97) gaps++;
          }
        expect(inside).toBeGreaterThan(100);
        expect(gaps, `unfilled pixels inside the stroke at width ${widthPx}`).toBe(0);
      }
    });
  }
});
