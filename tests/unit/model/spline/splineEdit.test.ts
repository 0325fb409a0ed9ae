/**
 * Editing: drags keep the knot's join (C1: equal derivatives, G1: parallel with free lengths);
 * a knot inserted on the curve leaves a manual curve unchanged; computed rules bake to manual
 * without a jump; counts stay within 2 … 1 000 with error values, not throws.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../../../src/math/vec';
import {
  type Knot,
  MAX_KNOTS,
  measureJoin,
  type Spline,
  segmentCount,
  splinePoint,
  splineTangent,
} from '../../../../src/model/spline/spline';
import {
  deleteKnot,
  insertKnot,
  joinOf,
  setClosed,
  withJoin,
  withKnotMoved,
  withRule,
  withTangentDragged,
} from '../../../../src/model/spline/splineEdit';
import { expectClosePoint } from '../../helpers';
import { arbComputedSpline, arbJoin, arbManualSpline, arbPoint, maxGap, relTol, splineFrom } from './splineArbitraries';

const RUNS = { numRuns: 300 };
const arbDrag = fc.tuple(fc.nat(), fc.constantFrom<'in' | 'out'>('in', 'out'), arbPoint);

/** A manual spline whose every knot already satisfies its join (set through withJoin). */
const arbJoinedSpline = fc
  .tuple(arbManualSpline, fc.array(arbJoin, { minLength: 10, maxLength: 10 }))
  .map(([s, joins]) => {
    let joined: Spline = { ...s, knots: s.knots.map((k) => ({ ...k, join: 'C0' as const })) };
    for (let i = 0; i < s.knots.length; i++) joined = withJoin(joined, i, joins[i] ?? 'C0');
    return joined;
  });

/** Is a knot's join satisfied by the curve (measured, not read from the knot)? */
function joinHolds(s: Spline, i: number): boolean {
  const k = s.knots[i] as Knot;
  const j = measureJoin(s, i);
  if (j === null) return true; // an open end has no join
  if (k.join === 'C1') return j.holds.C1;
  if (k.join === 'G1') return j.holds.G1 || j.g1 === null; // a zero tangent has no direction to keep
  return j.holds.C0;
}

describe('dragging a tangent', () => {
  it('keeps every knot’s join: C1 joins have equal derivatives, G1 joins parallel ones', () => {
    fc.assert(
      fc.property(arbJoinedSpline, fc.array(arbDrag, { maxLength: 8 }), (start, drags) => {
        let s = start;
        for (const [i, role, v] of drags) s = withTangentDragged(s, i % s.knots.length, role, v);
        for (let i = 0; i < s.knots.length; i++) expect(joinHolds(s, i), `knot ${i} (${s.knots[i]?.join})`).toBe(true);
      }),
      RUNS,
    );
  });

  it('G1 turns the other tangent but keeps its length; C0 leaves it alone; C1 copies it', () => {
    const knot = (join: Knot['join']): Spline => ({
      closed: false,
      rule: { kind: 'manual' },
      knots: [
        { p: [0, 0], in: [1, 0], out: [1, 0], join: 'C1' },
        { p: [1, 0], in: [2, 0], out: [2, 0], join },
        { p: [2, 0], in: [1, 0], out: [1, 0], join: 'C1' },
      ],
    });
    const dragged = (join: Knot['join']) => withTangentDragged(knot(join), 1, 'out', [0, 3]).knots[1];
    expect(dragged('G1')).toEqual({ p: [1, 0], in: [0, 2], out: [0, 3], join: 'G1' });
    expect(dragged('C0')).toEqual({ p: [1, 0], in: [2, 0], out: [0, 3], join: 'C0' });
    expect(dragged('C1')).toEqual({ p: [1, 0], in: [0, 3], out: [0, 3], join: 'C1' });
    const inDragged = withTangentDragged(knot('G1'), 1, 'in', [0, -4]).knots[1];
    expect(inDragged).toEqual({ p: [1, 0], in: [0, -4], out: [0, -2], join: 'G1' });
  });

  it('on a computed rule bakes it to manual first, so the rest of the curve does not move', () => {
    fc.assert(
      fc.property(arbComputedSpline, arbDrag, (s, [i, role, v]) => {
        const k = i % s.knots.length;
        const baked = withRule(s, { kind: 'manual' });
        expect(maxGap(baked, s)).toBeLessThanOrEqual(relTol(s));
        for (let j = 0; j < baked.knots.length; j++) expect(joinHolds(baked, j), `baked knot ${j}`).toBe(true);
        const after = withTangentDragged(s, k, role, v);
        expect(after.rule.kind).toBe('manual');
        expect(role === 'out' ? after.knots[k]?.out : after.knots[k]?.in).toEqual(v);
      }),
      RUNS,
    );
  });
});

describe('moving a knot', () => {
  it('moves its point only; the same object comes back when nothing moved or the knot is not there', () => {
    fc.assert(
      fc.property(arbManualSpline, fc.nat(), arbPoint, (s, i, p) => {
        const k = i % s.knots.length;
        const moved = withKnotMoved(s, k, p);
        expect(moved.knots[k]).toEqual({ ...(s.knots[k] as Knot), p });
        expect(moved.knots.filter((_, j) => j !== k)).toEqual(s.knots.filter((_, j) => j !== k));
        expect(withKnotMoved(s, k, s.knots[k]?.p ?? [0, 0])).toBe(s);
        expect(withKnotMoved(s, s.knots.length, p)).toBe(s);
        const [x, y] = s.knots[k]?.p ?? [0, 0];
        expect(withKnotMoved(s, k, [x, y + 1]).knots[k]?.p).toEqual([x, y + 1]); // a vertical drag moves it too
      }),
      RUNS,
    );
  });
});

