/**
 * The curvature comb on the GPU (docs/derivatives.md, "Overlays"): one non-instanced draw of
 * TRIANGLES whose every vertex comb.vert evaluates from gl_VertexID, the curve's segment data (a
 * segment texture of its own, segmentBuffer.ts: uploaded only where segments changed) and the
 * same basis matrix as the curve. No vertex buffer, no per-frame vertex upload: per frame only
 * uniforms and the changed segments. Every segment has its 128 teeth however long the spline, so
 * the comb is drawn into a coverage layer of its own (coverageMask.ts) kept between frames and
 * painted through it: a frame where the comb did not change runs no comb vertex, and a drag
 * redraws the layer only round the segments that changed — the runs of segments whose comb
 * reaches there (gl_VertexID starts at drawArrays' `first`, so a run is one range of ids;
 * combBoxes.ts). `bindCapture` is the seam the transform-feedback parity test uses
 * (combCapture.ts).
 *
 * Allocation convention: the program, the vertex array, the segment texture, the layer and the run list are
 * made once (the runs grow with the most segments seen); `draw` allocates nothing.
 */
import type { DisplayComb } from '../../model/display/overlays';
import combFragment from './comb.frag?raw';
import combVertex from './comb.vert?raw';
import { createCombBoxes } from './combBoxes';
import { createCoverageMask } from './coverageMask';
import { addBox, clearRect, createRect, type DamageRect, isEmpty, runsWhere, scissorBox } from './damage';
import { must } from './must';
import { createProgram, type Program } from './program';
import { createSegmentBuffer } from './segmentBuffer';

export { combFragment, combVertex };

/** Texture unit of the comb's segment texture (0: coverage mask, 1: curve, 2 and 3: marks). */
const GEOMETRY_UNIT = 4;

/** Vertices of a comb of `segments` segments with `samples` intervals each (6 per piece). */
export const combVertices = (segments: number, samples: number): number => segments * 6 * (2 * samples + 1);

/** Device px a piece reaches past its ends and sides beyond its half-width: comb.vert's AA_PAD_PX, plus float32's slack. */
const PIECE_PAD_PX = 2;
/** Runs of segments at most this many apart are drawn as one (damage.ts runsWhere). */
const RUN_GAP = 4;

/** The comb renderer. */
export interface CombRenderer {
  /**
   * Draw `comb` (on or not: the caller asks) into the bound framebuffer, only the segments that
   * reach into `clip` (device px, bottom-up; null: the canvas); returns the segment bytes uploaded.
   */
  draw(comb: DisplayComb, worldToClip: Float32Array, dpr: number, clip?: DamageRect | null): number;
  /**
   * Grow `damage` by the old and new places of the comb's segments that changed since the last
   * call; false when the comb must be drawn whole (its segment count or basis changed).
   */
  damage(comb: DisplayComb, worldToClip: Float32Array, dpr: number, damage: DamageRect): boolean;
  /** Vertices the last `draw` ran (the culled comb's cost). */
  readonly drawnVertices: number;
  /**
   * Bind the comb program with `comb`'s uniforms and segments, as `draw` would, and return its
   * vertex count: what combCapture.ts runs under transform feedback.
   */
  bindCapture(comb: DisplayComb, worldToClip: Float32Array, dpr: number): number;
  dispose(): void;
}

