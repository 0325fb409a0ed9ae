/**
 * Handles, arrows and points: one instanced draw, one instance per mark (see marks.vert). Up to
 * UNIFORM_MARKS marks travel as a uniform array, as the lecture's few marks always have (a drag
 * frame uploads no buffer bytes); beyond that they come from a per-instance buffer, so a spline
 * of any size draws all its marks. Only marks that changed since the last frame are uploaded (a
 * CPU mirror, compared float by float; changed marks sent in contiguous runs), so dragging one
 * knot of a long spline re-sends that knot's few marks, not thousands. The buffer and mirror grow
 * (doubling) when a frame has more marks than ever before; otherwise nothing is allocated.
 */
import { MARK_FLOATS } from '../model/display';
import marksFragment from './marks.frag?raw';
import marksVertex from './marks.vert?raw';
import { must } from './must';
import { createProgram } from './program';

/** Floats per mark: three vec4s (the display list's layout, sizes in device px here). */
export { MARK_FLOATS, marksFragment, marksVertex };

const MARK_BYTES = MARK_FLOATS * 4;
/** Marks drawn from the uniform array (must match UNIFORM_MARKS in marks.vert). */
export const UNIFORM_MARKS = 64;

/** A marks renderer owning one program and its instance buffer. */
export interface MarksRenderer {
  /** Draw the first `count` marks of `data` (MARK_FLOATS floats each). */
  draw(data: Float32Array, count: number, worldToClip: Float32Array): void;
  /** Buffer bytes the last `draw` uploaded (0 when its marks fit the uniform array). */
  readonly uploadedBytes: number;
  dispose(): void;
}

/** Create the marks renderer. */
export function createMarksRenderer(gl: WebGL2RenderingContext): MarksRenderer {
  const program = createProgram(gl, marksVertex, marksFragment, { label: 'marks' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  // No attributes enabled: disabled attributes read a constant, so no buffer size is validated.
  let uniformVao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  let buffer: WebGLBuffer | null = must(gl.createBuffer(), 'could not create a marks buffer');
  const u = {
    marks: program.uniform('u_marks'),
    fromBuffer: program.uniform('u_fromBuffer'),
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
  // What the buffer holds (float32, as uploaded); NaN-filled on growth so everything is re-sent.
  let mirror = new Float32Array(0);

  /** Copy mark m of `data` into the mirror; true when any float changed. */
  const changed = (data: Float32Array, m: number): boolean => {
    let diff = false;
    for (let k = m * MARK_FLOATS; k < (m + 1) * MARK_FLOATS; k++) {
      const v = data[k] ?? 0;
      if (mirror[k] !== v) {
        mirror[k] = v;
        diff = true;
      }
    }
    return diff;
  };
  const upload = (data: Float32Array, from: number, to: number): void => {
    gl.bufferSubData(gl.ARRAY_BUFFER, from * MARK_BYTES, data, from * MARK_FLOATS, (to - from) * MARK_FLOATS);
    uploaded += (to - from) * MARK_BYTES;
  };

  return {
    get uploadedBytes() {
      return uploaded;
    },
    draw(data, count, worldToClip) {
      uploaded = 0;
      const n = Math.min(count, Math.floor(data.length / MARK_FLOATS));
      if (n < count) throw new Error(`marks: ${count} marks, but the data holds ${n}`);
      if (n <= 0) return;
      gl.useProgram(program.program);
      const fromBuffer = n > UNIFORM_MARKS;
      gl.uniform1i(u.fromBuffer, fromBuffer ? 1 : 0);
      if (fromBuffer) {
        gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
        if (n > capacity) {
          capacity = Math.max(n, capacity * 2, 16);
          gl.bufferData(gl.ARRAY_BUFFER, capacity * MARK_BYTES, gl.DYNAMIC_DRAW);
          mirror = new Float32Array(capacity * MARK_FLOATS).fill(Number.NaN);
        }
        let run = -1;
        for (let m = 0; m < n; m++) {
          const dirty = changed(data, m);
          if (dirty && run < 0) run = m;
          else if (!dirty && run >= 0) {
            upload(data, run, m);
            run = -1;
          }
        }
        if (run >= 0) upload(data, run, n);
        gl.bindVertexArray(vao);
      } else {
        gl.uniform4fv(u.marks, data, 0, n * MARK_FLOATS);
        gl.bindVertexArray(uniformVao);
      }
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, n);
      gl.bindVertexArray(null);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      if (uniformVao) gl.deleteVertexArray(uniformVao);
      if (buffer) gl.deleteBuffer(buffer);
      vao = null;
      uniformVao = null;
      buffer = null;
    },
  };
}