describe('inserting a knot', () => {
  const arbInsert = fc.tuple(fc.nat(), fc.double({ min: 1e-3, max: 1 - 1e-3, noNaN: true }));

  it('on a manual curve leaves the curve unchanged (max distance < 1e-9 × size)', () => {
    fc.assert(
      fc.property(arbManualSpline, arbInsert, (s, [seg, t]) => {
        const segment = seg % segmentCount(s);
        const r = insertKnot(s, segment, t);
        if (!r.ok) return expect.fail(r.errors.join(' '));
        const after = r.value;
        expect(after.knots.length).toBe(s.knots.length + 1);
        const tol = relTol(s);
        // Old u ↦ new u: the split segment's halves run over [segment, segment + 1] and [+1, +2].
        const newU = (u: number): number => {
          if (u <= segment) return u;
          if (u >= segment + 1) return u + 1;
          const local = u - segment;
          return local <= t ? segment + local / t : segment + 1 + (local - t) / (1 - t);
        };
        for (let k = 0; k <= segmentCount(s) * 32; k++) {
          const u = k / 32;
          expectClosePoint(splinePoint(after, newU(u)), splinePoint(s, u), tol);
        }
        expectClosePoint(after.knots[segment + 1]?.p ?? [Number.NaN, 0], splinePoint(s, segment + t), tol);
      }),
      RUNS,
    );
  });

  it('makes the new knot G1 (in = p′t, out = p′(1 − t)) and keeps every join satisfied', () => {
    fc.assert(
      fc.property(arbJoinedSpline, arbInsert, (s, [seg, t]) => {
        const segment = seg % segmentCount(s);
        const r = insertKnot(s, segment, t);
        if (!r.ok) return expect.fail(r.errors.join(' '));
        const d = splineTangent(s, segment + t);
        const added = r.value.knots[segment + 1] as Knot;
        expectClosePoint(added.in, [d[0] * t, d[1] * t], relTol(s));
        expectClosePoint(added.out, [d[0] * (1 - t), d[1] * (1 - t)], relTol(s));
        for (let i = 0; i < r.value.knots.length; i++) expect(joinHolds(r.value, i), `knot ${i}`).toBe(true);
      }),
      RUNS,
    );
  });

  it('on a computed rule puts the knot on the old curve and keeps the rule', () => {
    fc.assert(
      fc.property(arbComputedSpline, arbInsert, (s, [seg, t]) => {
        const segment = seg % segmentCount(s);
        const r = insertKnot(s, segment, t);
        if (!r.ok) return expect.fail(r.errors.join(' '));
        expect(r.value.rule).toBe(s.rule);
        expectClosePoint(r.value.knots[segment + 1]?.p ?? [Number.NaN, 0], splinePoint(s, segment + t), relTol(s));
      }),
      RUNS,
    );
  });

  it('refuses a 1 001st knot, t outside (0, 1) and a missing segment, with sentences', () => {
    const full = splineFrom(
      Array.from({ length: MAX_KNOTS }, (_, i): Vec2 => [i, 0]),
      { kind: 'cardinal', tension: 0 },
    );
    expect(insertKnot(full, 3, 0.5)).toEqual({
      ok: false,
      errors: ['Cannot insert a knot: a spline has at most 1 000 knots; 1 001 is too many.'],
    });
    const two = splineFrom(
      [
        [0, 0],
        [1, 0],
      ],
      { kind: 'natural' },
    );
    expect(insertKnot(two, 0, 0)).toEqual({ ok: false, errors: [expect.stringMatching(/0 < t < 1/)] });
    expect(insertKnot(two, 0, 1).ok).toBe(false);
    expect(insertKnot(two, 0, Number.NaN).ok).toBe(false);
    expect(insertKnot(two, 1, 0.5)).toEqual({ ok: false, errors: [expect.stringMatching(/no segment 1.*0 … 0/)] });
  });
});

describe('deleting a knot and closing', () => {
  it('removes exactly that knot, down to 2; then an error', () => {
    fc.assert(
      fc.property(arbManualSpline, fc.nat(), (s, i) => {
        const k = i % s.knots.length;
        const r = deleteKnot(s, k);
        if (s.knots.length === 2) {
          expect(r).toEqual({ ok: false, errors: ['Cannot delete a knot: a spline needs at least 2 knots, not 1.'] });
          return;
        }
        if (!r.ok) return expect.fail(r.errors.join(' '));
        expect(r.value.knots).toEqual(s.knots.filter((_, j) => j !== k));
      }),
      RUNS,
    );
  });

  it('closing adds the segment back to knot 0; opening again is the same curve', () => {
    fc.assert(
      fc.property(arbManualSpline, (s) => {
        const closed = setClosed(s, true);
        expect(segmentCount(closed)).toBe(s.knots.length);
        expect(setClosed(closed, true)).toBe(closed);
        expectClosePoint(splinePoint(closed, segmentCount(closed)), s.knots[0]?.p ?? [0, 0], relTol(s));
        expect(setClosed(closed, false).knots).toBe(closed.knots);
      }),
      RUNS,
    );
  });
});

describe('joinOf', () => {
  it('names what two tangents satisfy', () => {
    expect(joinOf([1, 2], [1, 2])).toBe('C1');
    expect(joinOf([1, 2], [2, 4])).toBe('G1');
    expect(joinOf([1, 2], [-1, -2])).toBe('C0');
    expect(joinOf([1, 0], [0, 1])).toBe('C0');
  });
});
