/**
 * The curve's features as display-list marks (derivatives/featureLabels.ts says which and where):
 * each a dark bead with a white outline and a white centre, so it reads on the curve it sits on
 * and apart from the handles (solid discs in the entry colours) and p(t) (orange). Written after
 * de Casteljau's construction and before the handles, so a handle on a feature stays on top.
 * Sizes scale with projector mode like every mark.
 *
 * Allocation convention: writes into the display list's preallocated array; allocates nothing.
 */
import { FEATURE_LABELS, FEATURE_RADIUS, featurePoints } from '../derivatives/featureLabels';
import type { AppState } from '../state/intents';
import { writeMark } from './displayMarks';
import { CANVAS_COLOR, rgb } from './palette';

/** The most marks the features write (two per feature). */
export const FEATURE_MARKS = 2 * FEATURE_LABELS;

const BEAD = rgb(CANVAS_COLOR.curve);
const WHITE = [1, 1, 1] as const;

/**
 * Write the features' marks for `state` into `out` from mark `start` (sizes × `scale`); returns the
 * count of marks written in all (`start` when the features are not shown).
 */
export function writeFeatureMarks(state: AppState, scale: number, out: Float64Array, start: number): number {
  let n = start;
  for (const f of featurePoints(state)) {
    writeMark(out, n++, scale, f.x, f.y, f.x, f.y, BEAD, 1, FEATURE_RADIUS, 0, 1.5, 0);
    writeMark(out, n++, scale, f.x, f.y, f.x, f.y, WHITE, 1, 0.4 * FEATURE_RADIUS, 0, 0, 0);
  }
  return n;
}
