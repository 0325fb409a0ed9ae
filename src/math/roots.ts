/**
 * Real roots of small polynomials on an interval, for the derivative features (features.ts) and
 * the arc length's split points (arcLength.ts). A polynomial is its coefficients, highest power
 * first ([a, b, c] is at² + bt + c), degree ≤ 4.
 *
 * The roots are isolated by the derivative's roots (between two of them the polynomial is
 * monotone, so a sign change brackets exactly one root) and refined by bisection to the last
 * bit: robust where Newton alone wanders, and never a sampling guess. Roots of even multiplicity
 * (touching, no sign change) are not reported: callers want sign changes (an inflection, an
 * extremum, a turning speed).
 *
 * Allocation convention: `rootsIn` writes into a caller's Float64Array and returns the count;
 * the derivative chains use small fixed scratch arrays, so a call allocates nothing.
 */

/** The value of a polynomial (highest power first) at t, by Horner's rule. */
export function polyAt(c: ArrayLike<number>, n: number, t: number): number {
  let v = 0;
  for (let i = 0; i < n; i++) v = v * t + (c[i] ?? 0);
  return v;
}

// One scratch row per derivative level (degree ≤ 4 ⇒ at most 4 levels below the top).
const scratch = [new Float64Array(5), new Float64Array(5), new Float64Array(5), new Float64Array(5)];
const inner = [new Float64Array(6), new Float64Array(6), new Float64Array(6), new Float64Array(6)];

/**
 * The roots of c (n coefficients, highest first) in the open interval (a, b) where c changes
 * sign, ascending, written into `out`; returns how many. Leading coefficients negligible against
 * the largest (1e-14) are dropped, so a cubic whose t³ term cancels is solved as the quadratic it is.
 */
export function rootsIn(c: ArrayLike<number>, n: number, a: number, b: number, out: Float64Array): number {
  return rootsAtLevel(c, n, a, b, out, 0);
}

function rootsAtLevel(c: ArrayLike<number>, n: number, a: number, b: number, out: Float64Array, level: number): number {
  let big = 0;
  for (let i = 0; i < n; i++) big = Math.max(big, Math.abs(c[i] ?? 0));
  if (big === 0) return 0;
  let lead = 0;
  while (lead < n - 1 && Math.abs(c[lead] ?? 0) <= 1e-14 * big) lead++;
  const deg = n - 1 - lead;
  if (deg <= 0) return 0;
  if (deg === 1) {
    const t = -(c[lead + 1] ?? 0) / (c[lead] ?? 1);
    if (t > a && t < b) {
      out[0] = t;
      return 1;
    }
    return 0;
  }
  // The derivative's roots split (a, b) into pieces where c is monotone.
  const d = scratch[level];
  const dr = inner[level];
  if (!d || !dr) return 0; // degree > 4: not used by this program
  for (let i = 0; i < deg; i++) d[i] = (c[lead + i] ?? 0) * (deg - i);
  const m = rootsAtLevel(d, deg, a, b, dr, level + 1);
  let count = 0;
  let lo = a;
  for (let k = 0; k <= m; k++) {
    const hi = k < m ? (dr[k] ?? b) : b;
    const r = bracketed(c, n, lo, hi);
    if (r !== null && r > a && r < b && (count === 0 || r > (out[count - 1] ?? a))) out[count++] = r;
    // A root exactly at a split point counts when the sign differs on its two sides.
    if (k < m && polyAt(c, n, hi) === 0) {
      const next = k + 1 < m ? (dr[k + 1] ?? b) : b;
      const left = polyAt(c, n, 0.5 * (lo + hi));
      const right = polyAt(c, n, 0.5 * (hi + next));
      if (left !== 0 && right !== 0 && left > 0 !== right > 0) out[count++] = hi;
    }
    lo = hi;
  }
  return count;
}

/** The root of c in [lo, hi] if c changes sign there (c is monotone on it), by bisection; else null. */
function bracketed(c: ArrayLike<number>, n: number, lo: number, hi: number): number | null {
  let flo = polyAt(c, n, lo);
  const fhi = polyAt(c, n, hi);
  if (flo === 0) return null; // a root at an end belongs to the neighbouring piece or the interval's end
  if (fhi === 0) return null; // judged by the caller, which sees both sides
  if (flo > 0 === fhi > 0) return null;
  let l = lo;
  let h = hi;
  for (let i = 0; i < 200; i++) {
    const mid = 0.5 * (l + h);
    if (mid <= l || mid >= h) break;
    const fm = polyAt(c, n, mid);
    if (fm === 0) return mid;
    if (fm > 0 === flo > 0) {
      l = mid;
      flo = fm;
    } else h = mid;
  }
  return 0.5 * (l + h);
}
