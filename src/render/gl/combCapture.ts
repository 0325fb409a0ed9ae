/**
 * The comb's vertex shader, captured: for the GPU parity test, which compares what comb.vert
 * computes with the CPU maths (math/comb.ts). Not part of drawing (the app never imports it): it
 * uses the comb renderer's `bindCapture` seam and the one transform-feedback runner (feedback.ts).
 */
import type { DisplayComb } from '../../model/display/overlays';
import type { CombRenderer } from './combRenderer';
import { captureFeedback } from './feedback';
import { must } from './must';

/** Floats per captured vertex: v_base (vec2), v_tip (vec2), gl_Position (vec4). */
export const COMB_CAPTURE_STRIDE = 8;

/**
 * Run `comb`'s vertex shader with transform feedback and return, per vertex, the captured
 * [p.x, p.y, tip.x, tip.y] (world) at the sample the vertex sits on, then gl_Position (clip).
 * Segment i's vertices start at i · 4(2S + 1), S = comb.samples; piece q's four corners at 4q
 * within it: tooth q (sample q) for q ≤ S, else outline piece j = q − S − 1, whose odd corners
 * (its end 1) sit on sample j + 1 and the others on sample j.
 */
export function captureComb(
  gl: WebGL2RenderingContext,
  renderer: CombRenderer,
  comb: DisplayComb,
  worldToClip: Float32Array,
  dpr = 1,
): Float32Array {
  const count = renderer.bindCapture(comb, worldToClip, dpr);
  const out = captureFeedback(gl, count, COMB_CAPTURE_STRIDE);
  gl.bindVertexArray(null);
  return must(out, 'could not create transform feedback');
}
