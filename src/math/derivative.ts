/**
 * The derivative views of one cubic segment (CURVES.md, "Differential quantities"): p′(t) =
 * [3t² 2t 1 0] · M · G and p″(t) = [6t 2 0 0] · M · G, speed, signed curvature and the
 * hodograph, all from the basis matrix the caller names (the same M the curve is drawn with).
 *
 * The polynomial form is kept because the features and the arc length need it: the rows of
 * M · G are the coefficients A, B, C, D of p(t) = At³ + Bt² + Ct + D, so p′ = 3At² + 2Bt + C and
 * p″ = 6At + 2B — the derivative rows times the same product, evaluated by Horner.
 *
 * Units: p′ in world units per unit t, p″ per unit t², κ in 1 / world units (positive: the curve
 * turns left, counter-clockwise, in the y-up world).
 *
 * Allocation convention: a `Derivative` is built once per geometry (`derivativeOf`, or
 * `derivativeInto` reusing one) and every evaluation writes into an `out` or returns a number.
 */
import {
  basisDerivativeAt,
  basisSecondDerivativeAt,
  coefficientsInto,
  combine,
  type Geometry,
  type Mat4,
} from './hermite';
import { type MutVec2, type MutVec4, vec2, vec4 } from './vec';

/** One segment's polynomial coefficients, [A B C D] per coordinate (world units). */
export interface Derivative {
  readonly x: MutVec4;
  readonly y: MutVec4;
}

/** A fresh Derivative for geometry g in basis m. */
export function derivativeOf(g: Geometry, m: Mat4): Derivative {
  return derivativeInto(g, m, { x: vec4(), y: vec4() });
}

/** Fill `out` with g's coefficients in basis m (the rows of M · G) and return it. */
export function derivativeInto(g: Geometry, m: Mat4, out: Derivative): Derivative {
  coefficientsInto(g, m, out.x, out.y);
  return out;
}

/** p′(t) = 3At² + 2Bt + C (world units per unit t). */
export function velocityAt(d: Derivative, t: number, out: MutVec2 = vec2()): MutVec2 {
  out[0] = (3 * d.x[0] * t + 2 * d.x[1]) * t + d.x[2];
  out[1] = (3 * d.y[0] * t + 2 * d.y[1]) * t + d.y[2];
  return out;
}

/** p″(t) = 6At + 2B (world units per unit t²). */
export function accelerationAt(d: Derivative, t: number, out: MutVec2 = vec2()): MutVec2 {
  out[0] = 6 * d.x[0] * t + 2 * d.x[1];
  out[1] = 6 * d.y[0] * t + 2 * d.y[1];
  return out;
}

/** p(t) = At³ + Bt² + Ct + D (world units). */
export function pointAt(d: Derivative, t: number, out: MutVec2 = vec2()): MutVec2 {
  out[0] = ((d.x[0] * t + d.x[1]) * t + d.x[2]) * t + d.x[3];
  out[1] = ((d.y[0] * t + d.y[1]) * t + d.y[2]) * t + d.y[3];
  return out;
}

/** The speed |p′(t)| (world units per unit t). */
export function speedAt(d: Derivative, t: number): number {
  const vx = (3 * d.x[0] * t + 2 * d.x[1]) * t + d.x[2];
  const vy = (3 * d.y[0] * t + 2 * d.y[1]) * t + d.y[2];
  return Math.hypot(vx, vy);
}

/** The cross product x′y″ − y′x″ at t (world units² per unit t³); its sign is the turn's. */
export function turnAt(d: Derivative, t: number): number {
  const vx = (3 * d.x[0] * t + 2 * d.x[1]) * t + d.x[2];
  const vy = (3 * d.y[0] * t + 2 * d.y[1]) * t + d.y[2];
  const ax = 6 * d.x[0] * t + 2 * d.x[1];
  const ay = 6 * d.y[0] * t + 2 * d.y[1];
  return vx * ay - vy * ax;
}

