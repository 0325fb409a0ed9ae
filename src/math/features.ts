/**
 * A segment's features, found by root finding on its polynomials, never by sampling (CURVES.md,
 * docs/derivatives.md): cusps, inflections, loops, the extrema of x and y, and the tight bounding
 * box they give.
 *
 * - Cusp: a turning point of the speed (a root of p′ · p″, a cubic) where the speed is a minimum
 *   no more than CUSP_TOLERANCE of the mean speed (the length, over t ∈ [0, 1]) and the direction
 *   reverses across it. p′ = 0 exactly is the limit; a loop about to collapse, or a turn about to
 *   become one, is within the tolerance. The Make-a-cusp exercise uses the same test.
 * - Inflection: where x′y″ − y′x″ (a quadratic: the t³ terms cancel) changes sign.
 * - Loop: p(t₁) = p(t₂), t₁ < t₂. Dividing p(t₂) − p(t₁) by t₂ − t₁ leaves
 *   A(σ² − π) + Bσ + C = 0 with σ = t₁ + t₂, π = t₁t₂; crossing with A leaves σ alone (see
 *   `loopOf`), then t₁, t₂ are the roots of z² − σz + π: a closed form.
 * - Extrema: x′ = 0 and y′ = 0 with a sign change (quadratics). At a cusp p′ = 0, so x′ = y′ = 0
 *   there too: an extremum (or an inflection) that is part of a cusp — `partOfCusp`: the point
 *   stays within the cusp tolerance's speed all the way from the cusp to it — or lies on a loop
 *   collapsing into one is the cusp, not a feature of its own.
 *
 * Allocation convention: `segmentFeatures` returns fresh, frozen values (call it once per
 * geometry; the model memoises it); `tightBoundsInto` writes into a caller's array.
 */
import { type ArcLength, arcLengthOf } from './arcLength';
import {
  accelerationAt,
  type Derivative,
  pointAt,
  speedAt,
  speedSlopePolynomial,
  turnPolynomial,
  velocityAt,
} from './derivative';
import type { Geometry, Mat4 } from './hermite';
import { polyAt, rootsIn } from './roots';
import { vec2 } from './vec';

/**
 * The one cusp tolerance: the slowest interior speed, as a fraction of the mean speed, at or
 * below which a reversing turn is called a cusp (the features list and the Make-a-cusp exercise).
 */
export const CUSP_TOLERANCE = 0.06;

/** What a feature is. */
export type FeatureKind = 'cusp' | 'inflection' | 'loop' | 'x-extremum' | 'y-extremum';

/** One feature of a segment: its kind and local t (a loop has two, t < t2). */
export interface Feature {
  readonly kind: FeatureKind;
  readonly t: number;
  readonly t2?: number;
}

/** Interior t this close to an end is the end: an end at rest is not a cusp, an end on a crossing is not a loop. */
const END = 1e-9;

const poly = new Float64Array(5);
const found = new Float64Array(5);
const v = vec2();
const w = vec2();

/**
 * The cusps of a segment: interior speed minima within CUSP_TOLERANCE of the mean speed where the
 * direction reverses (p′ a little before and a little after point more than 90° apart).
 */
export function cuspsOf(a: ArcLength): number[] {
  const d = a.d;
  const out: number[] = [];
  if (!(a.length > 0)) return out;
  const n = rootsIn(speedSlopePolynomial(d, poly), 4, END, 1 - END, found);
  for (let i = 0; i < n; i++) {
    const t = found[i] ?? 0;
    // A minimum: p′ · p″ goes from negative to positive.
    if (!(polyAt(poly, 4, t + 1e-7) > polyAt(poly, 4, t - 1e-7))) continue;
    const slow = speedAt(d, t);
    if (slow > CUSP_TOLERANCE * a.length) continue;
    if (reverses(d, t, slow)) out.push(t);
  }
  return out;
}

/**
 * Does the direction reverse across the speed minimum at t? Near it p′ ≈ e + (τ − t)p″(t) with
 * e ⟂ p″(t); at |τ − t| = 3|e|/|p″| the two sides are 143° apart, and along a straight slow-down
 * (p″ ∥ e or p″ = 0) 0°. A cusp exactly (e = 0) is judged 1e-6 either side.
 */
