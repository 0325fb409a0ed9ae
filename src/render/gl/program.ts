/** Compile and link GLSL ES 3.00 programs, reporting errors with source line numbers. */
import { must } from './must';

/** A linked program and its active uniform locations. */
export interface Program {
  readonly program: WebGLProgram;
  /** Location of a uniform; throws if the shader has no such active uniform. */
  uniform(name: string): WebGLUniformLocation;
  dispose(): void;
}

/** Prefix every source line with its number (`#version 300 es` is line 1), for error messages. */
export function numberLines(source: string): string {
  return source
    .split('\n')
    .map((line, i) => `${String(i + 1).padStart(3, ' ')}| ${line}`)
    .join('\n');
}

/**
 * Pick the offending lines out of a driver log such as "ERROR: 0:12: 'x' : undeclared", and show
 * each with its source line, so a broken shader explains itself.
 */
export function explainShaderLog(source: string, log: string): string {
  const lines = source.split('\n');
  const out: string[] = [];
  for (const entry of log.split('\n')) {
    const m = /(?:ERROR|WARNING):\s*\d+:(\d+):/.exec(entry);
    out.push(entry);
    const n = m ? Number(m[1]) : 0;
    if (n > 0 && n <= lines.length) out.push(`  ${n} | ${lines[n - 1]}`);
  }
  return out.join('\n');
}

function compile(gl: WebGL2RenderingContext, type: number, source: string, label: string): WebGLShader {
  const shader = must(gl.createShader(type), `could not create ${label} shader`);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = (gl.getShaderInfoLog(shader) ?? '').replace(/\0/g, ''); // ANGLE ends its log with NUL
    gl.deleteShader(shader);
    throw new Error(`${label} shader failed to compile:\n${explainShaderLog(source, log)}`);
  }
  return shader;
}

/** Options for `createProgram`. */
export interface ProgramOptions {
  /** Vertex outputs to capture with transform feedback (interleaved); set before linking. */
  readonly captureVaryings?: readonly string[];
  /** Name used in error messages. */
  readonly label?: string;
}

/** Compile, link and introspect a program. */
export function createProgram(
  gl: WebGL2RenderingContext,
  vertexSource: string,
  fragmentSource: string,
  options: ProgramOptions = {},
): Program {
  const label = options.label ?? 'program';
  const vs = compile(gl, gl.VERTEX_SHADER, vertexSource, `${label} vertex`);
  const fs = compile(gl, gl.FRAGMENT_SHADER, fragmentSource, `${label} fragment`);
  let program: WebGLProgram | null = must(gl.createProgram(), `could not create ${label}`);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  if (options.captureVaryings) {
    gl.transformFeedbackVaryings(program, [...options.captureVaryings], gl.INTERLEAVED_ATTRIBS);
  }
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
    const log = (gl.getProgramInfoLog(program) ?? '').replace(/\0/g, '');
    gl.deleteProgram(program);
    throw new Error(`${label} failed to link:\n${log}`);
  }
  const locations = new Map<string, WebGLUniformLocation>();
  const count = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
  for (let i = 0; i < count; i++) {
    const info = gl.getActiveUniform(program, i);
    if (!info) continue;
    const name = info.name.replace(/\[0\]$/, '');
    const loc = gl.getUniformLocation(program, info.name);
    if (loc) locations.set(name, loc);
  }
  const linked = program;
  return {
    program: linked,
    uniform(name) {
      return must(locations.get(name), `${label} has no active uniform ${name}`);
    },
    dispose() {
      if (program) gl.deleteProgram(program);
      program = null;
    },
  };
}
