/**
 * The tangent rules against CURVES.md: every rule interpolates its knots; the special cases
 * agree (cardinal c = 0, Catmull-Rom α = 0, KB T = B = C = 0 are all the uniform rule written out
 * here independently); KB's C = −1 makes corners; natural splines are C2 with p″ = 0 at open ends;
 * centripetal Catmull-Rom stays finite on coincident knots.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { neighbourPoint } from '../../../src/math/splineRules';
import type { Vec2 } from '../../../src/math/vec';
import {
  knotTangents,
  measureJoin,
  segmentCount,
  segments,
  splinePoint,
  splineSecondDerivative,
  splineTangent,
} from '../../../src/model/spline/spline';
import { expectClosePoint } from '../helpers';
import { arbComputedRule, arbPoints, maxGap, relTol, splineFrom } from '../model/spline/splineArbitraries';

const RUNS = { numRuns: 300 };

/** The uniform Catmull-Rom tangent, (pᵢ₊₁ − pᵢ₋₁)/2, with CURVES.md's phantom points typed out here. */
function uniformTangent(points: readonly Vec2[], i: number, closed: boolean): Vec2 {
  const n = points.length;
  const p = (j: number): Vec2 => points[((j % n) + n) % n] ?? [0, 0];
  const first = p(0);
  const second = p(1);
  const last = p(n - 1);
  const beforeLast = p(n - 2);
  const prev: Vec2 = !closed && i === 0 ? [2 * first[0] - second[0], 2 * first[1] - second[1]] : p(i - 1);
  const next: Vec2 = !closed && i === n - 1 ? [2 * last[0] - beforeLast[0], 2 * last[1] - beforeLast[1]] : p(i + 1);
  return [(next[0] - prev[0]) / 2, (next[1] - prev[1]) / 2];
}

describe('phantom end points', () => {
  it('reflect the neighbour when open and wrap when closed', () => {
    const pts: Vec2[] = [
      [0, 0],
      [1, 2],
      [3, 3],
    ];
    expect(neighbourPoint(pts, -1, false)).toEqual([-1, -2]);
    expect(neighbourPoint(pts, 3, false)).toEqual([5, 4]);
    expect(neighbourPoint(pts, -1, true)).toEqual([3, 3]);
    expect(neighbourPoint(pts, 3, true)).toEqual([0, 0]);
  });
});

describe('every rule', () => {
  it('interpolates its knots (u = i is knot i; closed: u = n is knot 0 again)', () => {
    fc.assert(
      fc.property(arbPoints, arbComputedRule, fc.boolean(), (points, rule, closed) => {
        const s = splineFrom(points, rule, closed);
        const tol = relTol(s);
        for (let i = 0; i <= segmentCount(s); i++)
          expectClosePoint(splinePoint(s, i), points[i % points.length] ?? [0, 0], tol);
      }),
      RUNS,
    );
  });

  it('gives finite tangents (no NaN), also for coincident knots', () => {
    const clustered = fc.array(
      fc.tuple(
        fc.integer({ min: 0, max: 2 }),
        fc.integer({ min: 0, max: 2 }),
        fc.constantFrom(0, 1e-300, 5e-324, 1e-12),
      ),
      { minLength: 2, maxLength: 8 },
    );
    fc.assert(
      fc.property(clustered, arbComputedRule, fc.boolean(), (cells, rule, closed) => {
        const points = cells.map(([x, y, e]): Vec2 => [x + e, y]);
        const s = splineFrom(points, rule, closed);
        for (const g of segments(s))
          for (const v of [g.dp0, g.dp1]) expect(Number.isFinite(v[0]) && Number.isFinite(v[1])).toBe(true);
        for (let u = 0; u <= segmentCount(s); u += 0.25) {
          const p = splinePoint(s, u);
          expect(Number.isFinite(p[0]) && Number.isFinite(p[1])).toBe(true);
        }
      }),
      RUNS,
    );
  });
});

