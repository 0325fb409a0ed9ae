import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decimateM4 } from '../../../src/math/decimate';

/** Per column: [min, max] of the samples whose x falls in it. */
function extents(xs: ArrayLike<number>, ys: ArrayLike<number>, n: number, x0: number, column: number) {
  const m = new Map<number, [number, number]>();
  for (let k = 0; k < n; k++) {
    const c = Math.floor(((xs[k] ?? 0) - x0) / column + 1e-9);
    const y = ys[k] ?? 0;
    const e = m.get(c);
    m.set(c, e ? [Math.min(e[0], y), Math.max(e[1], y)] : [y, y]);
  }
  return m;
}

describe('decimateM4', () => {
  it('keeps every column’s lowest and highest sample, the line’s ends, in order, at most 4 a column', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 1, maxLength: 400 }),
        fc.double({ min: 0.01, max: 3, noNaN: true }),
        (vals, dx) => {
          const n = vals.length;
          const xs = Array.from({ length: n }, (_, k) => 5 + k * dx);
          const outX = new Float64Array(n);
          const outY = new Float64Array(n);
          const kept = decimateM4(vals, n, 5, dx, 1, outX, outY);
          expect(kept).toBeGreaterThan(0);
          expect(kept).toBeLessThanOrEqual(n);
          expect(outX[0]).toBe(5);
          expect(outY[0]).toBe(vals[0]);
          expect(outY[kept - 1]).toBe(vals[n - 1]);
          for (let i = 1; i < kept; i++) expect(outX[i] ?? 0).toBeGreaterThan(outX[i - 1] ?? 0);
          const want = extents(xs, vals, n, 5, 1);
          const got = extents(outX, outY, kept, 5, 1);
          expect([...got.keys()].sort()).toEqual([...want.keys()].sort());
          for (const [c, e] of want) {
            expect(got.get(c)).toEqual(e);
          }
          // at most four points a column once there are more than two samples a column
          if (dx * 2 < 1)
            for (const c of got.keys())
              expect(outX.slice(0, kept).filter((x) => Math.floor(x - 5 + 1e-9) === c).length).toBeLessThanOrEqual(4);
        },
      ),
      { seed: 418, numRuns: 300 },
    );
  });

  it('keeps a sparse line (two samples or fewer a column) whole', () => {
    const v = [3, 1, 4, 1, 5];
    const outX = new Float64Array(5);
    const outY = new Float64Array(5);
    expect(decimateM4(v, 5, 0, 0.5, 1, outX, outY)).toBe(5);
    expect([...outY]).toEqual(v);
  });
});

describe('decimateM4 from an index', () => {
  it('decimates a part of a line exactly as it is decimated within the whole (columns counted from x0)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 2, maxLength: 300 }),
        fc.double({ min: 0.05, max: 0.45, noNaN: true }),
        fc.nat(),
        (vals, dx, at) => {
          const n = vals.length;
          const wholeX = new Float64Array(n);
          const wholeY = new Float64Array(n);
          const all = decimateM4(vals, n, 0, dx, 1, wholeX, wholeY);
          // start at a column's first sample: the part's points are the whole's from there on
          const col = Math.floor(((at % n) * dx) / 1);
          let from = 0;
          while (from < n && Math.floor((from * dx) / 1) < col) from++;
          const partX = new Float64Array(n);
          const partY = new Float64Array(n);
          const part = decimateM4(vals, n, 0, dx, 1, partX, partY, from);
          const startX = from * dx;
          const tailX = [...wholeX.slice(0, all)].filter((x) => x >= startX - 1e-12);
          expect([...partX.slice(0, part)]).toEqual(tailX);
        },
      ),
      { seed: 418, numRuns: 200 },
    );
  });
});
