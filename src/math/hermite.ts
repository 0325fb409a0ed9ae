/**
 * Cubic curves in the lecture's notation (CS 418 "Hermite Curves"):
 *
 *   p(t) = [t³ t² t 1] · M · [p0 p1 p′0 p′1]ᵀ
 *
 * M is the ONE copy of the Hermite basis in this program. The basis functions H0..H3, their
 * derivatives, the coefficients A–D, the shader's uniform and the on-screen formulas are all
 * derived from it. Other books (e.g. Foley–van Dam) write the same product with the geometry
 * vector on the right of a column of t-powers, or order the rows [1 t t² t³]; the lecture's
 * layout is used everywhere here.
 *
 * Allocation convention: functions that produce vectors write into an optional `out` buffer and
 * return it, so per-frame callers can preallocate.
 */
import { type MutVec2, type MutVec4, type Vec2, type Vec4, vec2, vec4 } from './vec';

/** A 4×4 matrix stored row-major, exactly as written on the slide. */
export type Mat4 = readonly number[];

/** The Hermite basis matrix, row-major, exactly as the lecture writes it. */
// biome-ignore format: keep the slide's 4×4 layout
export const HERMITE_MATRIX: Mat4 = Object.freeze([
  2, -2, 1, 1,
  -3, 3, -2, -1,
  0, 0, 1, 0,
  1, 0, 0, 0,
]);

/**
 * Linear interpolation written in the same form, so the lecture's first slides use the same
 * renderer, plots and panels: [t³ t² t 1] · L · G = (1 − t)p0 + t p1 (the tangent rows are unused).
 */
// biome-ignore format: keep the 4×4 layout
export const LERP_MATRIX: Mat4 = Object.freeze([
  0, 0, 0, 0,
  0, 0, 0, 0,
  -1, 1, 0, 0,
  1, 0, 0, 0,
]);

/** The geometry vector G = [p0 p1 p′0 p′1]ᵀ (world units; p′ in world units per unit t). */
export interface Geometry {
  readonly p0: Vec2;
  readonly p1: Vec2;
  readonly dp0: Vec2;
  readonly dp1: Vec2;
}

/** The geometry entries in the order of G's rows. */
export const GEOMETRY_KEYS = ['p0', 'p1', 'dp0', 'dp1'] as const;
/** One of the four geometry entries. */
export type GeometryKey = (typeof GEOMETRY_KEYS)[number];

/** Entry (row, col) of a row-major 4×4 matrix. */
export const entry = (m: Mat4, row: number, col: number): number => m[row * 4 + col] ?? 0;

/** The monomial row [t³ t² t 1]. */
export function monomialRow(t: number, out: MutVec4 = vec4()): MutVec4 {
  out[0] = t * t * t;
  out[1] = t * t;
  out[2] = t;
  out[3] = 1;
  return out;
}

/** Its derivative d/dt [t³ t² t 1] = [3t² 2t 1 0]. */
export function monomialRowDerivative(t: number, out: MutVec4 = vec4()): MutVec4 {
  out[0] = 3 * t * t;
  out[1] = 2 * t;
  out[2] = 1;
  out[3] = 0;
  return out;
}

/** Its second derivative [6t 2 0 0] (used for the curve's direction at a cusp). */
export function monomialRowSecondDerivative(t: number, out: MutVec4 = vec4()): MutVec4 {
  out[0] = 6 * t;
  out[1] = 2;
  out[2] = 0;
  out[3] = 0;
  return out;
}

/** row · M, a row 4-vector times a row-major 4×4 matrix. */
export function rowTimesMatrix(row: Vec4, m: Mat4, out: MutVec4 = vec4()): MutVec4 {
  const [r0, r1, r2, r3] = row;
  for (let j = 0; j < 4; j++) {
    out[j] = r0 * entry(m, 0, j) + r1 * entry(m, 1, j) + r2 * entry(m, 2, j) + r3 * entry(m, 3, j);
  }
  return out;
}

const scratchRow = vec4();

/** Basis values [H0 H1 H2 H3](t) = [t³ t² t 1] · M. */
export function basisAt(t: number, m: Mat4, out: MutVec4 = vec4()): MutVec4 {
  return rowTimesMatrix(monomialRow(t, scratchRow), m, out);
}

/** Basis derivatives [H0′ H1′ H2′ H3′](t) = [3t² 2t 1 0] · M. */
export function basisDerivativeAt(t: number, m: Mat4, out: MutVec4 = vec4()): MutVec4 {
  return rowTimesMatrix(monomialRowDerivative(t, scratchRow), m, out);
}

/** Basis second derivatives [6t 2 0 0] · M. */
export function basisSecondDerivativeAt(t: number, m: Mat4, out: MutVec4 = vec4()): MutVec4 {
  return rowTimesMatrix(monomialRowSecondDerivative(t, scratchRow), m, out);
}

/** Σ wᵢ Gᵢ: the point a weight vector (basis values or their derivatives) picks out of G. */
export function combine(g: Geometry, w: Vec4, out: MutVec2 = vec2()): MutVec2 {
  out[0] = w[0] * g.p0[0] + w[1] * g.p1[0] + w[2] * g.dp0[0] + w[3] * g.dp1[0];
  out[1] = w[0] * g.p0[1] + w[1] * g.p1[1] + w[2] * g.dp0[1] + w[3] * g.dp1[1];
  return out;
}

const scratchBasis = vec4();

