/**
 * The names of de Casteljau's level points for exported figures (SVG, TikZ): Q0 … Q2 and R0, R1
 * beside their points, in their level's colour, as ui/canvas/casteljauLabels.ts names them on
 * screen. Pure: anchors in CSS px of the view, sizes from the caller's text-width estimate.
 *
 * Allocation convention: fresh values every call (an export, not a frame).
 */
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../math/casteljau';
import { type View, worldToCss } from '../../math/space';
import type { LabelAnchor } from '../canvas/labelPlacement';
import type { AppState } from '../state/intents';
import { drawMatrix, sceneRowsGeometry, sceneT } from '../state/scene';
import { CASTELJAU_COLOR, casteljauCollapsed, casteljauShown } from './casteljauMarks';

/** One figure label of the construction. */
export interface CasteljauFigureLabel {
  readonly anchor: LabelAnchor;
  readonly text: string;
  readonly tex: string;
  readonly color: string;
}

const POINTS = [
  { at: 8, text: 'Q₀', tex: '$Q_0$', color: CASTELJAU_COLOR.level1 },
  { at: 10, text: 'Q₁', tex: '$Q_1$', color: CASTELJAU_COLOR.level1 },
  { at: 12, text: 'Q₂', tex: '$Q_2$', color: CASTELJAU_COLOR.level1 },
  { at: 14, text: 'R₀', tex: '$R_0$', color: CASTELJAU_COLOR.level2 },
  { at: 16, text: 'R₁', tex: '$R_1$', color: CASTELJAU_COLOR.level2 },
] as const;
/** The level discs' radius, CSS px at scale 1 (casteljauMarks.ts). */
const DISC_RADIUS = 5;

/** The construction's labels for `state` in `view` (none while it is off). */
export function casteljauFigureAnchors(
  state: AppState,
  view: View,
  scale: number,
  width: (text: string) => number,
  height: number,
): CasteljauFigureLabel[] {
  if (!casteljauShown(state) || casteljauCollapsed(state.scene)) return [];
  const s = state.scene;
  const c = casteljauOfBasis(sceneRowsGeometry(s), drawMatrix(s), sceneT(s), new Float64Array(CASTELJAU_FLOATS));
  return POINTS.map(({ at, text, tex, color }) => {
    const [x, y] = worldToCss(view, [c[at] ?? 0, c[at + 1] ?? 0]);
    return { anchor: { x, y, r: DISC_RADIUS * scale, w: width(text), h: height }, text, tex, color };
  });
}
