/**
 * Draws a chain of cubic segments (a whole spline) in one non-instanced draw: gl_VertexID picks
 * the segment and the sample, the segment's G is fetched from a data texture (segmentBuffer.ts)
 * that is uploaded only where segments changed, and every vertex is evaluated by curve.vert with
 * the same `u_basis`. (Measured in SwiftShader: a pass over 100 segments costs ~0.6 µs per
 * vertex whether instanced or not, so the saving is in vertices — curveSamples.ts gives a
 * spline's segments only the samples their on-screen bend needs — and one draw call.) The
 * segments draw their coverage into a mask with MAX blending, then the same strip is drawn again
 * painting the colour through the mask once per pixel (coverageMask.ts), so joins are seamless
 * and never double-blended. Two draws per curve, no per-pixel cost beyond the stroke's area.
 *
 * Each display-list slot (the target, the curve) keeps its own segment texture, so drawing two
 * curves a frame does not re-upload either. Per frame: uniforms, the changed segments, no
 * allocation beyond the upload's views.
 */
import { bezierFromBasis } from '../math/bezier';
import type { Geometry, Mat4 } from '../math/hermite';
import { compositeFragment, createCoverageMask } from './coverageMask';
import fragmentSource from './curve.frag?raw';
import vertexSource from './curve.vert?raw';
import directFragment from './curveDirect.frag?raw';
import { accumulateBend, splineSamples } from './curveSamples';
import { must } from './must';
import { createProgram, type Program } from './program';
import { createSegmentBuffer, type SegmentBuffer } from './segmentBuffer';

export { fragmentSource as curveFragmentSource, vertexSource as curveVertexSource };

/** What one curve draw needs. */
export interface CurveDrawParams {
  /** The segments in order (the display list's shared array; identity means "unchanged"). */
  readonly segments: readonly Geometry[];
  /** Row-major basis matrix, the same for every segment. */
  readonly basis: Mat4;
  /** World → clip as [sx, sy, ox, oy] (see space.ts). */
  readonly worldToClip: Float32Array;
  /** Stroke width in device pixels. */
  readonly widthPx: number;
  /** Straight RGBA, 0..1. */
  readonly color: readonly [number, number, number, number];
  /** Number of dashes along each segment's t; 0 or absent draws a solid stroke. */
  readonly dashes?: number;
}

/** A curve renderer owning its programs and one segment texture per slot. */
export interface CurveRenderer {
  /** Strip segments per curve segment for a one-segment curve (the most). */
  readonly segments: number;
  /** Strip segments per curve segment when a curve has `count` segments. */
  samplesFor(count: number): number;
  /**
   * Draw the curve from slot `slot`'s segment texture (updated first where segments changed)
   * into `target` (default: the canvas; else a framebuffer of the drawing buffer's size, with a
   * stencil, already bound).
   */
  draw(params: CurveDrawParams, slot?: number, target?: WebGLFramebuffer | null): void;
  /** Bytes of segment data the last `draw` uploaded (0 when no segment changed). */
  readonly uploadedBytes: number;
  /**
   * Run the vertex shader with transform feedback and return, per segment and strip vertex,
   * the captured [p.x, p.y, p′.x, p′.y] (world) and gl_Position (clip, 4 floats). Segment i's
   * vertices start at i · 2(samplesFor(n) + 3); within it vertices 2k+2 and 2k+3 are the two
   * sides of t = k / samplesFor(n); the first and last pairs are the round caps. (Captured
   * without the bridging vertices that join the segments' strips when drawing.)
   */
  capture(params: CurveDrawParams): Float32Array;
  dispose(): void;
}

/** Floats per captured vertex: v_point (vec2), v_tangent (vec2), gl_Position (vec4). */
export const CAPTURE_STRIDE = 8;

/**
 * Strip vertices a whole curve may use before segments get fewer samples each (software GL
 * pays per vertex): 32 × the one-segment count. A 1000-segment spline gets 32 per segment.
 */
const VERTEX_BUDGET_FACTOR = 32;
/** Fewest strip segments per curve segment. */
const MIN_SAMPLES = 32;
/** Slots a renderer keeps segment textures for (the display list has MAX_CURVES = 2). */
const MAX_SLOTS = 8;
/** Texture unit of the segment texture (unit 0 is the coverage mask's). */
const GEOMETRY_UNIT = 1;
/** Slot used by `capture`, apart from the drawing slots. */
const CAPTURE_SLOT = MAX_SLOTS;

