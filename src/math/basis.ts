/**
 * The basis registry (docs/bases.md, ../shared/CURVES.md): every cubic basis as data, in the lecture's
 * layout p(t) = [t³ t² t 1] · M · G with M row-major. Each basis has exact rational entries (integer
 * numerators over one common denominator, so a panel prints ⅙ and ½, never 0.1666…), the names
 * and roles of its four geometry rows (a point, or a vector such as a tangent), how a spline takes
 * its rows from the knots, and its properties. The properties that follow from the matrix alone
 * (end points, affine invariance, convex hull) are computed from it (`matrixProperties`), so a
 * matrix the user types gets the same analysis; the continuity its splines get is stated.
 *
 * The Hermite matrix is HERMITE_MATRIX (hermite.ts) and the Bézier one BEZIER_MATRIX (bezier.ts):
 * one copy each; the registry's numerators are checked against them in the unit tests.
 *
 * Allocation convention: the registry is built once and frozen; functions return fresh values.
 */
import { BEZIER_MATRIX } from './bezier';
import { entry, HERMITE_MATRIX, invert4, LERP_MATRIX, type Mat4, matMul } from './hermite';

/** The registry's ids, in the order a menu lists them (the lecture's Hermite first). */
export const BASIS_IDS = ['hermite', 'bezier', 'bspline', 'catmull-rom', 'cardinal', 'monomial', 'linear'] as const;
/** A basis id. */
export type BasisId = (typeof BASIS_IDS)[number];

/** What a geometry row is: a point (moves with translations) or a vector (a tangent, a coefficient). */
export type RowRole = 'point' | 'vector';

/**
 * How a spline of this basis takes its four rows from the knots: a Hermite pair (pᵢ, pᵢ₊₁ and
 * their tangents), a Bézier quadruple (segments share end points, 3 new points each), a sliding
 * window of four control points (B-spline, Catmull-Rom, cardinal: segment i uses Pᵢ₋₁ … Pᵢ₊₂), or
 * none (a single segment: monomial, linear).
 */
export type SplineWindow = 'hermite-pair' | 'bezier-quadruple' | 'sliding' | 'single';

/** A cubic basis. */
export interface Basis {
  readonly id: BasisId;
  readonly name: string;
  /** Integer numerators, row-major; M = numerators / denominator. */
  readonly numerators: readonly number[];
  readonly denominator: number;
  /** M as floats (numerators / denominator), for the CPU maths and the shader's mat4. */
  readonly matrix: Mat4;
  /** The rows of G, top to bottom, in this basis's notation (the lecture's for Hermite). */
  readonly rows: readonly [string, string, string, string];
  readonly roles: readonly [RowRole, RowRole, RowRole, RowRole];
  readonly window: SplineWindow;
  /** The continuity a spline of this basis gets at its joins without further conditions. */
  readonly splineContinuity: 'C0' | 'C1' | 'C2' | 'none';
  /** One sentence on where other books differ (row order, scaling). */
  readonly note: string;
}

const basis = (b: Omit<Basis, 'matrix'> & { readonly numerators: readonly number[] }): Basis =>
  Object.freeze({ ...b, matrix: Object.freeze(b.numerators.map((n) => n / b.denominator)) });

const POINTS: Basis['roles'] = ['point', 'point', 'point', 'point'];

// biome-ignore format: keep the 4×4 layouts
const REGISTRY: readonly Basis[] = Object.freeze([
  basis({
    id: 'hermite', name: 'Hermite', denominator: 1,
    numerators: HERMITE_MATRIX,
    rows: ['p0', 'p1', 'p′0', 'p′1'], roles: ['point', 'point', 'vector', 'vector'],
    window: 'hermite-pair', splineContinuity: 'C1',
    note: 'The lecture’s: G = [p0 p1 p′0 p′1]. Some books order G as [p0 p′0 p1 p′1], which permutes M’s columns.',
  }),
  basis({
    id: 'bezier', name: 'Bézier (Bernstein)', denominator: 1,
    numerators: BEZIER_MATRIX,
    rows: ['P0', 'P1', 'P2', 'P3'], roles: POINTS,
    window: 'bezier-quadruple', splineContinuity: 'C0',
    note: 'Pomax and Mathfs write the power row as [1 t t² t³], which reverses M’s rows.',
  }),
  basis({
    id: 'bspline', name: 'Uniform cubic B-spline', denominator: 6,
    numerators: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0],
    rows: ['P0', 'P1', 'P2', 'P3'], roles: POINTS,
    window: 'sliding', splineContinuity: 'C2',
    note: 'Approximates its control points (passes near, not through them); the 1/6 is written outside M.',
  }),
  basis({
    id: 'catmull-rom', name: 'Catmull-Rom', denominator: 2,
    numerators: [-1, 3, -3, 1, 2, -5, 4, -1, -1, 0, 1, 0, 0, 2, 0, 0],
    rows: ['P0', 'P1', 'P2', 'P3'], roles: POINTS,
    window: 'sliding', splineContinuity: 'C1',
    note: 'The segment runs from P1 to P2; uniform parametrisation (the spline rules also offer α).',
  }),
  cardinalBasis(1, 2),
  basis({
    id: 'monomial', name: 'Monomial (power)', denominator: 1,
    numerators: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    rows: ['A', 'B', 'C', 'D'], roles: ['vector', 'vector', 'vector', 'point'],
    window: 'single', splineContinuity: 'none',
    note: 'G holds the coefficients A, B, C, D of the lecture’s step 4; only D is a point (p(0)).',
  }),
  basis({
    id: 'linear', name: 'Linear (lerp)', denominator: 1,
    numerators: LERP_MATRIX,
    rows: ['p0', 'p1', '—', '—'], roles: ['point', 'point', 'vector', 'vector'],
    window: 'hermite-pair', splineContinuity: 'C0',
    note: 'The lecture’s first slides in the same form: (1 − t)p0 + t p1; the last two rows are unused.',
  }),
]);

