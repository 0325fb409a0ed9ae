/**
 * Editing a spline: every edit returns a new spline (or the same object when nothing changed, so
 * the memoised segments are reused) and never throws; edits that would leave MIN_KNOTS …
 * MAX_KNOTS, or name a knot or segment that is not there, return an error value instead.
 *
 * Allocation convention: each edit copies the knot array once (O(knots)); the knots it does not
 * touch are shared with the old spline.
 */
import { curvePoint, curveTangent, type Geometry, HERMITE_MATRIX } from '../../math/hermite';
import type { TangentRule } from '../../math/splineRules';
import { length, type Vec2 } from '../../math/vec';
import type { Parsed } from '../core/parsed';
import {
  type JoinKind,
  type Knot,
  knotCountProblem,
  knotTangents,
  noteKnotMoved,
  type Spline,
  segmentCount,
  segments,
} from './spline';

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });
const copy = (v: Vec2): Vec2 => [v[0], v[1]];

/** Which tangent of a knot a handle drags. */
export type TangentRole = 'in' | 'out';

/**
 * The join two tangents already satisfy: C1 when equal, G1 when parallel and pointing the same
 * way (to 1e-12 relative, the rounding of CURVES.md's α-scaling), else C0.
 */
export function joinOf(inT: Vec2, outT: Vec2): JoinKind {
  if (inT[0] === outT[0] && inT[1] === outT[1]) return 'C1';
  const cross = inT[0] * outT[1] - inT[1] * outT[0];
  const dot = inT[0] * outT[0] + inT[1] * outT[1];
  return dot > 0 && Math.abs(cross) <= 1e-12 * length(inT) * length(outT) ? 'G1' : 'C0';
}

/**
 * The same curve under the manual rule: the rule's tangents become the knots' own, with the join
 * they already satisfy (Catmull-Rom α > 0 gives G1, cardinal and natural C1, KB with C ≠ 0 C0).
 * A manual spline comes back unchanged.
 */
export function withTangentsBaked(s: Spline): Spline {
  if (s.rule.kind === 'manual') return s;
  const { ins, outs } = knotTangents(s);
  const knots = s.knots.map((k, j): Knot => {
    const inT = copy(ins[j] ?? k.in);
    const outT = copy(outs[j] ?? k.out);
    return { p: k.p, in: inT, out: outT, join: joinOf(inT, outT) };
  });
  return { closed: s.closed, knots, rule: { kind: 'manual' } };
}

/** The spline with another tangent rule; becoming manual bakes the current tangents in (no jump). */
export function withRule(s: Spline, rule: TangentRule): Spline {
  if (rule.kind === 'manual') return withTangentsBaked(s);
  return { ...s, rule };
}

const replaceKnot = (s: Spline, i: number, knot: Knot): Spline => {
  const knots = [...s.knots]; // a copy with one knot replaced (a closure per knot cost ~50 µs at 1 000)
  if (i >= 0 && i < knots.length) knots[i] = knot;
  return { ...s, knots };
};

/** Knot i moved to p (its tangents are vectors and stay as they are); out-of-range i changes nothing. */
export function withKnotMoved(s: Spline, i: number, p: Vec2): Spline {
  const k = s.knots[i];
  if (!k || (k.p[0] === p[0] && k.p[1] === p[1])) return s;
  const next = replaceKnot(s, i, { ...k, p: copy(p) });
  noteKnotMoved(next, s, i); // only knot i moved: its rule's tangents and segments are patched locally
  return next;
}

/** Knot i's join kind set; the tangents are made to satisfy it at once (the out tangent leads). */
export function withJoin(s: Spline, i: number, join: JoinKind): Spline {
  const baked = withTangentsBaked(s);
  const k = baked.knots[i];
  if (!k) return s;
  if (k.join === join) return baked;
  return replaceKnot(baked, i, { ...k, join, in: follower(join, k.out, k.in) });
}

/**
 * The other tangent of a knot whose `leader` tangent was set: C1 copies it; G1 keeps the other's
 * length along the leader's direction (a zero leader has no direction, so the other stays); C0
 * leaves it alone.
 */
function follower(join: JoinKind, leader: Vec2, other: Vec2): Vec2 {
  if (join === 'C1') return copy(leader);
  if (join === 'C0') return other;
  const l = length(leader);
  if (l === 0) return other;
  // Unit direction first: length(other) / l overflows for a denormal leader, and 0 · ∞ is NaN.
  const keep = length(other);
  return [(leader[0] / l) * keep, (leader[1] / l) * keep];
}

/**
 * Knot i's `role` tangent dragged to v, the other following the knot's join (G1: parallel,
 * lengths free; C1: in = out). A spline under a computed rule is baked to manual first — a drag
 * is a manual edit.
 */
