import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  accumulateBend,
  CHORD_TOL_PX,
  ladderStep,
  MIN_SPLINE_SAMPLES,
  splineSamples,
} from '../../../../src/render/gl/curveSamples';

/** A cubic Bézier's point at t (control points [x0 y0 … x3 y3]). */
function bezier(c: readonly number[], t: number): [number, number] {
  const u = 1 - t;
  const w = [u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t];
  let x = 0;
  let y = 0;
  for (let k = 0; k < 4; k++) {
    x += (w[k] ?? 0) * (c[2 * k] ?? 0);
    y += (w[k] ?? 0) * (c[2 * k + 1] ?? 0);
  }
  return [x, y];
}

/** Distance from p to the segment a–b. */
function toSegment(p: [number, number], a: [number, number], b: [number, number]): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const s = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
  return Math.hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
}

const arbControl = fc.array(fc.double({ min: -50, max: 50, noNaN: true }), { minLength: 8, maxLength: 8 });

describe('splineSamples', () => {
  it('every chord of the sampled strip stays within CHORD_TOL_PX of the curve (device px)', () => {
    fc.assert(
      fc.property(arbControl, fc.double({ min: 1, max: 40, noNaN: true }), (ctrl, pxPerUnit) => {
        const stats = new Float64Array(3);
        accumulateBend(ctrl, stats);
        const max = 4096;
        const n = splineSamples(stats, pxPerUnit, pxPerUnit, max);
        if (n === max) return; // the budget, not the bound, decided
        const px = ctrl.map((v) => v * pxPerUnit);
        let worst = 0;
        for (let k = 0; k < n; k++) {
          const a = bezier(px, k / n);
          const b = bezier(px, (k + 1) / n);
          for (let j = 1; j < 8; j++) worst = Math.max(worst, toSegment(bezier(px, (k + j / 8) / n), a, b));
        }
        expect(worst).toBeLessThanOrEqual(CHORD_TOL_PX * 1.0001);
      }),
      { seed: 10, numRuns: 300 },
    );
  });

  it('a flat segment gets the fewest samples; zooming in never gives fewer; the budget caps it', () => {
    const flat = new Float64Array(3);
    accumulateBend([0, 0, 1, 0, 2, 0, 3, 0], flat);
    expect(splineSamples(flat, 100, 100, 256)).toBe(MIN_SPLINE_SAMPLES);
    const bent = new Float64Array(3);
    accumulateBend([0, 0, 1, 2, 2, -2, 3, 0], bent);
    const near = splineSamples(bent, 400, 400, 256);
    expect(near).toBeGreaterThan(splineSamples(bent, 40, 40, 256));
    expect(splineSamples(bent, 4000, 4000, 32)).toBe(32);
    expect(splineSamples(new Float64Array([Number.NaN, 0, 0]), 1, 1, 77)).toBe(77);
  });

  it('counts come from a ladder of steps of at most a third: the least step at or above the need', () => {
    const ladder = [4, 5, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 64, 80, 96, 128];
    for (let n = 1; n <= 128; n++) {
      const want = ladder.find((s) => s >= n);
      expect(ladderStep(n), `n = ${n}`).toBe(want);
    }
    for (let i = 1; i < ladder.length; i++) expect((ladder[i] ?? 0) / (ladder[i - 1] ?? 1)).toBeLessThanOrEqual(4 / 3);
  });

  it('a thick stroke turning sharply gets more samples than a thin one', () => {
    const hook = new Float64Array(3);
    accumulateBend([0, 0, 1, 0, 1, 0.001, 0, 0.001], hook); // turns by π within 1e-3 world units
    expect(splineSamples(hook, 1, 1, 256, 0, 20)).toBeGreaterThan(splineSamples(hook, 1, 1, 256, 0, 1));
  });
});
