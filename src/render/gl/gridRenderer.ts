/** World grid and axes: a clear plus one draw of thin quads, six vertices each (see grid.vert). */
import type { WorldFrame } from '../../math/space';
import { CANVAS_COLOR, rgb } from '../../model/display/palette';
import fragmentSource from './grid.frag?raw';
import vertexSource from './grid.vert?raw';
import { must } from './must';
import { createProgram } from './program';

export { fragmentSource as gridFragmentSource, vertexSource as gridVertexSource };

/** World units between minor grid lines in the default view (every 4th line is major: whole units). */
export const GRID_STEP = 0.25;

/** A grid renderer owning one program. */
export interface GridRenderer {
  /**
   * Clear to the background and draw the lines visible in `visible`, `step` world units apart
   * (every 4th major; `strong`: projector contrast).
   */
  draw(worldToClip: Float32Array, visible: WorldFrame, dpr: number, strong?: boolean, step?: number): void;
  dispose(): void;
}

/** Create the grid renderer. */
export function createGridRenderer(gl: WebGL2RenderingContext): GridRenderer {
  const program = createProgram(gl, vertexSource, fragmentSource, { label: 'grid' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    visible: program.uniform('u_visible'),
    step: program.uniform('u_step'),
    countX: program.uniform('u_countX'),
    dpr: program.uniform('u_dpr'),
  };
  const background = rgb(CANVAS_COLOR.background);
  // Constant colours: set once at creation (a context restore recreates this renderer).
  gl.useProgram(program.program);
  gl.uniform3fv(program.uniform('u_background'), background);
  const palettes = {
    normal: [rgb(CANVAS_COLOR.gridMinor), rgb(CANVAS_COLOR.gridMajor), rgb(CANVAS_COLOR.axis)],
    strong: [rgb(CANVAS_COLOR.gridMinorStrong), rgb(CANVAS_COLOR.gridMajorStrong), rgb(CANVAS_COLOR.axisStrong)],
  } as const;
  const uMinor = program.uniform('u_minor');
  const uMajor = program.uniform('u_major');
  const uAxis = program.uniform('u_axis');
  let current: 'normal' | 'strong' | null = null;
  const setPalette = (which: 'normal' | 'strong') => {
    if (which === current) return;
    current = which;
    const [minor, major, axis] = palettes[which];
    gl.uniform3fv(uMinor, minor);
    gl.uniform3fv(uMajor, major);
    gl.uniform3fv(uAxis, axis);
  };
  setPalette('normal');
  let currentStep = GRID_STEP;
  gl.uniform1f(u.step, GRID_STEP);
  return {
    draw(worldToClip, visible, dpr, strong = false, step = GRID_STEP) {
      gl.clearColor(background[0], background[1], background[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      const countX = Math.floor(visible.xMax / step) - Math.ceil(visible.xMin / step) + 1;
      const countY = Math.floor(visible.yMax / step) - Math.ceil(visible.yMin / step) + 1;
      if (countX + countY <= 0 || countX + countY > 4096) return;
      gl.useProgram(program.program);
      if (step !== currentStep) {
        currentStep = step;
        gl.uniform1f(u.step, step);
      }
      gl.bindVertexArray(vao);
      setPalette(strong ? 'strong' : 'normal');
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.uniform4f(u.visible, visible.xMin, visible.yMin, visible.xMax, visible.yMax);
      gl.uniform1i(u.countX, countX);
      gl.uniform1f(u.dpr, dpr);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.MIN);
      gl.drawArrays(gl.TRIANGLES, 0, 6 * (countX + countY));
      gl.blendEquation(gl.FUNC_ADD);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
}