export function withTangentDragged(s: Spline, i: number, role: TangentRole, v: Vec2): Spline {
  const baked = withTangentsBaked(s);
  const k = baked.knots[i];
  if (!k) return s;
  const led = copy(v);
  const knot: Knot =
    role === 'out'
      ? { ...k, out: led, in: follower(k.join, led, k.in) }
      : { ...k, in: led, out: follower(k.join, led, k.out) };
  return replaceKnot(baked, i, knot);
}

/**
 * A knot inserted on segment `segment` at local t (0 < t < 1). Under the manual rule the shape is
 * unchanged (de Casteljau for Hermite segments): the new knot is p(t) with in = p′(t)·t and
 * out = p′(t)·(1 − t), since the halves run at 1/t and 1/(1 − t) of the old speed; the neighbours'
 * tangents shrink by t and (1 − t), so a C1 neighbour becomes G1 (same direction, new lengths).
 * Under a computed rule the knot lands on the curve and the rule recomputes the tangents, so the
 * shape near it may change.
 */
export function insertKnot(s: Spline, segment: number, t: number): Parsed<Spline> {
  const count = segmentCount(s);
  if (!Number.isInteger(segment) || segment < 0 || segment >= count)
    return fail(`There is no segment ${segment} to insert a knot into (segments are 0 … ${count - 1}).`);
  if (!(t > 0 && t < 1)) return fail(`A knot is inserted strictly inside a segment (0 < t < 1), not at t = ${t}.`);
  const problem = knotCountProblem(s.knots.length + 1);
  if (problem !== null) return fail(`Cannot insert a knot: ${problem}.`);
  const g: Geometry | undefined = segments(s)[segment];
  if (!g) return fail(`There is no segment ${segment}.`);
  const p = curvePoint(g, t, HERMITE_MATRIX);
  const d = curveTangent(g, t, HERMITE_MATRIX);
  const inT: Vec2 = [d[0] * t, d[1] * t];
  const outT: Vec2 = [d[0] * (1 - t), d[1] * (1 - t)];
  const n = s.knots.length;
  const a = segment;
  const b = (segment + 1) % n;
  const knots = s.knots.map((k, j): Knot => {
    if (s.rule.kind !== 'manual') return k;
    let next = k;
    if (j === a) next = { ...next, out: [g.dp0[0] * t, g.dp0[1] * t], join: weakened(next.join) };
    if (j === b) next = { ...next, in: [g.dp1[0] * (1 - t), g.dp1[1] * (1 - t)], join: weakened(next.join) };
    return next;
  });
  const added: Knot = { p, in: inT, out: outT, join: joinOf(inT, outT) };
  knots.splice(segment + 1, 0, added);
  return { ok: true, value: { ...s, knots } };
}

/** Scaling one tangent of a C1 knot keeps its direction, not its length: it becomes G1. */
const weakened = (join: JoinKind): JoinKind => (join === 'C1' ? 'G1' : join);

/** The spline without knot i (its neighbours keep their tangents); at MIN_KNOTS, an error. */
export function deleteKnot(s: Spline, i: number): Parsed<Spline> {
  if (!Number.isInteger(i) || i < 0 || i >= s.knots.length)
    return fail(`There is no knot ${i} to delete (knots are 0 … ${s.knots.length - 1}).`);
  const problem = knotCountProblem(s.knots.length - 1);
  if (problem !== null) return fail(`Cannot delete a knot: ${problem}.`);
  return { ok: true, value: { ...s, knots: s.knots.filter((_, j) => j !== i) } };
}

/** The spline opened or closed (closing adds the segment from the last knot to the first). */
export function setClosed(s: Spline, closed: boolean): Spline {
  return s.closed === closed ? s : { ...s, closed };
}

/** Today's one-segment geometry as the 2-knot manual spline (each knot's in = out, join C1). */
export function splineFromGeometry(g: Geometry): Spline {
  return {
    closed: false,
    rule: { kind: 'manual' },
    knots: [
      { p: copy(g.p0), in: copy(g.dp0), out: copy(g.dp0), join: 'C1' },
      { p: copy(g.p1), in: copy(g.dp1), out: copy(g.dp1), join: 'C1' },
    ],
  };
}

/** The one-segment geometry of a spline that is a single segment (2 knots, open), else null. */
export function geometryFromSpline(s: Spline): Geometry | null {
  if (s.closed || s.knots.length !== 2) return null;
  const g = segments(s)[0];
  return g ? { p0: copy(g.p0), p1: copy(g.p1), dp0: copy(g.dp0), dp1: copy(g.dp1) } : null;
}
