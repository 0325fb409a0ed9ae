import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { GEOMETRY_KEYS } from '../../../../src/math/hermite';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { allHandles, handlePosition, tangentFolded } from '../../../../src/model/canvas/handles';
import { MARK_FLOATS, MAX_MARKS } from '../../../../src/model/display/display';
import { marksNeeded, segmentRgb, writeMarks } from '../../../../src/model/display/displayMarks';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from '../../../../src/model/display/palette';
import { MAX_KNOTS, type Spline } from '../../../../src/model/spline/spline';
import { entryColour } from '../../../../src/model/spline/splineText';
import type { AppState } from '../../../../src/model/state/intents';
import type { Scene } from '../../../../src/model/state/scene';
import {
  defaultScene as lectureDefault,
  sceneSegment,
  sceneSegmentCount,
  segmentIndex,
} from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { arbComputedSpline, arbManualSpline } from '../spline/splineArbitraries';

const arbSpline = fc.oneof(arbManualSpline, arbComputedSpline);
const stateOf = (spline: Spline, u: number, extra: Partial<AppState> = {}): AppState => ({
  ...initialState({ spline, u, mode: 'hermite', basis: HERMITE_CHOICE } as Scene),
  ...extra,
});
const marksOf = (out: Float64Array, count: number) =>
  Array.from({ length: count }, (_, i) => Array.from(out.subarray(i * MARK_FLOATS, (i + 1) * MARK_FLOATS)));
/** The segment under u's discs: p0, p1 and each tangent tip that does not fold into its knot at 100 px per unit. */
const segmentDiscs = (state: AppState): number => {
  const g = sceneSegment(state.scene);
  const tips = [g.dp0, g.dp1].filter((v) => !tangentFolded(state.scene, v[0], v[1], 100, 1)).length;
  return 2 + tips;
};
const sameRgb = (m: number[], hex: string) => rgb(hex).every((c, i) => Math.abs((m[4 + i] ?? -1) - c) < 1e-9);

describe('marks for every knot', () => {
  it('with room for a spline, every handle of every knot is drawn (a disc or an arrow end at it)', () => {
    fc.assert(
      fc.property(arbSpline, fc.double({ min: 0, max: 12, noNaN: true }), (spline, u) => {
        const state = stateOf(spline, u);
        const out = new Float64Array(marksNeeded(spline.knots.length) * MARK_FLOATS);
        const n = writeMarks(state, 1, 100, out);
        expect(n).toBeLessThanOrEqual(marksNeeded(spline.knots.length));
        const marks = marksOf(out, n);
        for (const id of allHandles(state.scene)) {
          const h = handlePosition(state.scene, id);
          const at = (x: number, y: number) => Math.hypot(x - h[0], y - h[1]) <= 1e-9 * (1 + Math.hypot(h[0], h[1]));
          expect(
            marks.some((m) => at(m[0] ?? Number.NaN, m[1] ?? Number.NaN) || at(m[2] ?? Number.NaN, m[3] ?? Number.NaN)),
            id,
          ).toBe(true);
        }
        // the other knots are neutral; the segment under u's four handles are coloured …
        const discs = marks.filter((m) => m[0] === m[2] && m[1] === m[3] && m[7] === 1 && m[9] === 0);
        const neutral = discs.filter((m) => sameRgb(m, CANVAS_COLOR.knot)).length;
        expect(neutral).toBe(spline.knots.length - 2);
        // … in the segment's entry colours (the knots' colours in a spline, as the panels show them)
        const want = segmentRgb(state.scene);
        const ofSegment = discs.filter((m) =>
          GEOMETRY_KEYS.some((k) => want[k].every((c, i) => Math.abs((m[4 + i] ?? -1) - c) < 1e-9)),
        );
        expect(ofSegment.length).toBe(segmentDiscs(state));
      }),
    );
  });

  it('1000 knots fit in 3 · knots + 16 marks (the renderers’ new capacity is 3 · MAX_KNOTS + 64)', () => {
    expect(marksNeeded(MAX_KNOTS)).toBeLessThanOrEqual(3 * MAX_KNOTS + 64);
    const knots = Array.from({ length: MAX_KNOTS }, (_, i) => ({
      p: [i / 100, Math.sin(i)] as [number, number],
      in: [0.1, 0] as [number, number],
      out: [0.1, 0] as [number, number],
      join: 'C1' as const,
    }));
    const state = stateOf({ closed: true, rule: { kind: 'manual' }, knots }, 500.5, {
      showWeights: true,
      hover: 'k7.in',
    });
    const out = new Float64Array(marksNeeded(MAX_KNOTS) * MARK_FLOATS);
    // closed: 3 per knot, of which the segment's 4 handles are drawn as the lecture draws them
    expect(writeMarks(state, 1, 100, out)).toBe(3 * MAX_KNOTS - 4 + 4 + 2 + 1 + 1 + 1 + 4 + 1);
  });

  it('a list of today’s 16 marks never overflows: the segment under u whole, other knots as they fit', () => {
    fc.assert(
      fc.property(arbSpline, fc.double({ min: 0, max: 12, noNaN: true }), fc.boolean(), (spline, u, weights) => {
        const state = stateOf(spline, u, { showWeights: weights, hover: 'k1' });
        const out = new Float64Array(MAX_MARKS * MARK_FLOATS);
        const n = writeMarks(state, 1, 100, out);
        expect(n).toBeLessThanOrEqual(MAX_MARKS);
        const discs = marksOf(out, n).filter((m) => m[0] === m[2] && m[1] === m[3] && m[7] === 1 && m[9] === 0);
        // … in the segment's entry colours (the knots' colours in a spline, as the panels show them)
        const want = segmentRgb(state.scene);
        const ofSegment = discs.filter((m) =>
          GEOMETRY_KEYS.some((k) => want[k].every((c, i) => Math.abs((m[4 + i] ?? -1) - c) < 1e-9)),
        );
        expect(ofSegment.length).toBe(segmentDiscs(state));
      }),
    );
  });
});

