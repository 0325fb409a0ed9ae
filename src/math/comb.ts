/**
 * The curvature overlays' geometry (docs/derivatives.md, "Overlays"): the curvature comb's tooth
 * and the osculating circle, from a segment's `Derivative` (the rows of M · G, derivative.ts).
 * comb.vert computes the same tooth on the GPU; the transform-feedback test holds the two equal.
 *
 * Units: world. A tooth is the unit left normal n = perp(p′)/|p′| times κ · scale (so it points
 * to the side the curve turns: left where κ > 0, y up), its length clamped to `maxLength`; scale
 * is in world units² (κ is 1 / world units).
 *
 * Allocation convention: every function writes into an `out` the caller owns.
 */
import { accelerationAt, type Derivative, velocityAt } from './derivative';
import { type MutVec2, vec2 } from './vec';

const v = vec2();
const a = vec2();

/**
 * The comb's tooth at t into `out` (world): n · κ · scale with |tooth| ≤ maxLength, or (0, 0)
 * where p′ = 0 (κ undefined: no tooth rather than a NaN).
 */
export function combToothInto(d: Derivative, t: number, scale: number, maxLength: number, out: MutVec2): MutVec2 {
  velocityAt(d, t, v);
  accelerationAt(d, t, a);
  const s2 = v[0] * v[0] + v[1] * v[1];
  if (!(s2 > 0)) {
    out[0] = 0;
    out[1] = 0;
    return out;
  }
  const s = Math.sqrt(s2);
  // |κ| · scale = |cross| · scale / |p′|³, compared with the clamp before dividing, so a tiny
  // |p′| (whose cube may underflow) gives the longest tooth, never Infinity or NaN. comb.vert
  // does the same in float32.
  const cross = v[0] * a[1] - v[1] * a[0];
  const wanted = Math.abs(cross) * scale;
  const limit = maxLength * s2 * s;
  const len = wanted >= limit ? (wanted > 0 ? maxLength : 0) : wanted / (s2 * s);
  // Along the unit left normal perp(p′)/|p′|, turned by κ's sign.
  const k = (Math.sign(cross) * len) / s;
  out[0] = -v[1] * k;
  out[1] = v[0] * k;
  return out;
}

/**
 * κ counts as 0 for the osculating circle where its radius would exceed this many times the
 * segment's own size (`size`, e.g. its length): the circle is then a straight line to the eye
 * and its centre far off the screen.
 */
export const OSCULATING_FLAT = 1000;

/**
 * The osculating circle at t into `out` as [cx, cy, r] (world): centre p + n/κ, radius 1/|κ|.
 * False (and `out` untouched) where it is not drawn: p′ = 0 (κ undefined) or κ ≈ 0, i.e.
 * 1/|κ| > OSCULATING_FLAT · size.
 */
export function osculatingCircleInto(d: Derivative, t: number, size: number, out: Float64Array): boolean {
  velocityAt(d, t, v);
  accelerationAt(d, t, a);
  const s2 = v[0] * v[0] + v[1] * v[1];
  if (!(s2 > 0)) return false;
  const s = Math.sqrt(s2);
  const kappa = (v[0] * a[1] - v[1] * a[0]) / (s2 * s);
  if (!Number.isFinite(kappa) || !(Math.abs(kappa) * OSCULATING_FLAT * size > 1)) return false;
  // p + n/κ: n = perp(p′)/|p′| turned toward the centre by κ's sign.
  const px = ((d.x[0] * t + d.x[1]) * t + d.x[2]) * t + d.x[3];
  const py = ((d.y[0] * t + d.y[1]) * t + d.y[2]) * t + d.y[3];
  out[0] = px + -v[1] / s / kappa;
  out[1] = py + v[0] / s / kappa;
  out[2] = 1 / Math.abs(kappa);
  return true;
}
