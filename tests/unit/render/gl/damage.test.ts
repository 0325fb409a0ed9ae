import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  addBox,
  addMark,
  clearRect,
  createRect,
  intersectInto,
  isEmpty,
  markOverlaps,
  pxX,
  pxY,
  runsWhere,
  scissorBox,
  worldBoxPx,
} from '../../../../src/render/gl/damage';

describe('damage rectangles', () => {
  it('start empty, grow to hold every box, and round outward into a clipped scissor box', () => {
    const r = createRect();
    expect(isEmpty(r)).toBe(true);
    const box = new Int32Array(4);
    expect(scissorBox(r, 2, 100, 80, box)).toBe(0);
    addBox(r, 10.2, 20.7, 30.5, 25);
    addBox(r, 40, 5, 35, 8); // corners in any order
    expect([...r]).toEqual([10.2, 5, 40, 25]);
    expect(scissorBox(r, 2, 100, 80, box)).toBe((42 - 8) * (27 - 3));
    expect([...box]).toEqual([8, 3, 34, 24]);
    addBox(r, -50, -50, 500, 500);
    scissorBox(r, 0, 100, 80, box);
    expect([...box]).toEqual([0, 0, 100, 80]);
    clearRect(r);
    expect(isEmpty(r)).toBe(true);
  });

  it('a world box in device px holds its corners’ pixels, grown by the pad, ordered under a flipped axis', () => {
    const out = new Float64Array(4);
    const boxes = new Float64Array([9, 9, 9, 9, -1, -0.5, 2, 0.25]);
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 2, noNaN: true }).filter((v) => Math.abs(v) > 1e-3),
        fc.double({ min: -2, max: 2, noNaN: true }).filter((v) => Math.abs(v) > 1e-3),
        fc.double({ min: 0, max: 20, noNaN: true }),
        (sx, sy, pad) => {
          const m = [sx, sy, 0.1, -0.2];
          const b = worldBoxPx(boxes, 4, m, 640, 480, pad, out);
          expect(b).toBe(out);
          expect(out[0] ?? 0).toBeLessThanOrEqual(out[2] ?? 0);
          expect(out[1] ?? 0).toBeLessThanOrEqual(out[3] ?? 0);
          const xs = [pxX(-1, m, 640), pxX(2, m, 640)];
          const ys = [pxY(-0.5, m, 480), pxY(0.25, m, 480)];
          expect(out[0]).toBeCloseTo(Math.min(...xs) - pad, 9);
          expect(out[2]).toBeCloseTo(Math.max(...xs) + pad, 9);
          expect(out[1]).toBeCloseTo(Math.min(...ys) - pad, 9);
          expect(out[3]).toBeCloseTo(Math.max(...ys) + pad, 9);
        },
      ),
    );
  });

  it('the intersection of two rectangles, empty when either is or when they do not meet', () => {
    const a = createRect();
    addBox(a, 0, 0, 10, 10);
    const b = createRect();
    addBox(b, 5, -5, 20, 8);
    expect([...intersectInto(a, b, createRect())]).toEqual([5, 0, 10, 8]);
    const far = createRect();
    addBox(far, 30, 30, 40, 40);
    expect(isEmpty(intersectInto(a, far, createRect()))).toBe(true);
    expect(isEmpty(intersectInto(a, createRect(), createRect()))).toBe(true);
    expect([...intersectInto(a, b, a)], 'into one of its inputs').toEqual([5, 0, 10, 8]);
  });

  it('a non-finite box damages everything (NaN never shrinks the damage)', () => {
    const r = createRect();
    addBox(r, 0, 0, 1, 1);
    addBox(r, Number.NaN, 0, 1, 1);
    const box = new Int32Array(4);
    expect(scissorBox(r, 0, 64, 48, box)).toBe(64 * 48);
  });

  it('a mark damages its ends out by radius + ring + 0.6 · head + 1.5 px (marks.vert) and overlaps what it covers', () => {
    // a: (0, 0), b: (1, 0) world; radius 4, head 10, ring 2 (device px); clip = world (identity), 100 × 100 buffer
    const data = [0, 0, 1, 0, 1, 0, 0, 1, 4, 10, 2, 0];
    const m = [1, 1, 0, 0];
    const r = createRect();
    addMark(r, data, 0, 12, m, 100, 100);
    const reach = 4 + 2 + 6 + 1.5;
    expect([...r]).toEqual([50 - reach, 50 - reach, 100 + reach, 50 + reach]);
    const probe = createRect();
    addBox(probe, 100 + reach - 1, 50, 120, 60);
    expect(markOverlaps(probe, data, 0, 12, m, 100, 100)).toBe(true);
    clearRect(probe);
    addBox(probe, 100 + reach + 1, 50, 120, 60);
    expect(markOverlaps(probe, data, 0, 12, m, 100, 100)).toBe(false);
  });

  it('runs cover exactly the hits (gap 0), and merged runs (any gap) cover every hit, in order, more than gap apart', () => {
    fc.assert(
      fc.property(fc.array(fc.boolean(), { maxLength: 60 }), fc.integer({ min: 0, max: 8 }), (hits, gap) => {
        const out = new Int32Array(2 * hits.length);
        const n = runsWhere(hits.length, (i) => hits[i] === true, out, gap);
        const covered = new Array(hits.length).fill(false);
        let prevEnd = -Infinity;
        for (let r = 0; r < n; r++) {
          const a = out[2 * r] ?? 0;
          const b = out[2 * r + 1] ?? 0;
          expect(b).toBeGreaterThan(a);
          expect(hits[a]).toBe(true); // runs start and end on hits
          expect(hits[b - 1]).toBe(true);
          expect(a - prevEnd).toBeGreaterThan(gap); // more than `gap` misses between runs
          prevEnd = b;
          for (let i = a; i < b; i++) covered[i] = true;
        }
        hits.forEach((h, i) => {
          if (h) expect(covered[i]).toBe(true);
          if (gap === 0) expect(covered[i]).toBe(h);
        });
      }),
      { seed: 418, numRuns: 400 },
    );
  });
});
