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
import { MARK_FIELD, MARK_FLOATS } from './displayMarks';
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
  const F = MARK_FIELD;
  const put = (x: number, y: number, c: readonly [number, number, number], radius: number, ring: number) => {
    const o = n * MARK_FLOATS;
    if (o + MARK_FLOATS > out.length)
      throw new Error(`display list: more than ${out.length / MARK_FLOATS} marks (the preallocated array is full)`);
    out[o + F.ax] = x;
    out[o + F.ay] = y;
    out[o + F.bx] = x;
    out[o + F.by] = y;
    out[o + F.r] = c[0];
    out[o + F.g] = c[1];
    out[o + F.b] = c[2];
    out[o + F.alpha] = 1;
    out[o + F.radius] = radius * scale;
    out[o + F.head] = 0;
    out[o + F.ring] = ring * scale;
    out[o + F.inset] = 0;
    n++;
  };
  for (const f of featurePoints(state)) {
    put(f.x, f.y, BEAD, FEATURE_RADIUS, 1.5);
    put(f.x, f.y, WHITE, 0.4 * FEATURE_RADIUS, 0);
  }
  return n;
}
