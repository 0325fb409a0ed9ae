/**
 * The dots' parameter values and Play at constant speed (docs/derivatives.md): equal-distance
 * dots are equal in arc length within 1e-4 of the length against a reference written here
 * (adaptive Simpson on the lecture's A–D formulas), equal-t dots at k · n/(N − 1), and a
 * constant-speed Play step covers L · dt/(n · period) of arc length.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { nextPlayU } from '../../../../src/model/derivatives/constantSpeed';
import { dotParameters } from '../../../../src/model/derivatives/dots';
import {
  DOTS_MAX,
  DOTS_MIN,
  DOTS_OFF,
  dotsCountProblem,
  withDots,
} from '../../../../src/model/derivatives/dotsOptions';
import { arbGeometry } from '../../helpers';
import { refSpeed, simpson } from '../../math/derivativeRefs';

const H = HERMITE_MATRIX;

/** The reference s(u) over the segments (whole ones before ⌊u⌋, then part of the next). */
function refLength(segs: readonly Geometry[], u: number, tol: number): number {
  let s = 0;
  segs.forEach((g, i) => {
    if (u > i) s += simpson(refSpeed(g), 0, Math.min(1, u - i), tol);
  });
  return s;
}

/** A slow start, a fast end: equal t and equal distance are far apart. */
const eased: Geometry = { p0: [-1.5, 0], p1: [1.5, 0], dp0: [0.3, 0], dp1: [6, 0] };

describe('the dots’ parameter values', () => {
  it('puts equal-distance dots equal in arc length within 1e-4 of the length, equal-t dots at k·n/(N − 1)', () => {
    fc.assert(
      fc.property(
        fc.array(arbGeometry, { minLength: 1, maxLength: 3 }),
        fc.integer({ min: DOTS_MIN, max: DOTS_MAX }),
        (segs, count) => {
          const d = dotParameters(segs, H, count);
          expect(d.count).toBe(count);
          const total = refLength(segs, segs.length, 1e-10);
          const step = total / (count - 1);
          // (a curve shorter than 1e-6 world units is held to 1e-10 absolute: far below a pixel)
          const scale = Math.max(total, 1e-6);
          for (let k = 0; k < count; k++) {
            const s = refLength(segs, d.equalS[k] ?? Number.NaN, 1e-10 * scale);
            expect(Math.abs(s - k * step)).toBeLessThanOrEqual(1e-4 * scale);
            expect(d.equalT[k]).toBeCloseTo((segs.length * k) / (count - 1), 12);
          }
        },
      ),
      { numRuns: 20 },
    );
  });

  it('differs from equal t where the point is slow (and agrees at the ends)', () => {
    const d = dotParameters([eased], H, 5);
    expect(d.equalS[0]).toBe(0);
    expect(d.equalS[4]).toBe(1);
    // Slow at the start: the first quarter of the length takes far more than a quarter of t.
    expect(d.equalS[1] ?? 0).toBeGreaterThan(0.4);
  });

  it('is memoised per curve and count (a frame that only moves t gets the same arrays)', () => {
    const segs = Object.freeze([eased]);
    expect(dotParameters(segs, H, 16)).toBe(dotParameters(segs, H, 16));
    expect(dotParameters(segs, H, 16)).not.toBe(dotParameters(segs, H, 17));
  });

  it('takes only counts 2 … 64', () => {
    expect(withDots(DOTS_OFF, true, undefined)).toEqual({ on: true, count: DOTS_OFF.count });
    for (const bad of [1, 65, 2.5, Number.NaN]) expect(withDots(DOTS_OFF, undefined, bad)).toBe(DOTS_OFF);
    expect(withDots(DOTS_OFF, undefined, 64).count).toBe(64);
    expect(withDots(DOTS_OFF, false, DOTS_OFF.count)).toBe(DOTS_OFF);
  });

  it('says what is wrong with a typed count, and nothing for one it takes (the same counts withDots takes)', () => {
    expect(dotsCountProblem(2.5, '2.5')).toBe('2.5 is not a whole number of dots');
    expect(dotsCountProblem(-5, '−5')).toBe('−5 is outside 2 … 64');
    expect(dotsCountProblem(65, '65')).toBe('65 is outside 2 … 64');
    for (let n = -3; n <= 70; n++)
      expect(dotsCountProblem(n, String(n)) === null, String(n)).toBe(withDots(DOTS_OFF, undefined, n).count === n);
  });
});

describe('Play at constant speed', () => {
  it('covers the same arc length every frame, and by t the same t', () => {
    const segs = [eased];
    const total = refLength(segs, 1, 1e-12);
    let u = 0;
    for (let frame = 0; frame < 10; frame++) {
      const next = nextPlayU(segs, H, u, 0.1, 4, 'arc');
      const ds = refLength(segs, next, 1e-12) - refLength(segs, u, 1e-12);
      expect(Math.abs(ds - (total * 0.1) / 4)).toBeLessThanOrEqual(1e-6 * total);
      u = next;
    }
    expect(nextPlayU(segs, H, 0.2, 0.1, 4, 't')).toBeCloseTo(0.225, 12);
  });

  it('wraps from the end to the start, over every segment of a spline', () => {
    const line: Geometry = { p0: [1.5, 0], p1: [3.5, 0], dp0: [2, 0], dp1: [2, 0] };
    const segs = [eased, line];
    const near = nextPlayU(segs, H, 1.999, 0.4, 4, 'arc');
    expect(near).toBeGreaterThanOrEqual(0);
    expect(near).toBeLessThan(0.5);
    expect(nextPlayU(segs, H, 1.99, 0.4, 4, 't')).toBeCloseTo(0.09, 12);
    // a curve of no length plays by t
    const dot: Geometry = { p0: [0, 0], p1: [0, 0], dp0: [0, 0], dp1: [0, 0] };
    expect(nextPlayU([dot], H, 0.5, 0.4, 4, 'arc')).toBeCloseTo(0.6, 12);
  });
});
