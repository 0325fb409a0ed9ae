/** The GPU draws what the maths says: shader outputs vs the CPU, then pixels vs the CPU curve. */
import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, curveTangent, type Geometry, HERMITE_MATRIX } from '../../src/math/hermite';
import { fitView, worldToClipParams, worldToDeviceBottomUp } from '../../src/math/space';
import { customChoiceFromNumbers, REGISTERED_CHOICES } from '../../src/model/bases/basisChoice';
import { geometryOfRows, rowsInBasis } from '../../src/model/bases/basisGeometry';
import { CONTEXT_ATTRIBUTES, rendererName } from '../../src/render/gl/context';
import { CAPTURE_STRIDE, captureCurve } from '../../src/render/gl/curveCapture';
import { type CurveDrawParams, createCurveRenderer } from '../../src/render/gl/curveRenderer';
import { distanceToPolyline, makeCanvas, randomGeometry, readAll, seededRandom, webgl2 } from './glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

describe('WebGL2', () => {
  it('is present and is the SwiftShader renderer the test flags ask for', () => {
    const canvas = makeCanvas(8, 8);
    const gl = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
    expect(gl, 'no WebGL2 context: the browser tests cannot prove anything').toBeInstanceOf(WebGL2RenderingContext);
    const name = rendererName(gl as WebGL2RenderingContext);
    console.info(`WebGL2 renderer: ${name}`);
    expect(name).toMatch(/SwiftShader/i);
  });
});

function params(g: Geometry, worldToClip: Float32Array, widthPx = 2): CurveDrawParams {
  return { segments: [g], basis: HERMITE_MATRIX, worldToClip, widthPx, color: [0, 0, 0, 1] };
}

describe('GPU parity (transform feedback)', () => {
  it('vertex-shader p(t) and p′(t) equal the CPU maths within 1e-5 for 100 random curves × 64 t', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCurveRenderer(gl, 63); // 64 samples: t = k/63
    const worldToClip = new Float32Array([0.4, 0.4, 0, 0]);
    const rand = seededRandom(418);
    let maxPointErr = 0;
    let maxTangentErr = 0;
    let compared = 0;
    const p = [0, 0] as [number, number];
    const dp = [0, 0] as [number, number];
    for (let c = 0; c < 100; c++) {
      const g = randomGeometry(rand);
      const out = captureCurve(gl, renderer, params(g, worldToClip));
      expect(out.length).toBe(2 * 66 * CAPTURE_STRIDE);
      for (let v = 0; v < 132; v++) {
        const t = Math.min(63, Math.max(0, (v >> 1) - 1)) / 63; // pairs 0 and 65 are the caps
        curvePoint(g, t, HERMITE_MATRIX, p);
        curveTangent(g, t, HERMITE_MATRIX, dp);
        const o = v * CAPTURE_STRIDE;
        maxPointErr = Math.max(maxPointErr, Math.abs(out[o]! - p[0]), Math.abs(out[o + 1]! - p[1]));
        maxTangentErr = Math.max(maxTangentErr, Math.abs(out[o + 2]! - dp[0]), Math.abs(out[o + 3]! - dp[1]));
        compared++;
      }
    }
    console.info(
      `parity: ${compared} vertices, max |Δp| = ${maxPointErr.toExponential(2)}, max |Δp′| = ${maxTangentErr.toExponential(2)}`,
    );
    expect(compared).toBe(100 * 132);
    expect(maxPointErr).toBeLessThan(1e-5);
    expect(maxTangentErr).toBeLessThan(1e-5);
    renderer.dispose();
  });

  it('every registered basis and a typed matrix: the shader with that M and the converted rows draws the same curve as the CPU (30 curves × 64 t each)', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCurveRenderer(gl, 63);
    const worldToClip = new Float32Array([0.4, 0.4, 0, 0]);
    const typed = customChoiceFromNumbers([-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0.5]);
    if (!typed.ok) throw new Error(typed.errors.join(' '));
    const rand = seededRandom(1984);
    const p = [0, 0] as [number, number];
    const dp = [0, 0] as [number, number];
    const report: string[] = [];
    for (const choice of [...REGISTERED_CHOICES, typed.value]) {
      let maxErr = 0;
      let compared = 0;
      for (let c = 0; c < 30; c++) {
        const g = randomGeometry(rand);
        const rows = rowsInBasis(g, choice.matrix);
        if (!rows) throw new Error(`${choice.id} is singular`);
        const out = captureCurve(gl, renderer, { ...params(geometryOfRows(rows), worldToClip), basis: choice.matrix });
        // The rows are larger than G_h in some bases (monomial, cardinal): compare relative to them.
        const size = Math.max(1, ...rows.flat().map(Math.abs));
        for (let v = 2; v < 130; v += 2) {
          const t = ((v >> 1) - 1) / 63;
          curvePoint(g, t, HERMITE_MATRIX, p);
          curveTangent(g, t, HERMITE_MATRIX, dp);
          const o = v * CAPTURE_STRIDE;
          const e = Math.max(
            Math.abs(out[o]! - p[0]),
            Math.abs(out[o + 1]! - p[1]),
            Math.abs(out[o + 2]! - dp[0]),
            Math.abs(out[o + 3]! - dp[1]),
          );
          maxErr = Math.max(maxErr, e / size);
          compared++;
        }
      }
      report.push(`${choice.id} ${maxErr.toExponential(1)}`);
      expect(compared, choice.id).toBe(30 * 64);
      expect(maxErr, choice.id).toBeLessThan(2e-6);
    }
    console.info(`basis parity (max |Δ| / row size): ${report.join(', ')}`);
    renderer.dispose();
  });

  it('a cusp (p′ = 0 mid-curve and at an end) gives finite clip positions everywhere', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCurveRenderer(gl, 256);
    // p′(0.5) = 1.5(p1 − p0) − 0.25(p′0 + p′1) = 0 when p′0 + p′1 = 6(p1 − p0): a cusp at t = 0.5
    // (sample 128 exactly). Also p′0 = 0 in the second case.
    const cusps: Geometry[] = [
      { p0: [-1, 0], p1: [1, 0], dp0: [6, 6], dp1: [6, -6] },
      { p0: [-1, 0], p1: [1, 0], dp0: [0, 0], dp1: [0, 0] },
      { p0: [0, 0], p1: [0, 0], dp0: [0, 0], dp1: [0, 0] },
    ];
    // The first really has p′(0.5) = 0 (so sample 128 takes the p″ fallback).
    expect(curveTangent(cusps[0]!, 0.5, HERMITE_MATRIX)).toEqual([0, 0]);
    for (const g of cusps) {
      const out = captureCurve(gl, renderer, params(g, new Float32Array([0.4, 0.4, 0, 0]), 12));
      for (let i = 0; i < out.length; i++) expect(Number.isFinite(out[i]!), `captured float ${i}`).toBe(true);
    }
    renderer.dispose();
  });
});

