/** Handles, arrows and points: one instanced draw from a uniform array (see marks.vert). */
import { MARK_FLOATS, MAX_MARKS } from '../model/display';
import marksFragment from './marks.frag?raw';
import marksVertex from './marks.vert?raw';
import { must } from './must';
import { createProgram } from './program';

/** Must match MAX_MARKS in marks.vert (the display list's default capacity). */
/** Floats per mark: three vec4s (the display list's layout, sizes in device px here). */
export { MARK_FLOATS, MAX_MARKS, marksFragment, marksVertex };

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
      if (count > MAX_MARKS) throw new Error(`marks: ${count} marks, but marks.vert holds ${MAX_MARKS}`);
      const n = count;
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
