/**
 * The hodograph plot draws p′(t): its end dots sit at p′0 and p′1 (in their handles' colours) on
 * one scale about the origin (wherever the fit puts it), and its dark curve passes through p′(s) computed here
 * from the lecture's derivative basis functions — and not through the mirror image of those points;
 * the current p′(t) is a vector from the origin; a spline's segments are drawn apart, with a gap where p′ jumps.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { Geometry } from '../../src/math/hermite';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from '../../src/model/display/palette';
import { knotOf } from '../../src/model/spline/spline';
import { lectureScene, type Scene, splineScene } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createDerivativePlots } from '../../src/ui/plots/derivativePlots';

afterEach(() => {
  document.body.replaceChildren();
});

const G: Geometry = { p0: [-1, 0], p1: [1, 0.2], dp0: [2, 3], dp1: [3, -2] };
/** p′(s) = (6s² − 6s)p0 + (−6s² + 6s)p1 + (3s² − 4s + 1)p′0 + (3s² − 2s)p′1. */
const velocity = (s: number): [number, number] => hermiteVelocity(G, s);

/** The plot drawn once its canvas's ResizeObserver has reported its size (plotCanvas.ts), as in the app. */
async function plotPixels(scene: Scene = lectureScene(G, 0.5, 'hermite')) {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = 'display:block;width:240px;height:240px;font-size:13px;--plot-stroke:1';
  document.body.appendChild(canvas);
  const text = document.body.appendChild(document.createElement('p'));
  const box = () => ({ canvas: document.createElement('canvas'), text: document.createElement('p') });
  let resized = false;
  const plots = createDerivativePlots({ hodograph: { canvas, text }, speed: box(), kappa: box() }, () => {
    resized = true;
  });
  for (let i = 0; i < 20 && !resized; i++) await new Promise((r) => requestAnimationFrame(r));
  expect(resized, 'the observer reported the size').toBe(true);
  plots.update(initialState(scene));
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D context');
  const { width, height } = canvas;
  return { data: ctx.getImageData(0, 0, width, height).data, width, height, ratio: width / 240 };
}

type Pixels = Awaited<ReturnType<typeof plotPixels>>;
/** The centre (CSS px) of the pixels within a small distance of colour `hex`. */
function centroidOf({ data, width, height, ratio }: Pixels, hex: string): [number, number] {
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
}
/** Whether a dark (curve) pixel is within 2 CSS px of (x, y). */
function darkNear({ data, width, ratio }: Pixels, x: number, y: number): boolean {
  for (let dy = -2; dy <= 2; dy++)
    for (let dx = -2; dx <= 2; dx++) {
      const i = 4 * (Math.round((y + dy) * ratio) * width + Math.round((x + dx) * ratio));
      if ((data[i] ?? 255) < 110 && (data[i + 1] ?? 255) < 110 && (data[i + 2] ?? 255) < 120) return true;
    }
  return false;
}
/** Whether a pixel within 2 CSS px of (x, y) has colour `hex`. */
function colourNear({ data, width, ratio }: Pixels, x: number, y: number, hex: string): boolean {
  const [r, g, b] = rgb(hex);
  for (let dy = -2; dy <= 2; dy++)
    for (let dx = -2; dx <= 2; dx++) {
      const i = 4 * (Math.round((y + dy) * ratio) * width + Math.round((x + dx) * ratio));
      const near =
        Math.abs((data[i] ?? 0) - 255 * r) +
        Math.abs((data[i + 1] ?? 0) - 255 * g) +
        Math.abs((data[i + 2] ?? 0) - 255 * b);
      if (near < 24) return true;
    }
  return false;
}
/** p′(s) of the Hermite segment (p0, p1, p′0, p′1), by the lecture's derivative basis functions. */
const hermiteVelocity = (g: Geometry, s: number): [number, number] => {
  const w = [6 * s * s - 6 * s, -6 * s * s + 6 * s, 3 * s * s - 4 * s + 1, 3 * s * s - 2 * s] as const;
  const at = (i: 0 | 1) => w[0] * g.p0[i] + w[1] * g.p1[i] + w[2] * g.dp0[i] + w[3] * g.dp1[i];
  return [at(0), at(1)];
};

