/**
 * A spline as the scene will hold it (docs/splines.md): knots, each a point with an incoming and an
 * outgoing tangent and a join kind; open or closed; a tangent rule. Segments are derived, never
 * stored: segment i is the lecture's Hermite segment G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁] (CURVES.md), and
 * the lecture's single segment (p0, p1, p′0, p′1) is the 2-knot manual spline. The global
 * parameter u runs over [0, segment count], segment ⌊u⌋ at local t = u − ⌊u⌋.
 *
 * A knot's `in`/`out`/`join` are the manual tangents: the manual rule draws them; any other rule
 * computes its tangents from the points and ignores them (splineEdit.ts bakes the computed ones in
 * when the rule becomes manual, so switching never makes the curve jump).
 *
 * Allocation convention: `segments` and `knotTangents` are computed once per spline object
 * (WeakMap; a spline is immutable, so identity means "unchanged") and returned shared and
 * frozen — never mutate them. `splinePoint`/`splineTangent`/`splineSecondDerivative` write into
 * an optional `out` and return it (allocation-free per frame when the caller passes one);
 * everything else returns fresh values.
 */
import {
  basisAt,
  basisDerivativeAt,
  basisSecondDerivativeAt,
  combine,
  curvePoint,
  curveTangent,
  type Geometry,
  HERMITE_MATRIX,
} from '../../math/hermite';
import {
  bsplineJoint,
  isLocalRule,
  type KnotTangents,
  localTangentsAt,
  ruleTangents,
  type TangentRule,
} from '../../math/splineRules';
import { distance, length, type MutVec2, type Vec2, vec2, vec4 } from '../../math/vec';
import { groupDigits } from '../core/format';
import type { Parsed } from '../core/parsed';

/** How two segments meet at a knot when tangents are edited by hand. */
export type JoinKind = 'C0' | 'G1' | 'C1';
/** The join kinds, weakest first. */
export const JOIN_KINDS: readonly JoinKind[] = Object.freeze(['C0', 'G1', 'C1']);

/** A knot: a point, its manual tangents (world units per unit local t) and its join kind. */
export interface Knot {
  readonly p: Vec2;
  readonly in: Vec2;
  readonly out: Vec2;
  readonly join: JoinKind;
}

/** A knot with the given tangents (join C1 when in = out, else C0): how the lessons and exercises write theirs. */
export const knotOf = (p: Vec2, inT: Vec2, outT: Vec2 = inT): Knot => ({
  p,
  in: inT,
  out: outT,
  join: inT[0] === outT[0] && inT[1] === outT[1] ? 'C1' : 'C0',
});

/** The spline: open (knots − 1 segments) or closed (as many segments as knots). */
export interface Spline {
  readonly closed: boolean;
  readonly knots: readonly Knot[];
  readonly rule: TangentRule;
}

/** Fewest knots a spline has (one segment). */
export const MIN_KNOTS = 2;
/** Most knots a spline may have; beyond it editing and reading return an error, not a throw. */
export const MAX_KNOTS = 1000;

/** The sentence for a knot count outside MIN_KNOTS … MAX_KNOTS, or null when it is fine. */
export function knotCountProblem(count: number): string | null {
  if (count < MIN_KNOTS) return `a spline needs at least ${MIN_KNOTS} knots, not ${groupDigits(count)}`;
  if (count > MAX_KNOTS)
    return `a spline has at most ${groupDigits(MAX_KNOTS)} knots; ${groupDigits(count)} is too many`;
  return null;
}

/** A spline from parts, or the sentence saying why not (knot count). */
export function splineOf(knots: readonly Knot[], rule: TangentRule, closed: boolean): Parsed<Spline> {
  const problem = knotCountProblem(knots.length);
  if (problem !== null) return { ok: false, errors: [`${capitalise(problem)}.`] };
  return { ok: true, value: { closed, knots, rule } };
}

const capitalise = (s: string): string => s.charAt(0).toUpperCase() + s.slice(1);