/** Create a renderer that draws `segments` strip segments per curve segment (fewer for long splines). */
export function createCurveRenderer(gl: WebGL2RenderingContext, segments = 256): CurveRenderer {
  const program: Program = createProgram(gl, vertexSource, fragmentSource, {
    label: 'curve',
    captureVaryings: ['v_point', 'v_tangent', 'gl_Position'],
  });
  // No attributes: an empty vertex array, so no buffer size is validated.
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const mask = createCoverageMask(gl);
  // The paint pass: the same strips (curve.vert) painting the colour through the mask.
  const paint: Program = createProgram(gl, vertexSource, compositeFragment, { label: 'curve paint' });
  const strokeUniforms = (q: Program) => ({
    basis: q.uniform('u_basis'),
    segments: q.uniform('u_segments'),
    bridge: q.uniform('u_bridge'),
    geometry: q.uniform('u_geometry'),
    worldToClip: q.uniform('u_worldToClip'),
    viewport: q.uniform('u_viewportPx'),
    halfWidth: q.uniform('u_halfWidthPx'),
  });
  const u = { ...strokeUniforms(program), dashes: program.uniform('u_dashes') };
  const up = { ...strokeUniforms(paint), mask: paint.uniform('u_mask'), color: paint.uniform('u_color') };
  // One opaque segment (the lecture's curve) needs no mask: one pass straight onto the canvas.
  const direct: Program = createProgram(gl, vertexSource, directFragment, { label: 'curve direct' });
  const ud = {
    ...strokeUniforms(direct),
    dashes: direct.uniform('u_dashes'),
    color: direct.uniform('u_color'),
  };
  const slots: (SegmentBuffer | undefined)[] = [];
  const basis = new Float32Array(16);
  const box = new Int32Array(4);
  // The world box of each slot's curve, cached by segments array and basis identity.
  const boxes = new Float64Array((MAX_SLOTS + 1) * 4);
  // …and its bend (curveSamples.ts: max |x″|, max |y″|, turning), for the samples it needs.
  const bends = new Float64Array((MAX_SLOTS + 1) * 3);
  const bend = new Float64Array(3);
  const boxSegs: (readonly Geometry[] | undefined)[] = [];
  const boxBasis: (Mat4 | undefined)[] = [];
  const ctrl = new Float64Array(8);
  let uploaded = 0;

  const samplesFor = (count: number) =>
    Math.max(
      Math.min(MIN_SAMPLES, segments),
      Math.min(segments, Math.round((VERTEX_BUDGET_FACTOR * segments) / count)),
    );
  const verticesFor = (count: number) => 2 * (samplesFor(count) + 3);
  // The whole curve as one strip: each segment's vertices plus its two repeated ends.
  const stripFor = (count: number, samples: number) => count * (2 * (samples + 3) + 2);

  const slotBuffer = (slot: number): SegmentBuffer => {
    if (!Number.isInteger(slot) || slot < 0 || slot > MAX_SLOTS) throw new Error(`curve slot ${slot} out of range`);
    let b = slots[slot];
    if (!b) {
      b = createSegmentBuffer(gl);
      slots[slot] = b;
    }
    return b;
  };

  /** Set the strip uniforms shared by the coverage and paint programs (the program in use). */
  function strokeUniformsFor(
    loc: ReturnType<typeof strokeUniforms>,
    p: CurveDrawParams,
    samples: number,
    bridge = 1,
  ): void {
    // Row-major in, transpose = true: GLSL sees the slide's matrix (WebGL2 allows transpose).
    gl.uniformMatrix4fv(loc.basis, true, basis);
    gl.uniform1i(loc.segments, samples);
    gl.uniform1i(loc.bridge, bridge);
    gl.uniform1i(loc.geometry, GEOMETRY_UNIT);
    gl.uniform4fv(loc.worldToClip, p.worldToClip);
    gl.uniform2f(loc.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.uniform1f(loc.halfWidth, p.widthPx / 2);
  }

  function bind(p: CurveDrawParams, slot: number, bridge = 1): SegmentBuffer {
    const buffer = slotBuffer(slot);
    // The segment texture on its own unit (the coverage mask uses unit 0).
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    uploaded = buffer.sync(p.segments);
    gl.activeTexture(gl.TEXTURE0);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = p.basis[i] ?? 0;
    strokeUniformsFor(u, p, samplesFor(p.segments.length), bridge);
    gl.uniform1f(u.dashes, p.dashes ?? 0);
    return buffer;
  }

  /** The curve's device-px box (bottom-up), padded by the half-width and the AA fringe, into `box`. */
  function pixelBox(p: CurveDrawParams, slot: number): Int32Array {
    const o = slot * 4;
    if (boxSegs[slot] !== p.segments || boxBasis[slot] !== p.basis) {
      // Every Bézier segment lies in its control points' hull (any basis converts exactly).
      let x0 = Infinity;
      let y0 = Infinity;
      let x1 = -Infinity;
      let y1 = -Infinity;
      bend.fill(0);
      for (const g of p.segments) {
        bezierFromBasis(g, p.basis, ctrl);
        accumulateBend(ctrl, bend);
        for (let k = 0; k < 8; k += 2) {
          const x = ctrl[k] ?? 0;
          const y = ctrl[k + 1] ?? 0;
          x0 = Math.min(x0, x);
          x1 = Math.max(x1, x);
          y0 = Math.min(y0, y);
          y1 = Math.max(y1, y);
        }
      }
      boxes[o] = x0;
      boxes[o + 1] = y0;
      boxes[o + 2] = x1;
      boxes[o + 3] = y1;
      bends.set(bend, slot * 3);
      boxSegs[slot] = p.segments;
      boxBasis[slot] = p.basis;
    }
    // World → device px, bottom-up: ((world · scale + offset) · ½ + ½) · size.
    const W = gl.drawingBufferWidth;
    const H = gl.drawingBufferHeight;
    const m = p.worldToClip;
    const sx = (m[0] ?? 0) * 0.5 * W;
    const ox = ((m[2] ?? 0) * 0.5 + 0.5) * W;
    const sy = (m[1] ?? 0) * 0.5 * H;
    const oy = ((m[3] ?? 0) * 0.5 + 0.5) * H;
    const ax = (boxes[o] ?? 0) * sx + ox;
    const bx = (boxes[o + 2] ?? 0) * sx + ox;
    const ay = (boxes[o + 1] ?? 0) * sy + oy;
    const by = (boxes[o + 3] ?? 0) * sy + oy;
    const pad = p.widthPx / 2 + 3;
    const left = clamp(Math.floor(Math.min(ax, bx) - pad), W);
    const right = clamp(Math.ceil(Math.max(ax, bx) + pad), W);
    const bottom = clamp(Math.floor(Math.min(ay, by) - pad), H);
    const top = clamp(Math.ceil(Math.max(ay, by) + pad), H);
    // A NaN box (no segments, non-finite data) draws nothing rather than everything.
    box[0] = left;
    box[1] = bottom;
    box[2] = Number.isFinite(right - left) ? right - left : 0;
    box[3] = Number.isFinite(top - bottom) ? top - bottom : 0;
    return box;
  }

  /**
   * Samples per segment for drawing: a spline gets what its bend needs at this zoom (pixelBox has
   * measured it; curveSamples.ts), at most samplesFor(n); one segment keeps samplesFor(1).
   */
  function screenSamples(p: CurveDrawParams, slot: number, n: number): number {
    if (n === 1) return samplesFor(1);
    const m = p.worldToClip;
    const pxX = Math.abs((m[0] ?? 0) * 0.5 * gl.drawingBufferWidth);
    const pxY = Math.abs((m[1] ?? 0) * 0.5 * gl.drawingBufferHeight);
    // Half the width plus the fringe: how far the stroke's edge lies from the centre line.
    return splineSamples(bends, pxX, pxY, samplesFor(n), slot * 3, p.widthPx / 2 + 1);
  }

  return {
    segments,
    samplesFor,
    get uploadedBytes() {
      return uploaded;
    },
    draw(p, slot = 0, target = null) {
      const buffer = bind(p, slot);
      const n = buffer.count;
      if (n === 0) return;
      if (n === 1 && p.color[3] >= 1) {
        const samples = samplesFor(1);
        gl.useProgram(direct.program);
        strokeUniformsFor(ud, p, samples);
        gl.uniform1f(ud.dashes, p.dashes ?? 0);
        gl.uniform4f(ud.color, p.color[0], p.color[1], p.color[2], p.color[3]);
        gl.enable(gl.BLEND);
        gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(n, samples));
        gl.bindVertexArray(null);
        return;
      }
      const b = pixelBox(p, slot);
      if ((b[2] ?? 0) <= 0 || (b[3] ?? 0) <= 0) return;
      const samples = screenSamples(p, slot, n);
      gl.uniform1i(u.segments, samples); // the coverage program is in use (bind)
      mask.begin(b);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(n, samples));
      mask.beginPaint(b, target);
      if (mask.strips) {
        gl.useProgram(paint.program);
        strokeUniformsFor(up, p, samples);
        gl.uniform1i(up.mask, 0);
        gl.uniform4f(up.color, p.color[0], p.color[1], p.color[2], p.color[3]);
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(n, samples));
      } else {
        mask.paintBox(p.color);
      }
      mask.endPaint();
      gl.bindVertexArray(null);
    },
    capture(p) {
      const buffer = bind(p, CAPTURE_SLOT, 0);
      const n = buffer.count;
      const perInstance = verticesFor(n);
      const out = new Float32Array(n * perInstance * CAPTURE_STRIDE);
      if (n === 0) return out;
      const tfBuffer = must(gl.createBuffer(), 'could not create a capture buffer');
      const tf = must(gl.createTransformFeedback(), 'could not create transform feedback');
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, tfBuffer);
      gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, out.byteLength, gl.STREAM_READ);
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.beginTransformFeedback(gl.POINTS);
      // Segment by segment, each segment's vertices in order (u_bridge = 0: no repeated ends).
      gl.drawArrays(gl.POINTS, 0, n * perInstance);
      gl.endTransformFeedback();
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      // Read through COPY_READ_BUFFER: a buffer may not be read while bound for feedback.
      gl.bindBuffer(gl.COPY_READ_BUFFER, tfBuffer);
      gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, out);
      gl.bindBuffer(gl.COPY_READ_BUFFER, null);
      gl.deleteTransformFeedback(tf);
      gl.deleteBuffer(tfBuffer);
      gl.bindVertexArray(null);
      return out;
    },
    dispose() {
      program.dispose();
      paint.dispose();
      direct.dispose();
      mask.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      for (const b of slots) b?.dispose();
      slots.length = 0;
    },
  };
}

/** v clamped to 0 … max. */
const clamp = (v: number, max: number): number => Math.max(0, Math.min(max, v));
