/** Handles, arrows and points: one instanced draw from a uniform array (see marks.vert). */
import marksFragment from './marks.frag?raw';
import marksVertex from './marks.vert?raw';
import { must } from './must';
import { createProgram } from './program';

export { marksFragment, marksVertex };

/** Must match MAX_MARKS in marks.vert. */
export const MAX_MARKS = 16;
/** Floats per mark: three vec4s. */
export const MARK_FLOATS = 12;

/** A marks renderer owning one program. */
export interface MarksRenderer {
  /** Draw the first `count` marks of `data` (MARK_FLOATS floats each). */
  draw(data: Float32Array, count: number, worldToClip: Float32Array): void;
  dispose(): void;
}

/** Create the marks renderer. */
export function createMarksRenderer(gl: WebGL2RenderingContext): MarksRenderer {
  const program = createProgram(gl, marksVertex, marksFragment, { label: 'marks' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    marks: program.uniform('u_marks'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
  };
  return {
    draw(data, count, worldToClip) {
      const n = Math.min(count, MAX_MARKS);
      if (n <= 0) return;
      gl.useProgram(program.program);
      gl.bindVertexArray(vao);
      gl.uniform4fv(u.marks, data, 0, n * MARK_FLOATS);
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, n);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
}