/** How many segments the spline has: knots − 1 open, knots closed. */
export const segmentCount = (s: Spline): number => (s.closed ? s.knots.length : s.knots.length - 1);

const tangentMemo = new WeakMap<Spline, KnotTangents>();
const segmentMemo = new WeakMap<Spline, readonly Geometry[]>();

/**
 * Splines made from another by moving one knot (splineEdit's withKnotMoved, i.e. a drag): the
 * spline it came from and the knot. Under a local rule only that knot's and its neighbours'
 * tangents change, and only the four segments that touch them: knotTangents and segments patch a
 * copy of the previous spline's (memoised) results instead of recomputing all of them, so a drag
 * frame of a 1 000-knot spline costs a few array copies, not 1 000 tangent evaluations.
 */
const movedFrom = new WeakMap<Spline, { readonly from: Spline; readonly knot: number }>();

/** Record that `next` is `from` with knot `knot` moved (nothing else changed). */
export function noteKnotMoved(next: Spline, from: Spline, knot: number): void {
  movedFrom.set(next, { from, knot });
}

/** The previous spline and moved knot when `s` is a one-knot move of it under the same local rule and shape. */
function localOrigin(s: Spline): { readonly from: Spline; readonly knot: number } | null {
  const o = movedFrom.get(s);
  if (!o || o.from.closed !== s.closed || o.from.knots.length !== s.knots.length) return null;
  return sameRule(o.from.rule, s.rule) ? o : null;
}

/** Indices i + lo … i + hi, wrapped (closed) or clipped to 0 … n − 1 (open), each once. */
function around(i: number, lo: number, hi: number, n: number, closed: boolean): number[] {
  const out: number[] = [];
  for (let d = lo; d <= hi; d++) {
    const j = closed ? (((i + d) % n) + n) % n : i + d;
    if (j >= 0 && j < n && !out.includes(j)) out.push(j);
  }
  return out;
}

/** Every knot's tangents as the spline's rule gives them (the manual ones under `manual`). */
export function knotTangents(s: Spline): KnotTangents {
  const hit = tangentMemo.get(s);
  if (hit) return hit;
  const origin = localOrigin(s);
  const before = origin ? tangentMemo.get(origin.from) : undefined;
  if (origin && before && isLocalRule(s.rule)) {
    const points = s.knots.map((k) => k.p);
    // spread, not slice: V8 copies a frozen array ~50× slower with slice (~50 µs at 1 000 knots)
    const ins = [...before.ins];
    const outs = [...before.outs];
    for (const j of around(origin.knot, -1, 1, s.knots.length, s.closed)) {
      const t = localTangentsAt(points, s.closed, s.rule, j);
      ins[j] = t[0];
      outs[j] = t[1];
    }
    const patched = Object.freeze({ ins: Object.freeze(ins), outs: Object.freeze(outs) });
    tangentMemo.set(s, patched);
    return patched;
  }
  const computed: KnotTangents =
    s.rule.kind === 'manual'
      ? { ins: s.knots.map((k) => k.in), outs: s.knots.map((k) => k.out) }
      : ruleTangents(
          s.knots.map((k) => k.p),
          s.closed,
          s.rule,
        );
  const frozen = Object.freeze({ ins: Object.freeze(computed.ins), outs: Object.freeze(computed.outs) });
  tangentMemo.set(s, frozen);
  return frozen;
}

