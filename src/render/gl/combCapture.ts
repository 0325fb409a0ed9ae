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
 * Segment i's vertices start at i · combVertices(1, S), S = comb.samples: first the S + 1 teeth,
 * four corners each, all on the tooth's sample; then the S outline pieces, three corners each
 * (one triangle), piece j's corners 0 and 1 on sample j and corner 2 on sample j + 1
 * (combRenderer.ts combVertexSample).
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
