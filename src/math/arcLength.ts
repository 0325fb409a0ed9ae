/**
 * Arc length of one cubic segment, s(t) = ∫₀ᵗ |p′(τ)| dτ, and its inverse (CURVES.md).
 *
 * |p′| is the square root of a quartic: smooth except where p′ comes close to 0 (a cusp, or a
 * loop about to become one), where it has a kink — or nearly one. The integral is therefore split
 * at the speed's turning points (the roots of p′ · p″, a cubic, solved in roots.ts), so every
 * piece is monotone with its kink, if any, at an end; each piece is integrated by adaptive
 * 8-point Gauss–Legendre (exact for degree 15), halving until the halves agree with the whole to
 * 1e-12 of the length. The inverse t(s) is Newton's method on that quadrature (ds/dt = |p′|),
 * safeguarded by bisection inside the piece that holds s: no lookup table.
 *
 * Allocation convention: an `ArcLength` is built once per geometry (`arcLengthOf`, or
 * `arcLengthInto` reusing one); s(t), t(s) and the length allocate nothing.
 */
import {
  accelerationAt,
  type Derivative,
  derivativeInto,
  speedAt,
  speedSlopePolynomial,
  velocityAt,
} from './derivative';
import type { Geometry, Mat4 } from './hermite';
import { rootsIn } from './roots';
import { vec2, vec4 } from './vec';

// Gauss–Legendre, 8 points on [−1, 1] (Abramowitz & Stegun 25.4.30).
const NODES = [0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363] as const;
const WEIGHTS = [0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763] as const;

/** One segment prepared for arc length: its derivative and the pieces it is split into. */
export interface ArcLength {
  readonly d: Derivative;
  /** Split points 0 = b₀ < b₁ < … < b_k = 1 (at most 3 interior ones). */
  readonly breaks: Float64Array;
  /** s(bᵢ), the length up to each split point. */
  readonly cumulative: Float64Array;
  /** How many split points are in use (k + 1). */
  count: number;
  /** The whole length s(1) (world units). */
  length: number;
}

/**
 * Work counted for the tests that hold the dots' work down (tests/perf; the app never reads it):
 * Newton steps of `parameterAtLength` (each one quadrature) and 8-point rules evaluated by
 * anything here.
 */
export const arcSolverWork = { steps: 0, rules: 0 };

const slope = new Float64Array(4);
const vel = vec2();
const acc = vec2();
const roots = new Float64Array(4);

/** A fresh ArcLength for g in basis m. */
export function arcLengthOf(g: Geometry, m: Mat4): ArcLength {
  return arcLengthInto(g, m, {
    d: { x: vec4(), y: vec4() },
    breaks: new Float64Array(6),
    cumulative: new Float64Array(6),
    count: 0,
    length: 0,
  });
}

/** Prepare `out` for g in basis m and return it. */
export function arcLengthInto(g: Geometry, m: Mat4, out: ArcLength): ArcLength {
  derivativeInto(g, m, out.d);
  const n = rootsIn(speedSlopePolynomial(out.d, slope), 4, 0, 1, roots);
  out.breaks[0] = 0;
  for (let i = 0; i < n; i++) out.breaks[i + 1] = roots[i] ?? 0;
  out.breaks[n + 1] = 1;
  out.count = n + 2;
  // A rough scale for the tolerance: the 8-point rule on the whole.
  const scale = gauss(out.d, 0, 1) + 1e-300;
  out.cumulative[0] = 0;
  let s = 0;
  for (let i = 0; i + 1 < out.count; i++) {
    s += adaptive(out.d, out.breaks[i] ?? 0, out.breaks[i + 1] ?? 1, 1e-13 * scale, 0);
    out.cumulative[i + 1] = s;
  }
  out.length = s;
  return out;
}

/** ∫ₐᵇ |p′| by the 8-point rule. */
function gauss(d: Derivative, a: number, b: number): number {
  arcSolverWork.rules++;
  const h = 0.5 * (b - a);
  const c = 0.5 * (a + b);
  let s = 0;
  for (let i = 0; i < 4; i++) {
    const x = h * (NODES[i] ?? 0);
    s += (WEIGHTS[i] ?? 0) * (speedAt(d, c - x) + speedAt(d, c + x));
  }
  return s * h;
}