/** The Hermite geometry of every segment, G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁] (memoised per spline). */
export function segments(s: Spline): readonly Geometry[] {
  const hit = segmentMemo.get(s);
  if (hit) return hit;
  const { ins, outs } = knotTangents(s);
  const n = s.knots.length;
  const count = segmentCount(s);
  // A B-spline's segments start and end at its joints, not at the knots (its control points).
  const points = s.rule.kind === 'bspline' ? s.knots.map((k) => k.p) : null;
  const segment = (i: number): Geometry | null => {
    const j = (i + 1) % n;
    const a = s.knots[i];
    const b = s.knots[j];
    if (!a || !b) return null;
    const p0 = points ? bsplineJoint(points, i, s.closed) : a.p;
    const p1 = points ? bsplineJoint(points, j, s.closed) : b.p;
    return { p0, p1, dp0: outs[i] ?? a.out, dp1: ins[j] ?? b.in };
  };
  // One knot moved: the segments touching it and its neighbours (i − 2 … i + 1) change, no others
  // (natural tangents are global: every segment is rebuilt).
  const origin = localOrigin(s);
  const before = origin ? segmentMemo.get(origin.from) : undefined;
  if (origin && before && before.length === count && s.rule.kind !== 'natural') {
    const out = [...before]; // spread: see knotTangents
    for (const i of around(origin.knot, -2, 1, n, s.closed)) {
      const g = i < count ? segment(i) : null;
      if (g) out[i] = g;
    }
    const frozen = Object.freeze(out);
    segmentMemo.set(s, frozen);
    return frozen;
  }
  const out: Geometry[] = [];
  for (let i = 0; i < count; i++) {
    const g = segment(i);
    if (!g) break;
    out.push(g);
  }
  const frozen = Object.freeze(out);
  segmentMemo.set(s, frozen);
  return frozen;
}

/** Where u falls: a segment and the local t in it. */
export interface SplineLocation {
  readonly segment: number;
  readonly t: number;
}

/**
 * Segment ⌊u⌋ and t = u − ⌊u⌋; u = segment count is the end of the last segment (t = 1). Open
 * splines clamp u to [0, count]; closed ones wrap it (u = count stays the end, the same point as
 * 0); NaN reads as 0.
 */
export function locate(s: Spline, u: number): SplineLocation {
  const count = segmentCount(s);
  if (count <= 0) return { segment: 0, t: 0 }; // fewer than 2 knots: nothing to locate in
  let v = Number.isNaN(u) ? 0 : u;
  if (s.closed && (v < 0 || v > count)) v = ((v % count) + count) % count;
  v = Math.min(count, Math.max(0, v));
  if (v >= count) return { segment: count - 1, t: 1 };
  const segment = Math.floor(v);
  return { segment, t: v - segment };
}

const scratchBasis = vec4();

/**
 * The segment a location names. A spline made by splineOf always has one; a hand-built one with
 * fewer than 2 knots gets a still point at its first knot (or the origin) instead of a throw.
 */
function segmentAt(s: Spline, at: SplineLocation): Geometry {
  const g = segments(s)[at.segment];
  if (g) return g;
  const p = s.knots[0]?.p ?? ORIGIN;
  return { p0: p, p1: p, dp0: ORIGIN, dp1: ORIGIN };
}
const ORIGIN: Vec2 = Object.freeze([0, 0]) as Vec2;

/** p(u), through the one Hermite matrix. */
export function splinePoint(s: Spline, u: number, out: MutVec2 = vec2()): MutVec2 {
  const at = locate(s, u);
  return curvePoint(segmentAt(s, at), at.t, HERMITE_MATRIX, out);
}

/** p′(u) (world units per unit u, which is per unit local t). */
export function splineTangent(s: Spline, u: number, out: MutVec2 = vec2()): MutVec2 {
  const at = locate(s, u);
  return curveTangent(segmentAt(s, at), at.t, HERMITE_MATRIX, out);
}

/** p″(u), [6t 2 0 0] · M · G. */
export function splineSecondDerivative(s: Spline, u: number, out: MutVec2 = vec2()): MutVec2 {
  const at = locate(s, u);
  return combine(segmentAt(s, at), basisSecondDerivativeAt(at.t, HERMITE_MATRIX, scratchBasis), out);
}

const sameVec = (a: Vec2, b: Vec2): boolean => a[0] === b[0] && a[1] === b[1];
/** Same rule and parameters (field by field: key order does not matter). */
function sameRule(a: TangentRule, b: TangentRule): boolean {
  const ra = a as unknown as Readonly<Record<string, unknown>>;
  const rb = b as unknown as Readonly<Record<string, unknown>>;
  const keys = Object.keys(ra);
  return keys.length === Object.keys(rb).length && keys.every((k) => ra[k] === rb[k]);
}

