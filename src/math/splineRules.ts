/**
 * Tangent rules for splines made of Hermite segments (CURVES.md, "Splines as Hermite segments"):
 * from the knot points alone, each rule gives every knot an incoming tangent (the end of the
 * segment before it) and an outgoing one (the start of the segment after it), both in world units
 * per unit of the segment's local t ∈ [0, 1]. Segment i is then G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁].
 *
 * Where other books differ:
 * - Open ends. Many texts duplicate the end point (p₋₁ = p0) or make the user supply an extra
 *   control point; here, as in CURVES.md, the missing neighbours are reflections, p₋₁ = 2p0 − p1
 *   and pₙ₊₁ = 2pₙ − pₙ₋₁, so the end tangent points along the first (last) chord.
 * - Non-uniform Catmull-Rom. Barry–Goldman / Yuksel et al. evaluate the curve over the knot
 *   parameter (intervals |Δ|^α) with a pyramid of lerps; three.js and this file instead evaluate
 *   every segment as a Hermite segment over local t ∈ [0, 1], so the tangent over the knot
 *   parameter, mᵢ, is multiplied by the segment's own interval d. The shape is identical; the
 *   price is that in and out differ in length at a knot (G1, not C1, in the global u).
 * - Kochanek–Bartels is written here for uniform knot spacing (the 1984 paper also rescales the
 *   tangents by neighbouring interval lengths; we do not, so T = B = C = 0 is uniform Catmull-Rom).
 *
 * Allocation convention: every function returns fresh arrays of fresh tuples; callers memoise
 * (src/model/spline/spline.ts does so per spline object), so nothing here runs per frame.
 */
import { type MutVec2, sub, type Vec2 } from './vec';

/** How a spline's tangents are chosen, as data. */
export type TangentRule =
  | { readonly kind: 'manual' }
  | { readonly kind: 'catmull-rom'; readonly alpha: number }
  | { readonly kind: 'cardinal'; readonly tension: number }
  | { readonly kind: 'kb'; readonly tension: number; readonly bias: number; readonly continuity: number }
  | { readonly kind: 'natural' }
  /**
   * The knots are the control points of a uniform cubic B-spline (docs/splines.md, "B-spline"): segment i is drawn
   * from Pᵢ₋₁ … Pᵢ₊₂ through the B-spline matrix, so the curve approximates its knots and is C2.
   * As Hermite segments its joints are (Pᵢ₋₁ + 4Pᵢ + Pᵢ₊₁)/6 with tangent (Pᵢ₊₁ − Pᵢ₋₁)/2 (the
   * uniform Catmull-Rom tangent): the tangents below are those, the joints are `bsplineJoint`.
   */
  | { readonly kind: 'bspline' };

/** A rule's name (`rule=` in links). */
export type RuleKind = TangentRule['kind'];

/** The rules that compute tangents (every rule but manual). */
export type ComputedRule = Exclude<TangentRule, { readonly kind: 'manual' }>;

/** The rule names, in the order the link grammar lists them. */
export const RULE_KINDS = ['manual', 'catmull-rom', 'cardinal', 'kb', 'natural', 'bspline'] as const;

/** Each knot's incoming and outgoing tangent (world units per unit local t). */
export interface KnotTangents {
  readonly ins: readonly Vec2[];
  readonly outs: readonly Vec2[];
}

/**
 * Knot j's neighbour at index j (−1 … n): wrapped when closed, reflected past the ends when open.
 * Needs at least two points.
 */
export function neighbourPoint(points: readonly Vec2[], j: number, closed: boolean): Vec2 {
  const n = points.length;
  if (closed) return at(points, ((j % n) + n) % n);
  if (j < 0) return reflect(at(points, 0), at(points, 1));
  if (j >= n) return reflect(at(points, n - 1), at(points, n - 2));
  return at(points, j);
}

const at = (points: readonly Vec2[], j: number): Vec2 => points[j] ?? ORIGIN;
const ORIGIN: Vec2 = [0, 0];
/** 2a − b: b mirrored through a. */
const reflect = (a: Vec2, b: Vec2): Vec2 => [2 * a[0] - b[0], 2 * a[1] - b[1]];

