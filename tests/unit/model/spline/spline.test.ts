/**
 * The spline model: the lecture's segment is the 2-knot manual spline exactly; u locates
 * segments as the issue says; segments are derived once per spline object; joins are measured
 * from the polynomials; 1 000 knots are cheap and 1 001 are refused with a sentence.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, curveTangent, HERMITE_MATRIX } from '../../../../src/math/hermite';
import type { ComputedRule } from '../../../../src/math/splineRules';
import type { Vec2 } from '../../../../src/math/vec';
import {
  type Knot,
  locate,
  MAX_KNOTS,
  measureJoin,
  segmentCount,
  segments,
  splineOf,
  splinePoint,
  splineTangent,
} from '../../../../src/model/spline/spline';
import { geometryFromSpline, splineFromGeometry } from '../../../../src/model/spline/splineEdit';
import { arbGeometry, arbT } from '../../helpers';
import { arbManualSpline, splineFrom } from './splineArbitraries';

const RUNS = { numRuns: 500 };

describe('the lecture’s segment', () => {
  it('is the 2-knot manual spline: the same point and tangent bit for bit at every t', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (g, t) => {
        const s = splineFromGeometry(g);
        expect(splinePoint(s, t)).toEqual(curvePoint(g, t, HERMITE_MATRIX));
        expect(splineTangent(s, t)).toEqual(curveTangent(g, t, HERMITE_MATRIX));
      }),
      RUNS,
    );
  });

  it('converts both ways without loss; a longer or closed spline has no one-segment form', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        expect(geometryFromSpline(splineFromGeometry(g))).toEqual(g);
      }),
      RUNS,
    );
    const three = splineFrom(
      [
        [0, 0],
        [1, 1],
        [2, 0],
      ],
      { kind: 'natural' },
    );
    expect(geometryFromSpline(three)).toBeNull();
    expect(geometryFromSpline({ ...splineFromGeometry(arbGeometrySample), closed: true })).toBeNull();
  });
});
const arbGeometrySample = { p0: [0, 0], p1: [1, 0], dp0: [1, 1], dp1: [1, -1] } as const;

describe('locate', () => {
  const open = splineFrom(
    [
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ],
    { kind: 'natural' },
  );
  it('is segment ⌊u⌋ at t = u − ⌊u⌋, and u = n is the end of the last segment', () => {
    expect(locate(open, 0)).toEqual({ segment: 0, t: 0 });
    expect(locate(open, 1.25)).toEqual({ segment: 1, t: 0.25 });
    expect(locate(open, 2)).toEqual({ segment: 2, t: 0 });
    expect(locate(open, 3)).toEqual({ segment: 2, t: 1 });
  });
  it('clamps an open spline, wraps a closed one, and reads NaN as 0', () => {
    expect(locate(open, -1)).toEqual({ segment: 0, t: 0 });
    expect(locate(open, 7)).toEqual({ segment: 2, t: 1 });
    expect(locate(open, Number.NaN)).toEqual({ segment: 0, t: 0 });
    const closed = { ...open, closed: true };
    expect(segmentCount(closed)).toBe(4);
    expect(locate(closed, 4)).toEqual({ segment: 3, t: 1 });
    expect(locate(closed, 5.5)).toEqual({ segment: 1, t: 0.5 });
    expect(locate(closed, -0.5)).toEqual({ segment: 3, t: 0.5 });
  });
  it('always names a segment that exists, with t in [0, 1]', () => {
    fc.assert(
      fc.property(arbManualSpline, fc.double({ noNaN: true, min: -1e6, max: 1e6 }), (s, u) => {
        const at = locate(s, u);
        expect(at.segment).toBeGreaterThanOrEqual(0);
        expect(at.segment).toBeLessThan(segmentCount(s));
        expect(at.t >= 0 && at.t <= 1).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('segments', () => {
  it('are G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁], the last closing back to knot 0', () => {
    fc.assert(
      fc.property(arbManualSpline, (s) => {
        const all = segments(s);
        expect(all.length).toBe(segmentCount(s));
        all.forEach((g, i) => {
          const a = s.knots[i] as Knot;
          const b = s.knots[(i + 1) % s.knots.length] as Knot;
          expect(g).toEqual({ p0: a.p, p1: b.p, dp0: a.out, dp1: b.in });
        });
      }),
      RUNS,
    );
  });
});

describe('measureJoin', () => {
  const corner = splineOf(
    [
      { p: [0, 0], in: [1, 0], out: [1, 0], join: 'C0' },
      { p: [1, 0], in: [1, 0], out: [0, 2], join: 'C0' },
      { p: [1, 1], in: [0, 1], out: [0, 1], join: 'C0' },
    ],
    { kind: 'manual' },
    false,
  );
  it('reports the numbers of a right-angle corner and which continuities hold', () => {
    expect(corner.ok).toBe(true);
    if (!corner.ok) return;
    const j = measureJoin(corner.value, 1);
    expect(j?.c0).toBe(0);
    expect(j?.c1).toBeCloseTo(Math.sqrt(5), 12);
    expect(j?.g1).toBeCloseTo(Math.PI / 2, 12);
    expect(j?.holds).toEqual({ C0: true, C1: false, G1: false, C2: false });
  });
  it('has no join at an open spline’s ends or at a knot that is not there', () => {
    if (!corner.ok) return expect.fail('corner spline');
    expect(measureJoin(corner.value, 0)).toBeNull();
    expect(measureJoin(corner.value, 2)).toBeNull();
    expect(measureJoin(corner.value, 3)).toBeNull();
    expect(measureJoin(corner.value, 0.5)).toBeNull();
    expect(measureJoin({ ...corner.value, closed: true }, 0)).not.toBeNull();
  });
  it('gives no angle (not NaN) where a tangent vanishes', () => {
    const cusp = splineFrom(
      [
        [0, 0],
        [1, 0],
        [1, 0],
        [2, 0],
      ],
      { kind: 'catmull-rom', alpha: 0.5 },
    );
    expect(measureJoin(cusp, 1)?.g1).toBeNull();
  });
});

describe('size limits', () => {
  const many = (n: number): Knot[] =>
    Array.from({ length: n }, (_, i): Knot => {
      const p: Vec2 = [Math.cos(i * 0.1) * (1 + i / 100), Math.sin(i * 0.37)];
      return { p, in: [1, 0], out: [1, 0], join: 'C1' };
    });

  it('refuses 1 001 knots and 1 knot with a sentence naming the limit, never a throw', () => {
    expect(splineOf(many(1001), { kind: 'manual' }, false)).toEqual({
      ok: false,
      errors: ['A spline has at most 1 000 knots; 1 001 is too many.'],
    });
    expect(splineOf(many(1), { kind: 'manual' }, false)).toEqual({
      ok: false,
      errors: ['A spline needs at least 2 knots, not 1.'],
    });
    expect(splineOf(many(MAX_KNOTS), { kind: 'manual' }, true).ok).toBe(true);
  });

  // How long this takes is a bench row (scripts/bench-model.mjs), not an assertion here.
  it('derives 1 000 knots’ segments for every rule, open and closed', () => {
    const rules: ({ kind: 'manual' } | ComputedRule)[] = [
      { kind: 'manual' },
      { kind: 'catmull-rom', alpha: 0.5 },
      { kind: 'cardinal', tension: 0.3 },
      { kind: 'kb', tension: 0.1, bias: 0.2, continuity: -0.3 },
      { kind: 'natural' },
    ];
    for (const closed of [false, true])
      for (const rule of rules) {
        const all = segments({ closed, knots: many(MAX_KNOTS), rule });
        expect(all.length).toBe(closed ? 1000 : 999);
        expect(all.every((g) => [g.p0, g.p1, g.dp0, g.dp1].flat().every(Number.isFinite))).toBe(true);
      }
  });
});