function reverses(d: Derivative, t: number, slow: number): boolean {
  accelerationAt(d, t, v);
  const bend = Math.hypot(v[0], v[1]);
  if (!(bend > 0)) return false;
  const delta = Math.max((3 * slow) / bend, 1e-6);
  velocityAt(d, Math.max(0, t - delta), v);
  velocityAt(d, Math.min(1, t + delta), w);
  return v[0] * w[0] + v[1] * w[1] < 0;
}

/**
 * The inflections: roots of x′y″ − y′x″ in (0, 1) where it changes sign. A quadratic whose
 * discriminant is within its coefficients' rounding of zero touches zero (a double root, e.g.
 * p′1 = 0 makes it (t − 1)²·(q × q′)) and has no sign change, though rounding may split the
 * touch into two roots 1e-5 apart: those are not inflections.
 */
export function inflectionsOf(d: Derivative): number[] {
  turnPolynomial(d, poly);
  const a = Math.hypot(d.x[0], d.y[0]);
  const b = Math.hypot(d.x[1], d.y[1]);
  const c = Math.hypot(d.x[2], d.y[2]);
  // Each coefficient's rounding: a few ulps of the products it is the difference of.
  const noise0 = 64 * Number.EPSILON * 6 * a * b;
  const noise1 = 64 * Number.EPSILON * 6 * c * a;
  const noise2 = 64 * Number.EPSILON * 2 * c * b;
  const q0 = poly[0] ?? 0;
  const q1 = poly[1] ?? 0;
  const q2 = poly[2] ?? 0;
  if (Math.abs(q0) > noise0) {
    const disc = q1 * q1 - 4 * q0 * q2;
    const discNoise = 2 * Math.abs(q1) * noise1 + 4 * Math.abs(q0) * noise2 + 4 * Math.abs(q2) * noise0;
    if (disc <= discNoise) return [];
  }
  const n = rootsIn(poly, 3, END, 1 - END, found);
  return Array.from(found.subarray(0, n));
}

/** The extrema of x (coord 0) or y (coord 1): roots of x′ = 3At² + 2Bt + C with a sign change. */
export function extremaOf(d: Derivative, coord: 0 | 1): number[] {
  const c = coord === 0 ? d.x : d.y;
  poly[0] = 3 * c[0];
  poly[1] = 2 * c[1];
  poly[2] = c[2];
  const n = rootsIn(poly, 3, END, 1 - END, found);
  return Array.from(found.subarray(0, n));
}

/**
 * The self-intersection p(t₁) = p(t₂), 0 ≤ t₁ < t₂ ≤ 1, or null. With σ = t₁ + t₂, π = t₁t₂ the
 * divided difference is A(σ² − π) + Bσ + C = 0; its cross product with A removes π:
 * σ (B×A) + C×A = 0. Then π = (Aσ² + Bσ + C)·A / |A|², and t₁,₂ = (σ ∓ √(σ² − 4π)) / 2.
 */
export function loopOf(d: Derivative): readonly [number, number] | null {
  const ax = d.x[0];
  const ay = d.y[0];
  const bx = d.x[1];
  const by = d.y[1];
  const cx = d.x[2];
  const cy = d.y[2];
  const aa = ax * ax + ay * ay;
  const bxa = bx * ay - by * ax;
  // A = 0 is a parabola (no loop); B ∥ A keeps the curve on a line or makes σ indeterminate.
  if (!(aa > 0) || Math.abs(bxa) <= 1e-12 * Math.sqrt(aa) * Math.hypot(bx, by)) return null;
  const cxa = cx * ay - cy * ax;
  const sigma = -cxa / bxa;
  const pi = ((ax * sigma + bx) * sigma * ax + cx * ax + (ay * sigma + by) * sigma * ay + cy * ay) / aa;
  const disc = sigma * sigma - 4 * pi;
  if (!(disc > 0)) return null;
  const r = Math.sqrt(disc);
  const t1 = 0.5 * (sigma - r);
  const t2 = 0.5 * (sigma + r);
  if (t1 < -END || t2 > 1 + END) return null;
  return [Math.max(0, t1), Math.min(1, t2)];
}