describe('Catmull-Rom', () => {
  it('with α = 0 is the uniform rule (pᵢ₊₁ − pᵢ₋₁)/2, in = out', () => {
    fc.assert(
      fc.property(arbPoints, fc.boolean(), (points, closed) => {
        const { ins, outs } = knotTangents(splineFrom(points, { kind: 'catmull-rom', alpha: 0 }, closed));
        points.forEach((_, i) => {
          const m = uniformTangent(points, i, closed);
          expectClosePoint(ins[i] ?? [Number.NaN, 0], m, 1e-12 * 200);
          expectClosePoint(outs[i] ?? [Number.NaN, 0], m, 1e-12 * 200);
        });
      }),
      RUNS,
    );
  });

  it('centripetal and chordal are G1 in u, with in and out scaled by the two knot intervals', () => {
    const s = splineFrom(
      [
        [0, 0],
        [1, 0],
        [5, 3],
        [6, 0],
      ],
      { kind: 'catmull-rom', alpha: 0.5 },
    );
    const j = measureJoin(s, 1);
    expect(j?.holds.G1).toBe(true);
    expect(j?.holds.C1).toBe(false); // intervals 1 and √5 differ: d/du jumps (CURVES.md)
    const { ins, outs } = knotTangents(s);
    const ratio = Math.hypot(...(outs[1] ?? [0, 0])) / Math.hypot(...(ins[1] ?? [0, 0]));
    expect(ratio).toBeCloseTo(Math.sqrt(5), 12); // out/in = dᵢ/dᵢ₋₁ = 5^½ / 1^½
  });

  it('centripetal matches the Barry–Goldman pyramid on the knot parameter', () => {
    // An independent evaluation: Yuksel et al.'s recursive lerps over tⱼ₊₁ = tⱼ + |Δ|^α.
    fc.assert(
      fc.property(
        arbPoints.filter((p) => p.length >= 4),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, local) => {
          const alpha = 0.5;
          const s = splineFrom(points, { kind: 'catmull-rom', alpha });
          const [p0, p1, p2, p3] = [points[0], points[1], points[2], points[3]] as [Vec2, Vec2, Vec2, Vec2];
          const gap = (a: Vec2, b: Vec2) => Math.hypot(b[0] - a[0], b[1] - a[1]) ** alpha;
          const t0 = 0;
          const t1 = t0 + gap(p0, p1);
          const t2 = t1 + gap(p1, p2);
          const t3 = t2 + gap(p2, p3);
          fc.pre(t1 - t0 > 1e-3 && t2 - t1 > 1e-3 && t3 - t2 > 1e-3);
          const mix = (a: Vec2, b: Vec2, ta: number, tb: number, t: number): Vec2 => {
            const w = (t - ta) / (tb - ta);
            return [a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])];
          };
          const t = t1 + local * (t2 - t1);
          const a1 = mix(p0, p1, t0, t1, t);
          const a2 = mix(p1, p2, t1, t2, t);
          const a3 = mix(p2, p3, t2, t3, t);
          const b1 = mix(a1, a2, t0, t2, t);
          const b2 = mix(a2, a3, t1, t3, t);
          const c = mix(b1, b2, t1, t2, t);
          expectClosePoint(splinePoint(s, 1 + local), c, 1e-7 * Math.max(1, Math.hypot(...c)));
        },
      ),
      RUNS,
    );
  });
});

describe('cardinal', () => {
  it('with c = 0 equals uniform Catmull-Rom (and Catmull-Rom α = 0), point for point', () => {
    fc.assert(
      fc.property(arbPoints, fc.boolean(), (points, closed) => {
        const cardinal = splineFrom(points, { kind: 'cardinal', tension: 0 }, closed);
        const uniform = splineFrom(points, { kind: 'catmull-rom', alpha: 0 }, closed);
        expect(maxGap(cardinal, uniform)).toBeLessThanOrEqual(relTol(uniform));
      }),
      RUNS,
    );
  });

  it('is (1 − c)(pᵢ₊₁ − pᵢ₋₁)/2 and C1 at every interior knot', () => {
    fc.assert(
      fc.property(arbPoints, fc.double({ min: -1, max: 1, noNaN: true }), fc.boolean(), (points, c, closed) => {
        const s = splineFrom(points, { kind: 'cardinal', tension: c }, closed);
        const { outs } = knotTangents(s);
        points.forEach((_, i) => {
          const m = uniformTangent(points, i, closed);
          expectClosePoint(outs[i] ?? [Number.NaN, 0], [(1 - c) * m[0], (1 - c) * m[1]], 1e-12 * 400);
          expect(measureJoin(s, i)?.holds.C1 ?? true).toBe(true);
        });
      }),
      RUNS,
    );
  });
});