/** Do two splines hold exactly the same knots, joins, rule and closure? */
export function sameSpline(a: Spline, b: Spline): boolean {
  if (a === b) return true;
  if (a.closed !== b.closed || a.knots.length !== b.knots.length || !sameRule(a.rule, b.rule)) return false;
  return a.knots.every((k, i) => {
    const o = b.knots[i];
    return !!o && k.join === o.join && sameVec(k.p, o.p) && sameVec(k.in, o.in) && sameVec(k.out, o.out);
  });
}

/** The spline's size for relative tolerances: the larger of its knots' bounding-box diagonal and its longest tangent (floored at 1e-3 of its distance from the origin). */
export function splineSize(s: Spline): number {
  // Memoised per spline: every join's tolerance needs it, so measuring all joins stays O(n).
  const hit = sizeMemo.get(s);
  if (hit !== undefined) return hit.size;
  const parts = computeSize(s);
  sizeMemo.set(s, parts);
  return parts.size;
}

/** What splineSize is made of: the knots' bounding box and the longest tangent (and its segment, −1: none). */
interface SizeParts {
  readonly size: number;
  readonly xMin: number;
  readonly xMax: number;
  readonly yMin: number;
  readonly yMax: number;
  readonly tan: number;
  readonly tanAt: number;
}
const sizeMemo = new WeakMap<Spline, SizeParts>();

const segmentTangent = (g: Geometry): number => Math.max(length(g.dp0), length(g.dp1));

/**
 * The size's parts, from scratch or — when `s` is a one-knot move of a spline whose parts are
 * known (a drag) — from those: the box grows to the new point unless the old one was on its edge,
 * and the longest tangent is the old one or a changed segment's unless the old one's segment
 * changed (then everything is measured again). Both give the same numbers (max and min are exact).
 */
function computeSize(s: Spline): SizeParts {
  const segs = segments(s);
  const origin = localOrigin(s);
  const was = origin ? sizeMemo.get(origin.from) : undefined;
  const old = origin?.from.knots[origin.knot]?.p;
  const q = origin ? s.knots[origin.knot]?.p : undefined;
  const before = origin ? segmentMemo.get(origin.from) : undefined;
  let xMin = Infinity;
  let xMax = -Infinity;
  let yMin = Infinity;
  let yMax = -Infinity;
  if (was && old && q && was.xMin < old[0] && old[0] < was.xMax && was.yMin < old[1] && old[1] < was.yMax) {
    xMin = Math.min(was.xMin, q[0]);
    xMax = Math.max(was.xMax, q[0]);
    yMin = Math.min(was.yMin, q[1]);
    yMax = Math.max(was.yMax, q[1]);
  } else
    for (const k of s.knots) {
      xMin = Math.min(xMin, k.p[0]);
      xMax = Math.max(xMax, k.p[0]);
      yMin = Math.min(yMin, k.p[1]);
      yMax = Math.max(yMax, k.p[1]);
    }
  let tan = -Infinity;
  let tanAt = -1;
  if (was && before && before.length === segs.length && was.tanAt >= 0 && segs[was.tanAt] === before[was.tanAt]) {
    tan = was.tan;
    tanAt = was.tanAt;
    for (let i = 0; i < segs.length; i++) {
      const g = segs[i];
      if (!g || g === before[i]) continue;
      const t = segmentTangent(g);
      if (t > tan) {
        tan = t;
        tanAt = i;
      }
    }
  } else
    for (let i = 0; i < segs.length; i++) {
      const g = segs[i];
      if (!g) continue;
      const t = segmentTangent(g);
      if (t > tan) {
        tan = t;
        tanAt = i;
      }
    }
  const size = Math.max(Math.hypot(xMax - xMin, yMax - yMin), tan);
  // Never below what doubles resolve at the curve's coordinates: a curve 1e-4 across at y = −100
  // carries rounding of ~1e-12 in p″, which a tolerance of 1e-9 × 1e-4 would call a broken join.
  const far = Math.max(Math.abs(xMin), Math.abs(xMax), Math.abs(yMin), Math.abs(yMax));
  return { size: Math.max(size, 1e-3 * far), xMin, xMax, yMin, yMax, tan, tanAt };
}

