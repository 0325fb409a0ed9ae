/**
 * The curvature comb on the GPU (docs/derivatives.md, "Overlays"): one instanced draw of indexed
 * TRIANGLES per run of segments (instance = segment, a static index buffer of one segment's
 * pieces: a tooth a quad of four vertices, an outline piece one triangle of three holding its
 * rectangle) whose every vertex comb.vert evaluates from its ids, the curve's segment data (a
 * segment texture of its own, segmentBuffer.ts: uploaded only where segments changed) and the
 * same basis matrix as the curve. No vertex buffer, no per-frame vertex upload: per frame only
 * uniforms and the changed segments. Every segment has its 128 teeth however long the spline, so
 * the comb is drawn into coverage layers of its own (combLayers.ts) kept between frames and
 * painted through them: a frame where the comb did not change runs no comb vertex, and a drag
 * draws only the few segments it changes (the hot set) over a copy of the layer that holds all
 * the others — not every comb reaching into their places, which in a dense comb is 30-odd
 * segments for a 4-segment change. A run of segments is a range of instances (u_firstSegment
 * says where it starts); which segments reach where is combBoxes.ts. The layer's paint also
 * paints a curve's deferred paint under the comb (combLayers.ts). `bindCapture` is the seam the transform-feedback parity test uses
 * (combCapture.ts).
 *
 * Allocation convention: the program, the vertex array, the index buffer (again for another
 * sample count), the segment texture, the layers and the per-segment arrays are made once (the
 * arrays grow with the most segments seen); `draw` allocates nothing.
 */
import { type Geometry, HERMITE_MATRIX } from '../../math/hermite';
import { createCombHotSet } from '../../model/display/combHotSet';
import type { DisplayComb } from '../../model/display/overlays';
import combFragment from './comb.frag?raw';
import combVertex from './comb.vert?raw';
import { createCombBoxes } from './combBoxes';
import { type CombLayer, createCombLayers } from './combLayers';
import type { DeferredPaint } from './coverageMask';
import {
  addBox,
  clearRect,
  createRect,
  type DamageRect,
  intersectInto,
  isEmpty,
  runsWhere,
  scissorBox,
} from './damage';
import { must } from './must';
import { createProgram, type Program } from './program';
import { createSegmentBuffer, type SegmentBuffer } from './segmentBuffer';
import { WARM_CLIP, WARM_SEGMENTS } from './warmUp';

export { combFragment, combVertex };

/** Texture unit of the comb's segment texture (0: coverage mask, 1: curve, 2 and 3: marks). */
const GEOMETRY_UNIT = 4;

/** Vertices of a tooth (comb.vert's TOOTH_IDS: its quad's four corners). */
export const COMB_TOOTH_VERTICES = 4;
/** Vertices of an outline piece (comb.vert's LINK_IDS: one triangle holding its rectangle). */
export const COMB_LINK_VERTICES = 3;

/**
 * Vertices comb.vert runs for a comb of `segments` segments with `samples` intervals each: a
 * tooth's four (its quad's corners; the draw's index buffer names each twice or once) for each
 * of the samples + 1 teeth, an outline piece's three for each of the samples pieces.
 */
export const combVertices = (segments: number, samples: number): number =>
  segments * (COMB_TOOTH_VERTICES * (samples + 1) + COMB_LINK_VERTICES * samples);

/** Indices of one segment: two triangles a tooth (corners 0 1 2 and 2 1 3), one an outline piece (comb.vert). */
export const combIndices = (samples: number): number => 6 * (samples + 1) + 3 * samples;

/**
 * The comb sample a vertex of a segment sits on (`v` in 0 … combVertices(1, samples) − 1),
 * for the capture's readers (combCapture.ts): a tooth's every corner on its sample, an outline
 * piece's corners 0 and 1 on its first sample, corner 2 on the next.
 */
export function combVertexSample(v: number, samples: number): number {
  const teeth = COMB_TOOTH_VERTICES * (samples + 1);
  if (v < teeth) return Math.floor(v / COMB_TOOTH_VERTICES);
  const j = Math.floor((v - teeth) / COMB_LINK_VERTICES);
  return j + (v - teeth - COMB_LINK_VERTICES * j === 2 ? 1 : 0);
}

