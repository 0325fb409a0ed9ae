/**
 * Where a pointer is on the curve (for double-click to insert a knot): the segment and local t of
 * the CPU curve point nearest a CSS position, if it is within a radius. Each segment is sampled as
 * a polyline in CSS px, the nearest sample span is found, then t is refined by golden-section
 * search on the true cubic (the same basis matrix the renderers use), so t is exact to ~1e-9.
 *
 * Allocation convention: module scratch; one result object per call (a user action, not a frame).
 */
import { curvePoint, type Geometry, type Mat4 } from '../../math/hermite';
import type { CssPt, View } from '../../math/space';
import type { MutVec2 } from '../../math/vec';
import { segments } from '../spline/spline';
import { basisFor, type Scene } from '../state/scene';
import { HIT_RADIUS_CSS } from './handles';

/** A point on the curve: segment, local t in it, and its distance from the pointer (CSS px). */
export interface CurveHit {
  readonly segment: number;
  readonly t: number;
  readonly distanceCss: number;
}

/** Samples per segment for the coarse pass: a cubic bends at most twice, so spans stay short. */
const SAMPLES = 32;
const w: MutVec2 = [0, 0];

/** CSS distance from `q` to the segment's point at t. */
function distAt(g: Geometry, m: Mat4, t: number, view: View, q: CssPt): number {
  curvePoint(g, t, m, w);
  const x = view.cssWidth / 2 + (w[0] - view.centerX) * view.cssPerUnit;
  const y = view.cssHeight / 2 - (w[1] - view.centerY) * view.cssPerUnit;
  return Math.hypot(x - q[0], y - q[1]);
}

/**
 * The nearest point of the scene's curve to CSS point `q` within `radius` px, or null. Ties go to
 * the earlier segment. O(segments · SAMPLES).
 */
export function curveHit(scene: Scene, view: View, q: CssPt, radius = HIT_RADIUS_CSS): CurveHit | null {
  const m = basisFor(scene.mode);
  const all = segments(scene.spline);
  let bestSeg = -1;
  let bestT = 0;
  let bestD = Number.POSITIVE_INFINITY;
  for (let s = 0; s < all.length; s++) {
    const g = all[s] as Geometry;
    // Coarse: the nearest sample (the distance to a span would need the span's t anyway).
    let kBest = 0;
    let dBest = Number.POSITIVE_INFINITY;
    for (let k = 0; k <= SAMPLES; k++) {
      const d = distAt(g, m, k / SAMPLES, view, q);
      if (d < dBest) {
        dBest = d;
        kBest = k;
      }
    }
    // A sample farther than radius + the longest possible span cannot refine into the radius.
    if (dBest > bestD && dBest > radius * 4) continue;
    // Refine in the spans either side of the nearest sample (distance is unimodal there).
    let a = Math.max(0, (kBest - 1) / SAMPLES);
    let b = Math.min(1, (kBest + 1) / SAMPLES);
    // The distance need not be unimodal in those two spans (a cusp or a tight loop inside them):
    // sample them finely first, then refine around the nearest fine sample.
    {
      const FINE = 64;
      let jBest = 0;
      let fBest = Number.POSITIVE_INFINITY;
      for (let j = 0; j <= FINE; j++) {
        const f = distAt(g, m, a + ((b - a) * j) / FINE, view, q);
        if (f < fBest) {
          fBest = f;
          jBest = j;
        }
      }
      const span = (b - a) / FINE;
      const mid = a + span * jBest;
      a = Math.max(0, mid - span);
      b = Math.min(1, mid + span);
    }
    const phi = (Math.sqrt(5) - 1) / 2;
    let c = b - phi * (b - a);
    let d = a + phi * (b - a);
    let fc = distAt(g, m, c, view, q);
    let fd = distAt(g, m, d, view, q);
    for (let i = 0; i < 48 && b - a > 1e-10; i++) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - phi * (b - a);
        fc = distAt(g, m, c, view, q);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + phi * (b - a);
        fd = distAt(g, m, d, view, q);
      }
    }
    const t = (a + b) / 2;
    const dist = Math.min(distAt(g, m, t, view, q), dBest);
    const tBest = dist === dBest ? kBest / SAMPLES : t;
    if (dist < bestD) {
      bestD = dist;
      bestSeg = s;
      bestT = tBest;
    }
  }
  if (bestSeg < 0 || bestD > radius) return null;
  return { segment: bestSeg, t: bestT, distanceCss: bestD };
}
