/**
 * The spline model (spline.ts): the lecture's segment is the 2-knot manual spline exactly; u
 * locates segments as the issue says; joins are measured from the polynomials; 1 000 knots are
 * derived and 1 001 are refused with a sentence. After a knot move the patched tangents and
 * segments equal a full computation exactly, for every rule, open or closed. The B-spline rule:
 * the knots are control points, each segment is the uniform B-spline matrix applied to four of
 * them, converted to a Hermite segment — the same curve as basisGeometry's sliding window, C2 at
 * every join, near (not through) its interior knots, starting and ending at the open ends' knots.
 * (Memo identity and segment reuse: tests/perf/model/spline.)
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, curveTangent, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import type { ComputedRule, TangentRule } from '../../../../src/math/splineRules';
import type { Vec2 } from '../../../../src/math/vec';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { slidingSegments } from '../../../../src/model/bases/basisGeometry';
import { hasHandle } from '../../../../src/model/canvas/handles';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { parseLink } from '../../../../src/model/io/link';
import { readSplineKeys, writeSplineKeys } from '../../../../src/model/io/splineLink';
import {
  type Knot,
  knotTangents,
  locate,
  MAX_KNOTS,
  measureJoin,
  type Spline,
  segmentCount,
  segments,
  splineOf,
  splinePoint,
  splineSize,
  splineTangent,
} from '../../../../src/model/spline/spline';
import { geometryFromSpline, splineFromGeometry, withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { ruleFormula } from '../../../../src/model/spline/splineTex';
import { splineScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { arbGeometry, arbT, expectClosePoint } from '../../helpers';
import { arbComputedRule, arbManualSpline, arbPoint, arbPoints, relTol, splineFrom } from './splineArbitraries';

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

describe('after a knot move', () => {
  const arbRule: fc.Arbitrary<TangentRule> = fc.oneof(arbComputedRule, fc.constant<TangentRule>({ kind: 'bspline' }));

  /** The same spline as a fresh object (no record of where it came from): computed from scratch. */
  const fresh = (s: Spline): Spline => ({ ...s, knots: s.knots.map((k) => ({ ...k })) });

  describe('patched tangents and segments after a knot move', () => {
    it('equal a full computation for every rule, open or closed, over a chain of moves (property)', () => {
      fc.assert(
        fc.property(
          arbPoints,
          arbRule,
          fc.boolean(),
          fc.array(fc.tuple(fc.nat(), arbPoint), { minLength: 1, maxLength: 6 }),
          (points, rule, closed, moves) => {
            let s = splineFrom(points, rule, closed);
            segments(s); // the first spline's results are memoised, as in the app
            for (const [k, p] of moves) {
              s = withKnotMoved(s, k % points.length, p);
              const full = fresh(s);
              expect(knotTangents(s)).toEqual(knotTangents(full));
              expect(segments(s)).toEqual(segments(full));
              expect(splineSize(s)).toBe(splineSize(full));
            }
          },
        ),
        { numRuns: 500 },
      );
    });
  });
});

describe('bspline rule', () => {
  const BSPLINE_M = registeredChoice('bspline').matrix;

  describe('the B-spline rule', () => {
    it('draws the uniform B-spline of its knots: the same curve as the sliding window through M_BS (property)', () => {
      fc.assert(
        fc.property(arbPoints, fc.boolean(), (points, closed) => {
          const s = splineFrom(points, { kind: 'bspline' }, closed);
          const mine = segments(s);
          const window = slidingSegments(points, closed, BSPLINE_M);
          expect(mine).toHaveLength(window.length);
          const tol = relTol(s) * 10;
          mine.forEach((g, i) => {
            const w = window[i];
            if (!w) throw new Error('no window segment');
            for (const t of [0, 0.37, 1])
              expectClosePoint(curvePoint(g, t, HERMITE_MATRIX), curvePoint(w, t, HERMITE_MATRIX), tol);
          });
        }),
      );
    });

    it('is C2 at every join (the badges measure it) and starts and ends at the open ends’ knots', () => {
      fc.assert(
        fc.property(arbPoints, (points) => {
          const s = splineFrom(points, { kind: 'bspline' }, false);
          for (let j = 1; j < points.length - 1; j++) {
            const m = measureJoin(s, j);
            expect(m?.c1 ?? 1).toBeLessThanOrEqual(relTol(s) * 10);
            expect(m?.c2 ?? 1).toBeLessThanOrEqual(relTol(s) * 100);
          }
          const segs = segments(s);
          expectClosePoint(segs[0]?.p0 ?? [Number.NaN, 0], points[0] ?? [0, 0], relTol(s));
          expectClosePoint(
            segs[segs.length - 1]?.p1 ?? [Number.NaN, 0],
            points[points.length - 1] ?? [0, 0],
            relTol(s),
          );
        }),
      );
    });

    it('approximates: an interior knot off the line of its neighbours is not on the curve; Catmull-Rom passes through it', () => {
      const pts: [number, number][] = [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
      ];
      const bs = segments(splineFrom(pts, { kind: 'bspline' }));
      const cr = segments(splineFrom(pts, { kind: 'catmull-rom', alpha: 0 }));
      expect(Math.hypot((bs[1]?.p0[0] ?? 0) - 1, (bs[1]?.p0[1] ?? 0) - 1)).toBeGreaterThan(0.2); // (P0 + 4P1 + P2)/6
      expectClosePoint(cr[1]?.p0 ?? [0, 0], [1, 1], 1e-12);
      // Same tangents at the joints: (Pᵢ₊₁ − Pᵢ₋₁)/2, uniform Catmull-Rom's.
      expectClosePoint(bs[1]?.dp0 ?? [0, 0], cr[1]?.dp0 ?? [1, 1], 1e-12);
    });

    it('has no tangent handles; its links say rule=bspline and read back; its formula has live numbers', () => {
      const s = splineFrom(
        [
          [-1, 0],
          [0, 1],
          [1, 0],
        ],
        { kind: 'bspline' },
      );
      const scene = splineScene(s, 0.5, 'hermite');
      expect(hasHandle(scene, 1, 'p')).toBe(true);
      expect(hasHandle(scene, 1, 'in')).toBe(false);
      expect(hasHandle(scene, 1, 'out')).toBe(false);
      const keys = writeSplineKeys(s, 0.5);
      expect(keys.join('&')).toContain('rule=bspline');
      const back = readSplineKeys(new Map(keys.map((k) => k.split('=') as [string, string])));
      expect(back.ok && back.value.spline.rule).toEqual({ kind: 'bspline' });
      expect(parseLink('#knots=0,0;1,1;2,0&rule=bspline&u=1').ok).toBe(true);
      const f = ruleFormula(s, 1);
      expect(f.tex).toContain('\\tfrac{1}{6}');
      expect(f.slots.length).toBeGreaterThanOrEqual(4);
    });

    it('the canvas shows the control polygon and every knot, within the marks a spline may need', () => {
      const pts = Array.from({ length: 50 }, (_, i): [number, number] => [i / 10 - 2, Math.sin(i)]);
      const state = initialState(splineScene(splineFrom(pts, { kind: 'bspline' }), 10.5, 'hermite'));
      const list = fillDisplayList(createDisplayList(), state, fitView(WORLD_FRAME, 1000, 700, 1));
      // 49 polygon edges + 50 discs + p′(t) and p(t) (no hover): exactly.
      expect(list.markCount).toBe(49 + 50 + 2);
    });
  });
});