const W = 320;
const H = 240;

/** Draw `g` black on white at `widthPx`, return the pixels and the CPU curve in device px. */
function rasterise(g: Geometry, widthPx: number) {
  const gl = webgl2(makeCanvas(W, H));
  const renderer = createCurveRenderer(gl, 256);
  const view = fitView({ xMin: -2, xMax: 2, yMin: -1.5, yMax: 1.5 }, W, H, 1);
  gl.viewport(0, 0, W, H);
  gl.clearColor(1, 1, 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.enable(gl.BLEND);
  gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  renderer.draw(params(g, worldToClipParams(view, new Float32Array(4)), widthPx));
  const px = readAll(gl);
  const n = 4000;
  const poly = new Float64Array(2 * (n + 1));
  for (let k = 0; k <= n; k++) {
    const [x, y] = worldToDeviceBottomUp(view, curvePoint(g, k / n, HERMITE_MATRIX));
    poly[2 * k] = x;
    poly[2 * k + 1] = y;
  }
  renderer.dispose();
  return { px, poly };
}

/** Coverage 0..1 of pixel (i, j) (bottom-up) from how dark it is on white. */
const ink = (px: Uint8Array, i: number, j: number): number => 1 - (px[4 * (j * W + i)] ?? 255) / 255;

function checkRaster(g: Geometry, widthPx: number) {
  const { px, poly } = rasterise(g, widthPx);
  let inked = 0;
  let worst = 0;
  for (let j = 0; j < H; j++) {
    for (let i = 0; i < W; i++) {
      if (ink(px, i, j) < 0.5) continue;
      inked++;
      worst = Math.max(worst, distanceToPolyline(i + 0.5, j + 0.5, poly) - widthPx / 2);
    }
  }
  // No gaps: the pixel under every point of the CPU curve is inked.
  let gaps = 0;
  for (let k = 0; k < poly.length; k += 2) {
    const i = Math.floor(poly[k]!);
    const j = Math.floor(poly[k + 1]!);
    if (i < 0 || j < 0 || i >= W || j >= H) continue;
    if (ink(px, i, j) < 0.5) gaps++;
  }
  return { inked, worst, gaps };
}

describe('raster', () => {
  const rand = seededRandom(2026);
  const curves: Geometry[] = [
    { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [2, 5], dp1: [2, 5] },
    ...Array.from({ length: 4 }, () => randomGeometry(rand)),
  ];
  for (const widthPx of [2, 12]) {
    it(`pixels lie within 1.5 px of the CPU curve and have no gaps at width ${widthPx}`, () => {
      for (const g of curves) {
        const { inked, worst, gaps } = checkRaster(g, widthPx);
        expect(inked).toBeGreaterThan(50);
        expect(worst, 'farthest inked pixel beyond the nominal half-width, px').toBeLessThanOrEqual(1.5);
        expect(gaps).toBe(0);
      }
    });
  }

  it('a cusp draws without holes', () => {
    const g: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [6, 6], dp1: [6, -6] };
    for (const widthPx of [2, 12]) {
      const { inked, worst, gaps } = checkRaster(g, widthPx);
      expect(inked).toBeGreaterThan(50);
      expect(worst).toBeLessThanOrEqual(1.5);
      expect(gaps).toBe(0);
    }
  });
});
