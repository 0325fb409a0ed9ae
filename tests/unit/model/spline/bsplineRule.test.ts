/**
 * The B-spline rule (docs/splines.md): the knots are control points, each segment is the uniform
 * B-spline matrix applied to four of them, converted to a Hermite segment for the renderers, the
 * badges and the link — so it is the same curve as basisGeometry's sliding window, it is C2 at
 * every join, it passes near (not through) its interior knots and starts and ends at the open
 * ends' knots (reflected phantoms), and Catmull-Rom on the same knots interpolates them.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { slidingSegments } from '../../../../src/model/bases/basisGeometry';
import { hasHandle } from '../../../../src/model/canvas/handles';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { parseLink } from '../../../../src/model/io/link';
import { readSplineKeys, writeSplineKeys } from '../../../../src/model/io/splineLink';
import { measureJoin, segments } from '../../../../src/model/spline/spline';
import { ruleFormula } from '../../../../src/model/spline/splineTex';
import { splineScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';
import { arbPoints, relTol, splineFrom } from './splineArbitraries';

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
        expectClosePoint(segs[segs.length - 1]?.p1 ?? [Number.NaN, 0], points[points.length - 1] ?? [0, 0], relTol(s));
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
