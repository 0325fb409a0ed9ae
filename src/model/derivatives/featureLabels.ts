/**
 * The features on the canvas (docs/derivatives.md, "Features on the canvas"): each feature the
 * Derivatives workspace lists — cusp, inflection, loop (at its crossing, p(t₁) = p(t₂)), the x and
 * y extrema — marked at its point and named there ("cusp", "inflection", "loop", "x extremum"),
 * while Explore's workspace is shown or a lesson step asks for them (`features` in its record). The
 * marks are display-list marks (display/featureMarks.ts), so both renderers, SVG, PNG and TikZ
 * draw them; the names are placed with the canvas's other labels (labelPlacement.ts), on screen by
 * ui/canvas/featureLabels.ts and in figures by `featureFigureAnchors`. Pure.
 *
 * Allocation convention: a curve's feature points are built once per curve (memoised on the
 * workspace's memoised CurveDerivatives) and frozen; a frame reads them and allocates nothing.
 */
import { pointAt } from '../../math/derivative';
import type { FeatureKind } from '../../math/features';
import { type View, worldToCss } from '../../math/space';
import { vec2 } from '../../math/vec';
import type { LabelAnchor } from '../canvas/labelPlacement';
import { stepAt } from '../lessons/lecture';
import type { AppState } from '../state/intents';
import { type CurveDerivatives, sceneDerivatives } from './derivativeViews';

/** The most features marked and named at once (a long spline's beyond these are in the list only). */
export const FEATURE_LABELS = 16;
/** The feature marks' disc radius, CSS px at scale 1 (display/featureMarks.ts draws it). */
export const FEATURE_RADIUS = 5;

/** A feature's name on the canvas (the list's word for its kind). */
export const FEATURE_WORD: Readonly<Record<FeatureKind, string>> = {
  cusp: 'cusp',
  inflection: 'inflection',
  loop: 'loop',
  'x-extremum': 'x extremum',
  'y-extremum': 'y extremum',
};

/** One feature where the canvas marks it: its kind, its name and its point (world units). */
export interface FeaturePoint {
  readonly kind: FeatureKind;
  readonly text: string;
  readonly x: number;
  readonly y: number;
}

/**
 * Are the features marked and named for `state`: Explore's Derivatives workspace on screen, or a
 * lesson step whose record asks for them (a step showing only the speed plot keeps its canvas
 * clear; model/lessons/stepViews.ts decides its panel's views the same way).
 */
export function featuresShown(state: AppState): boolean {
  if (state.step === 0) return state.workspace === 'derivatives';
  return stepAt(state.step).features === true;
}

const memo = new WeakMap<CurveDerivatives, readonly FeaturePoint[]>();
const at = vec2();

/**
 * The curve's features where the canvas marks them, in the list's order (at most FEATURE_LABELS;
 * an extremum at a cusp is the cusp; memoised).
 */
export function curveFeaturePoints(d: CurveDerivatives): readonly FeaturePoint[] {
  const hit = memo.get(d);
  if (hit) return hit;
  const points: FeaturePoint[] = [];
  const cusps = d.features.filter((f) => f.kind === 'cusp');
  for (const f of d.features) {
    if (points.length >= FEATURE_LABELS) break;
    // At a cusp x′ = y′ = 0, so the list may name an extremum there too: on the canvas it is the cusp.
    const extremum = f.kind === 'x-extremum' || f.kind === 'y-extremum';
    if (extremum && cusps.some((c) => c.segment === f.segment && Math.abs(c.t - f.t) < 1e-6)) continue;
    const piece = d.arc.pieces[f.segment];
    if (!piece) continue;
    // a loop is marked where it crosses itself: p(t₁) = p(t₂)
    pointAt(piece.d, f.t, at);
    points.push(Object.freeze({ kind: f.kind, text: FEATURE_WORD[f.kind], x: at[0], y: at[1] }));
  }
  const made = Object.freeze(points);
  memo.set(d, made);
  return made;
}

/** The features the canvas shows for `state` (none when they are not shown). */
export const featurePoints = (state: AppState): readonly FeaturePoint[] =>
  featuresShown(state) ? curveFeaturePoints(sceneDerivatives(state.scene)) : NONE;
const NONE: readonly FeaturePoint[] = Object.freeze([]);

/** One figure label of a feature (SVG, TikZ): its anchor in CSS px of the view, and its text. */
export interface FeatureFigureLabel {
  readonly anchor: LabelAnchor;
  readonly text: string;
  readonly tex: string;
}

/** The features' labels for `state` in `view`, sized by the caller's text-width estimate (an export, not a frame). */
export function featureFigureAnchors(
  state: AppState,
  view: View,
  scale: number,
  width: (text: string) => number,
  height: number,
): FeatureFigureLabel[] {
  return featurePoints(state).map(({ text, x, y }) => {
    const [cx, cy] = worldToCss(view, [x, y]);
    return {
      anchor: { x: cx, y: cy, r: FEATURE_RADIUS * scale, w: width(text), h: height },
      text,
      tex: `\\textit{${text}}`,
    };
  });
}