/** comb.vert's AA_PAD_PX: device px a piece's quad reaches past its half-width. */
const AA_PAD_PX = 0.5;
/** Float32's slack (the GPU's teeth against the CPU's), device px. */
const PIECE_PAD_PX = 1;
/** Runs of segments at most this many apart are drawn as one (damage.ts runsWhere). */
const RUN_GAP = 4;

/** Every segment. */
const ALL = (): boolean => true;

/** The comb renderer. */
export interface CombRenderer {
  /**
   * Draw `comb` (on or not: the caller asks) into the bound framebuffer, only the segments that
   * reach into `clip` (device px, bottom-up; null: the canvas); returns the segment bytes uploaded.
   * A curve's paint deferred to this one (`under`, pending) is painted in the comb's paint pass,
   * under the comb (combLayers.ts), always — whether or not the comb reaches into `clip`.
   */
  draw(
    comb: DisplayComb,
    worldToClip: Float32Array,
    dpr: number,
    clip?: DamageRect | null,
    under?: DeferredPaint | null,
  ): number;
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
  /**
   * Draw a transparent comb of WARM_SEGMENTS through a 1 px layer of its own onto `target`, so
   * software GL builds the comb's pipelines before a frame needs them (renderer.ts `warm`); the
   * comb's own layers and segments are not touched.
   */
  warm(target: WebGLFramebuffer): void;
  dispose(): void;
}

/** The warm-up's comb (`warm`): a few teeth on WARM_SEGMENTS, transparent. */
const WARM_COMB: DisplayComb = {
  on: true,
  segments: WARM_SEGMENTS,
  basis: HERMITE_MATRIX,
  samples: 2,
  scale: 0.01,
  maxTooth: 0.01,
  color: [0, 0, 0, 0],
  toothWidthCss: 1,
  outlineWidthCss: 1,
};

