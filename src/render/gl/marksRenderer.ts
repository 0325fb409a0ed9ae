/**
 * Handles, arrows and points: one non-instanced draw, MARK_VERTICES vertices per mark (see
 * marks.vert: a narrow cover for an arrow's shaft, another for its head; SwiftShader charges
 * ~40 µs per instance, so 3 000 instanced marks would cost ~100 ms). Up to
 * UNIFORM_MARKS marks travel as a uniform array, as the lecture's few marks always have (a drag
 * frame uploads no buffer bytes); beyond that they come from two data textures (floatTexture.ts),
 * so a spline of any size draws all its marks. The textures split each mark into its ends (two
 * RG32F texels: a, b) and its style (two RGBA32F texels: colour, shape), and only texels that
 * changed since the last frame are uploaded — dragging one knot of a long spline re-sends the ends
 * that moved (8 bytes each), not the marks' colours or thousands of marks. The textures are made
 * for MAX_MARKS at creation (floatTexture.ts) and grow only past it; otherwise nothing is allocated.
 */
import { MARK_FLOATS, MAX_MARKS } from '../../model/display/display';
import { MARK_FIELD as F } from '../../model/display/displayMarks';
import { createFloatTexture } from './floatTexture';
import marksFragment from './marks.frag?raw';
import marksVertex from './marks.vert?raw';
import { must } from './must';
import { createProgram } from './program';
import { WARM_CLIP } from './warmUp';

/** Floats per mark: three vec4s (the display list's layout, sizes in device px here). */
export { MARK_FLOATS, marksFragment, marksVertex };

/** Vertices per mark: three pieces of cover (must match MARK_VERTS in marks.vert). */
export const MARK_VERTICES = 15;
/** Marks drawn from the uniform array (must match UNIFORM_MARKS in marks.vert). */
export const UNIFORM_MARKS = 64;
/** Texture units of the ends and style textures. */
const ENDS_UNIT = 2;
const STYLE_UNIT = 3;

/** A marks renderer owning one program and its data textures. */
export interface MarksRenderer {
  /**
   * Hold the first `count` marks of `data` (MARK_FLOATS floats each) and draw them all, or only
   * the `runCount` runs [first, end) listed in `runs` (a partial redraw: damage.ts). `changed`
   * [from, to): the only marks that may differ from the last draw's `data` (the same array, the
   * same count); the others are not copied again (all are when the count or the array changed).
   * Returns the texture bytes it uploaded (0 when the marks fit the uniform array).
   */
  draw(
    data: Float32Array,
    count: number,
    worldToClip: Float32Array,
    runs?: Int32Array | null,
    runCount?: number,
    changed?: readonly [number, number],
  ): number;
  /**
   * Draw UNIFORM_MARKS + 1 transparent marks from the textures into the bound framebuffer (the
   * caller scissors it to a pixel and sets the marks' blending), so software GL has set up the
   * texture path before a long spline's first frame needs it (curveRenderer.ts `warm`).
   */
  warm(): void;
  dispose(): void;
}

/** Create the marks renderer. */
export function createMarksRenderer(gl: WebGL2RenderingContext): MarksRenderer {
  const program = createProgram(gl, marksVertex, marksFragment, { label: 'marks' });
  // No attributes: an empty vertex array, so no buffer size is validated.
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const ends = createFloatTexture(gl, 2, 2, MAX_MARKS);
  const style = createFloatTexture(gl, 4, 2, MAX_MARKS);
  const u = {
    marks: program.uniform('u_marks'),
    fromTexture: program.uniform('u_fromTexture'),
    ends: program.uniform('u_ends'),
    style: program.uniform('u_style'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
  };
  // The data array and count the textures' mirrors hold (null: none, e.g. after a uniform draw).
  let held: Float32Array | null = null;
  let heldCount = 0;

  /** Copy marks [from, to) of the first n of `data` into the textures' mirrors and upload what changed. */
  const sync = (data: Float32Array, n: number, from: number, to: number): number => {
    // Grown textures come back empty (NaN mirrors), so every texel below is sent again.
    const grew = ends.reserve(n);
    if (style.reserve(n) || grew) {
      from = 0;
      to = n;
    }
    for (let m = Math.max(0, from); m < Math.min(n, to); m++) {
      const o = m * MARK_FLOATS;
      const d = (k: number) => data[o + k] ?? 0;
      ends.set(2 * m, d(F.ax), d(F.ay));
      ends.set(2 * m + 1, d(F.bx), d(F.by));
      style.set(2 * m, d(F.r), d(F.g), d(F.b), d(F.alpha));
      style.set(2 * m + 1, d(F.radius), d(F.head), d(F.ring), d(F.inset));
    }
    gl.activeTexture(gl.TEXTURE0 + ENDS_UNIT);
    let bytes = ends.flush();
    gl.activeTexture(gl.TEXTURE0 + STYLE_UNIT);
    bytes += style.flush();
    gl.activeTexture(gl.TEXTURE0);
    return bytes;
  };

  const api: MarksRenderer = {
    draw(data, count, worldToClip, runs = null, runCount = 0, changed) {
      let uploaded = 0;
      const n = Math.min(count, Math.floor(data.length / MARK_FLOATS));
      if (n < count) throw new Error(`marks: ${count} marks, but the data holds ${n}`);
      if (n <= 0) return uploaded;
      gl.useProgram(program.program);
      const fromTexture = n > UNIFORM_MARKS;
      gl.uniform1i(u.fromTexture, fromTexture ? 1 : 0);
      // Always on their own units, so the samplers never read the coverage mask's unit 0.
      gl.uniform1i(u.ends, ENDS_UNIT);
      gl.uniform1i(u.style, STYLE_UNIT);
      if (fromTexture) {
        const same = held === data && heldCount === n && changed;
        uploaded = sync(data, n, same ? changed[0] : 0, same ? changed[1] : n);
        held = data;
        heldCount = n;
      } else {
        gl.uniform4fv(u.marks, data, 0, n * MARK_FLOATS);
        held = null;
      }
      gl.bindVertexArray(vao);
      gl.uniform4fv(u.worldToClip, worldToClip);
      gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
      if (!runs) gl.drawArrays(gl.TRIANGLES, 0, MARK_VERTICES * n);
      else
        for (let r = 0; r < runCount; r++) {
          const first = Math.max(0, Math.min(n, runs[2 * r] ?? 0));
          const end = Math.max(first, Math.min(n, runs[2 * r + 1] ?? 0));
          if (end > first) gl.drawArrays(gl.TRIANGLES, MARK_VERTICES * first, MARK_VERTICES * (end - first));
        }
      gl.bindVertexArray(null);
      return uploaded;
    },
    warm() {
      // Discs of radius 1 device px at world = clip (−1, −1), the bottom-left pixel; alpha 0.
      const n = UNIFORM_MARKS + 1;
      const data = new Float32Array(n * MARK_FLOATS);
      for (let m = 0; m < n; m++) {
        const o = m * MARK_FLOATS;
        data[o + F.ax] = -1;
        data[o + F.ay] = -1;
        data[o + F.bx] = -1;
        data[o + F.by] = -1;
        data[o + F.radius] = 1;
      }
      api.draw(data, n, WARM_CLIP);
    },
    dispose() {
      program.dispose();
      ends.dispose();
      style.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
  return api;
}
