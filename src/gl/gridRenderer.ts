/** World grid and axes, drawn as one full-screen triangle (see grid.frag). */
import { CANVAS_COLOR, rgb } from '../model/palette';
import vertexSource from './fullscreen.vert?raw';
import fragmentSource from './grid.frag?raw';
import { must } from './must';
import { createProgram } from './program';

export { fragmentSource as gridFragmentSource, vertexSource as fullscreenVertexSource };

/** A grid renderer owning one program. */
export interface GridRenderer {
  /** Draw the grid for a world → clip map [sx, sy, ox, oy] at `dpr` device px per CSS px. */
  draw(worldToClip: Float32Array, dpr: number): void;
  dispose(): void;
}

/** Create the grid renderer. */
export function createGridRenderer(gl: WebGL2RenderingContext): GridRenderer {
  const program = createProgram(gl, vertexSource, fragmentSource, { label: 'grid' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    pxPerUnit: program.uniform('u_pxPerUnit'),
    dpr: program.uniform('u_dpr'),
    background: program.uniform('u_background'),
    minor: program.uniform('u_minor'),
    major: program.uniform('u_major'),
    axis: program.uniform('u_axis'),
  };
  // Constant colours: set once at creation (and again after a context restore, which recreates us).
  gl.useProgram(program.program);
  gl.uniform3fv(u.background, rgb(CANVAS_COLOR.background));
  gl.uniform3fv(u.minor, rgb(CANVAS_COLOR.gridMinor));
  gl.uniform3fv(u.major, rgb(CANVAS_COLOR.gridMajor));
  gl.uniform3fv(u.axis, rgb(CANVAS_COLOR.axis));
  return {
    draw(worldToClip, dpr) {
      gl.useProgram(program.program);
      gl.bindVertexArray(vao);
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.uniform1f(u.pxPerUnit, ((worldToClip[0] ?? 0) * gl.drawingBufferWidth) / 2);
      gl.uniform1f(u.dpr, dpr);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
}
