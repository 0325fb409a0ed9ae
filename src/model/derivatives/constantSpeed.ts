/**
 * Play's next parameter (docs/derivatives.md, "Play at constant speed"): by t, u runs one segment
 * per `period` seconds; by arc length the point runs the same whole loop in the same time, but at
 * constant speed along the curve: s advances by L · dt / (n · period) and u = s⁻¹(s), Newton's
 * method on the quadrature (splineArc.ts). Both wrap from the end back to the start.
 *
 * Allocation convention: none (the arc length is the memoised one of derivativeViews.ts).
 */
import type { Geometry, Mat4 } from '../../math/hermite';
import { splineArcLengthAt, splineParameterAtLength } from '../../math/splineArc';
import { curveDerivatives } from './derivativeViews';
import type { PlayBy } from './dotsOptions';

/** The u Play moves to from `u` after `dt` seconds, over the curve `segs` in basis m. */
export function nextPlayU(
  segs: readonly Geometry[],
  m: Mat4,
  u: number,
  dt: number,
  period: number,
  by: PlayBy,
): number {
  const n = segs.length;
  if (n === 0) return 0;
  if (by === 't') {
    const next = u + dt / period;
    return next >= n ? next - n : next;
  }
  const arc = curveDerivatives(segs, m).arc;
  // A curve of length 0 has no distance to run along: it plays by t.
  if (!(arc.length > 0)) return nextPlayU(segs, m, u, dt, period, 't');
  let s = splineArcLengthAt(arc, u) + (arc.length * dt) / (n * period);
  if (s >= arc.length) s -= arc.length;
  return splineParameterAtLength(arc, s);
}
