/**
 * Draws a cubic curve whose every vertex is evaluated by the vertex shader (curve.vert).
 * Nothing is uploaded per frame but uniforms: the basis matrix (a constant), the geometry
 * (8 floats) and the view. Vertices come from gl_VertexID, so there is no vertex buffer at all.
 */
import type { Geometry, Mat4 } from '../math/hermite';
import fragmentSource from './curve.frag?raw';
import vertexSource from './curve.vert?raw';
import { must } from './must';
import { createProgram, type Program } from './program';

export { fragmentSource as curveFragmentSource, vertexSource as curveVertexSource };

/** What one curve draw needs. */
export interface CurveDrawParams {
  readonly geometry: Geometry;
  /** Row-major basis matrix (the lecture's Hermite matrix by default). */
  readonly basis: Mat4;
  /** World → clip as [sx, sy, ox, oy] (see space.ts). */
  readonly worldToClip: Float32Array;
  /** Stroke width in device pixels. */
  readonly widthPx: number;
  /** Straight RGBA, 0..1. */
  readonly color: readonly [number, number, number, number];
  /** Number of dashes along t; 0 or absent draws a solid stroke. */
  readonly dashes?: number;
}

/** A curve renderer owning one program. */
export interface CurveRenderer {
  readonly segments: number;
  draw(params: CurveDrawParams): void;
  /**
   * Run the vertex shader with transform feedback and return, per strip vertex, the captured
   * [p.x, p.y, p′.x, p′.y] (world) and gl_Position (clip, 4 floats). Vertices 2k+2 and 2k+3
   * are the two sides of t = k / segments; the first and last pairs are the round caps.
   */
  capture(params: CurveDrawParams): Float32Array;
  dispose(): void;
}

/** Floats per captured vertex: v_point (vec2), v_tangent (vec2), gl_Position (vec4). */
export const CAPTURE_STRIDE = 8;

/** Create a renderer that draws `segments` strip segments per curve. */
export function createCurveRenderer(gl: WebGL2RenderingContext, segments = 256): CurveRenderer {
  const program: Program = createProgram(gl, vertexSource, fragmentSource, {
    label: 'curve',
    captureVaryings: ['v_point', 'v_tangent', 'gl_Position'],
  });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    basis: program.uniform('u_basis'),
    geometry: program.uniform('u_geometry'),
    segments: program.uniform('u_segments'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    halfWidth: program.uniform('u_halfWidthPx'),
    color: program.uniform('u_color'),
    dashes: program.uniform('u_dashes'),
  };
  const basis = new Float32Array(16);
  const geometry = new Float32Array(8);
  // Two vertices per sample, plus a pair before t = 0 and after t = 1 for the round caps.
  const vertexCount = 2 * (segments + 3);

  function bind(p: CurveDrawParams): void {
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = p.basis[i] ?? 0;
    // Row-major in, transpose = true: GLSL sees the slide's matrix (WebGL2 allows transpose).
    gl.uniformMatrix4fv(u.basis, true, basis);
    const g = p.geometry;
    geometry[0] = g.p0[0];
    geometry[1] = g.p0[1];
    geometry[2] = g.p1[0];
    geometry[3] = g.p1[1];
    geometry[4] = g.dp0[0];
    geometry[5] = g.dp0[1];
    geometry[6] = g.dp1[0];
    geometry[7] = g.dp1[1];
    gl.uniformMatrix4x2fv(u.geometry, false, geometry);
    gl.uniform1i(u.segments, segments);
    gl.uniform4fv(u.worldToClip, p.worldToClip);
    gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.uniform1f(u.halfWidth, p.widthPx / 2);
    gl.uniform4f(u.color, p.color[0], p.color[1], p.color[2], p.color[3]);
    gl.uniform1f(u.dashes, p.dashes ?? 0);
  }

  return {
    segments,
    draw(p) {
      bind(p);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, vertexCount);
    },
    capture(p) {
      bind(p);
      const out = new Float32Array(vertexCount * CAPTURE_STRIDE);
      const buffer = must(gl.createBuffer(), 'could not create a capture buffer');
      const tf = must(gl.createTransformFeedback(), 'could not create transform feedback');
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
      gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, out.byteLength, gl.STREAM_READ);
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.beginTransformFeedback(gl.POINTS);
      gl.drawArrays(gl.POINTS, 0, vertexCount);
      gl.endTransformFeedback();
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      // Read through COPY_READ_BUFFER: a buffer may not be read while bound for feedback.
      gl.bindBuffer(gl.COPY_READ_BUFFER, buffer);
      gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, out);
      gl.bindBuffer(gl.COPY_READ_BUFFER, null);
      gl.deleteTransformFeedback(tf);
      gl.deleteBuffer(buffer);
      return out;
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
}