/** ∫ₐᵇ |p′|, halving until the halves agree with the whole within tol (absolute, world units). */
function adaptive(d: Derivative, a: number, b: number, tol: number, depth: number): number {
  const whole = gauss(d, a, b);
  const m = 0.5 * (a + b);
  const left = gauss(d, a, m);
  const right = gauss(d, m, b);
  if (Math.abs(left + right - whole) <= tol || depth >= 40) return left + right;
  return adaptive(d, a, m, 0.5 * tol, depth + 1) + adaptive(d, m, b, 0.5 * tol, depth + 1);
}

/** The piece index holding t (breaks[i] ≤ t ≤ breaks[i + 1]). */
function pieceOf(a: ArcLength, t: number): number {
  let i = 0;
  while (i + 2 < a.count && t > (a.breaks[i + 1] ?? 1)) i++;
  return i;
}

/** s(t) = ∫₀ᵗ |p′| (world units); t is clamped to [0, 1]. */
export function arcLengthAt(a: ArcLength, t: number): number {
  if (!(t > 0)) return 0;
  if (t >= 1) return a.length;
  const i = pieceOf(a, t);
  const b = a.breaks[i] ?? 0;
  return (a.cumulative[i] ?? 0) + adaptive(a.d, b, t, 1e-13 * (a.length + 1e-300), 0);
}

/**
 * The t with s(t) = s (s clamped to [0, length]): Newton's method on the quadrature inside the
 * piece holding s, falling back to bisection when a step leaves the piece or the speed is ~0.
 * With a known point (`fromT`, `fromS` = s(fromT), fromS ≤ s) in that piece — the previous dot
 * of an equal-distance fill — the quadrature runs from there, not from the piece's start, and
 * Newton starts one step from it: the same root, for less work.
 */
export function parameterAtLength(a: ArcLength, s: number, fromT = 0, fromS = 0): number {
  if (!(s > 0) || !(a.length > 0)) return 0;
  if (s >= a.length) return 1;
  let i = 0;
  while (i + 2 < a.count && s > (a.cumulative[i + 1] ?? a.length)) i++;
  let lo = a.breaks[i] ?? 0;
  let hi = a.breaks[i + 1] ?? 1;
  const s1 = a.cumulative[i + 1] ?? a.length;
  const tol = 1e-12 * a.length;
  // The base the quadrature runs from: the known point when it lies in this piece before s.
  const warm = fromT > lo && fromT < hi && fromS <= s;
  const base = warm ? fromT : lo;
  const s0 = warm ? fromS : (a.cumulative[i] ?? 0);
  if (warm) lo = fromT;
  // Start from the known point by t(s)'s Taylor series to second order (dt/ds = 1/v,
  // d²t/ds² = −v′/v³ with v′ = p′ · p″ / v), or where the piece's chord in (t, s) puts s.
  let t = s1 > s0 ? lo + ((s - s0) / (s1 - s0)) * (hi - lo) : lo;
  if (warm) {
    velocityAt(a.d, fromT, vel);
    accelerationAt(a.d, fromT, acc);
    const v2 = vel[0] * vel[0] + vel[1] * vel[1];
    const ds = s - s0;
    if (v2 > 0) t = fromT + ds / Math.sqrt(v2) - (ds * ds * (vel[0] * acc[0] + vel[1] * acc[1])) / (2 * v2 * v2);
  }
  if (!(t >= lo && t <= hi)) t = 0.5 * (lo + hi);
  for (let k = 0; k < 100; k++) {
    arcSolverWork.steps++;
    const f = s0 + adaptive(a.d, base, t, 1e-13 * a.length, 0) - s;
    if (Math.abs(f) <= tol) return t;
    if (f > 0) hi = t;
    else lo = t;
    const v = speedAt(a.d, t);
    let next = v > 0 ? t - f / v : Number.NaN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === t || hi - lo <= 1e-15) return next;
    t = next;
  }
  return t;
}
