/**
 * Spline edits on a scene (docs/splines.md): the intents the store applies to the spline, with u kept on
 * the same point of the curve where it can be (inserting a knot before u shifts u; deleting one
 * clamps it). Each edit returns the new scene, the same scene when nothing changed, or the
 * sentence saying why it cannot be done (too many knots, no such knot) — the store keeps the
 * scene then, and the UI shows the sentence (`sceneEdit` is what both call).
 *
 * Allocation convention: fresh values per edit (edits are user actions, not frames).
 */
import type { TangentRule } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';
import type { Parsed } from '../core/parsed';
import { type JoinKind, knotCountProblem, locate, segmentCount } from '../spline/spline';
import {
  deleteKnot,
  insertKnot,
  setClosed,
  type TangentRole,
  withJoin,
  withKnotMoved,
  withRule,
  withTangentDragged,
} from '../spline/splineEdit';
import { COORD_LIMIT, type Scene } from './scene';

/** Which part of a knot a handle edits: its point, or one of its tangents. */
export type KnotRole = 'p' | TangentRole;

/** A spline edit, as the store's intents carry them. */
export type SplineEdit =
  /** Knot `knot`'s point (role p) or tangent (in/out, world units per unit t) set to `value`. */
  | { readonly type: 'setKnot'; readonly knot: number; readonly role: KnotRole; readonly value: Vec2 }
  /** A knot appended after the last one at `at` (its tangents: the last chord, so the curve continues). */
  | { readonly type: 'addKnot'; readonly at: Vec2 }
  /** A knot inserted on `segment` at local t, 0 < t < 1 (manual rule: the shape does not change). */
  | { readonly type: 'insertKnot'; readonly segment: number; readonly t: number }
  | { readonly type: 'deleteKnot'; readonly knot: number }
  | { readonly type: 'setClosed'; readonly closed: boolean }
  | { readonly type: 'setJoin'; readonly knot: number; readonly join: JoinKind }
  | { readonly type: 'setRule'; readonly rule: TangentRule };

const ok = (value: Scene): Parsed<Scene> => ({ ok: true, value });
const fail = (error: string): Parsed<Scene> => ({ ok: false, errors: [error] });
const finite = (v: Vec2): boolean =>
  Number.isFinite(v[0]) && Number.isFinite(v[1]) && Math.abs(v[0]) <= COORD_LIMIT && Math.abs(v[1]) <= COORD_LIMIT;

/** Apply a spline edit to a scene; never throws. */
export function sceneEdit(scene: Scene, edit: SplineEdit): Parsed<Scene> {
  const s = scene.spline;
  const grows = edit.type === 'addKnot' || edit.type === 'insertKnot' || (edit.type === 'setClosed' && edit.closed);
  if (grows && scene.basis.id !== 'hermite')
    return fail(
      `The ${scene.basis.name} basis shows one segment: switch the basis to Hermite to add knots or close the curve (for a B-spline or Catmull-Rom spline choose that tangent rule).`,
    );
  switch (edit.type) {
    case 'setKnot': {
      const k = s.knots[edit.knot];
      if (!k) return fail(`There is no knot ${edit.knot} (knots are 0 … ${s.knots.length - 1}).`);
      if (!finite(edit.value))
        return fail(`A knot's point and tangents are finite numbers within ±${COORD_LIMIT.toExponential(0)}.`);
      const old = edit.role === 'p' ? k.p : k[edit.role];
      if (old[0] === edit.value[0] && old[1] === edit.value[1]) return ok(scene);
      const spline =
        edit.role === 'p'
          ? withKnotMoved(s, edit.knot, edit.value)
          : withTangentDragged(s, edit.knot, edit.role, edit.value);
      return ok({ ...scene, spline });
    }
    case 'addKnot': {
      if (!finite(edit.at)) return fail('A new knot needs a point within the canvas’s limits.');
      const problem = knotCountProblem(s.knots.length + 1);
      if (problem !== null) return fail(`Cannot add a knot: ${problem}.`);
      const last = s.knots[s.knots.length - 1];
      if (!last) return fail('The spline has no knots to continue from.');
      // The new knot's tangent: the chord into it, so the new segment leaves the old end smoothly.
      const d: Vec2 = [edit.at[0] - last.p[0], edit.at[1] - last.p[1]];
      const knots = [...s.knots, { p: [edit.at[0], edit.at[1]] as Vec2, in: d, out: d, join: 'C1' as const }];
      return ok({ ...scene, spline: { ...s, knots } });
    }
    case 'insertKnot': {
      const r = insertKnot(s, edit.segment, edit.t);
      if (!r.ok) return r as Parsed<Scene>;
      // u stays on the same point: segments after the new knot move up by one; inside the split
      // segment the two halves reparametrise [0, t] and [t, 1].
      const at = locate(s, scene.u);
      let u = scene.u;
      if (at.segment > edit.segment) u += 1;
      else if (at.segment === edit.segment)
        u = at.t < edit.t ? edit.segment + at.t / edit.t : edit.segment + 1 + (at.t - edit.t) / (1 - edit.t);
      return ok({ ...scene, spline: r.value, u: Math.min(segmentCount(r.value), u) });
    }
    case 'deleteKnot': {
      const r = deleteKnot(s, edit.knot);
      if (!r.ok) return r as Parsed<Scene>;
      // Segments after the deleted knot move down by one, so does u; it stays within the new range.
      const u = scene.u > edit.knot ? scene.u - 1 : scene.u;
      return ok({ ...scene, spline: r.value, u: Math.max(0, Math.min(segmentCount(r.value), u)) });
    }
    case 'setClosed': {
      const spline = setClosed(s, edit.closed);
      return ok(spline === s ? scene : { ...scene, spline, u: Math.min(segmentCount(spline), scene.u) });
    }
    case 'setJoin': {
      if (!s.knots[edit.knot]) return fail(`There is no knot ${edit.knot} (knots are 0 … ${s.knots.length - 1}).`);
      const spline = withJoin(s, edit.knot, edit.join);
      return ok(spline === s ? scene : { ...scene, spline });
    }
    case 'setRule': {
      if (ruleProblem(edit.rule) !== null) return fail(ruleProblem(edit.rule) ?? '');
      const spline = withRule(s, edit.rule);
      return ok(spline === s ? scene : { ...scene, spline });
    }
  }
}

/** The sentence for a rule whose parameters are out of range (α ∈ [0, 1]; tension, bias, continuity ∈ [−1, 1]). */
export function ruleProblem(rule: TangentRule): string | null {
  const within = (v: number, min: number, max: number) => Number.isFinite(v) && v >= min && v <= max;
  switch (rule.kind) {
    case 'catmull-rom':
      return within(rule.alpha, 0, 1) ? null : 'Catmull-Rom’s α is between 0 (uniform) and 1 (chordal).';
    case 'cardinal':
      return within(rule.tension, -1, 1) ? null : 'Cardinal tension c is between −1 and 1.';
    case 'kb':
      return [rule.tension, rule.bias, rule.continuity].every((v) => within(v, -1, 1))
        ? null
        : 'Kochanek–Bartels tension, bias and continuity are each between −1 and 1.';
    default:
      return null;
  }
}
