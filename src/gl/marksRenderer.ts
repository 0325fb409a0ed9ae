/**
 * Handles, arrows and points: one instanced draw, one instance per mark from a per-instance
 * buffer (see marks.vert), so a spline of any size draws all its marks. The buffer grows
 * (doubling) when a frame has more marks than ever before; otherwise a frame uploads its marks
 * with one bufferSubData and allocates nothing.
 */
import { MARK_FLOATS } from '../model/display';
import marksFragment from './marks.frag?raw';
import marksVertex from './marks.vert?raw';
import { must } from './must';
import { createProgram } from './program';

/** Floats per mark: three vec4s (the display list's layout, sizes in device px here). */
export { MARK_FLOATS, marksFragment, marksVertex };

const MARK_BYTES = MARK_FLOATS * 4;

/** A marks renderer owning one program and its instance buffer. */
export interface MarksRenderer {
  /** Draw the first `count` marks of `data` (MARK_FLOATS floats each). */
  draw(data: Float32Array, count: number, worldToClip: Float32Array): void;
  /** Bytes the last `draw` uploaded. */
  readonly uploadedBytes: number;
  dispose(): void;
}

/** Create the marks renderer. */
export function createMarksRenderer(gl: WebGL2RenderingContext): MarksRenderer {
  const program = createProgram(gl, marksVertex, marksFragment, { label: 'marks' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  let buffer: WebGLBuffer | null = must(gl.createBuffer(), 'could not create a marks buffer');
  const u = {
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
  };
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  ['a_ends', 'a_color', 'a_shape'].forEach((name, i) => {
    const loc = gl.getAttribLocation(program.program, name);
    if (loc < 0) {
      if (gl.isContextLost()) return;
      throw new Error(`marks vertex shader has no ${name}`);
    }
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 4, gl.FLOAT, false, MARK_BYTES, 16 * i);
    gl.vertexAttribDivisor(loc, 1);
  });
  gl.bindVertexArray(null);
  let capacity = 0;
  let uploaded = 0;

  return {
    get uploadedBytes() {
      return uploaded;
    },
    draw(data, count, worldToClip) {
      uploaded = 0;
      const n = Math.min(count, Math.floor(data.length / MARK_FLOATS));
      if (n < count) throw new Error(`marks: ${count} marks, but the data holds ${n}`);
      if (n <= 0) return;
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      if (n > capacity) {
        capacity = Math.max(n, capacity * 2, 16);
        gl.bufferData(gl.ARRAY_BUFFER, capacity * MARK_BYTES, gl.DYNAMIC_DRAW);
      }
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, data, 0, n * MARK_FLOATS);
      uploaded = n * MARK_BYTES;
      gl.useProgram(program.program);
      gl.bindVertexArray(vao);
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, n);
      gl.bindVertexArray(null);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      if (buffer) gl.deleteBuffer(buffer);
      vao = null;
      buffer = null;
    },
  };
}
