/**
 * The curvature comb on the GPU (docs/derivatives.md, "Overlays"): one non-instanced draw of
 * TRIANGLES whose every vertex comb.vert evaluates from gl_VertexID, the curve's segment data (a
 * segment texture of its own, segmentBuffer.ts: uploaded only where segments changed) and the
 * same basis matrix as the curve. No vertex buffer, no per-frame vertex upload: per frame only
 * uniforms and the changed segments. `bindCapture` is the seam the transform-feedback parity test
 * uses (combCapture.ts).
 *
 * Allocation convention: the program, the vertex array and the segment texture are made once;
 * `draw` allocates nothing.
 */
import type { DisplayComb } from '../../model/display/overlays';
import combFragment from './comb.frag?raw';
import combVertex from './comb.vert?raw';
import { must } from './must';
import { createProgram, type Program } from './program';
import { createSegmentBuffer } from './segmentBuffer';

export { combFragment, combVertex };

/** Texture unit of the comb's segment texture (0: coverage mask, 1: curve, 2 and 3: marks). */
const GEOMETRY_UNIT = 4;

/** Vertices of a comb of `segments` segments with `samples` intervals each (6 per piece). */
export const combVertices = (segments: number, samples: number): number => segments * 6 * (2 * samples + 1);

/** The comb renderer. */
export interface CombRenderer {
  /** Draw `comb` (on or not: the caller asks) into the bound framebuffer; returns the segment bytes uploaded. */
  draw(comb: DisplayComb, worldToClip: Float32Array, dpr: number): number;
  /**
   * Bind the comb program with `comb`'s uniforms and segments, as `draw` would, and return its
   * vertex count: what combCapture.ts runs under transform feedback.
   */
  bindCapture(comb: DisplayComb, worldToClip: Float32Array, dpr: number): number;
  dispose(): void;
}

/** Create the comb renderer (its program captures v_base, v_tip and gl_Position for the parity test). */
export function createCombRenderer(gl: WebGL2RenderingContext): CombRenderer {
  const program: Program = createProgram(gl, combVertex, combFragment, {
    label: 'comb',
    captureVaryings: ['v_base', 'v_tip', 'gl_Position'],
  });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const buffer = createSegmentBuffer(gl);
  const basis = new Float32Array(16);
  const u = {
    basis: program.uniform('u_basis'),
    samples: program.uniform('u_samples'),
    geometry: program.uniform('u_geometry'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    scale: program.uniform('u_scale'),
    maxTooth: program.uniform('u_maxTooth'),
    toothHalf: program.uniform('u_toothHalfPx'),
    outlineHalf: program.uniform('u_outlineHalfPx'),
    color: program.uniform('u_color'),
  };

  function bind(c: DisplayComb, worldToClip: Float32Array, dpr: number): number {
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    const uploaded = buffer.sync(c.segments);
    gl.activeTexture(gl.TEXTURE0);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = c.basis[i] ?? 0;
    // Row-major in, transpose = true: GLSL sees the slide's matrix (as the curve renderer).
    gl.uniformMatrix4fv(u.basis, true, basis);
    gl.uniform1i(u.samples, c.samples);
    gl.uniform1i(u.geometry, GEOMETRY_UNIT);
    gl.uniform4fv(u.worldToClip, worldToClip);
    gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.uniform1f(u.scale, c.scale);
    gl.uniform1f(u.maxTooth, c.maxTooth);
    gl.uniform1f(u.toothHalf, (c.toothWidthCss * dpr) / 2);
    gl.uniform1f(u.outlineHalf, (c.outlineWidthCss * dpr) / 2);
    gl.uniform4f(u.color, c.color[0], c.color[1], c.color[2], c.color[3]);
    return uploaded;
  }

  return {
    draw(c, worldToClip, dpr) {
      const uploaded = bind(c, worldToClip, dpr);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.drawArrays(gl.TRIANGLES, 0, combVertices(buffer.count, c.samples));
      gl.bindVertexArray(null);
      return uploaded;
    },
    bindCapture(c, worldToClip, dpr) {
      bind(c, worldToClip, dpr);
      return combVertices(buffer.count, c.samples);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      buffer.dispose();
    },
  };
}
