/**
 * The equal-t and equal-distance dots (docs/derivatives.md): one non-instanced draw of six
 * vertices per dot (dots.vert), each evaluating the curve at its parameter value from the curve's
 * own segment texture (the curve renderer's slot, curveRenderer.ts) and the same basis matrix.
 * The 2N parameter values are the only dot data the GPU gets: one uniform array (`u_params`, 32
 * vec4s), written again only when the values change — they are memoised per curve and N
 * (model/derivatives/dots.ts), so identity says when — and never per frame otherwise; no vertex
 * buffer at all.
 *
 * Allocation convention: the uniform mirror is made once; `draw` and `changed` allocate nothing.
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import type { View } from '../../math/space';
import type { DotParameters } from '../../model/derivatives/dots';
import { DOTS_MAX } from '../../model/derivatives/dotsOptions';
import type { DisplayList, Rgba } from '../../model/display/display';
import fragmentSource from './dots.frag?raw';
import vertexSource from './dots.vert?raw';
import { must } from './must';
import { createProgram } from './program';
import { WARM_CLIP, WARM_SEGMENTS } from './warmUp';

export { fragmentSource as dotsFragmentSource, vertexSource as dotsVertexSource };

const TRANSPARENT: Rgba = Object.freeze([0, 0, 0, 0] as const);

/** Texture unit the segment texture is read from (the curve renderer's GEOMETRY_UNIT). */
const GEOMETRY_UNIT = 1;
/** Floats compared frame to frame besides the identities: sizes (3) and two colours (8). */
const STYLE_FLOATS = 11;

/** The dots' program and the uniform array it holds. */
export interface DotsRenderer {
  /**
   * Would drawing `list`'s dots change the canvas since the last call (other values, another
   * curve or basis, other sizes or colours, dots that came or went)? Remembers this call's; the
   * GL renderer then draws the frame whole (a partial redraw does not know where the dots were).
   */
  changed(list: DisplayList): boolean;
  /**
   * Draw `list`'s dots (none when it has none) over the curve whose segments are in `geometry`.
   * Returns the bytes of parameter values written to the uniform array (0 when they are the last draw's).
   */
  draw(list: DisplayList, view: View, worldToClip: Float32Array, geometry: WebGLTexture | null): number;
  /** Might `draw` draw any dot of `list` (false: it surely draws none)? */
  draws(list: DisplayList): boolean;
  /**
   * Bind the program with `list`'s dots for a pass under transform feedback (dots.vert's v_point
   * is captured, one per vertex; six vertices a dot) and return its vertex count (tests).
   */
  bindPoints(list: DisplayList, view: View, worldToClip: Float32Array, geometry: WebGLTexture | null): number;
  /**
   * Draw two transparent dots at device px (0, 0) of the bound framebuffer (world = clip) on the
   * curve in `geometry` (WARM_SEGMENTS), so software GL builds the dots' pipeline before a frame
   * needs it (renderer.ts `warm`); the next draw uploads its parameters again.
   */
  warm(geometry: WebGLTexture): void;
  dispose(): void;
}

