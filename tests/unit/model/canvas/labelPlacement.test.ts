import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Box,
  type LabelAnchor,
  overlapArea,
  placeLabels,
  type Stroke,
  segmentInBox,
} from '../../../../src/model/canvas/labelPlacement';

const boxes = (n: number): Box[] => Array.from({ length: n }, () => ({ x: 0, y: 0, w: 0, h: 0 }));

describe('canvas label placement', () => {
  it('puts a lone label up-right of its anchor, clear of the disc', () => {
    const out = boxes(1);
    expect(placeLabels([{ x: 100, y: 100, r: 10, w: 20, h: 12 }], [], 400, 300, out)).toBe(0);
    const b = out[0] as Box;
    expect(b.x).toBeGreaterThan(100);
    expect(b.y + b.h).toBeLessThan(100);
    expect(overlapArea(b, { x: 90, y: 90, w: 20, h: 20 })).toBeLessThan(20); // at most a corner of the disc's square
  });

  it('moves a label to another side when an obstacle or an earlier label takes the first', () => {
    const out = boxes(2);
    const a: LabelAnchor = { x: 100, y: 100, r: 10, w: 30, h: 14 };
    const left = placeLabels([a, a], [{ x: 100, y: 60, w: 60, h: 38 }], 400, 300, out);
    expect(left).toBe(0);
    expect(overlapArea(out[0] as Box, out[1] as Box)).toBe(0);
  });

  it('measures the part of a stroke under a box', () => {
    const box: Box = { x: 10, y: 10, w: 20, h: 10 };
    expect(segmentInBox({ x0: 0, y0: 15, x1: 100, y1: 15, w: 1 }, box)).toBeCloseTo(20);
    expect(segmentInBox({ x0: 15, y0: 15, x1: 15, y1: 100, w: 1 }, box)).toBeCloseTo(5);
    expect(segmentInBox({ x0: 0, y0: 0, x1: 40, y1: 40, w: 1 }, box)).toBeCloseTo(10 * Math.SQRT2);
    expect(segmentInBox({ x0: 0, y0: 0, x1: 5, y1: 50, w: 1 }, box)).toBe(0);
    expect(segmentInBox({ x0: 12, y0: 12, x1: 12, y1: 12, w: 1 }, box)).toBe(0); // a point has no length
  });

  it('keeps a label off an arrow leaving its handle (p0 beside p′0’s shaft; p(t) beside the last weight)', () => {
    // the arrow leaves the anchor up-right, through the preferred side
    const a: LabelAnchor = { x: 100, y: 100, r: 9, w: 26, h: 18 };
    const shaft: Stroke = { x0: 100, y0: 100, x1: 160, y1: 20, w: 7 };
    const out = boxes(1);
    expect(placeLabels([a], [], 400, 300, out)).toBe(0);
    expect(segmentInBox(shaft, out[0] as Box)).toBeGreaterThan(0); // without strokes: on the shaft
    expect(placeLabels([a], [], 400, 300, out, undefined, [shaft])).toBe(0);
    expect(segmentInBox(shaft, out[0] as Box)).toBe(0);
    // an arrow ending at the anchor from the lower right (the H₃·p′1 weight ending at p(t)), and one leaving it
    const into: Stroke = { x0: 150, y0: 140, x1: 100, y1: 100, w: 6 };
    expect(placeLabels([a], [], 400, 300, out, undefined, [shaft, into])).toBe(0);
    expect(segmentInBox(shaft, out[0] as Box) + segmentInBox(into, out[0] as Box)).toBe(0);
  });

  it('lies on an arrow rather than on an obstacle: strokes only choose among clear sides', () => {
    const a: LabelAnchor = { x: 100, y: 100, r: 9, w: 26, h: 18 };
    const out = boxes(1);
    // every side but up-right is taken by an obstacle ring; a stroke runs through up-right
    const ring: Box[] = [
      { x: 40, y: 104, w: 120, h: 60 },
      { x: 40, y: 40, w: 58, h: 64 },
      { x: 40, y: 30, w: 120, h: 10 },
    ];
    const shaft: Stroke = { x0: 100, y0: 100, x1: 160, y1: 20, w: 7 };
    expect(placeLabels([a], ring, 400, 300, out, undefined, [shaft])).toBe(0);
    expect(segmentInBox(shaft, out[0] as Box)).toBeGreaterThan(0);
  });

  it('keeps labels inside the canvas when the anchor is at an edge', () => {
    const out = boxes(1);
    placeLabels([{ x: 398, y: 2, r: 8, w: 30, h: 14 }], [], 400, 300, out);
    const b = out[0] as Box;
    expect(b.x).toBeGreaterThanOrEqual(0);
    expect(b.x + b.w).toBeLessThanOrEqual(400);
    expect(b.y).toBeGreaterThanOrEqual(0);
  });

  it('property: five labels at well-separated anchors never overlap each other', () => {
    const pt = fc.record({ x: fc.integer({ min: 40, max: 760 }), y: fc.integer({ min: 40, max: 560 }) });
    fc.assert(
      fc.property(fc.array(pt, { minLength: 5, maxLength: 5 }), (pts) => {
        // anchors at least 90 px apart: room for a label on some side of each
        for (let i = 0; i < pts.length; i++)
          for (let j = i + 1; j < pts.length; j++) {
            const a = pts[i] as { x: number; y: number };
            const b = pts[j] as { x: number; y: number };
            if (Math.hypot(a.x - b.x, a.y - b.y) < 90) return true;
          }
        const anchors = pts.map((p) => ({ ...p, r: 10, w: 34, h: 18 }));
        const out = boxes(5);
        placeLabels(anchors, [], 800, 600, out);
        for (let i = 0; i < 5; i++)
          for (let j = i + 1; j < 5; j++) if (overlapArea(out[i] as Box, out[j] as Box) > 0) return false;
        return true;
      }),
      { numRuns: 500 },
    );
  });
});