describe('one colour rule for the canvas and the panels', () => {
  it('the canvas marks take the colour the panels give each entry (entryColour), segment by segment', () => {
    const knots = [0, 1, 2, 3, 4].map((i) => ({
      p: [i, i % 2] as [number, number],
      in: [1, 0] as [number, number],
      out: [1, 0] as [number, number],
      join: 'C1' as const,
    }));
    for (const closed of [false, true])
      for (let u = 0.5; u < (closed ? 5 : 4); u += 1) {
        const scene = {
          spline: { closed, knots, rule: { kind: 'manual' as const } },
          u,
          mode: 'hermite' as const,
          basis: HERMITE_CHOICE,
        };
        const rgbs = segmentRgb(scene);
        for (const key of GEOMETRY_KEYS)
          expect(rgbs[key], `${closed} u=${u} ${key}`).toEqual(
            rgb(entryColour(key, segmentIndex(scene), sceneSegmentCount(scene))),
          );
      }
    // the lecture keeps its four colours
    const lecture = segmentRgb(lectureDefault());
    for (const key of GEOMETRY_KEYS) expect(lecture[key]).toEqual(rgb(ENTRY_COLOR[key]));
  });
});

describe('the weights drawn tip to tail (the lecture’s basis-functions step)', () => {
  // The lecture's own curve: p1 = −p0, so the two point terms lie on one line through the origin.
  const state: AppState = { ...initialState(lectureDefault()), step: 8, showWeights: true };
  const out = new Float64Array(MAX_MARKS * MARK_FLOATS);
  const chain = marksOf(out, writeMarks(state, 1, 100, out)).slice(0, 4);
  const end = (m: number[] | undefined): [number, number] => [m?.[2] ?? Number.NaN, m?.[3] ?? Number.NaN];
  const start = (m: number[] | undefined): [number, number] => [m?.[0] ?? Number.NaN, m?.[1] ?? Number.NaN];

  it('runs p0, p′0, p1, p′1 from the origin, each arrow starting where the last ended', () => {
    expect(start(chain[0])).toEqual([0, 0]);
    for (let i = 1; i < 4; i++) expect(start(chain[i])).toEqual(end(chain[i - 1]));
    const colours = ['p0', 'dp0', 'p1', 'dp1'] as const;
    for (const [i, m] of chain.entries()) expect(sameRgb(m, ENTRY_COLOR[colours[i] ?? 'p0']), colours[i]).toBe(true);
  });

  it('no arrow lies on another, and the last stops short of the p(t) disc', () => {
    // distance from point q to segment m (world units)
    const dist = (q: [number, number], m: number[]) => {
      const [ax, ay] = start(m);
      const [bx, by] = end(m);
      const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
      const k = l2 === 0 ? 0 : Math.max(0, Math.min(1, ((q[0] - ax) * (bx - ax) + (q[1] - ay) * (by - ay)) / l2));
      return Math.hypot(q[0] - ax - k * (bx - ax), q[1] - ay - k * (by - ay));
    };
    for (const [i, a] of chain.entries())
      for (const [j, b] of chain.entries()) {
        if (i === j) continue;
        // a's middle is clear of b by 0.1 (a tenth of the grid's unit), or a third of a's length
        // when a is short (neighbours share an end: a short arrow's middle is near its neighbour)
        const [ax, ay] = start(a);
        const [bx, by] = end(a);
        const need = Math.min(0.1, Math.hypot(bx - ax, by - ay) / 3);
        expect(dist([(ax + bx) / 2, (ay + by) / 2], b), `arrow ${i} on arrow ${j}`).toBeGreaterThan(need);
      }
    expect(chain[3]?.[11]).toBeGreaterThanOrEqual(9);
    expect(chain[0]?.[11]).toBe(0);
  });
});
