/**
 * The equal-t and equal-distance dots in the display list (docs/derivatives.md): which curve slot
 * they lie on, the two sets of parameter values u (model/derivatives/dots.ts), their colours and
 * sizes (CSS px; projector mode scales them like the other marks). The renderers evaluate the
 * curve at the values themselves — the GPU in dots.vert, Canvas 2D and the figures with
 * `dotPointInto` — so no dot's position is stored here.
 *
 * Allocation convention: the record is made once with the list and refilled in place; the
 * parameter arrays are the memoised ones (identity means "unchanged").
 */
import { curvePoint, type Geometry, type Mat4 } from '../../math/hermite';
import type { MutVec2 } from '../../math/vec';
import { type DotParameters, dotParameters } from '../derivatives/dots';
import { dotsShown } from '../lessons/stepViews';
import { segments } from '../spline/spline';
import type { AppState } from '../state/intents';
import { basisFor } from '../state/scene';
import { CANVAS_COLOR, rgb } from './palette';

/** Straight RGBA, 0..1 (display.ts's Rgba; display.ts imports this file). */
type Rgba = readonly [number, number, number, number];

/** What the list says about the dots. */
export interface DisplayDots {
  /** The parameter values, or null: no dots drawn. */
  params: DotParameters | null;
  /** The index in `DisplayList.curves` of the curve they lie on. */
  curve: number;
  /** Equal-t dots' radius and white outline, CSS px (drawn first). */
  radiusT: number;
  /** Equal-distance dots' radius (drawn over the equal-t ones, smaller, so both show where they meet). */
  radiusS: number;
  ring: number;
  colorT: Rgba;
  colorS: Rgba;
}

/** CSS px at scale 1 (the default style): larger than the curve's half-width, under the handles. */
export const DOT_RADIUS_T = 5;
export const DOT_RADIUS_S = 3.25;
export const DOT_RING = 1.25;

const opaque = (hex: string): Rgba => {
  const [r, g, b] = rgb(hex);
  return Object.freeze([r, g, b, 1] as const);
};
/** The two sets' colours (palette.ts). */
export const DOT_COLOR_T: Rgba = opaque(CANVAS_COLOR.dotEqualT);
export const DOT_COLOR_S: Rgba = opaque(CANVAS_COLOR.dotEqualS);

/** An empty record (no dots). */
export const createDisplayDots = (): DisplayDots => ({
  params: null,
  curve: 0,
  radiusT: 0,
  radiusS: 0,
  ring: 0,
  colorT: DOT_COLOR_T,
  colorS: DOT_COLOR_S,
});

/** Fill `out` from `state`: the dots on curve slot `curve` at size factor `scale`, or none. */
export function writeDots(out: DisplayDots, state: AppState, curve: number, scale: number): void {
  // Explore's toggle, a step's record (stepViews.ts): a toggle left on in Explore never draws over a step.
  const dots = dotsShown(state);
  if (!dots.on) {
    out.params = null;
    return;
  }
  // The stored Hermite segments in the mode's matrix: the same curve, and the same parameter, as
  // the slot draws (in another basis its one segment's rows convert exactly, see scene.ts).
  out.params = dotParameters(segments(state.scene.spline), basisFor(state.scene.mode), dots.count);
  out.curve = curve;
  out.radiusT = DOT_RADIUS_T * scale;
  out.radiusS = DOT_RADIUS_S * scale;
  out.ring = DOT_RING * scale;
  out.colorT = DOT_COLOR_T;
  out.colorS = DOT_COLOR_S;
}

/**
 * p(u) on the curve of `segs` in basis m (a display curve's; world units) into `out`: segment ⌊u⌋
 * (the last one at u = n) at t = u − ⌊u⌋, as dots.vert evaluates it.
 */
export function dotPointInto(segs: readonly Geometry[], m: Mat4, u: number, out: MutVec2): MutVec2 {
  const n = segs.length;
  const i = Math.max(0, Math.min(n - 1, Math.floor(u)));
  const g = segs[i];
  if (!g) {
    out[0] = Number.NaN;
    out[1] = Number.NaN;
    return out;
  }
  return curvePoint(g, u - i, m, out);
}
