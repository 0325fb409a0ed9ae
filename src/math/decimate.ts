/**
 * M4 decimation of a densely sampled plot line: of the samples that fall in one pixel column it
 * keeps the first, the lowest, the highest and the last, in index order. Drawn as a polyline,
 * the result covers each column's vertical extent as the full line does and joins neighbouring
 * columns where it did (Jugel et al., "M4: a visualization-oriented time series data
 * aggregation", VLDB 2014) — so a 1 000-segment spline's coordinate plot strokes at most 4
 * points per pixel column instead of thousands of overlapping chords. Pure, no allocation
 * beyond one closure per call.
 */

/**
 * Decimate samples v[from … n−1] at x = x0 + k·dx into columns `column` wide (the units of x,
 * counted from x0, so a part of a line decimates as it does within the whole), writing the kept
 * points into outX/outY (each must hold n − from); returns how many were kept. A line with at
 * most two samples per column is kept whole.
 */
export function decimateM4(
  v: ArrayLike<number>,
  n: number,
  x0: number,
  dx: number,
  column: number,
  outX: Float64Array,
  outY: Float64Array,
  from = 0,
): number {
  if (n <= from) return 0;
  const step = Math.abs(dx);
  if (!(column > 0) || !(step * 2 < column)) {
    for (let k = from; k < n; k++) {
      outX[k - from] = x0 + k * dx;
      outY[k - from] = v[k] ?? 0;
    }
    return n - from;
  }
  let out = 0;
  let lastKept = -1;
  const keep = (k: number) => {
    if (k === lastKept) return;
    outX[out] = x0 + k * dx;
    outY[out] = v[k] ?? 0;
    out++;
    lastKept = k;
  };
  let col = Math.floor((from * step) / column);
  let first = from;
  let lo = from;
  let hi = from;
  for (let k = from + 1; k <= n; k++) {
    const c = k < n ? Math.floor((k * step) / column) : -1;
    if (c !== col) {
      // indices kept in order: first ≤ min(lo, hi) ≤ max(lo, hi) ≤ last
      keep(first);
      keep(Math.min(lo, hi));
      keep(Math.max(lo, hi));
      keep(k - 1);
      if (k === n) break;
      col = c;
      first = k;
      lo = k;
      hi = k;
    } else {
      const y = v[k] ?? 0;
      if (y < (v[lo] ?? 0)) lo = k;
      if (y > (v[hi] ?? 0)) hi = k;
    }
  }
  return out;
}