/** Every rule's parameters, 0 where a rule has none (α of Catmull-Rom; tension, bias, continuity). */
export interface RuleParams {
  readonly alpha: number;
  readonly tension: number;
  readonly bias: number;
  readonly continuity: number;
}

/** The parameters of a rule (0 for those it does not have). */
export const ruleParams = (rule: TangentRule): RuleParams => ({
  alpha: 'alpha' in rule ? rule.alpha : 0,
  tension: 'tension' in rule ? rule.tension : 0,
  bias: 'bias' in rule ? rule.bias : 0,
  continuity: 'continuity' in rule ? rule.continuity : 0,
});

/** Knot j's [in, out] from its neighbours, under a local rule's parameters. */
type LocalTangents = (points: readonly Vec2[], closed: boolean, p: RuleParams, j: number) => [Vec2, Vec2];

/** How a rule computes tangents: knot by knot from the neighbours (local), all at once, or not at all (manual). */
export interface RuleMaths {
  /** A local rule's knot j tangents (they depend only on knots j − 1 … j + 1); null otherwise. */
  readonly at: LocalTangents | null;
  /** A global rule's tangents for every knot at once (one linear system); null otherwise. */
  readonly all: ((points: readonly Vec2[], closed: boolean) => KnotTangents) | null;
}

/** One record per rule: adding a rule is adding an entry here (and its name, formula and link word). */
export const RULE_MATHS: Readonly<Record<RuleKind, RuleMaths>> = {
  manual: { at: null, all: null },
  'catmull-rom': { at: (points, closed, p, j) => catmullRomAt(points, closed, p.alpha, j), all: null },
  cardinal: { at: (points, closed, p, j) => same(chordTangent(points, j, closed, (1 - p.tension) / 2)), all: null },
  kb: { at: (points, closed, p, j) => kochanekBartelsAt(points, closed, p, j), all: null },
  natural: { at: null, all: (points, closed) => sameInOut(closed ? naturalClosed(points) : naturalOpen(points)) },
  bspline: { at: (points, closed, _p, j) => same(chordTangent(points, j, closed, 1 / 2)), all: null },
};

/** The tangents a computed rule gives every knot (open: reflected ends; closed: wrapped). */
export function ruleTangents(points: readonly Vec2[], closed: boolean, rule: ComputedRule): KnotTangents {
  const { at: local, all } = RULE_MATHS[rule.kind];
  if (all) return all(points, closed);
  const p = ruleParams(rule);
  const ins: Vec2[] = [];
  const outs: Vec2[] = [];
  for (let j = 0; j < points.length; j++) {
    const t = local ? local(points, closed, p, j) : same(ORIGIN);
    ins.push(t[0]);
    outs.push(t[1]);
  }
  return { ins, outs };
}

/** The rules whose tangent at knot j depends only on knots j − 1 … j + 1 (all but natural). */
export type LocalRule = Exclude<ComputedRule, { readonly kind: 'natural' }>;

/** Is the rule local (moving one knot changes only its own and its neighbours' tangents)? */
export const isLocalRule = (rule: TangentRule): rule is LocalRule => RULE_MATHS[rule.kind].at !== null;

/** Knot j's [in, out] under a local rule (what ruleTangents computes for every knot). */
export function localTangentsAt(points: readonly Vec2[], closed: boolean, rule: LocalRule, j: number): [Vec2, Vec2] {
  const local = RULE_MATHS[rule.kind].at;
  return local ? local(points, closed, ruleParams(rule), j) : same(ORIGIN);
}

/** One tangent as both in and out. */
const same = (m: Vec2): [Vec2, Vec2] => [m, m];

/**
 * Where a B-spline on control points `points` passes at knot j: (Pⱼ₋₁ + 4Pⱼ + Pⱼ₊₁)/6, with the
 * ends' phantoms (open: reflection, so the curve starts at P0 and ends at Pₙ₋₁; closed: wrapped).
 */