/** placeLabels as it was before it kept only the strokes near each anchor: every stroke, every side. */
function placeAllStrokes(
  anchors: LabelAnchor[],
  obstacles: Box[],
  w: number,
  h: number,
  out: Box[],
  strokes: Stroke[],
) {
  const sides = [
    [1, -1],
    [1, 1],
    [-1, -1],
    [-1, 1],
    [1, 0],
    [-1, 0],
    [0, -1],
    [0, 1],
  ] as const;
  const gap = 3;
  anchors.forEach((a, i) => {
    let best = Number.POSITIVE_INFINITY;
    for (const [sx, sy] of sides) {
      const d = a.r + gap;
      const k = sx !== 0 && sy !== 0 ? Math.SQRT1_2 : 1;
      const t: Box = {
        w: a.w,
        h: a.h,
        x: sx > 0 ? a.x + d * k : sx < 0 ? a.x - d * k - a.w : a.x - a.w / 2,
        y: sy > 0 ? a.y + d * k : sy < 0 ? a.y - d * k - a.h : a.y - a.h / 2,
      };
      let cost = 0;
      for (const o of obstacles) cost += overlapArea(t, o);
      anchors.forEach((o, j) => {
        if (j < i) cost += overlapArea(t, out[j] as Box);
        if (j !== i) cost += overlapArea(t, { x: o.x - o.r, y: o.y - o.r, w: 2 * o.r, h: 2 * o.r });
      });
      cost += Math.max(0, t.w * t.h - overlapArea(t, { x: 0, y: 0, w, h }));
      let soft = 0;
      for (const st of strokes) soft += segmentInBox(st, t) * st.w;
      const key = cost + 1e-3 * soft;
      if (key < best - 1e-9) {
        best = key;
        out[i] = t;
        if (key < 1e-6) break;
      }
    }
  });
}

describe('canvas label placement among many strokes', () => {
  it('equals testing every stroke against every side (the strokes near each anchor are enough; property)', () => {
    const pt = fc.integer({ min: 0, max: 400 });
    const arbStroke = fc.record({ x0: pt, y0: pt, x1: pt, y1: pt, w: fc.integer({ min: 1, max: 6 }) });
    const arbAnchor = fc.record({
      x: pt,
      y: pt,
      r: fc.integer({ min: 0, max: 12 }),
      w: fc.integer({ min: 5, max: 60 }),
      h: fc.integer({ min: 5, max: 20 }),
    });
    fc.assert(
      fc.property(
        fc.array(arbAnchor, { minLength: 1, maxLength: 6 }),
        fc.array(arbStroke, { maxLength: 80 }),
        (anchors, strokes) => {
          // short strokes near the anchors decide among sides; long ones cross many
          const all = [
            ...strokes,
            ...anchors.map((a) => ({ x0: a.x + a.r + 4, y0: a.y - 8, x1: a.x + a.r + 30, y1: a.y - 2, w: 3 })),
          ];
          const got = boxes(anchors.length);
          const want = boxes(anchors.length);
          placeLabels(anchors, [], 400, 400, got, 3, all);
          placeAllStrokes(anchors, [], 400, 400, want, all);
          expect(got).toEqual(want);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