/**
 * Is the extremum at `t` part of the cusp at `cusp`: the speed at most CUSP_TOLERANCE of the mean
 * speed from the cusp all the way to t? Between two turning points of the speed (roots of p′ · p″)
 * the speed is monotone, so that is: slow enough at t, and no turning point strictly between
 * (a speed maximum between them would make them two places the point slows down). The same
 * tolerance as `cuspsOf`, so a near-cusp whose extrema sit a little off it lists one feature.
 */
export function partOfCusp(a: ArcLength, cusp: number, t: number): boolean {
  if (!(speedAt(a.d, t) <= CUSP_TOLERANCE * a.length)) return false;
  const lo = Math.min(cusp, t);
  const hi = Math.max(cusp, t);
  const n = rootsIn(speedSlopePolynomial(a.d, poly), 4, END, 1 - END, found);
  for (let i = 0; i < n; i++) {
    const r = found[i] ?? 0;
    // The cusp is itself a turning point (and so, within rounding, may t be): only those strictly inside count.
    if (r > lo + 1e-9 && r < hi - 1e-9) return false;
  }
  return true;
}

/**
 * Every feature of the segment g in basis m, in order of t: cusps, inflections, the loop (left
 * out when a cusp lies inside it: that loop is collapsing into the cusp, one feature), extrema.
 * Inflections and extrema on that collapsing loop, or part of a cusp (`partOfCusp`), are the
 * cusp and are left out too: one feature.
 */
export function segmentFeatures(g: Geometry, m: Mat4, a: ArcLength = arcLengthOf(g, m)): readonly Feature[] {
  const d = a.d;
  const list: Feature[] = [];
  const cusps = cuspsOf(a);
  for (const t of cusps) list.push({ kind: 'cusp', t });
  const loop = loopOf(d);
  const collapsing = loop !== null && cusps.some((t) => t > loop[0] && t < loop[1]);
  if (loop && !collapsing) list.push({ kind: 'loop', t: loop[0], t2: loop[1] });
  // A point of a cusp's own (on the loop collapsing into it, or as slow as it from the cusp on)
  // is that cusp: rounding splits an exact cusp's double root of the turn into two inflections
  // beside it, and x′ = y′ = 0 there.
  const own = (t: number) =>
    !(collapsing && loop && t >= loop[0] && t <= loop[1]) && !cusps.some((c) => partOfCusp(a, c, t));
  for (const t of inflectionsOf(d)) if (own(t)) list.push({ kind: 'inflection', t });
  for (const t of extremaOf(d, 0)) if (own(t)) list.push({ kind: 'x-extremum', t });
  for (const t of extremaOf(d, 1)) if (own(t)) list.push({ kind: 'y-extremum', t });
  list.sort((p, q) => p.t - q.t);
  return Object.freeze(list.map((f) => Object.freeze(f)));
}

/**
 * The tight bounding box [minX, minY, maxX, maxY] of the segment (world units), from its ends and
 * the extrema of x and y (roots of x′ and y′), into `out`.
 */
export function tightBoundsInto(d: Derivative, out: Float64Array): Float64Array {
  pointAt(d, 0, v);
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[0];
  out[3] = v[1];
  const grow = (t: number) => {
    pointAt(d, t, v);
    out[0] = Math.min(out[0] ?? v[0], v[0]);
    out[1] = Math.min(out[1] ?? v[1], v[1]);
    out[2] = Math.max(out[2] ?? v[0], v[0]);
    out[3] = Math.max(out[3] ?? v[1], v[1]);
  };
  grow(1);
  for (const c of [d.x, d.y]) {
    poly[0] = 3 * c[0];
    poly[1] = 2 * c[1];
    poly[2] = c[2];
    const n = rootsIn(poly, 3, 0, 1, found);
    for (let i = 0; i < n; i++) grow(found[i] ?? 0);
  }
  return out;
}