describe('Kochanek–Bartels', () => {
  it('with T = B = C = 0 equals Catmull-Rom', () => {
    fc.assert(
      fc.property(arbPoints, fc.boolean(), (points, closed) => {
        const kb = splineFrom(points, { kind: 'kb', tension: 0, bias: 0, continuity: 0 }, closed);
        const cr = splineFrom(points, { kind: 'catmull-rom', alpha: 0 }, closed);
        expect(maxGap(kb, cr)).toBeLessThanOrEqual(relTol(cr));
      }),
      RUNS,
    );
  });

  it('with C = −1 makes corners: in along Δ⁻, out along Δ⁺', () => {
    const arbT = fc.double({ min: -1, max: 0.9, noNaN: true });
    const arbB = fc.double({ min: -0.9, max: 0.9, noNaN: true });
    fc.assert(
      fc.property(arbPoints, arbT, arbB, fc.boolean(), (points, tension, bias, closed) => {
        const { ins, outs } = knotTangents(splineFrom(points, { kind: 'kb', tension, bias, continuity: -1 }, closed));
        points.forEach((p, i) => {
          const prev = neighbourPoint(points, i - 1, closed);
          const next = neighbourPoint(points, i + 1, closed);
          const along = (v: Vec2, d: Vec2, k: number) => expectClosePoint(v, [k * d[0], k * d[1]], 1e-12 * 800);
          along(ins[i] ?? [Number.NaN, 0], [p[0] - prev[0], p[1] - prev[1]], (1 - tension) * (1 + bias));
          along(outs[i] ?? [Number.NaN, 0], [next[0] - p[0], next[1] - p[1]], (1 - tension) * (1 - bias));
        });
      }),
      RUNS,
    );
  });
});

describe('natural C2', () => {
  it('open: p″ is continuous at interior knots and 0 at both ends', () => {
    fc.assert(
      fc.property(arbPoints, (points) => {
        const s = splineFrom(points, { kind: 'natural' });
        const tol = 1e-9 * Math.max(1, Math.hypot(...points.flat()));
        for (let i = 1; i < points.length - 1; i++) {
          const j = measureJoin(s, i);
          expect(j?.holds.C2, `knot ${i}: p″ jumps by ${j?.c2}`).toBe(true);
          expect(j?.holds.C1).toBe(true);
        }
        expectClosePoint(splineSecondDerivative(s, 0), [0, 0], tol);
        expectClosePoint(splineSecondDerivative(s, segmentCount(s)), [0, 0], tol);
      }),
      RUNS,
    );
  });

  it('a tiny curve far from the origin still measures its C2 joins (tolerance floored at the coordinates’ resolution)', () => {
    // fast-check's counterexample from a CI run: 1.7e-4 across at y ≈ −100
    const s = splineFrom(
      [
        [0, -99.99982946982014],
        [0, -99.99994315671486],
        [0, -99.99982946987788],
      ],
      { kind: 'natural' },
      true,
    );
    for (let i = 0; i < 3; i++) expect(measureJoin(s, i)?.holds.C2, `knot ${i}`).toBe(true);
  });

  it('closed: p″ is continuous at every knot, knot 0 included', () => {
    fc.assert(
      fc.property(arbPoints, (points) => {
        const s = splineFrom(points, { kind: 'natural' }, true);
        for (let i = 0; i < points.length; i++) expect(measureJoin(s, i)?.holds.C2, `knot ${i}`).toBe(true);
      }),
      RUNS,
    );
  });

  it('solves the 2-knot case as the straight segment (m0 = m1 = p1 − p0)', () => {
    const s = splineFrom(
      [
        [0, 0],
        [3, 1],
      ],
      { kind: 'natural' },
    );
    expectClosePoint(splineTangent(s, 0), [3, 1], 1e-12);
    expectClosePoint(splineTangent(s, 1), [3, 1], 1e-12);
  });
});
