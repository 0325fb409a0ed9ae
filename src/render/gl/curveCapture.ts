/**
 * The curve renderer's vertex shader, captured: for the GPU parity tests, which compare what
 * curve.vert computes with the CPU maths. Not part of drawing (the app never imports it): it
 * uses the renderer's `bindPoints` seam and the one transform-feedback runner (feedback.ts).
 */
import type { CurveDrawParams, CurveRenderer } from './curveRenderer';
import { captureFeedback } from './feedback';
import { must } from './must';

/** Floats per captured vertex: v_point (vec2), v_tangent (vec2), gl_Position (vec4). */
export const CAPTURE_STRIDE = 8;

/**
 * Run `curve`'s vertex shader on `params` with transform feedback and return, per segment and
 * strip vertex, the captured [p.x, p.y, p′.x, p′.y] (world) and gl_Position (clip, 4 floats).
 * Segment i's vertices start at i · 2(samplesFor(n) + 3); within it vertices 2k+2 and 2k+3 are
 * the two sides of t = k / samplesFor(n); the first and last pairs are the round caps. (Captured
 * without the bridging vertices that join the segments' strips when drawing.)
 */
export function captureCurve(gl: WebGL2RenderingContext, curve: CurveRenderer, params: CurveDrawParams): Float32Array {
  const count = curve.bindPoints(params);
  const out = captureFeedback(gl, count, CAPTURE_STRIDE);
  gl.bindVertexArray(null);
  return must(out, 'could not create transform feedback');
}
