/**
 * The numbers a tangent rule's formula shows for one knot (the spline panel, splineTex.ts): the
 * knot, its neighbours (reflected "phantom" points past an open end, wrapped when closed), the
 * differences, the rule's intermediate quantities and the tangents `knotTangents` gives — the
 * very tangents the curve is drawn with, so the formula and the canvas can never disagree.
 *
 * Allocation convention: one fresh record per (spline, knot), memoised per spline object (a
 * spline is immutable, so a drag frame that changed nothing computes nothing).
 */
import { neighbourPoint, ruleParams } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';
import { knotTangents, type Spline } from './spline';

/** The quantities of one knot's tangent formula (world units; tangents per unit local t). */
export interface KnotNumbers {
  readonly knot: number;
  /** pᵢ₋₁, pᵢ, pᵢ₊₁ (a reflected phantom past an open end). */
  readonly prev: Vec2;
  readonly here: Vec2;
  readonly next: Vec2;
  /** Δ⁻ = pᵢ − pᵢ₋₁, Δ⁺ = pᵢ₊₁ − pᵢ, and the chord pᵢ₊₁ − pᵢ₋₁. */
  readonly before: Vec2;
  readonly after: Vec2;
  readonly chord: Vec2;
  /** The tangents the rule gives: in (ends segment i − 1) and out (starts segment i). */
  readonly in: Vec2;
  readonly out: Vec2;
  /** Catmull-Rom's knot intervals dᵢ₋₁ = |Δ⁻|^α, dᵢ = |Δ⁺|^α and mᵢ (the tangent over the knot parameter). */
  readonly d0: number;
  readonly d1: number;
  readonly m: Vec2;
  /** The rule's parameters (0 where the rule has none). */
  readonly alpha: number;
  readonly tension: number;
  readonly bias: number;
  readonly continuity: number;
  /** Kochanek–Bartels' weights of Δ⁻ and Δ⁺ in out and in (CURVES.md). */
  readonly kbOut: readonly [number, number];
  readonly kbIn: readonly [number, number];
  /** Natural: the neighbours' tangents in this knot's row, and its right-hand side. */
  readonly mPrev: Vec2;
  readonly mNext: Vec2;
  readonly rhs: Vec2;
}

/** Which row of the natural spline's system a knot has. */
export type NaturalRow = 'first' | 'last' | 'inner';

/** The natural system's row kind for knot i (closed splines: every row is inner). */
export function naturalRow(s: Spline, i: number): NaturalRow {
  if (s.closed) return 'inner';
  if (i === 0) return 'first';
  return i === s.knots.length - 1 ? 'last' : 'inner';
}

const memo = new WeakMap<Spline, Map<number, KnotNumbers>>();
const ZERO: Vec2 = Object.freeze([0, 0]) as Vec2;
const diff = (a: Vec2, b: Vec2): Vec2 => [a[0] - b[0], a[1] - b[1]];
const over = (v: Vec2, d: number): Vec2 => (d > 0 ? [v[0] / d, v[1] / d] : ZERO);

/** The numbers of knot i's tangent formula under the spline's rule (i clamped to the knots). */
export function knotNumbers(s: Spline, knot: number): KnotNumbers {
  let perKnot = memo.get(s);
  if (!perKnot) {
    perKnot = new Map();
    memo.set(s, perKnot);
  }
  const i = Math.max(0, Math.min(s.knots.length - 1, Math.trunc(knot) || 0));
  const hit = perKnot.get(i);
  if (hit) return hit;
  const points = s.knots.map((k) => k.p);
  const n = points.length;
  const prev = neighbourPoint(points, i - 1, s.closed);
  const here = points[i] ?? ZERO;
  const next = neighbourPoint(points, i + 1, s.closed);
  const before = diff(here, prev);
  const after = diff(next, here);
  const chord = diff(next, prev);
  const { ins, outs } = knotTangents(s);
  const { alpha, tension, bias, continuity } = ruleParams(s.rule);
  // Catmull-Rom α, term by term as CURVES.md writes mᵢ (and as splineRules.ts computes it).
  const d0 = Math.hypot(before[0], before[1]) ** alpha;
  const d1 = Math.hypot(after[0], after[1]) ** alpha;
  const a = over(before, d0);
  const b = over(chord, d0 + d1);
  const c = over(after, d1);
  const m: Vec2 = [a[0] - b[0] + c[0], a[1] - b[1] + c[1]];
  const k = (1 - tension) / 2;
  // Natural: the row's neighbours are knots (no phantoms); an open end's row has one neighbour.
  const row = naturalRow(s, i);
  const wrap = (j: number) => ((j % n) + n) % n;
  const mPrev = row === 'first' ? ZERO : (ins[wrap(i - 1)] ?? ZERO);
  const mNext = row === 'last' ? ZERO : (ins[wrap(i + 1)] ?? ZERO);
  const lo = row === 'first' ? here : s.closed ? prev : (points[i - 1] ?? here);
  const hi = row === 'last' ? here : s.closed ? next : (points[i + 1] ?? here);
  const value: KnotNumbers = {
    knot: i,
    prev,
    here,
    next,
    before,
    after,
    chord,
    in: ins[i] ?? ZERO,
    out: outs[i] ?? ZERO,
    d0,
    d1,
    m,
    alpha,
    tension,
    bias,
    continuity,
    kbOut: [k * (1 + bias) * (1 + continuity), k * (1 - bias) * (1 - continuity)],
    kbIn: [k * (1 + bias) * (1 - continuity), k * (1 - bias) * (1 + continuity)],
    mPrev,
    mNext,
    rhs: [3 * (hi[0] - lo[0]), 3 * (hi[1] - lo[1])],
  };
  perKnot.set(i, value);
  return value;
}
