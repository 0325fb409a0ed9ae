/**
 * The scene's Hermite segments in another basis and back (docs/bases.md, CURVES.md "Conversions"):
 * the same cubic has G_b = M_b⁻¹ · M_h · G_h in basis b, so switching the basis moves no point of
 * the curve. The alternative, "keep the numbers", reads the same four rows in the new basis (the
 * curve changes; the table does not). And the sliding-window bases (B-spline, Catmull-Rom,
 * cardinal) as spline rules: segment i takes P = pᵢ₋₁, pᵢ, pᵢ₊₁, pᵢ₊₂ from the knots, with the
 * CURVES.md ends (reflection p₋₁ = 2p0 − p1 when open, wrap-around when closed), and becomes a
 * Hermite segment again, so the renderers, the join badges and the link keep one code path.
 *
 * Allocation convention: fresh arrays and tuples every call (nothing here runs per frame; callers
 * memoise by geometry or spline identity).
 */
import { conversionMatrix } from '../../math/basis';
import { entry, type Geometry, HERMITE_MATRIX, type Mat4 } from '../../math/hermite';
import { neighbourPoint } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';

/** G's four rows, top to bottom, in some basis's own order (world units; vectors per unit t). */
export type Rows = readonly [Vec2, Vec2, Vec2, Vec2];

/** The Hermite geometry as rows [p0 p1 p′0 p′1]. */
export const hermiteRows = (g: Geometry): Rows => [g.p0, g.p1, g.dp0, g.dp1];

/** Rows [p0 p1 p′0 p′1] as the Hermite geometry. */
export const geometryOfRows = (r: Rows): Geometry => ({ p0: r[0], p1: r[1], dp0: r[2], dp1: r[3] });

const ORIGIN: Vec2 = [0, 0];

/** C · G: a 4×4 matrix applied to four 2D rows (each coordinate a column). */
export function rowsTimes(c: Mat4, g: Rows): Rows {
  const row = (r: number): Vec2 => {
    let x = 0;
    let y = 0;
    for (let k = 0; k < 4; k++) {
      const w = entry(c, r, k);
      const v = g[k] ?? ORIGIN;
      x += w * v[0];
      y += w * v[1];
    }
    return [x + 0, y + 0];
  };
  return [row(0), row(1), row(2), row(3)];
}

/** The segment's rows in basis M: M⁻¹ · M_h · G_h, the same curve; null when M is singular. */
export function rowsInBasis(g: Geometry, m: Mat4): Rows | null {
  const c = conversionMatrix(HERMITE_MATRIX, m);
  return c ? rowsTimes(c, hermiteRows(g)) : null;
}

/** The Hermite geometry of the curve [t³ t² t 1] · M · rows: M_h⁻¹ · M · G (M_h is invertible). */
export function hermiteOfRows(rows: Rows, m: Mat4): Geometry {
  const c = conversionMatrix(m, HERMITE_MATRIX);
  return geometryOfRows(c ? rowsTimes(c, rows) : rows); // c is never null: M_h is invertible
}

/** The rows of one curve converted from basis `from` to basis `to`; null when `to` is singular. */
export function convertRows(rows: Rows, from: Mat4, to: Mat4): Rows | null {
  const c = conversionMatrix(from, to);
  return c ? rowsTimes(c, rows) : null;
}

/**
 * "Keep the numbers": the Hermite geometry of the curve that the same four rows draw in basis M
 * (the table keeps p0, p1, p′0, p′1's values, now read as M's rows; the curve moves).
 */
export const hermiteKeepingNumbers = (g: Geometry, m: Mat4): Geometry => hermiteOfRows(hermiteRows(g), m);

/** How many segments a sliding-window spline on n knots has: n − 1 open, n closed (like the Hermite splines). */
export const slidingSegmentCount = (n: number, closed: boolean): number => (n < 2 ? 0 : closed ? n : n - 1);

/** Segment i's window P = pᵢ₋₁, pᵢ, pᵢ₊₁, pᵢ₊₂ (open: reflected past the ends; closed: wrapped). */
export function slidingRows(points: readonly Vec2[], closed: boolean, i: number): Rows {
  // Open: i + 2 ≤ n, so at most one reflected neighbour at each end (neighbourPoint's range −1 … n).
  const p = (j: number): Vec2 => neighbourPoint(points, j, closed);
  return [p(i - 1), p(i), p(i + 1), p(i + 2)];
}

/**
 * Every segment of a sliding-window spline with basis M (B-spline: approximating, C2; Catmull-Rom:
 * interpolating, C1) as Hermite geometry, so it is drawn and measured like any other spline.
 */
export function slidingSegments(points: readonly Vec2[], closed: boolean, m: Mat4): Geometry[] {
  const c = conversionMatrix(m, HERMITE_MATRIX);
  const out: Geometry[] = [];
  for (let i = 0; i < slidingSegmentCount(points.length, closed); i++) {
    const rows = slidingRows(points, closed, i);
    out.push(geometryOfRows(c ? rowsTimes(c, rows) : rows));
  }
  return out;
}

/**
 * Converted rows as a person reads them: 12 significant digits, and 0 for what is rounding noise
 * next to the largest coordinate (below 1e-12 of it). Converting G_h → G_b → G_h leaves errors of
 * a few ulps (−0.8000000000000003, 4.4e-16 for 0); the rows a panel, a handle or a link shows are
 * a view of the stored Hermite segment, so they are tidied once here (the curve moves by less
 * than 1e-12 of its size, far below a pixel).
 */
export function tidyRows(rows: Rows): Rows {
  let size = 0;
  for (const p of rows) size = Math.max(size, Math.abs(p[0]), Math.abs(p[1]));
  const tidy = (v: number): number => (Math.abs(v) <= size * 1e-12 ? 0 : Number(v.toPrecision(12)));
  const row = (p: Vec2): Vec2 => [tidy(p[0]), tidy(p[1])];
  return [row(rows[0]), row(rows[1]), row(rows[2]), row(rows[3])];
}
