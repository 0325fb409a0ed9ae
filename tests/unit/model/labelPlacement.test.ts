import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Box, type LabelAnchor, overlapArea, placeLabels } from '../../../src/model/labelPlacement';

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