/** Create the comb renderer (its program captures v_base, v_tip and gl_Position for the parity test). */
export function createCombRenderer(gl: WebGL2RenderingContext): CombRenderer {
  const program: Program = createProgram(gl, combVertex, combFragment, {
    label: 'comb',
    captureVaryings: ['v_base', 'v_tip', 'gl_Position'],
  });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const buffer = createSegmentBuffer(gl);
  const basis = new Float32Array(16);
  const boxes = createCombBoxes();
  // The comb's own layer: its coverage (R8, the drawing buffer's size), kept between frames, so
  // a frame where the comb did not change (Play) paints it through the layer without running a
  // vertex; a drag redraws the layer only round the segments that changed (`pending`).
  const layer = createCoverageMask(gl);
  let layerValid = false;
  const pending = createRect();
  const layerSeen = new Float64Array(12).fill(Number.NaN);
  const box = new Int32Array(4);
  const canvas = createRect();
  let runs = new Int32Array(0);
  let drawnVertices = 0;
  const u = {
    basis: program.uniform('u_basis'),
    samples: program.uniform('u_samples'),
    geometry: program.uniform('u_geometry'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    scale: program.uniform('u_scale'),
    maxTooth: program.uniform('u_maxTooth'),
    toothHalf: program.uniform('u_toothHalfPx'),
    outlineHalf: program.uniform('u_outlineHalfPx'),
    color: program.uniform('u_color'),
  };

  function bind(c: DisplayComb, worldToClip: Float32Array, dpr: number): number {
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    const uploaded = buffer.sync(c.segments);
    gl.activeTexture(gl.TEXTURE0);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = c.basis[i] ?? 0;
    // Row-major in, transpose = true: GLSL sees the slide's matrix (as the curve renderer).
    gl.uniformMatrix4fv(u.basis, true, basis);
    gl.uniform1i(u.samples, c.samples);
    gl.uniform1i(u.geometry, GEOMETRY_UNIT);
    gl.uniform4fv(u.worldToClip, worldToClip);
    gl.uniform2f(u.viewport, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.uniform1f(u.scale, c.scale);
    gl.uniform1f(u.maxTooth, c.maxTooth);
    gl.uniform1f(u.toothHalf, (c.toothWidthCss * dpr) / 2);
    gl.uniform1f(u.outlineHalf, (c.outlineWidthCss * dpr) / 2);
    gl.uniform4f(u.color, c.color[0], c.color[1], c.color[2], c.color[3]);
    return uploaded;
  }

  /** How far a segment's comb reaches past its curve's box, device px: the longest tooth, then the pieces' half-width and caps. */
  const reachPx = (c: DisplayComb, m: Float32Array, dpr: number): number =>
    c.maxTooth * Math.abs((m[0] ?? 0) * 0.5 * gl.drawingBufferWidth) +
    (Math.max(c.toothWidthCss, c.outlineWidthCss) * dpr) / 2 +
    PIECE_PAD_PX;

  // The clip and view of the `draw` under way, for `hit` (no closure made per frame).
  let hitClip: DamageRect = canvas;
  let hitM: Float32Array = new Float32Array(4);
  let hitReach = 0;
  const hit = (i: number): boolean =>
    boxes.hits(i, hitClip, hitM, gl.drawingBufferWidth, gl.drawingBufferHeight, hitReach);

  return {
    get drawnVertices() {
      return drawnVertices;
    },
    draw(c, worldToClip, dpr, clip = null) {
      const uploaded = bind(c, worldToClip, dpr);
      const W = gl.drawingBufferWidth;
      const H = gl.drawingBufferHeight;
      const n = buffer.count;
      hitReach = reachPx(c, worldToClip, dpr);
      if (!boxes.sync(c.segments, c.basis, pending, worldToClip, W, H, hitReach)) layerValid = false;
      // Anything but the segments that changes the comb's pixels redraws the whole layer.
      let k = 0;
      const put = (v: number) => {
        if (layerSeen[k] !== v) layerValid = false;
        layerSeen[k++] = v;
      };
      put(c.samples);
      put(c.scale);
      put(c.maxTooth);
      put(c.toothWidthCss);
      put(c.outlineWidthCss);
      put(dpr);
      put(W);
      put(H);
      for (let i = 0; i < 4; i++) put(worldToClip[i] ?? 0);
      canvas[0] = 0;
      canvas[1] = 0;
      canvas[2] = W;
      canvas[3] = H;
      if (!layerValid) {
        clearRect(pending);
        addBox(pending, 0, 0, W, H);
      }
      hitM = worldToClip;
      drawnVertices = 0;
      if (!isEmpty(pending) && scissorBox(pending, 0, W, H, box) > 0) {
        // Coverage into the layer (white: the pieces' alpha lands in its one channel, MAX-blended
        // so a joint is not darker), only the runs of segments reaching the redrawn box.
        layer.begin(box);
        gl.useProgram(program.program);
        gl.bindVertexArray(vao);
        gl.uniform4f(u.color, 1, 1, 1, 1);
        hitClip = pending;
        if (runs.length < 2 * n) runs = new Int32Array(2 * n);
        const count = runsWhere(n, hit, runs, RUN_GAP);
        const perSegment = combVertices(1, c.samples);
        for (let r = 0; r < count; r++) {
          const first = runs[2 * r] ?? 0;
          const end = runs[2 * r + 1] ?? 0;
          gl.drawArrays(gl.TRIANGLES, first * perSegment, (end - first) * perSegment);
          drawnVertices += (end - first) * perSegment;
        }
      }
      clearRect(pending);
      layerValid = true;
      // Paint the comb's colour through the layer over what this frame redraws.
      scissorBox(clip ?? canvas, 0, W, H, box);
      layer.beginPaint(box, null);
      layer.paintBox(c.color);
      layer.endPaint();
      // A partial frame goes on scissored to its box (endPaint turned the scissor off).
      if (clip) {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(box[0] ?? 0, box[1] ?? 0, box[2] ?? 0, box[3] ?? 0);
      }
      gl.bindVertexArray(null);
      return uploaded;
    },
    damage(c, worldToClip, dpr, rect) {
      const W = gl.drawingBufferWidth;
      const H = gl.drawingBufferHeight;
      const kept = boxes.sync(c.segments, c.basis, pending, worldToClip, W, H, reachPx(c, worldToClip, dpr));
      if (!kept) layerValid = false;
      // The layer's region to redraw is the frame's damage too.
      if (!isEmpty(pending)) addBox(rect, pending[0] ?? 0, pending[1] ?? 0, pending[2] ?? 0, pending[3] ?? 0);
      return kept;
    },
    bindCapture(c, worldToClip, dpr) {
      bind(c, worldToClip, dpr);
      return combVertices(buffer.count, c.samples);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      buffer.dispose();
      layer.dispose();
    },
  };
}