/** Create the dots renderer. */
export function createDotsRenderer(gl: WebGL2RenderingContext): DotsRenderer {
  const program = createProgram(gl, vertexSource, fragmentSource, { label: 'dots', captureVaryings: ['v_point'] });
  // No attributes: an empty vertex array, so no buffer size is validated.
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    params: program.uniform('u_params'),
    count: program.uniform('u_count'),
    segmentCount: program.uniform('u_segmentCount'),
    basis: program.uniform('u_basis'),
    geometry: program.uniform('u_geometry'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    colorT: program.uniform('u_colorT'),
    colorS: program.uniform('u_colorS'),
    size: program.uniform('u_sizePx'),
  };
  const values = new Float32Array(2 * DOTS_MAX);
  const basis = new Float32Array(16);
  // What the uniform array holds (null: nothing yet).
  let held: DotParameters | null = null;
  // What the last `changed` saw.
  let seenParams: DotParameters | null = null;
  let seenSegments: unknown = null;
  let seenBasis: unknown = null;
  const seenStyle = new Float64Array(STYLE_FLOATS).fill(Number.NaN);

  /** Use the program with `list`'s dots; returns the dots per set (0: nothing to draw) and the bytes written. */
  const bind = (list: DisplayList, view: View, worldToClip: Float32Array, geometry: WebGLTexture | null) => {
    const d = list.dots;
    const c = list.curves[d.curve];
    const p = d.params;
    if (!p || !c || !geometry || c.segments.length === 0 || d.curve >= list.curveCount) return [0, 0] as const;
    gl.useProgram(program.program);
    let bytes = 0;
    if (held !== p) {
      values.fill(0);
      for (let k = 0; k < p.count; k++) {
        values[k] = p.equalT[k] ?? 0;
        values[DOTS_MAX + k] = p.equalS[k] ?? 0;
      }
      gl.uniform4fv(u.params, values);
      gl.uniform1i(u.count, p.count);
      held = p;
      bytes = values.byteLength;
    }
    curveUniforms(c.basis, c.segments.length, geometry, worldToClip, d.colorT, d.colorS);
    gl.uniform3f(u.size, d.radiusT * view.dpr, d.radiusS * view.dpr, d.ring * view.dpr);
    gl.bindVertexArray(vao);
    return [p.count, bytes] as const;
  };

  /** The curve the dots lie on (its basis, segment count and texture), the view and the two colours. */
  function curveUniforms(
    m: ArrayLike<number>,
    segmentCount: number,
    geometry: WebGLTexture,
    worldToClip: Float32Array,
    colorT: Rgba,
    colorS: Rgba,
  ): void {
    for (let i = 0; i < 16; i++) basis[i] = m[i] ?? 0;
    // Row-major in, transpose = true: GLSL sees the slide's matrix (as curve.vert).
    gl.uniformMatrix4fv(u.basis, true, basis);
    gl.uniform1i(u.segmentCount, segmentCount);
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, geometry);
    gl.activeTexture(gl.TEXTURE0);
    gl.uniform1i(u.geometry, GEOMETRY_UNIT);
    gl.uniform4fv(u.worldToClip, worldToClip);
    gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.uniform4f(u.colorT, colorT[0], colorT[1], colorT[2], colorT[3]);
    gl.uniform4f(u.colorS, colorS[0], colorS[1], colorS[2], colorS[3]);
  }

  return {
    changed(list) {
      const d = list.dots;
      const c = d.params ? list.curves[d.curve] : undefined;
      let same = seenParams === d.params && seenSegments === (c?.segments ?? null) && seenBasis === (c?.basis ?? null);
      seenParams = d.params;
      seenSegments = c?.segments ?? null;
      seenBasis = c?.basis ?? null;
      let k = 0;
      const put = (v: number) => {
        if (seenStyle[k] !== v) same = false;
        seenStyle[k++] = v;
      };
      // (while there are no dots writeDots leaves the style as it was: no change is seen)
      put(d.radiusT);
      put(d.radiusS);
      put(d.ring);
      for (let i = 0; i < 4; i++) put(d.colorT[i] ?? 0);
      for (let i = 0; i < 4; i++) put(d.colorS[i] ?? 0);
      return !same;
    },
    draw(list, view, worldToClip, geometry) {
      const [count, bytes] = bind(list, view, worldToClip, geometry);
      if (count === 0) return bytes;
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.drawArrays(gl.TRIANGLES, 0, 6 * 2 * count);
      gl.bindVertexArray(null);
      return bytes;
    },
    draws(list) {
      const d = list.dots;
      const c = list.curves[d.curve];
      return !!d.params && d.params.count > 0 && !!c && c.segments.length > 0 && d.curve < list.curveCount;
    },
    bindPoints(list, view, worldToClip, geometry) {
      const [count] = bind(list, view, worldToClip, geometry);
      return 6 * 2 * count;
    },
    warm(geometry) {
      gl.useProgram(program.program);
      values.fill(0);
      gl.uniform4fv(u.params, values);
      gl.uniform1i(u.count, 1);
      held = null;
      curveUniforms(HERMITE_MATRIX, WARM_SEGMENTS.length, geometry, WARM_CLIP, TRANSPARENT, TRANSPARENT);
      gl.uniform3f(u.size, 1, 1, 0);
      gl.bindVertexArray(vao);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.drawArrays(gl.TRIANGLES, 0, 6 * 2);
      gl.bindVertexArray(null);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      held = null;
    },
  };
}
