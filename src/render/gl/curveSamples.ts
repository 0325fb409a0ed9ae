/**
 * How many strip samples a spline's segments need on screen. Software GL pays per vertex (and per
 * tiny triangle): a 100-segment spline at 82 samples a segment cost ~10 ms a pass in SwiftShader
 * at 1267×707, though each segment is ~15 px long. So a spline of more than one segment gets just
 * enough samples that
 *   - every chord stays within CHORD_TOL_PX of the curve: for a step h in t the chord error is at
 *     most h² · max|p″| / 8 (device px), and |p″| of a cubic is largest at an end, where it is
 *     6 (b0 − 2b1 + b2) or 6 (b1 − 2b2 + b3) in Bézier control points;
 *   - the direction turns at most θ per step, where the stroke's outer edge (reach px from the
 *     centre, straight between samples) strays reach · θ² / 8 ≤ CHORD_TOL_PX (θ ≤ MAX_TURN_RAD),
 *     counting the control polygon's total turning (a planar Bézier turns no more than its
 *     control polygon).
 * The count is then rounded up to the next step of a ladder (4, 5, 6, 8, 10, 12, 16, … : steps of
 * at most ⅓), so a knot drag that bends the sharpest segment a little does not change every
 * segment's tessellation each frame — which would force a whole redraw instead of a partial one
 * (sceneRenderer.ts) — while a fresh renderer still picks the same count for the same spline.
 * One segment (the lecture's curve) keeps the renderer's full count; this never exceeds the budget.
 * Pure functions, no allocation.
 */

/** Largest distance, device px, between a sampled chord (or the stroke's straight edge) and the curve. */
export const CHORD_TOL_PX = 0.1;
/** Largest turn of the tangent between two samples, radians, however thin the stroke. */
export const MAX_TURN_RAD = 0.5;
/** Fewest samples per segment of a spline. */
export const MIN_SPLINE_SAMPLES = 4;

/**
 * Accumulate one Bézier segment (control points [x0 y0 … x3 y3], world units) into `stats`:
 * [max |x″|, max |y″|] over the segment's ends (world units per unit t²) and the control
 * polygon's turning (radians) — each the max over the segments seen.
 */
export function accumulateBend(ctrl: ArrayLike<number>, stats: Float64Array): void {
  const c = (k: number) => ctrl[k] ?? 0;
  const ddx = 6 * Math.max(Math.abs(c(0) - 2 * c(2) + c(4)), Math.abs(c(2) - 2 * c(4) + c(6)));
  const ddy = 6 * Math.max(Math.abs(c(1) - 2 * c(3) + c(5)), Math.abs(c(3) - 2 * c(5) + c(7)));
  let turning = 0;
  let px = 0;
  let py = 0;
  let has = false;
  for (let k = 0; k < 6; k += 2) {
    const dx = c(k + 2) - c(k);
    const dy = c(k + 3) - c(k + 1);
    if (dx === 0 && dy === 0) continue; // a repeated control point: no direction
    if (has) turning += Math.abs(Math.atan2(px * dy - py * dx, px * dx + py * dy));
    px = dx;
    py = dy;
    has = true;
  }
  stats[0] = Math.max(stats[0] ?? 0, ddx);
  stats[1] = Math.max(stats[1] ?? 0, ddy);
  stats[2] = Math.max(stats[2] ?? 0, turning);
}

/**
 * Samples per segment for bend `stats` (accumulateBend's) seen at `pxPerUnitX` × `pxPerUnitY`
 * device px per world unit (stats read from `offset`), for a stroke reaching `reachPx` device px
 * from its centre line, between MIN_SPLINE_SAMPLES (or `max`, if smaller) and `max`.
 * Non-finite input gives `max`.
 */
export function splineSamples(
  stats: Float64Array,
  pxPerUnitX: number,
  pxPerUnitY: number,
  max: number,
  offset = 0,
  reachPx = 0,
): number {
  const ddPx = Math.hypot((stats[offset] ?? 0) * pxPerUnitX, (stats[offset + 1] ?? 0) * pxPerUnitY);
  const byChord = Math.sqrt(ddPx / (8 * CHORD_TOL_PX));
  const turn = Math.min(MAX_TURN_RAD, Math.sqrt((8 * CHORD_TOL_PX) / Math.max(reachPx, 1e-9)));
  const byTurn = (stats[offset + 2] ?? 0) / turn;
  const need = Math.ceil(Math.max(byChord, byTurn));
  if (!Number.isFinite(need)) return max;
  return Math.max(Math.min(MIN_SPLINE_SAMPLES, max), Math.min(max, ladderStep(need)));
}

/** The smallest of 4, 5, 6, 8, 10, 12, 16, 20, 24, 32, … (4, 5 or 6 times a power of two) ≥ n. */
export function ladderStep(n: number): number {
  let base = 1;
  while (6 * base < n) base *= 2;
  if (4 * base >= n) return 4 * base;
  return 5 * base >= n ? 5 * base : 6 * base;
}
