import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { createDisplayList, type DisplayCurve, fillDisplayList } from '../../../../src/model/display/display';
import { createMark, MARK_FIELD, MARK_FLOATS, markAt } from '../../../../src/model/display/displayMarks';
import { createMarkShape, curveEndInto, gridLineKind, markShapeAt } from '../../../../src/model/display/shapes';
import { defaultScene, sceneSegment, TANGENT_DISPLAY_SCALE, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { arbGeometry, expectClosePoint } from '../../helpers';

const view = fitView(WORLD_FRAME, 1000, 700, 1);

describe('markAt: the one reader of the writer’s layout', () => {
  it('reads the lecture’s handles and tangent arrows back as writeMarks meant them', () => {
    const state = initialState(defaultScene());
    const list = fillDisplayList(createDisplayList(), state, view);
    const g = sceneSegment(state.scene);
    const marks = Array.from({ length: list.markCount }, (_, i) => ({ ...markAt(list.marks, i, createMark()) }));
    // p0's handle: a disc at p0, 9 px with a 2 px outline, opaque, no head.
    const p0 = marks.find((m) => m.ax === g.p0[0] && m.ay === g.p0[1] && m.bx === m.ax && m.by === m.ay);
    expect(p0).toMatchObject({ radius: 9, ring: 2, head: 0, inset: 0, alpha: 1 });
    // p′1's arrow ends at p1, pulled back 11 px short of its disc, with a 16 px head.
    const dp1 = marks.find((m) => m.bx === g.p1[0] && m.by === g.p1[1] && m.head > 0);
    expect(dp1).toMatchObject({ head: 16, inset: 11, radius: 2.5, ring: 1.5 });
    expect(dp1?.ax).toBeCloseTo(g.p1[0] - TANGENT_DISPLAY_SCALE * g.dp1[0], 12);
  });

  it('every field comes from its own offset', () => {
    const data = new Float64Array(3 * MARK_FLOATS).map((_, k) => k + 0.5);
    const m = markAt(data, 2, createMark());
    for (const [name, offset] of Object.entries(MARK_FIELD))
      expect(m[name as keyof typeof m]).toBe(2 * 12 + offset + 0.5);
  });
});

describe('markShapeAt', () => {
  const one = (fields: Partial<Record<keyof typeof MARK_FIELD, number>>) => {
    const data = new Float64Array(MARK_FLOATS);
    for (const [k, v] of Object.entries(fields)) data[MARK_FIELD[k as keyof typeof MARK_FIELD]] = v;
    return data;
  };
  const id = (x: number) => x;

  it('a disc has no shaft and no head, whatever its outline', () => {
    const s = markShapeAt(one({ ax: 3, ay: 4, bx: 3, by: 4, radius: 9, ring: 2 }), 0, id, id, 2, createMarkShape());
    expect(s).toMatchObject({ disc: true, shaft: 0, head: 0, radius: 18, ring: 4, ux: 1, uy: 0, ax: 3, ay: 4 });
  });

  it('an arrow: the tip pulled back by the inset, the shaft ends 0.8 head before it, sizes × scale', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 40, max: 400, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.5, max: 3, noNaN: true }),
        (length, angle, scale) => {
          const data = one({
            bx: length * Math.cos(angle),
            by: length * Math.sin(angle),
            radius: 2,
            head: 5,
            inset: 3,
          });
          // An output with y down flips the direction's y.
          const s = markShapeAt(data, 0, id, (y) => -y, scale, createMarkShape());
          expect(s.disc).toBe(false);
          expect(s.ux).toBeCloseTo(Math.cos(angle), 9);
          expect(s.uy).toBeCloseTo(-Math.sin(angle), 9);
          expect(s.len).toBeCloseTo(length - 3 * scale, 9);
          expect(s.head).toBeCloseTo(5 * scale, 12);
          expect(s.shaft).toBeCloseTo(s.len - 0.8 * s.head, 9);
          expect(s.headHalfWidth).toBeCloseTo(Math.max(0.55 * 5, 1.8 * 2) * scale, 12);
        },
      ),
    );
  });
});

describe('curveEndInto: the round caps’ ends', () => {
  const curveOf = (segments: DisplayCurve['segments']): DisplayCurve => ({
    segments,
    closed: false,
    basis: HERMITE_MATRIX,
    widthCss: 5,
    color: [0, 0, 0, 1],
    dashes: 0,
  });
  const ctrl = new Float64Array(8);
  const out = new Float64Array(4);

  it('face away from the curve: against p′0 at the start, along p′1 at the end', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        fc.pre(Math.hypot(...g.dp0) > 1e-3 && Math.hypot(...g.dp1) > 1e-3);
        const c = curveOf([g]);
        expect(curveEndInto(c, 'start', 100, ctrl, out)).toBe(true);
        expectClosePoint([out[0] ?? Number.NaN, out[1] ?? Number.NaN], g.p0);
        const cross0 = (out[2] ?? 0) * g.dp0[1] - (out[3] ?? 0) * g.dp0[0];
        expect(Math.abs(cross0)).toBeLessThan(1e-9 * (1 + Math.hypot(...g.dp0) ** 2));
        expect((out[2] ?? 0) * g.dp0[0] + (out[3] ?? 0) * g.dp0[1]).toBeLessThan(0);
        expect(curveEndInto(c, 'end', 100, ctrl, out)).toBe(true);
        expectClosePoint([out[0] ?? Number.NaN, out[1] ?? Number.NaN], g.p1);
        expect((out[2] ?? 0) * g.dp1[0] + (out[3] ?? 0) * g.dp1[1]).toBeGreaterThan(0);
      }),
    );
  });

  it('a zero end tangent looks past its control point; no segments, no cap', () => {
    const g = { p0: [0, 0], p1: [1, 0], dp0: [0, 0], dp1: [0, 0] } as const;
    expect(curveEndInto(curveOf([g]), 'start', 100, ctrl, out)).toBe(true);
    expect(Math.sign(out[2] ?? 0)).toBe(-1); // away from p1, the next distinct control point
    expect(curveEndInto(curveOf([]), 'end', 100, ctrl, out)).toBe(false);
  });
});

describe('the grid’s lines', () => {
  it('are the axis at 0, major every fourth step either side, minor between', () => {
    expect([-8, -5, -4, -1, 0, 1, 3, 4, 12].map(gridLineKind)).toEqual([1, 0, 1, 0, 2, 0, 0, 1, 1]);
    // an index that a float division left a hair off a whole number is still that line
    expect(gridLineKind(3.9999999999)).toBe(1);
    expect(gridLineKind(-1e-12)).toBe(2);
  });
});