export function bsplineJoint(points: readonly Vec2[], j: number, closed: boolean): Vec2 {
  const prev = neighbourPoint(points, j - 1, closed);
  const here = at(points, j);
  const next = neighbourPoint(points, j + 1, closed);
  return [(prev[0] + 4 * here[0] + next[0]) / 6, (prev[1] + 4 * here[1] + next[1]) / 6];
}

const sameInOut = (m: readonly Vec2[]): KnotTangents => ({ ins: m, outs: m });

/** s·(pⱼ₊₁ − pⱼ₋₁): the cardinal tangent (s = ½ is uniform Catmull-Rom). */
function chordTangent(points: readonly Vec2[], j: number, closed: boolean, s: number): MutVec2 {
  const next = neighbourPoint(points, j + 1, closed);
  const prev = neighbourPoint(points, j - 1, closed);
  return [s * (next[0] - prev[0]), s * (next[1] - prev[1])];
}

/** v / d, or 0 when d = 0: a zero interval only occurs with a zero chord, whose limit term is 0 for α < 1. */
const over = (v: Vec2, d: number): Vec2 => (d > 0 ? [v[0] / d, v[1] / d] : ORIGIN);

/**
 * Catmull-Rom with knot intervals dⱼ = |pⱼ₊₁ − pⱼ|^α (CURVES.md's mᵢ), then outᵢ = dᵢ·mᵢ and
 * inᵢ = dᵢ₋₁·mᵢ. Coincident knots give a zero interval; `over` drops the 0/0 terms, so a doubled
 * knot gets a zero tangent (the α < 1 limit) instead of NaN.
 */
function catmullRomAt(points: readonly Vec2[], closed: boolean, alpha: number, j: number): [Vec2, Vec2] {
  {
    const prev = neighbourPoint(points, j - 1, closed);
    const here = at(points, j);
    const next = neighbourPoint(points, j + 1, closed);
    const before = sub(here, prev);
    const after = sub(next, here);
    // Math.hypot does not overflow or underflow for coordinates within ±1e6; 0^0 = 1 keeps α = 0 uniform.
    const d0 = Math.hypot(before[0], before[1]) ** alpha;
    const d1 = Math.hypot(after[0], after[1]) ** alpha;
    const a = over(before, d0);
    const b = over(sub(next, prev), d0 + d1);
    const c = over(after, d1);
    const m: Vec2 = [a[0] - b[0] + c[0], a[1] - b[1] + c[1]];
    return [
      [d0 * m[0], d0 * m[1]],
      [d1 * m[0], d1 * m[1]],
    ];
  }
}

/** Kochanek–Bartels (uniform), CURVES.md's formulas with Δ⁻ = pᵢ − pᵢ₋₁, Δ⁺ = pᵢ₊₁ − pᵢ. */
function kochanekBartelsAt(points: readonly Vec2[], closed: boolean, p: RuleParams, j: number): [Vec2, Vec2] {
  const { tension, bias, continuity } = p;
  const k = (1 - tension) / 2;
  const outMinus = k * (1 + bias) * (1 + continuity);
  const outPlus = k * (1 - bias) * (1 - continuity);
  const inMinus = k * (1 + bias) * (1 - continuity);
  const inPlus = k * (1 - bias) * (1 + continuity);
  const here = at(points, j);
  const dm = sub(here, neighbourPoint(points, j - 1, closed));
  const dp = sub(neighbourPoint(points, j + 1, closed), here);
  return [
    [inMinus * dm[0] + inPlus * dp[0], inMinus * dm[1] + inPlus * dp[1]],
    [outMinus * dm[0] + outPlus * dp[0], outMinus * dm[1] + outPlus * dp[1]],
  ];
}

