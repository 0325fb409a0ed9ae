/**
 * The shader exercise's GPU side (docs/shader.md): compile the assembled template (a student's
 * basis() in shaderExercise.vert) as a program of its own in the app's WebGL2 context, and capture
 * v_point and v_weights by transform feedback (feedback.ts) at the given values of t. It never touches the
 * renderers' programs or buffers: every object it makes is made and deleted within one `capture`,
 * so nothing of it survives to be broken by a context loss, and it leaves the context as the
 * renderers expect it: the program it found, no VAO, feedback or array buffer bound, rasterizer
 * discard off.
 *
 * Allocation convention: `capture` returns fresh arrays (once per check, never per frame).
 */
import type { Geometry, Mat4 } from '../../math/hermite';
import { captureFeedback } from './feedback';
import fragmentSource from './shaderExercise.frag?raw';
import templateSource from './shaderExercise.vert?raw';

/** The template vertex shader's source (the markers in it delimit the student's body). */
export const EXERCISE_TEMPLATE_SOURCE: string = templateSource;

/** What a capture gives: per t, the point (2 floats) and the weights (4 floats); or why not. */
export type ExerciseRun =
  | { readonly ok: true; readonly points: Float32Array; readonly weights: Float32Array }
  | { readonly ok: false; readonly stage: 'compile' | 'link' | 'gpu'; readonly log: string };

/** The exercise's GPU runner. */
export interface ShaderExerciseGl {
  /** Compile `source` (a whole vertex shader), run it at each t of `ts` with M and G, and read back. */
  capture(source: string, basis: Mat4, g: Geometry, ts: Float32Array): ExerciseRun;
  dispose(): void;
}

/** Floats captured per t: v_point (vec2) then v_weights (vec4), interleaved. */
const STRIDE = 6;

/** Create the runner on `gl` (the app's context, or any WebGL2 context). */
export function createShaderExercise(gl: WebGL2RenderingContext): ShaderExerciseGl {
  let disposed = false;
  const basis = new Float32Array(16);
  const geometry = new Float32Array(8);

  const compile = (type: number, source: string): { shader: WebGLShader | null; log: string } => {
    const shader = gl.createShader(type);
    if (!shader) return { shader: null, log: 'the GPU could not create a shader (is the context lost?)' };
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return { shader, log: '' };
    const log = (gl.getShaderInfoLog(shader) ?? '').replace(/\0/g, '');
    gl.deleteShader(shader);
    return { shader: null, log: log || 'the shader did not compile (no message from the compiler)' };
  };

  return {
    capture(source, m, g, ts) {
      if (disposed) return { ok: false, stage: 'gpu', log: 'the exercise runner was disposed' };
      if (gl.isContextLost()) return { ok: false, stage: 'gpu', log: 'the WebGL context is lost (reconnecting)' };
      const made: { del(): void }[] = [];
      const previousProgram = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram | null;
      try {
        const vs = compile(gl.VERTEX_SHADER, source);
        if (!vs.shader) return { ok: false, stage: gl.isContextLost() ? 'gpu' : 'compile', log: vs.log };
        made.push({ del: () => gl.deleteShader(vs.shader) });
        const fs = compile(gl.FRAGMENT_SHADER, fragmentSource);
        if (!fs.shader) return { ok: false, stage: 'gpu', log: `the template's fragment shader: ${fs.log}` };
        made.push({ del: () => gl.deleteShader(fs.shader) });
        const program = gl.createProgram();
        if (!program) return { ok: false, stage: 'gpu', log: 'the GPU could not create a program' };
        made.push({ del: () => gl.deleteProgram(program) });
        gl.attachShader(program, vs.shader);
        gl.attachShader(program, fs.shader);
        gl.transformFeedbackVaryings(program, ['v_point', 'v_weights'], gl.INTERLEAVED_ATTRIBS);
        gl.linkProgram(program);
        if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
          const log = (gl.getProgramInfoLog(program) ?? '').replace(/\0/g, '');
          return { ok: false, stage: gl.isContextLost() ? 'gpu' : 'link', log: log || 'the program did not link' };
        }
        const vao = gl.createVertexArray();
        const tBuffer = gl.createBuffer();
        if (!vao || !tBuffer) return { ok: false, stage: 'gpu', log: 'out of GPU objects' };
        made.push({ del: () => gl.deleteVertexArray(vao) }, { del: () => gl.deleteBuffer(tBuffer) });
        gl.useProgram(program);
        // M row-major as the slide writes it; transpose = true makes u_basis that matrix in GLSL.
        for (let i = 0; i < 16; i++) basis[i] = m[i] ?? 0;
        gl.uniformMatrix4fv(gl.getUniformLocation(program, 'u_basis'), true, basis);
        geometry.set([g.p0[0], g.p0[1], g.p1[0], g.p1[1], g.dp0[0], g.dp0[1], g.dp1[0], g.dp1[1]]);
        gl.uniformMatrix4x2fv(gl.getUniformLocation(program, 'u_geometry'), false, geometry);
        gl.bindVertexArray(vao);
        gl.bindBuffer(gl.ARRAY_BUFFER, tBuffer);
        gl.bufferData(gl.ARRAY_BUFFER, ts, gl.STATIC_DRAW);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 1, gl.FLOAT, false, 0, 0);
        gl.bindBuffer(gl.ARRAY_BUFFER, null);
        const out = captureFeedback(gl, ts.length, STRIDE);
        if (!out) return { ok: false, stage: 'gpu', log: 'out of GPU objects' };
        const error = gl.getError();
        if (gl.isContextLost()) return { ok: false, stage: 'gpu', log: 'the WebGL context was lost during the check' };
        if (error !== gl.NO_ERROR) return { ok: false, stage: 'gpu', log: `WebGL error 0x${error.toString(16)}` };
        const points = new Float32Array(ts.length * 2);
        const weights = new Float32Array(ts.length * 4);
        for (let k = 0; k < ts.length; k++) {
          points.set(out.subarray(k * STRIDE, k * STRIDE + 2), k * 2);
          weights.set(out.subarray(k * STRIDE + 2, k * STRIDE + 6), k * 4);
        }
        return { ok: true, points, weights };
      } catch (e) {
        return { ok: false, stage: 'gpu', log: e instanceof Error ? e.message : String(e) };
      } finally {
        // Leave the shared context as the renderers expect it, whatever happened above.
        try {
          gl.disable(gl.RASTERIZER_DISCARD);
          gl.bindVertexArray(null);
          gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
          gl.bindBuffer(gl.ARRAY_BUFFER, null);
          gl.useProgram(previousProgram && gl.isProgram(previousProgram) ? previousProgram : null);
          for (const o of made.reverse()) o.del();
        } catch {
          // a context gone mid-way: nothing left to restore
        }
      }
    },
    dispose() {
      disposed = true;
    },
  };
}