/** [t³ t² t 1] · M and its derivatives at t = 0 and t = 1 (M = the Hermite matrix), for measureJoin. */
const END_ROWS = Object.freeze({
  point0: basisAt(0, HERMITE_MATRIX),
  point1: basisAt(1, HERMITE_MATRIX),
  tangent0: basisDerivativeAt(0, HERMITE_MATRIX),
  tangent1: basisDerivativeAt(1, HERMITE_MATRIX),
  second0: basisSecondDerivativeAt(0, HERMITE_MATRIX),
  second1: basisSecondDerivativeAt(1, HERMITE_MATRIX),
});
// measureJoin's scratch points (its result holds only numbers, never these).
const joinScratch = [vec2(), vec2(), vec2(), vec2(), vec2(), vec2()] as const;

/** A join "holds" when its jump is at most this fraction of the spline's size (CURVES.md). */
export const JOIN_TOLERANCE = 1e-9;

/** The measured join at a knot between two segments. */
export interface JoinMeasure {
  /** |p(u⁺) − p(u⁻)|, world units. */
  readonly c0: number;
  /** |p′(u⁺) − p′(u⁻)|, world units per unit u. */
  readonly c1: number;
  /** Angle between p′(u⁻) and p′(u⁺), radians in [0, π]; null when either vanishes (no direction). */
  readonly g1: number | null;
  /** |p″(u⁺) − p″(u⁻)|, world units per unit u². */
  readonly c2: number;
  /** Which continuities hold within JOIN_TOLERANCE × size (G1 also holds where C1 does). */
  readonly holds: { readonly C0: boolean; readonly C1: boolean; readonly G1: boolean; readonly C2: boolean };
}

/**
 * The join at knot i, measured from the two segments' polynomials (not from the knot's stored
 * tangents); null for the ends of an open spline and for indices that are not knots.
 */
export function measureJoin(s: Spline, i: number): JoinMeasure | null {
  const n = s.knots.length;
  if (!Number.isInteger(i) || i < 0 || i >= n || (!s.closed && (i === 0 || i === n - 1))) return null;
  const all = segments(s);
  const before = all[(i - 1 + n) % n];
  const after = all[i];
  if (!before || !after) return null;
  const tol = JOIN_TOLERANCE * splineSize(s);
  // The end rows of the one Hermite matrix, computed once: measuring every join of a 1000-knot
  // spline each frame (the joins summary) allocates nothing and multiplies no matrices.
  const pm = combine(before, END_ROWS.point1, joinScratch[0]);
  const pp = combine(after, END_ROWS.point0, joinScratch[1]);
  const dm = combine(before, END_ROWS.tangent1, joinScratch[2]);
  const dp = combine(after, END_ROWS.tangent0, joinScratch[3]);
  const sm = combine(before, END_ROWS.second1, joinScratch[4]);
  const sp = combine(after, END_ROWS.second0, joinScratch[5]);
  const c0 = distance(pm, pp);
  const c1 = distance(dm, dp);
  const c2 = distance(sm, sp);
  const vanishes = length(dm) <= tol || length(dp) <= tol;
  const g1 = vanishes ? null : Math.atan2(Math.abs(dm[0] * dp[1] - dm[1] * dp[0]), dm[0] * dp[0] + dm[1] * dp[1]);
  return {
    c0,
    c1,
    g1,
    c2,
    holds: {
      C0: c0 <= tol,
      C1: c1 <= tol,
      G1: c1 <= tol || (g1 !== null && g1 <= JOIN_TOLERANCE),
      C2: c2 <= tol,
    },
  };
}