/**
 * Signed curvature κ(t) = (x′y″ − y′x″) / |p′|³ (1 / world units), or NaN where p′ = 0: there
 * the curvature is undefined (a cusp), and the caller says so instead of printing a number.
 */
export function curvatureAt(d: Derivative, t: number): number {
  const s = speedAt(d, t);
  if (!(s > 0)) return Number.NaN;
  return turnAt(d, t) / (s * s * s);
}

/**
 * The cross product as a quadratic in t, highest power first, into `out`:
 * (3At² + 2Bt + C) × (6At + 2B) = −6(A×B)t² + 6(C×A)t + 2(C×B) (the t³ terms cancel: A×A = 0).
 */
export function turnPolynomial(d: Derivative, out: Float64Array): Float64Array {
  const axb = d.x[0] * d.y[1] - d.y[0] * d.x[1];
  const cxa = d.x[2] * d.y[0] - d.y[2] * d.x[0];
  const cxb = d.x[2] * d.y[1] - d.y[2] * d.x[1];
  out[0] = -6 * axb;
  out[1] = 6 * cxa;
  out[2] = 2 * cxb;
  return out;
}

/** |p′(t)|² as a quartic in t, highest power first, into `out` (5 entries). */
export function speedSquaredPolynomial(d: Derivative, out: Float64Array): Float64Array {
  out.fill(0, 0, 5);
  for (const c of [d.x, d.y]) {
    const a = 3 * c[0];
    const b = 2 * c[1];
    const e = c[2];
    // (at² + bt + e)²
    out[0] = (out[0] ?? 0) + a * a;
    out[1] = (out[1] ?? 0) + 2 * a * b;
    out[2] = (out[2] ?? 0) + b * b + 2 * a * e;
    out[3] = (out[3] ?? 0) + 2 * b * e;
    out[4] = (out[4] ?? 0) + e * e;
  }
  return out;
}

/** p′ · p″ as a cubic in t, highest power first, into `out` (4 entries): half the speed²'s derivative. */
export function speedSlopePolynomial(d: Derivative, out: Float64Array): Float64Array {
  out.fill(0, 0, 4);
  for (const c of [d.x, d.y]) {
    const a = 3 * c[0];
    const b = 2 * c[1];
    const e = c[2];
    // (at² + bt + e)(2at + b)
    out[0] = (out[0] ?? 0) + 2 * a * a;
    out[1] = (out[1] ?? 0) + 3 * a * b;
    out[2] = (out[2] ?? 0) + b * b + 2 * a * e;
    out[3] = (out[3] ?? 0) + b * e;
  }
  return out;
}

const scratchRow = vec4();

/**
 * p′(t) straight from the derivative row: [3t² 2t 1 0] · M · G — the form the panel prints;
 * the same numbers as `velocityAt` (the unit tests hold them together).
 */
export const derivativeRowAt = (g: Geometry, m: Mat4, t: number, out: MutVec2 = vec2()): MutVec2 =>
  combine(g, basisDerivativeAt(t, m, scratchRow), out);

/** p″(t) = [6t 2 0 0] · M · G. */
export const secondDerivativeRowAt = (g: Geometry, m: Mat4, t: number, out: MutVec2 = vec2()): MutVec2 =>
  combine(g, basisSecondDerivativeAt(t, m, scratchRow), out);

/**
 * The hodograph (p′ as a curve, a quadratic) as its three Bézier control points 3(P1 − P0),
 * 3(P2 − P1), 3(P3 − P2), written into `out` as [x0, y0, x1, y1, x2, y2]: from the coefficients,
 * Q0 = p′(0) = C, Q1 = C + B, Q2 = p′(1) = 3A + 2B + C.
 */
export function hodographControls(d: Derivative, out: Float64Array = new Float64Array(6)): Float64Array {
  out[0] = d.x[2];
  out[1] = d.y[2];
  out[2] = d.x[2] + d.x[1];
  out[3] = d.y[2] + d.y[1];
  out[4] = 3 * d.x[0] + 2 * d.x[1] + d.x[2];
  out[5] = 3 * d.y[0] + 2 * d.y[1] + d.y[2];
  return out;
}