/** The curve point p(t) = [t³ t² t 1] · M · G. */
export function curvePoint(g: Geometry, t: number, m: Mat4, out: MutVec2 = vec2()): MutVec2 {
  return combine(g, basisAt(t, m, scratchBasis), out);
}

/** The curve's derivative p′(t) = [3t² 2t 1 0] · M · G (world units per unit t). */
export function curveTangent(g: Geometry, t: number, m: Mat4, out: MutVec2 = vec2()): MutVec2 {
  return combine(g, basisDerivativeAt(t, m, scratchBasis), out);
}

/** Per-coordinate polynomial coefficients [A B C D] with x(t) = At³ + Bt² + Ct + D. */
export interface Coefficients {
  readonly x: Vec4;
  readonly y: Vec4;
}

/** The coefficients A–D for x and for y: the rows of M · G, written into `x` and `y`. */
export function coefficientsInto(g: Geometry, m: Mat4, x: MutVec4, y: MutVec4): void {
  for (let i = 0; i < 4; i++) {
    const a = entry(m, i, 0);
    const b = entry(m, i, 1);
    const c = entry(m, i, 2);
    const d = entry(m, i, 3);
    x[i] = a * g.p0[0] + b * g.p1[0] + c * g.dp0[0] + d * g.dp1[0];
    y[i] = a * g.p0[1] + b * g.p1[1] + c * g.dp0[1] + d * g.dp1[1];
  }
}

/** The coefficients A–D for x and for y: the rows of M · G. */
export function coefficients(g: Geometry, m: Mat4): Coefficients {
  const x = vec4();
  const y = vec4();
  coefficientsInto(g, m, x, y);
  return { x, y };
}

/** The coefficients of basis function Hⱼ as [t³ t² t 1] weights: column j of M. */
export function basisPolynomial(j: number, m: Mat4): Vec4 {
  return [entry(m, 0, j), entry(m, 1, j), entry(m, 2, j), entry(m, 3, j)];
}

/** The equivalent cubic Bézier control points: p0, p0 + p′0/3, p1 − p′1/3, p1. */
export function bezierControlPoints(g: Geometry): [MutVec2, MutVec2, MutVec2, MutVec2] {
  return [
    [g.p0[0], g.p0[1]],
    [g.p0[0] + g.dp0[0] / 3, g.p0[1] + g.dp0[1] / 3],
    [g.p1[0] - g.dp1[0] / 3, g.p1[1] - g.dp1[1] / 3],
    [g.p1[0], g.p1[1]],
  ];
}

/** Evaluate a polynomial given as [t³ t² t 1] weights. */
export const polynomialAt = (c: Vec4, t: number): number => ((c[0] * t + c[1]) * t + c[2]) * t + c[3];

/**
 * The Hermite conditions as a linear system in the coefficients: [x0 x1 x′0 x′1]ᵀ = C · [A B C D]ᵀ.
 * Its rows are the monomial row and its derivative at the ends, [t³ t² t 1](0), (1),
 * [3t² 2t 1 0](0), (1) — the lecture's "put the four conditions into x(t) and x′(t)". M = C⁻¹.
 */
export function hermiteConditions(): Mat4 {
  return Object.freeze([
    ...monomialRow(0),
    ...monomialRow(1),
    ...monomialRowDerivative(0),
    ...monomialRowDerivative(1),
  ]);
}

/** a · b for row-major 4×4 matrices. */
export function matMul(a: Mat4, b: Mat4): Mat4 {
  const out: number[] = [];
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += entry(a, r, k) * entry(b, k, c);
      out.push(s);
    }
  return out;
}

/** The inverse of a row-major 4×4 matrix by Gauss–Jordan with partial pivoting; null when singular. */
export function invert4(m: Mat4): Mat4 | null {
  const a = [0, 1, 2, 3].map((r) =>
    [0, 1, 2, 3, 4, 5, 6, 7].map((c) => (c < 4 ? entry(m, r, c) : c - 4 === r ? 1 : 0)),
  );
  const scale = Math.max(1e-300, ...m.map(Math.abs));
  for (let col = 0; col < 4; col++) {
    let pivot = col;
    for (let r = col + 1; r < 4; r++) if (Math.abs(a[r]?.[col] ?? 0) > Math.abs(a[pivot]?.[col] ?? 0)) pivot = r;
    const p = a[pivot];
    const pv = p?.[col] ?? 0;
    if (!p || Math.abs(pv) <= 1e-12 * scale) return null;
    [a[col], a[pivot]] = [p, a[col] ?? p];
    for (let c = 0; c < 8; c++) p[c] = (p[c] ?? 0) / pv;
    for (let r = 0; r < 4; r++) {
      const row = a[r];
      if (r === col || !row) continue;
      const f = row[col] ?? 0;
      if (f !== 0) for (let c = 0; c < 8; c++) row[c] = (row[c] ?? 0) - f * (p[c] ?? 0);
    }
  }
  return a.flatMap((row) => row.slice(4).map(snapRational));
}

/**
 * Floating-point elimination leaves 1.9999999999999996 where the exact inverse has 2. Entries
 * within 1e-9 of a fraction with a small denominator (the cubic bases use 1, 2, 3, 6) are snapped
 * to it, so an integer or sixths matrix inverts to exactly what a slide would print; −0 becomes 0.
 */
function snapRational(v: number): number {
  for (const d of [1, 2, 3, 4, 6, 8, 12]) {
    const k = Math.round(v * d);
    if (Math.abs(v * d - k) < 1e-9 * Math.max(1, Math.abs(k))) return k / d + 0;
  }
  return v + 0;
}