describe('the hodograph plot', () => {
  it('draws p′(t) to one scale about the origin, its ends in p′0’s and p′1’s colours', async () => {
    const plot = await plotPixels();
    const a = centroidOf(plot, ENTRY_COLOR.dp0);
    const b = centroidOf(plot, ENTRY_COLOR.dp1);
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
    // the current p′(t) (t = 0.5) as a vector from the origin in the moving point's colour
    const now = velocity(0.5);
    const tip: [number, number] = [ox + k * now[0], oy - k * now[1]];
    expect(colourNear(plot, ...tip, CANVAS_COLOR.point), 'p′(t)’s tip').toBe(true);
    expect(colourNear(plot, (ox + tip[0]) / 2, (oy + tip[1]) / 2, CANVAS_COLOR.point), 'p′(t)’s shaft').toBe(true);
    const dark = (x: number, y: number) => darkNear(plot, x, y);
    for (const s of [0.15, 0.3, 0.7, 0.85]) {
      const v = velocity(s);
      expect(dark(ox + k * v[0], oy - k * v[1]), `p′(${s})`).toBe(true);
      // the mirror image across the x axis is not drawn: the curve is p′, not some parabola near it
      expect(dark(ox + k * v[0], oy + k * v[1]), `mirror of p′(${s})`).toBe(false);
    }
  });

  it('a spline: each segment’s hodograph on its own, a gap where p′ jumps at a C0 join', async () => {
    // knot 1's in tangent (1, 1) and out tangent (3, 3): p′ jumps from (1, 1) to (3, 3) there
    const knots = [knotOf([-1, 0], [1, 2]), knotOf([0, 0.5], [1, 1], [3, 3]), knotOf([1, 0], [1, -2])];
    const segs: Geometry[] = [
      { p0: [-1, 0], p1: [0, 0.5], dp0: [1, 2], dp1: [1, 1] },
      { p0: [0, 0.5], p1: [1, 0], dp0: [3, 3], dp1: [1, -2] },
    ];
    const px = await plotPixels(splineScene({ closed: false, rule: { kind: 'manual' }, knots }, 0.25, 'hermite'));
    // the end dots are segment 0's (u = 0.25 is on it): p′0 = (1, 2), p′1 = (1, 1); one scale k
    const a = centroidOf(px, ENTRY_COLOR.dp0);
    const b = centroidOf(px, ENTRY_COLOR.dp1);
    const k = Math.hypot(a[0] - b[0], a[1] - b[1]);
    expect(k).toBeGreaterThan(5);
    const at = (v: readonly [number, number]): [number, number] => [a[0] + k * (v[0] - 1), a[1] - k * (v[1] - 2)];
    // segment 1's hodograph is drawn from (3, 3) on
    for (const s of [0.02, 0.3, 0.6])
      expect(darkNear(px, ...at(hermiteVelocity(segs[1] as Geometry, s))), `${s}`).toBe(true);
    // nothing is drawn across the jump from (1, 1) to (3, 3), where no segment's hodograph passes
    for (const f of [0.4, 0.5, 0.6]) {
      const gap: [number, number] = [1 + 2 * f, 1 + 2 * f];
      const [gx, gy] = at(gap);
      let nearest = Number.POSITIVE_INFINITY;
      for (const g of segs)
        for (let j = 0; j <= 200; j++) {
          const [hx, hy] = at(hermiteVelocity(g, j / 200));
          nearest = Math.min(nearest, Math.hypot(hx - gx, hy - gy));
        }
      expect(nearest, 'the gap is away from both curves').toBeGreaterThan(6);
      expect(darkNear(px, gx, gy), `the jump at ${f}`).toBe(false);
    }
  });
});
