/**
 * Transform feedback, once: run the program in use over `count` points with the rasterizer off
 * and read back its captured varyings (interleaved, as the program was linked with
 * `transformFeedbackVaryings(…, INTERLEAVED_ATTRIBS)`). Used by the shader exercise (a student's
 * basis()) and by the curve renderer's parity capture (curveCapture.ts).
 *
 * The caller binds the program, its uniforms and its vertex array first. Every object made here
 * is deleted before returning, and the context is left as found for the renderers: no feedback
 * object or buffer bound, rasterizer discard off. Allocation: the returned array (once per
 * capture, never per frame).
 */

/** Floats captured per point for `count` points with `stride` floats each, or null when the GPU could not make the objects. */
export function captureFeedback(gl: WebGL2RenderingContext, count: number, stride: number): Float32Array | null {
  const out = new Float32Array(count * stride);
  if (count === 0) return out;
  const buffer = gl.createBuffer();
  const tf = gl.createTransformFeedback();
  try {
    if (!buffer || !tf) return null;
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, out.byteLength, gl.STREAM_READ);
    gl.enable(gl.RASTERIZER_DISCARD);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, count);
    gl.endTransformFeedback();
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    // Read through COPY_READ_BUFFER: a buffer may not be read while bound for feedback.
    gl.bindBuffer(gl.COPY_READ_BUFFER, buffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, out);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
    return out;
  } finally {
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    if (tf) gl.deleteTransformFeedback(tf);
    if (buffer) gl.deleteBuffer(buffer);
  }
}
