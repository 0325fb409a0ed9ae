/**
 * Any cubic basis as a cubic Bézier, through the basis matrices: the same curve in basis b has
 * G_b = M_b⁻¹ · M_a · G_a (CURVES.md). Canvas 2D draws Bézier curves natively, so this is how a
 * Hermite (or lerp, or any other basis) segment reaches `bezierCurveTo` — no hand-typed formulas.
 *
 * Allocation convention: conversion matrices are computed once per basis matrix (cached by the
 * matrix's identity; the bases are frozen constants) and control points are written into a
 * caller's `out` array, so a per-frame caller allocates nothing.
 */
import { entry, type Geometry, invert4, type Mat4, matMul } from './hermite';

/** The cubic Bézier basis matrix, row-major in the lecture's [t³ t² t 1] layout. */
// biome-ignore format: keep the 4×4 layout
export const BEZIER_MATRIX: Mat4 = Object.freeze([
  -1, 3, -3, 1,
  3, -6, 3, 0,
  -3, 3, 0, 0,
  1, 0, 0, 0,
]);

const inverse = invert4(BEZIER_MATRIX);
if (!inverse) throw new Error('the Bézier matrix is singular'); // it is not: a constant check
const BEZIER_INVERSE: Mat4 = Object.freeze(inverse);
const toBezierCache = new WeakMap<Mat4, Mat4>();

/** The matrix M_bezier⁻¹ · M that maps a geometry vector in basis M to Bézier control points. */
export function toBezierMatrix(m: Mat4): Mat4 {
  let c = toBezierCache.get(m);
  if (!c) {
    c = Object.freeze(matMul(BEZIER_INVERSE, m));
    toBezierCache.set(m, c);
  }
  return c;
}

/**
 * The Bézier control points P0..P3 of the curve [t³ t² t 1] · M · G, written into `out` as
 * [x0, y0, x1, y1, x2, y2, x3, y3] (world units): G_bezier = M_bezier⁻¹ · M · G.
 */
export function bezierFromBasis(g: Geometry, m: Mat4, out: Float64Array = new Float64Array(8)): Float64Array {
  const c = toBezierMatrix(m);
  for (let i = 0; i < 4; i++) {
    const a = entry(c, i, 0);
    const b = entry(c, i, 1);
    const d = entry(c, i, 2);
    const e = entry(c, i, 3);
    out[2 * i] = a * g.p0[0] + b * g.p1[0] + d * g.dp0[0] + e * g.dp1[0];
    out[2 * i + 1] = a * g.p0[1] + b * g.p1[1] + d * g.dp0[1] + e * g.dp1[1];
  }
  return out;
}

/**
 * The piece t ∈ [t0, t1] of a cubic Bézier (8 floats as above) as its own Bézier, written into
 * `out` (may not alias `ctrl`): two de Casteljau splits. Used for dashes measured along t.
 */
export function bezierPiece(ctrl: Float64Array, t0: number, t1: number, out: Float64Array): Float64Array {
  // Split at t1, keep the left part; then split that at t0 / t1, keep the right part.
  splitLeft(ctrl, t1, out);
  if (t1 > 0) splitRight(out, t0 / t1, out);
  return out;
}

const tmp = new Float64Array(8);

function splitLeft(c: Float64Array, t: number, out: Float64Array): void {
  for (let k = 0; k < 2; k++) {
    const [p0, p1, p2, p3] = [c[k] ?? 0, c[2 + k] ?? 0, c[4 + k] ?? 0, c[6 + k] ?? 0];
    const a = p0 + (p1 - p0) * t;
    const b = p1 + (p2 - p1) * t;
    const d = p2 + (p3 - p2) * t;
    const ab = a + (b - a) * t;
    const bd = b + (d - b) * t;
    out[k] = p0;
    out[2 + k] = a;
    out[4 + k] = ab;
    out[6 + k] = ab + (bd - ab) * t;
  }
}

function splitRight(c: Float64Array, t: number, out: Float64Array): void {
  tmp.set(c);
  for (let k = 0; k < 2; k++) {
    const [p0, p1, p2, p3] = [tmp[k] ?? 0, tmp[2 + k] ?? 0, tmp[4 + k] ?? 0, tmp[6 + k] ?? 0];
    const a = p0 + (p1 - p0) * t;
    const b = p1 + (p2 - p1) * t;
    const d = p2 + (p3 - p2) * t;
    const ab = a + (b - a) * t;
    const bd = b + (d - b) * t;
    out[k] = ab + (bd - ab) * t;
    out[2 + k] = bd;
    out[4 + k] = d;
    out[6 + k] = p3;
  }
}

/** The 8 control-point floats as a geometry in BEZIER_MATRIX's row order (P0, P1, P2, P3). */
export const bezierAsGeometry = (c: Float64Array): Geometry => ({
  p0: [c[0] ?? 0, c[1] ?? 0],
  p1: [c[2] ?? 0, c[3] ?? 0],
  dp0: [c[4] ?? 0, c[5] ?? 0],
  dp1: [c[6] ?? 0, c[7] ?? 0],
});
