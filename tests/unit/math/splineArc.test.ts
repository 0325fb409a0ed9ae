import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Geometry, HERMITE_MATRIX } from '../../../src/math/hermite';
import {
  equalLengthFill,
  equalParameterFill,
  splineArcLengthAt,
  splineArcOf,
  splineFeatures,
  splineParameterAtLength,
} from '../../../src/math/splineArc';
import { arbGeometry } from '../helpers';
import { refSpeed, simpson } from './derivativeRefs';

const H = HERMITE_MATRIX;
const arbSegments = fc.array(arbGeometry, { minLength: 1, maxLength: 4 });

/** The reference s(u): Simpson over every whole segment before ⌊u⌋, then the part of the next. */
function refLength(segs: readonly Geometry[], u: number, tol = 1e-11): number {
  let s = 0;
  segs.forEach((g, i) => {
    if (u > i) s += simpson(refSpeed(g), 0, Math.min(1, u - i), tol);
  });
  return s;
}

describe('a spline’s arc length on u', () => {
  it('runs over every segment', () => {
    fc.assert(
      fc.property(arbSegments, fc.double({ min: 0, max: 1, noNaN: true }), (segs, f) => {
        const arc = splineArcOf(segs, H);
        const u = f * segs.length;
        const ref = refLength(segs, u);
        expect(Math.abs(splineArcLengthAt(arc, u) - ref)).toBeLessThanOrEqual(1e-6 * Math.max(1, arc.length));
        expect(
          Math.abs(splineArcLengthAt(arc, splineParameterAtLength(arc, f * arc.length)) - f * arc.length),
        ).toBeLessThanOrEqual(1e-9 * Math.max(1, arc.length));
      }),
      { numRuns: 60 },
    );
  });

  it('places equal-distance dots equal in arc length within 1e-4 of the length; equal-t dots at k·n/(N − 1)', () => {
    fc.assert(
      fc.property(arbSegments, fc.integer({ min: 2, max: 64 }), (segs, count) => {
        const arc = splineArcOf(segs, H);
        const us = new Float64Array(count);
        equalLengthFill(arc, count, us);
        expect(us[0]).toBe(0);
        expect(us[count - 1]).toBe(segs.length);
        const step = arc.length / (count - 1);
        let before = 0;
        for (let k = 1; k < count; k++) {
          // The reference to a tolerance relative to the length (a curve can be 1e-11 long).
          const s = refLength(segs, us[k] ?? 0, 1e-9 * arc.length);
          expect(Math.abs(s - before - step)).toBeLessThanOrEqual(1e-4 * Math.max(arc.length, 1e-9));
          before = s;
        }
        equalParameterFill(arc, count, us);
        expect(us[1]).toBeCloseTo(segs.length / (count - 1), 12);
      }),
      { numRuns: 25 },
    );
  });

  it('names each feature’s segment and local t', () => {
    const cusp: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] };
    const line: Geometry = { p0: [1, -0.5], p1: [3, -0.5], dp0: [2, 0], dp1: [2, 0] };
    const list = splineFeatures([line, cusp], H, splineArcOf([line, cusp], H));
    const c = list.find((f) => f.kind === 'cusp');
    expect(c?.segment).toBe(1);
    expect(c?.t).toBeCloseTo(0.5, 9);
  });
});
