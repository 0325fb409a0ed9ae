/** Helpers for GL tests in a real browser: canvases, read-back, seeded randomness. */

import type { Geometry } from '../../src/math/hermite';
import { CONTEXT_ATTRIBUTES } from '../../src/render/gl/context';
import type { GlDrawObserver } from '../../src/render/gl/renderer';

/** A canvas of exactly w×h device pixels (CSS size w×h too), attached to the document. */
export function makeCanvas(w: number, h: number): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.width = w;
  canvas.height = h;
  canvas.style.width = `${w}px`;
  canvas.style.height = `${h}px`;
  document.body.appendChild(canvas);
  return canvas;
}

/** A WebGL2 context or a failing test (never a skip). */
export function webgl2(canvas: HTMLCanvasElement): WebGL2RenderingContext {
  const gl = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
  if (!gl) throw new Error('WebGL2 is unavailable in this browser: the GPU tests cannot run');
  return gl;
}

/** RGBA bytes of the whole drawing buffer, rows bottom-up (readPixels' convention). */
export function readAll(gl: WebGL2RenderingContext): Uint8Array {
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/** Mulberry32: a small seeded PRNG so failures reproduce. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Random geometry with points in [−1, 1]² and tangents in [−3, 3]² (coordinates of order 1). */
export function randomGeometry(rand: () => number): Geometry {
  const r = (s: number): [number, number] => [(rand() * 2 - 1) * s, (rand() * 2 - 1) * s];
  return { p0: r(1), p1: r(1), dp0: r(3), dp1: r(3) };
}

/** Distance from (x, y) to a polyline given as flat [x0, y0, x1, y1, …]. */
export function distanceToPolyline(x: number, y: number, poly: Float64Array): number {
  let best = Number.POSITIVE_INFINITY;
  for (let i = 0; i + 3 < poly.length; i += 2) {
    const ax = poly[i]!;
    const ay = poly[i + 1]!;
    const ex = poly[i + 2]! - ax;
    const ey = poly[i + 3]! - ay;
    const len2 = ex * ex + ey * ey;
    const u = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / len2)) : 0;
    const d = Math.hypot(x - ax - u * ex, y - ay - u * ey);
    if (d < best) best = d;
  }
  return best;
}

/** Resolve on the next `type` event from `target`. */
export const nextEvent = (target: EventTarget, type: string): Promise<Event> =>
  new Promise((resolve) => target.addEventListener(type, resolve, { once: true }));

/** Resolve after `n` animation frames. */
export async function frames(n = 1): Promise<void> {
  for (let i = 0; i < n; i++) await new Promise((r) => requestAnimationFrame(r));
}

/** What a GL renderer's draws did, as counted by `drawCounters` from its observer hook. */
export interface DrawCounts {
  /** Bytes of curve segment data the last draw uploaded (all curves). */
  readonly curveBytes: number;
  /** Bytes of mark data the last draw uploaded. */
  readonly markBytes: number;
  /** Draws so far that were partial redraws (only the rectangle that changed). */
  readonly partialFrames: number;
  /** Device pixels the last draw redrew: the whole buffer, the damage rectangle, or 0. */
  readonly drawnPixels: number;
}

/** An observer for createGlRenderer that counts uploads and redrawn pixels per draw. */
export function drawCounters(): GlDrawObserver & DrawCounts {
  let curve = 0;
  let marks = 0;
  const counts = { curveBytes: 0, markBytes: 0, partialFrames: 0, drawnPixels: 0 };
  return {
    uploaded(kind, bytes) {
      if (kind === 'curve') curve += bytes;
      else if (kind === 'marks') marks += bytes;
    },
    drawn(pixels, partial) {
      counts.curveBytes = curve;
      counts.markBytes = marks;
      counts.drawnPixels = pixels;
      if (partial) counts.partialFrames++;
      curve = 0;
      marks = 0;
    },
    get curveBytes() {
      return counts.curveBytes;
    },
    get markBytes() {
      return counts.markBytes;
    },
    get partialFrames() {
      return counts.partialFrames;
    },
    get drawnPixels() {
      return counts.drawnPixels;
    },
  };
}