/**
 * Natural C2, open: 2m0 + m1 = 3(p1 − p0); mᵢ₋₁ + 4mᵢ + mᵢ₊₁ = 3(pᵢ₊₁ − pᵢ₋₁); mₙ₋₁ + 2mₙ =
 * 3(pₙ − pₙ₋₁). The Thomas algorithm is stable here: the matrix is strictly diagonally dominant
 * except the 2-by-2 case, which it solves exactly (m0 = m1 = p1 − p0).
 */
function naturalOpen(points: readonly Vec2[]): Vec2[] {
  const n = points.length;
  const diag = new Float64Array(n).fill(4);
  diag[0] = 2;
  diag[n - 1] = 2;
  const rhs = points.map((_, j): Vec2 => {
    const lo = at(points, Math.max(0, j - 1));
    const hi = at(points, Math.min(n - 1, j + 1));
    return [3 * (hi[0] - lo[0]), 3 * (hi[1] - lo[1])];
  });
  return thomas(diag, rhs);
}

/**
 * Natural C2, closed: the cyclic system mᵢ₋₁ + 4mᵢ + mᵢ₊₁ = 3(pᵢ₊₁ − pᵢ₋₁), solved by
 * Sherman–Morrison around a tridiagonal solve (Numerical Recipes' cyclic()). With two knots the
 * right-hand side is 0 (pᵢ₊₁ = pᵢ₋₁), so every tangent is 0.
 */
function naturalClosed(points: readonly Vec2[]): Vec2[] {
  const n = points.length;
  const rhs = points.map((_, j): Vec2 => {
    const d = sub(neighbourPoint(points, j + 1, true), neighbourPoint(points, j - 1, true));
    return [3 * d[0], 3 * d[1]];
  });
  if (n < 3) return rhs.map((): Vec2 => [0, 0]);
  // A = T + u vᵀ with u = [γ, 0 … 0, 1], v = [1, 0 … 0, 1/γ], γ = −4: T's corners absorb the wrap.
  const gamma = -4;
  const diag = new Float64Array(n).fill(4);
  diag[0] = 4 - gamma;
  diag[n - 1] = 4 - 1 / gamma;
  const x = thomas(diag, rhs);
  const u: Vec2[] = points.map((_, j): Vec2 => (j === 0 ? [gamma, gamma] : j === n - 1 ? [1, 1] : [0, 0]));
  const z = thomas(diag, u);
  const x0 = at(x, 0);
  const xn = at(x, n - 1);
  const z0 = at(z, 0);
  const zn = at(z, n - 1);
  const fx = (x0[0] + xn[0] / gamma) / (1 + z0[0] + zn[0] / gamma);
  const fy = (x0[1] + xn[1] / gamma) / (1 + z0[1] + zn[1] / gamma);
  return x.map((xi, j): Vec2 => [xi[0] - fx * at(z, j)[0], xi[1] - fy * at(z, j)[1]]);
}

/** Solve a tridiagonal system with 1s off the diagonal, for both coordinates at once. */
function thomas(diag: Float64Array, rhs: readonly Vec2[]): Vec2[] {
  const n = diag.length;
  const c = new Float64Array(n); // the eliminated super-diagonal
  const dx = new Float64Array(n);
  const dy = new Float64Array(n);
  let b = diag[0] ?? 1;
  c[0] = 1 / b;
  dx[0] = at(rhs, 0)[0] / b;
  dy[0] = at(rhs, 0)[1] / b;
  for (let j = 1; j < n; j++) {
    b = (diag[j] ?? 1) - (c[j - 1] ?? 0);
    c[j] = 1 / b;
    dx[j] = (at(rhs, j)[0] - (dx[j - 1] ?? 0)) / b;
    dy[j] = (at(rhs, j)[1] - (dy[j - 1] ?? 0)) / b;
  }
  for (let j = n - 2; j >= 0; j--) {
    dx[j] = (dx[j] ?? 0) - (c[j] ?? 0) * (dx[j + 1] ?? 0);
    dy[j] = (dy[j] ?? 0) - (c[j] ?? 0) * (dy[j + 1] ?? 0);
  }
  return Array.from(dx, (x, j): Vec2 => [x, dy[j] ?? 0]);
}
