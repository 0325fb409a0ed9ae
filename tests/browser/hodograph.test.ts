/**
 * The hodograph plot draws p′(t): its end dots sit at p′0 and p′1 (in their handles' colours) on
 * one scale about the origin (wherever the fit puts it), and its dark curve passes through p′(s) computed here
 * from the lecture's derivative basis functions — and not through the mirror image of those points.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { Geometry } from '../../src/math/hermite';
import { ENTRY_COLOR, rgb } from '../../src/model/display/palette';
import { lectureScene } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createDerivativePlots } from '../../src/ui/plots/derivativePlots';

afterEach(() => {
  document.body.replaceChildren();
});

const G: Geometry = { p0: [-1, 0], p1: [1, 0.2], dp0: [2, 3], dp1: [3, -2] };
/** p′(s) = (6s² − 6s)p0 + (−6s² + 6s)p1 + (3s² − 4s + 1)p′0 + (3s² − 2s)p′1. */
const velocity = (s: number): [number, number] => {
  const w = [6 * s * s - 6 * s, -6 * s * s + 6 * s, 3 * s * s - 4 * s + 1, 3 * s * s - 2 * s] as const;
  const at = (i: 0 | 1) => w[0] * G.p0[i] + w[1] * G.p1[i] + w[2] * G.dp0[i] + w[3] * G.dp1[i];
  return [at(0), at(1)];
};

function plotPixels() {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = 'display:block;width:240px;height:240px;font-size:13px;--plot-stroke:1';
  document.body.appendChild(canvas);
  const text = document.body.appendChild(document.createElement('p'));
  const box = () => ({ canvas: document.createElement('canvas'), text: document.createElement('p') });
  createDerivativePlots({ hodograph: { canvas, text }, speed: box(), kappa: box() }).update(
    initialState(lectureScene(G, 0.5, 'hermite')),
  );
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D context');
  const { width, height } = canvas;
  return { data: ctx.getImageData(0, 0, width, height).data, width, height, ratio: width / 240 };
}

describe('the hodograph plot', () => {
  it('draws p′(t) to one scale about the origin, its ends in p′0’s and p′1’s colours', () => {
    const { data, width, height, ratio } = plotPixels();
    const centroid = (hex: string): [number, number] => {
      const [r, g, b] = rgb(hex);
      let sx = 0;
      let sy = 0;
      let n = 0;
      for (let y = 0; y < height; y++)
        for (let x = 0; x < width; x++) {
          const i = 4 * (y * width + x);
          const near =
            Math.abs((data[i] ?? 0) - 255 * r) +
            Math.abs((data[i + 1] ?? 0) - 255 * g) +
            Math.abs((data[i + 2] ?? 0) - 255 * b);
          if (near < 24) {
            sx += x;
            sy += y;
            n++;
          }
        }
      expect(n, hex).toBeGreaterThan(10);
      return [sx / n / ratio, sy / n / ratio];
    };
    const a = centroid(ENTRY_COLOR.dp0);
    const b = centroid(ENTRY_COLOR.dp1);
    // one scale k for x and y, the same for both ends: dot = origin + k·(x, −y); k from the ends'
    // distance, the origin from p′0's dot, and p′1's dot must then agree
    const k = Math.hypot(a[0] - b[0], a[1] - b[1]) / Math.hypot(G.dp0[0] - G.dp1[0], G.dp0[1] - G.dp1[1]);
    expect(k).toBeGreaterThan(5);
    const ox = a[0] - k * G.dp0[0];
    const oy = a[1] + k * G.dp0[1];
    // the origin is in the plot (the fit keeps it in view)
    expect(ox).toBeGreaterThan(0);
    expect(ox).toBeLessThan(240);
    expect(oy).toBeGreaterThan(0);
    expect(oy).toBeLessThan(240);
    expect(Math.abs(b[0] - (ox + k * G.dp1[0]))).toBeLessThan(1.5);
    expect(Math.abs(b[1] - (oy - k * G.dp1[1]))).toBeLessThan(1.5);
    const dark = (x: number, y: number) => {
      for (let dy = -2; dy <= 2; dy++)
        for (let dx = -2; dx <= 2; dx++) {
          const px = Math.round((x + dx) * ratio);
          const py = Math.round((y + dy) * ratio);
          const i = 4 * (py * width + px);
          if ((data[i] ?? 255) < 110 && (data[i + 1] ?? 255) < 110 && (data[i + 2] ?? 255) < 120) return true;
        }
      return false;
    };
    for (const s of [0.15, 0.3, 0.7, 0.85]) {
      const v = velocity(s);
      expect(dark(ox + k * v[0], oy - k * v[1]), `p′(${s})`).toBe(true);
      // the mirror image across the x axis is not drawn: the curve is p′, not some parabola near it
      expect(dark(ox + k * v[0], oy + k * v[1]), `mirror of p′(${s})`).toBe(false);
    }
  });
});
