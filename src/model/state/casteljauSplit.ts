/**
 * Split at t: de Casteljau's two halves made into two segments. Exact only where a knot can be
 * inserted without changing the curve — the Hermite basis under the manual rule, in the cubic
 * mode — through the spline's own exact knot insertion (splineEdit.ts: the new knot p(t) with
 * in = p′(t)·t, out = p′(t)·(1 − t)). Anywhere else it is refused with a sentence that says why,
 * as inserting a knot is (docs/bases.md).
 *
 * Allocation convention: fresh values every call (a click, not a frame).
 */
import type { Parsed } from '../core/parsed';
import { lessonOf } from '../lessons/lecture';
import type { AppState } from './intents';
import { sceneT, segmentIndex } from './scene';
import { type SplineEdit, sceneEdit } from './sceneEdit';

/** How close to a segment's end t may be and still split it (the halves would be empty). */
const END_GAP = 1e-6;

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });

/** The edit that splits the segment under u at its t, or why it cannot be split exactly. */
export function splitAtT(state: AppState): Parsed<SplineEdit> {
  const { scene } = state;
  const t = sceneT(scene);
  if (state.step > 0 && lessonOf(state.step).id === 'hermite')
    return fail(
      'The lecture’s steps teach one segment, so Split at t waits for Explore or the splines lesson; the two halves show the split here.',
    );
  if (scene.mode === 'linear')
    return fail(
      'In the linear mode the knots are joined by straight lines, so a knot on the cubic would change the picture: switch to Hermite to split.',
    );
  if (scene.basis.id !== 'hermite')
    return fail(
      `Split at t makes two Hermite segments; the ${scene.basis.name} basis shows one segment. Switch the basis to Hermite to split (the two halves show the split in this basis).`,
    );
  if (scene.spline.rule.kind !== 'manual')
    return fail(
      `Under the ${scene.spline.rule.kind} rule the tangents are computed from the knots, so a new knot would change the curve; Split at t is exact with hand-set (manual) tangents only.`,
    );
  if (!(t > END_GAP && t < 1 - END_GAP))
    return fail('t is at the end of its segment, where one half would be a single point: move t inside to split.');
  const edit: SplineEdit = { type: 'insertKnot', segment: segmentIndex(scene), t };
  const r = sceneEdit(scene, edit);
  return r.ok ? { ok: true, value: edit } : r;
}