/**
 * The cardinal basis with parameter s = sNum / sDen (tangents s·(P2 − P0) and s·(P3 − P1); s = ½ is
 * Catmull-Rom; the spline rules' tension c gives s = (1 − c)/2). Rational s keeps the entries exact.
 */
export function cardinalBasis(sNum: number, sDen: number): Basis {
  const s = sNum;
  const d = sDen;
  // [[−s, 2−s, s−2, s], [2s, s−3, 3−2s, −s], [−s, 0, s, 0], [0, 1, 0, 0]] with every entry × d
  // biome-ignore format: keep the 4×4 layout
  const numerators = [
    -s, 2 * d - s, s - 2 * d, s,
    2 * s, s - 3 * d, 3 * d - 2 * s, -s,
    -s, 0, s, 0,
    0, d, 0, 0,
  ];
  return basis({
    id: 'cardinal',
    name: `Cardinal (s = ${sNum}/${sDen})`,
    denominator: d,
    numerators,
    rows: ['P0', 'P1', 'P2', 'P3'],
    roles: POINTS,
    window: 'sliding',
    splineContinuity: 'C1',
    note: 'Tangents s·(P2 − P0) and s·(P3 − P1); s = ½ is Catmull-Rom. Tension c elsewhere means s = (1 − c)/2.',
  });
}

/** Every basis of the registry, Hermite first. */
export const BASES: readonly Basis[] = REGISTRY;

/** A basis by id (the cardinal one at s = ½; use cardinalBasis for other s). */
export function basisById(id: BasisId): Basis {
  const b = REGISTRY.find((x) => x.id === id);
  if (!b) throw new Error(`no basis ${id}`); // BasisId is a closed union: cannot happen
  return b;
}

/** What the matrix itself says about a basis (docs/bases.md, "What this matrix says"), for the registry and a typed matrix. */
export interface MatrixProperties {
  /** Weights of G's rows in p(0), p(1), p′(0), p′(1): rows of [0 0 0 1]·M, [1 1 1 1]·M, [0 0 1 0]·M, [3 2 1 0]·M. */
  readonly p0: readonly number[];
  readonly p1: readonly number[];
  readonly dp0: readonly number[];
  readonly dp1: readonly number[];
  /** p(0) and p(1) are geometry rows themselves (which ones), or null. */
  readonly interpolates: { readonly start: number | null; readonly end: number | null };
  /** The point rows' weights sum to 1 for every t, the vector rows' to 0: the curve moves with the geometry under affine maps. */
  readonly affine: boolean;
  /** Every basis function is ≥ 0 on [0, 1] and they sum to 1: the curve stays in its control points' convex hull. */
  readonly convexHull: boolean;
}

const rowTimes = (row: readonly number[], m: Mat4): number[] =>
  [0, 1, 2, 3].map((c) => row.reduce((s, r, k) => s + r * entry(m, k, c), 0));
const unit = (w: readonly number[]): number | null => {
  const i = w.findIndex((x) => Math.abs(x - 1) < 1e-12);
  return i >= 0 && w.every((x, j) => j === i || Math.abs(x) < 1e-12) ? i : null;
};

/** Analyse M with row roles (point rows take part in the affine and convex-hull conditions). */
export function matrixProperties(m: Mat4, roles: readonly RowRole[]): MatrixProperties {
  const p0 = rowTimes([0, 0, 0, 1], m);
  const p1 = rowTimes([1, 1, 1, 1], m);
  // Affine: M · r = [0 0 0 1]ᵀ where r marks the point rows (Σ point weights ≡ 1, as polynomials).
  const r: number[] = roles.map((x) => (x === 'point' ? 1 : 0));
  const mr = [0, 1, 2, 3].map((row) => r.reduce((s, ri, c) => s + ri * entry(m, row, c), 0));
  const affine = mr.every((v, i) => Math.abs(v - (i === 3 ? 1 : 0)) < 1e-12);
  let nonNegative = roles.every((x) => x === 'point');
  for (let k = 0; k <= 100 && nonNegative; k++) {
    const t = k / 100;
    const w = rowTimes([t * t * t, t * t, t, 1], m);
    nonNegative = w.every((x) => x >= -1e-12);
  }
  return {
    p0,
    p1,
    dp0: rowTimes([0, 0, 1, 0], m),
    dp1: rowTimes([3, 2, 1, 0], m),
    interpolates: { start: unit(p0), end: unit(p1) },
    affine,
    convexHull: affine && nonNegative,
  };
}

/**
 * The matrix taking G in basis `from` to the same curve's G in basis `to`: M_to⁻¹ · M_from
 * (null when `to` is singular, e.g. linear, which cannot hold every cubic).
 */
export function conversionMatrix(from: Mat4, to: Mat4): Mat4 | null {
  const inv = invert4(to);
  return inv ? matMul(inv, from) : null;
}
