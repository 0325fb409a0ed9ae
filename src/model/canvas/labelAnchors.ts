/**
 * Which canvas labels show for a state and where each one's anchor is, in CSS px of the view.
 * Only the segment under u is named (in the lecture's names, whatever knots it joins), so a long
 * spline stays uncluttered: p0 and p1 always, p′0 and p′1 when the step draws tangents, p(t) when it draws the moving
 * point. An anchor off the view is pulled to its edge and names the arrow that points to it.
 * Shared by the on-screen label layer and the figure writers, so both name the same things.
 */
import { curvePoint, GEOMETRY_KEYS, type GeometryKey } from '../../math/hermite';
import { clampToView, type View, worldToCss } from '../../math/space';
import { vec2 } from '../../math/vec';
import { stepAt } from '../lessons/lecture';
import type { AppState } from '../state/intents';
import { basisFor, sceneSegment, sceneT } from '../state/scene';
import {
  entryHandle,
  HANDLE_DISC_CSS,
  handleEntry,
  handleFolded,
  handleId,
  handlePosition,
  parseHandle,
} from './handles';

/** A label's id: a geometry entry, or the moving point. */
export type LabelId = GeometryKey | 'pt';

/** Every label, in placing order: points, tangents, then p(t). */
export const LABEL_IDS: readonly LabelId[] = [...GEOMETRY_KEYS, 'pt'];

/** Handle disc radii in CSS px at scale 1 (as the marks are drawn; see displayMarks). */
export const LABEL_RADIUS: Readonly<Record<LabelId, number>> = {
  p0: HANDLE_DISC_CSS.knot,
  p1: HANDLE_DISC_CSS.knot,
  dp0: HANDLE_DISC_CSS.tangent,
  dp1: HANDLE_DISC_CSS.tangent,
  pt: 7,
};

const ARROWS = ['→', '↗', '↑', '↖', '←', '↙', '↓', '↘'];

/** One shown label's anchor: position (inside the view), disc radius, and the off-view arrow or ''. */
export interface ShownAnchor {
  readonly id: LabelId;
  readonly x: number;
  readonly y: number;
  readonly r: number;
  readonly arrow: string;
}

const pt = vec2();

/**
 * Is label `id` shown in `state` seen through `view` at handle scale `scale`? A tangent folded into
 * its knot (handles.ts tangentFolded) has no tip drawn, so no label names one.
 */
export function labelShown(state: AppState, id: LabelId, view: View, scale: number): boolean {
  const step = stepAt(state.step);
  if (id === 'pt') return step.movingPoint;
  // A B-spline rule's knots are control points off the curve and it has no tangent handles: the
  // lecture's p0, p1, p′0, p′1 would name points the segment does not start or end at.
  if (state.scene.spline.rule.kind === 'bspline') return false;
  if (id === 'p0' || id === 'p1') return true;
  if (state.scene.mode !== 'hermite' || !step.tangents) return false;
  const ref = parseHandle(entryHandle(state.scene, id));
  return ref === null || !handleFolded(state.scene, ref.knot, ref.role, view.cssPerUnit, scale);
}

/** The anchor of a shown label (`scale`: the projector's handle size factor). */
export function labelAnchor(state: AppState, view: View, id: LabelId, scale: number): ShownAnchor {
  const { scene } = state;
  const world =
    id === 'pt'
      ? curvePoint(sceneSegment(scene), sceneT(scene), basisFor(scene.mode), pt)
      : handlePosition(scene, entryHandle(scene, id));
  const at = worldToCss(view, world);
  const r = LABEL_RADIUS[id] * scale;
  const inside = clampToView(view, at, r + 2);
  const off = inside[0] !== at[0] || inside[1] !== at[1];
  const dir = Math.round((Math.atan2(inside[1] - at[1], at[0] - inside[0]) / (Math.PI / 4) + 8) % 8);
  return { id, x: inside[0], y: inside[1], r, arrow: off ? (ARROWS[dir] ?? '') : '' };
}

/** Disc radius of a knot outside the segment under u, CSS px at scale 1 (see displayMarks). */
export const KNOT_LABEL_RADIUS = 8;

/** A label naming a knot that is not in the segment under u: where, and its text ("k3"). */
export interface KnotLabel {
  readonly knot: number;
  readonly text: string;
  readonly x: number;
  readonly y: number;
  readonly r: number;
  readonly arrow: string;
}

/**
 * The selected knot's name beside it, when it is not one of the segment under u's two knots
 * (those read p0 and p1) — in Explore only, so the lecture's steps show only the lecture's labels
 * and a long spline shows one knot name, not a thousand. Null when there is none to show.
 */
export function knotLabel(state: AppState, view: View, scale: number): KnotLabel | null {
  const { scene } = state;
  const k = state.selectedKnot;
  if (state.step !== 0 || !scene.spline.knots[k] || handleEntry(scene, k, 'p') !== null) return null;
  const at = worldToCss(view, handlePosition(scene, handleId(k, 'p')));
  const r = KNOT_LABEL_RADIUS * scale;
  const inside = clampToView(view, at, r + 2);
  const off = inside[0] !== at[0] || inside[1] !== at[1];
  const dir = Math.round((Math.atan2(inside[1] - at[1], at[0] - inside[0]) / (Math.PI / 4) + 8) % 8);
  return { knot: k, text: `k${k}`, x: inside[0], y: inside[1], r, arrow: off ? (ARROWS[dir] ?? '') : '' };
}