/** Create the comb renderer (its program captures v_base, v_tip and gl_Position for the parity test). */
export function createCombRenderer(gl: WebGL2RenderingContext): CombRenderer {
  const program: Program = createProgram(gl, combVertex, combFragment, {
    label: 'comb',
    captureVaryings: ['v_base', 'v_tip', 'gl_Position'],
  });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  // One segment's quads as indexed triangles, in the vertex array (ELEMENT_ARRAY_BUFFER is
  // vertex array state); made for the sample count in use.
  let indices: WebGLBuffer | null = must(gl.createBuffer(), 'could not create a buffer');
  let indexSamples = -1;
  const buffer = createSegmentBuffer(gl);
  const basis = new Float32Array(16);
  const boxes = createCombBoxes();
  // The comb's own layer: its coverage (R8, the drawing buffer's size), kept between frames, so
  // a frame where the comb did not change (Play) paints it through the layer without running a
  // vertex; a drag redraws the layer only round the segments that changed (`pending`).
  const layers = createCombLayers(gl);
  let layerValid = false;
  const pending = createRect();
  const layerSeen = new Float64Array(12).fill(Number.NaN);
  const box = new Int32Array(4);
  const canvas = createRect();
  // Where the comb reaches (every segment's box, device px), for the segments `extentFor`, and
  // the part of it a frame paints.
  const extent = createRect();
  let extentFor: readonly Geometry[] | null = null;
  const paintRect = createRect();
  const paintBox = new Int32Array(4);
  // Per segment: changed since the layers were last brought up to date (combBoxes.ts sets it),
  // and hot (drawn in the `all` layer only, not in `rest`: combLayers.ts, model/display/combHotSet.ts).
  const hotSet = createCombHotSet();
  // The region a frame redraws in a layer: `pending` grown by the segments leaving the hot set.
  const region = createRect();
  let runs = new Int32Array(0);
  let drawnVertices = 0;
  const u = {
    basis: program.uniform('u_basis'),
    samples: program.uniform('u_samples'),
    first: program.uniform('u_firstSegment'),
    geometry: program.uniform('u_geometry'),
    worldToClip: program.uniform('u_worldToClip'),
    viewport: program.uniform('u_viewportPx'),
    scale: program.uniform('u_scale'),
    maxTooth: program.uniform('u_maxTooth'),
    toothHalf: program.uniform('u_toothHalfPx'),
    outlineHalf: program.uniform('u_outlineHalfPx'),
    color: program.uniform('u_color'),
  };

  function bind(c: DisplayComb, worldToClip: Float32Array, dpr: number, from: SegmentBuffer = buffer): number {
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    const uploaded = from.sync(c.segments);
    gl.activeTexture(gl.TEXTURE0);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = c.basis[i] ?? 0;
    // Row-major in, transpose = true: GLSL sees the slide's matrix (as the curve renderer).
    gl.uniformMatrix4fv(u.basis, true, basis);
    gl.uniform1i(u.samples, c.samples);
    gl.uniform1i(u.first, 0);
    if (indexSamples !== c.samples) {
      const S = c.samples;
      const ids = new Uint16Array(combIndices(S));
      let o = 0;
      for (let q = 0; q <= S; q++) {
        const v = COMB_TOOTH_VERTICES * q;
        ids.set([v, v + 1, v + 2, v + 2, v + 1, v + 3], o);
        o += 6;
      }
      for (let j = 0; j < S; j++) {
        const v = COMB_TOOTH_VERTICES * (S + 1) + COMB_LINK_VERTICES * j;
        ids.set([v, v + 1, v + 2], o);
        o += 3;
      }
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, ids, gl.STATIC_DRAW);
      indexSamples = c.samples;
    }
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

  /**
   * How far a segment's comb reaches past its teeth's box (combBoxes.ts), device px: a piece's
   * quad reaches half-width + AA pad across and past its ends (comb.vert), so a corner of it up
   * to √2 times that along an axis.
   */
  const reachPx = (c: DisplayComb, _m: Float32Array, dpr: number): number =>
    Math.SQRT2 * ((Math.max(c.toothWidthCss, c.outlineWidthCss) * dpr) / 2 + AA_PAD_PX) + PIECE_PAD_PX;

  // The clip and view of the `draw` under way, for the run predicates (no closure made per frame).
  let hitClip: DamageRect = canvas;
  let hitM: Float32Array = new Float32Array(4);
  let hitReach = 0;
  const hit = (i: number): boolean =>
    boxes.hits(i, hitClip, hitM, gl.drawingBufferWidth, gl.drawingBufferHeight, hitReach);
  const restHit = (i: number): boolean => hotSet.hot[i] === 0 && hit(i);
  const hotHit = (i: number): boolean => hotSet.hot[i] === 1 && hit(i);
  const isHot = (i: number): boolean => hotSet.hot[i] === 1;
  // `box` (whole pixels) as a rectangle: segments are tested against what the scissor lets through.
  const boxRect = createRect();
  const clipToBox = (): DamageRect => {
    boxRect[0] = box[0] ?? 0;
    boxRect[1] = box[1] ?? 0;
    boxRect[2] = (box[0] ?? 0) + (box[2] ?? 0);
    boxRect[3] = (box[1] ?? 0) + (box[3] ?? 0);
    return boxRect;
  };

  /** Room for `n` segments in the per-segment arrays (new ones come with a new count: drawn whole). */
  const ensure = (n: number) => {
    if (hotSet.ensure(n)) runs = new Int32Array(2 * n);
  };

  /** Draw the segments `which(i)` picks (runs `gap` apart merged) into `layer` over `box` (cleared first when `clear`). */
  function drawInto(
    layer: CombLayer,
    clear: boolean,
    n: number,
    samples: number,
    which: (i: number) => boolean,
    gap: number,
  ) {
    layers.begin(layer, box, clear);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    // Coverage (white: the pieces' alpha lands in the layer's one channel, MAX-blended so a joint is not darker).
    gl.uniform4f(u.color, 1, 1, 1, 1);
    const count = runsWhere(n, which, runs, gap);
    const perSegment = combVertices(1, samples);
    const perInstance = combIndices(samples);
    for (let r = 0; r < count; r++) {
      const first = runs[2 * r] ?? 0;
      const end = runs[2 * r + 1] ?? 0;
      gl.uniform1i(u.first, first);
      gl.drawElementsInstanced(gl.TRIANGLES, perInstance, gl.UNSIGNED_SHORT, 0, end - first);
      drawnVertices += (end - first) * perSegment;
    }
  }

  /**
   * Bring the layers up to the segments that changed (`dirty`, their old and new places in
   * `pending`). The same few again (a drag's frames): `rest` is right, so copy it into `all`
   * over their places and draw only them there. Others: they become the hot set — `rest` is
   * cleared round the old and new places of every segment entering or leaving it and redrawn
   * there without the hot ones, and `all` is `rest` plus the hot ones, everywhere.
   */
  function update(n: number, samples: number, W: number, H: number) {
    const changed = hotSet.scan(n);
    if (changed === 0) return;
    if (hotSet.steady) {
      if (scissorBox(pending, 0, W, H, box) > 0) {
        layers.copyRest(box);
        hitClip = clipToBox();
        drawInto(1, false, n, samples, hotHit, RUN_GAP);
      }
    } else {
      clearRect(region);
      if (!isEmpty(pending)) addBox(region, pending[0] ?? 0, pending[1] ?? 0, pending[2] ?? 0, pending[3] ?? 0);
      for (let i = 0; i < n; i++) if (hotSet.leaving(i)) boxes.add(region, i, hitM, W, H, hitReach);
      hotSet.promote(n, changed);
      if (scissorBox(region, 0, W, H, box) > 0) {
        hitClip = clipToBox();
        // No run may bridge a hot segment: `rest` must not hold one.
        drawInto(0, true, n, samples, restHit, hotSet.count > 0 ? 0 : RUN_GAP);
      }
      if (hotSet.count > 0) {
        scissorBox(canvas, 0, W, H, box);
        layers.copyRest(box);
        drawInto(1, false, n, samples, isHot, RUN_GAP);
      }
    }
    hotSet.settle(n);
  }

  return {
    get drawnVertices() {
      return drawnVertices;
    },
    draw(c, worldToClip, dpr, clip = null, under = null) {
      const uploaded = bind(c, worldToClip, dpr);
      const W = gl.drawingBufferWidth;
      const H = gl.drawingBufferHeight;
      const n = buffer.count;
      hitReach = reachPx(c, worldToClip, dpr);
      hitM = worldToClip;
      ensure(c.segments.length);
      if (!boxes.sync(c, pending, worldToClip, W, H, hitReach, hotSet.dirty)) layerValid = false;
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
      drawnVertices = 0;
      if (!layerValid) {
        // Every segment into `rest`, none hot.
        hotSet.clear();
        hotSet.settle(hotSet.dirty.length);
        if (scissorBox(canvas, 0, W, H, box) > 0) drawInto(0, true, n, c.samples, ALL, 0);
      } else update(n, c.samples, W, H);
      clearRect(pending);
      layerValid = true;
      // Paint the comb's colour through the current layer over what this frame redraws, no wider
      // than the comb reaches: the paint pass samples the layer at every pixel it covers (a whole
      // 1267 × 707 canvas cost SwiftShader ~16 ms a frame while t moved the osculating circle).
      if (drawnVertices > 0 || extentFor !== c.segments) {
        clearRect(extent);
        for (let i = 0; i < n; i++) boxes.add(extent, i, worldToClip, W, H, hitReach);
        extentFor = c.segments;
      }
      intersectInto(clip ?? canvas, extent, paintRect);
      scissorBox(paintRect, 0, W, H, paintBox);
      layers.paint(hotSet.count > 0 ? 1 : 0, paintBox, c.color, under);
      scissorBox(clip ?? canvas, 0, W, H, box);
      // A partial frame goes on scissored to its box (the paint turned the scissor off).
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
      ensure(c.segments.length);
      const kept = boxes.sync(c, pending, worldToClip, W, H, reachPx(c, worldToClip, dpr), hotSet.dirty);
      if (!kept) layerValid = false;
      // The layer's region to redraw is the frame's damage too.
      if (!isEmpty(pending)) addBox(rect, pending[0] ?? 0, pending[1] ?? 0, pending[2] ?? 0, pending[3] ?? 0);
      return kept;
    },
    warm(target) {
      const geometry = createSegmentBuffer(gl, WARM_SEGMENTS.length);
      layers.warm(target, () => {
        bind(WARM_COMB, WARM_CLIP, 1, geometry);
        gl.uniform4f(u.color, 1, 1, 1, 1);
        gl.drawElementsInstanced(gl.TRIANGLES, combIndices(WARM_COMB.samples), gl.UNSIGNED_SHORT, 0, 1);
        gl.bindVertexArray(null);
      });
      geometry.dispose();
    },
    bindCapture(c, worldToClip, dpr) {
      bind(c, worldToClip, dpr);
      return combVertices(buffer.count, c.samples);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      if (indices) gl.deleteBuffer(indices);
      vao = null;
      indices = null;
      indexSamples = -1;
      buffer.dispose();
      layers.dispose();
    },
  };
}
