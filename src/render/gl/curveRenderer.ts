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
import { bezierFromBasis } from '../../math/bezier';
import { type Geometry, HERMITE_MATRIX, type Mat4 } from '../../math/hermite';
import { MAX_KNOTS } from '../../model/spline/spline';
import { compositeFragment, createCoverageMask, type DeferredPaint } from './coverageMask';
import fragmentSource from './curve.frag?raw';
import vertexSource from './curve.vert?raw';
import directFragment from './curveDirect.frag?raw';
import { accumulateBend, splineSamples } from './curveSamples';
import { addBox, type DamageRect, overlaps, pxX, pxY, runsWhere, worldBoxPx } from './damage';
import { must } from './must';
import { createProgram, type Program } from './program';
import { createSegmentBuffer, type SegmentBuffer } from './segmentBuffer';
import { WARM_CLIP, WARM_SEGMENTS } from './warmUp';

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
   * stencil, already bound). Returns the bytes of segment data it uploaded (0 when no segment changed).
   * With `defer`, a curve drawn through the coverage mask is not painted: its coverage stays in
   * the mask and `defer` says where and in what colour (pending), for the comb's paint to paint
   * with its own (combLayers.ts); nothing else may use the mask before that.
   */
  draw(
    params: CurveDrawParams,
    slot?: number,
    target?: WebGLFramebuffer | null,
    clip?: DamageRect | null,
    defer?: DeferredPaint | null,
  ): number;
  /**
   * Grow `rect` (device px) by what drawing `params` into `slot` would change on a canvas that
   * holds the slot's last draw: the old and new places of the segments that are not the same
   * objects as last time. False when the curve must be drawn whole instead: first draw, another
   * segment count or basis, or another number of samples per segment (then every segment's
   * tessellation moves). Call once per frame before `draw` with the same `params`.
   */
  damage(params: CurveDrawParams, slot: number, rect: DamageRect): boolean;
  /** The strip vertices one segment of `params` queues when drawn into `slot` now (every segment queues as many). */
  segmentVertices(params: CurveDrawParams, slot: number): number;
  /**
   * Draw segments [first, end) of `params` into the canvas (or `target`) as one slice of the
   * curve's first picture over several frames (coverageMask.ts keeps the coverage drawn so far):
   * slice 0 clears the curve's box, each slice paints only what it adds, and the last leaves what
   * one `draw` leaves. With `clip` (a partial redraw while slices are still to come), segments
   * [0, end) inside `clip` instead, the first `end` being those the canvas shows. Returns the
   * bytes of segment data it uploaded.
   */
  drawSlice(
    params: CurveDrawParams,
    slot: number,
    first: number,
    end: number,
    clip: DamageRect | null,
    target?: WebGLFramebuffer | null,
  ): number;
  /**
   * Bind the stroke program for one pass over `params`' segments (uploaded into a slot of their
   * own) that runs each segment's vertices alone, without the bridging vertices that join the
   * strips when drawing, and return how many vertices that pass has: what curveCapture.ts runs
   * as points under transform feedback. Segment i's vertices start at i · 2(samplesFor(n) + 3).
   */
  bindPoints(params: CurveDrawParams): number;
  /**
   * Draw a two-segment curve once with every program and state a spline's draw uses (coverage
   * into the mask, both paint passes), invisibly: 1 device px at the corner of `target` (a
   * framebuffer like the canvas's, with a stencil), transparent. Software GL builds each
   * pipeline at its first draw (~0.5 s for the coverage pass on this machine under load), so
   * the app calls this while idle rather than in the frame that first shows a spline
   * (docs/performance.md, the import section); a slice (drawSlice) too. Leaves the canvas and
   * every slot as they were (the coverage mask's corner pixel aside).
   */
  warm(target: WebGLFramebuffer): void;
  /** Slot `slot`'s segment texture as its last draw left it (null before one): the dots read it (dotsRenderer.ts). */
  geometryTexture(slot: number): WebGLTexture | null;
  dispose(): void;
}

/**
 * Strip vertices a whole curve may use before segments get fewer samples each (software GL
 * pays per vertex): 32 × the one-segment count. A 1000-segment spline gets 32 per segment.
 */
const VERTEX_BUDGET_FACTOR = 32;
/** Fewest strip segments per curve segment. */
const MIN_SAMPLES = 32;
/** Segment runs of a partial redraw closer than this are drawn as one (damage.ts runsWhere). */
const RUN_GAP = 16;
/**
 * Box pixels the paint pass covers for the cost of one strip vertex (SwiftShader: ~0.6 µs a vertex,
 * ~7 ns a pixel of the composite shader): beyond it the box is cheaper than the strips.
 */
const BOX_PX_PER_VERTEX = 80;
/** Slots a renderer keeps segment textures for (the display list has MAX_CURVES = 2). */
const MAX_SLOTS = 8;
/** Texture unit of the segment texture (unit 0 is the coverage mask's). */
const GEOMETRY_UNIT = 1;
/** Slot used by `bindPoints`, apart from the drawing slots. */
const POINTS_SLOT = MAX_SLOTS;
/** Slot used by `warm`, apart from the others. */
const WARM_SLOT = MAX_SLOTS + 1;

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
  // Per slot: each segment's world box (its Bézier hull) and bend (curveSamples.ts), patched
  // where segments changed, and their union / maximum; the samples its last draw used.
  const shapes: (SlotShape | undefined)[] = [];
  const ctrl = new Float64Array(8);
  const bend1 = new Float64Array(3);
  // Runs of segments that reach into the clip rectangle (pairs [first, end)).
  let runs = new Int32Array(0);
  let runCount = 0;
  // What the run predicate reads (set before runsWhere; one closure, made once).
  let hitShape: SlotShape | null = null;
  let hitClip: DamageRect | null = null;
  let hitM: Float32Array = new Float32Array(4);
  let hitPad = 0;
  const segmentHits = (i: number): boolean => {
    if (!hitShape || !hitClip) return false;
    const b = segmentPx(hitShape, i, hitM, hitPad);
    return overlaps(hitClip, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
  };
  const samplesFor = (count: number) =>
    Math.max(
      Math.min(MIN_SAMPLES, segments),
      Math.min(segments, Math.round((VERTEX_BUDGET_FACTOR * segments) / count)),
    );
  const verticesFor = (count: number) => 2 * (samplesFor(count) + 3);
  // The whole curve as one strip: each segment's vertices plus its two repeated ends.
  const stripFor = (count: number, samples: number) => count * (2 * (samples + 3) + 2);

  const slotBuffer = (slot: number): SegmentBuffer => {
    if (!Number.isInteger(slot) || slot < 0 || slot > WARM_SLOT) throw new Error(`curve slot ${slot} out of range`);
    let b = slots[slot];
    if (!b) {
      // Room for the longest spline (a closed one has MAX_KNOTS segments) from the start: see floatTexture.ts.
      b = createSegmentBuffer(gl, slot === WARM_SLOT ? WARM_SEGMENTS.length : MAX_KNOTS);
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

  /** Bind the coverage program for `p` on slot `slot`'s texture; returns the segment bytes uploaded. */
  function bind(p: CurveDrawParams, slot: number, bridge = 1): number {
    const buffer = slotBuffer(slot);
    // The segment texture on its own unit (the coverage mask uses unit 0).
    gl.activeTexture(gl.TEXTURE0 + GEOMETRY_UNIT);
    const uploaded = buffer.sync(p.segments);
    gl.activeTexture(gl.TEXTURE0);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    for (let i = 0; i < 16; i++) basis[i] = p.basis[i] ?? 0;
    strokeUniformsFor(u, p, samplesFor(p.segments.length), bridge);
    gl.uniform1f(u.dashes, p.dashes ?? 0);
    return uploaded;
  }

  /** Segment i's world box and bend into `shape` (from its Bézier control points). */
  function measureSegment(shape: SlotShape, g: Geometry, m: Mat4, i: number): void {
    bezierFromBasis(g, m, ctrl);
    bend1.fill(0);
    accumulateBend(ctrl, bend1);
    shape.bends.set(bend1, 3 * i);
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (let k = 0; k < 8; k += 2) {
      const x = ctrl[k] ?? 0;
      const y = ctrl[k + 1] ?? 0;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
    shape.boxes[4 * i] = x0;
    shape.boxes[4 * i + 1] = y0;
    shape.boxes[4 * i + 2] = x1;
    shape.boxes[4 * i + 3] = y1;
  }

  /** Segment i's device-px box in `shape`, padded by `pad`, as [x0, y0, x1, y1] (a shared array). */
  const segPx = new Float64Array(4);
  function segmentPx(shape: SlotShape, i: number, m: Float32Array, pad: number): Float64Array {
    return worldBoxPx(shape.boxes, 4 * i, m, gl.drawingBufferWidth, gl.drawingBufferHeight, pad, segPx);
  }

  /** Grow `rect` by segment i's device-px box in `shape` (padded by `pad`). */
  function addSegment(rect: DamageRect, shape: SlotShape, i: number, m: Float32Array, pad: number): void {
    const b = segmentPx(shape, i, m, pad);
    addBox(rect, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
  }

  /**
   * Bring slot `slot`'s shape up to `p` (every segment measured again only when the array has
   * another length or basis; else just the segments that are other objects), growing `rect` by
   * the old and new boxes of the changed ones when given. Returns whether it was patched (true)
   * or rebuilt or unchanged (false).
   */
  function updateShape(p: CurveDrawParams, slot: number, rect: DamageRect | null): SlotShape {
    let shape = shapes[slot];
    const segs = p.segments;
    const n = segs.length;
    if (!shape) {
      shape = {
        segs: undefined,
        basis: undefined,
        boxes: new Float64Array(0),
        bends: new Float64Array(0),
        n: 0,
        all: new Float64Array(4),
        bend: new Float64Array(3),
        drawnSamples: -1,
      };
      shapes[slot] = shape;
    }
    if (shape.segs === segs && shape.basis === p.basis) return shape;
    const pad = p.widthPx / 2 + 3;
    const patch = shape.segs !== undefined && shape.basis === p.basis && shape.n === n;
    if (!patch) {
      if (shape.boxes.length < 4 * n) {
        shape.boxes = new Float64Array(4 * n);
        shape.bends = new Float64Array(3 * n);
      }
      for (let i = 0; i < n; i++) {
        const g = segs[i];
        if (g) measureSegment(shape, g, p.basis, i);
      }
    } else {
      const old = shape.segs ?? segs;
      for (let i = 0; i < n; i++) {
        const g = segs[i];
        if (!g || g === old[i]) continue;
        if (rect) addSegment(rect, shape, i, p.worldToClip, pad);
        measureSegment(shape, g, p.basis, i);
        if (rect) addSegment(rect, shape, i, p.worldToClip, pad);
      }
    }
    // The union of the boxes and the largest bend (a cheap pass over the stored numbers).
    const a = shape.all;
    a[0] = Infinity;
    a[1] = Infinity;
    a[2] = -Infinity;
    a[3] = -Infinity;
    shape.bend.fill(0);
    const b = shape.boxes;
    const d = shape.bends;
    for (let i = 0; i < n; i++) {
      a[0] = Math.min(a[0] ?? 0, b[4 * i] ?? 0);
      a[1] = Math.min(a[1] ?? 0, b[4 * i + 1] ?? 0);
      a[2] = Math.max(a[2] ?? 0, b[4 * i + 2] ?? 0);
      a[3] = Math.max(a[3] ?? 0, b[4 * i + 3] ?? 0);
      for (let k = 0; k < 3; k++) shape.bend[k] = Math.max(shape.bend[k] ?? 0, d[3 * i + k] ?? 0);
    }
    shape.segs = segs;
    shape.basis = p.basis;
    shape.n = n;
    return shape;
  }

  /** The curve's device-px box (bottom-up), padded by the half-width and the AA fringe, into `box`. */
  function pixelBox(p: CurveDrawParams, shape: SlotShape): Int32Array {
    const a = shape.all;
    // World → device px, bottom-up: ((world · scale + offset) · ½ + ½) · size.
    const W = gl.drawingBufferWidth;
    const H = gl.drawingBufferHeight;
    const m = p.worldToClip;
    const ax = pxX(a[0] ?? 0, m, W);
    const bx = pxX(a[2] ?? 0, m, W);
    const ay = pxY(a[1] ?? 0, m, H);
    const by = pxY(a[3] ?? 0, m, H);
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

  /** The whole-pixel clip rectangle `clip` (null: the drawing buffer) as a box, clipped to the buffer. */
  const clearBox = new Int32Array(4);
  function damageBox(clip: DamageRect | null): Int32Array {
    const W = gl.drawingBufferWidth;
    const H = gl.drawingBufferHeight;
    const x0 = clip ? clamp(Math.floor(clip[0] ?? 0), W) : 0;
    const y0 = clip ? clamp(Math.floor(clip[1] ?? 0), H) : 0;
    const x1 = clip ? clamp(Math.ceil(clip[2] ?? 0), W) : W;
    const y1 = clip ? clamp(Math.ceil(clip[3] ?? 0), H) : H;
    clearBox[0] = x0;
    clearBox[1] = y0;
    clearBox[2] = Math.max(0, x1 - x0);
    clearBox[3] = Math.max(0, y1 - y0);
    return clearBox;
  }

  /** `box` cut down to the whole-pixel clip rectangle `clip` (empty boxes get zero size). */
  function clipBox(b: Int32Array, clip: DamageRect): Int32Array {
    const x0 = Math.max(b[0] ?? 0, Math.floor(clip[0] ?? 0));
    const y0 = Math.max(b[1] ?? 0, Math.floor(clip[1] ?? 0));
    const x1 = Math.min((b[0] ?? 0) + (b[2] ?? 0), Math.ceil(clip[2] ?? 0));
    const y1 = Math.min((b[1] ?? 0) + (b[3] ?? 0), Math.ceil(clip[3] ?? 0));
    b[0] = x0;
    b[1] = y0;
    b[2] = Math.max(0, x1 - x0);
    b[3] = Math.max(0, y1 - y0);
    return b;
  }

  /** The runs of the first `count` segments of `shape` that reach into `clip` (into `runs`, `runCount`). */
  function findRuns(p: CurveDrawParams, shape: SlotShape, clip: DamageRect, count = shape.n): void {
    if (runs.length < 2 * shape.n) runs = new Int32Array(2 * shape.n);
    hitShape = shape;
    hitClip = clip;
    hitM = p.worldToClip;
    hitPad = p.widthPx / 2 + 3;
    runCount = runsWhere(Math.min(count, shape.n), segmentHits, runs, RUN_GAP);
    hitShape = null;
    hitClip = null;
  }

  /** Draw the strip of every run (all segments when `clip` is null) with the bound program; returns the vertices drawn. */
  function drawStrips(n: number, samples: number, clip: DamageRect | null): number {
    if (!clip) {
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(n, samples));
      return stripFor(n, samples);
    }
    const per = stripFor(1, samples);
    let vertices = 0;
    for (let r = 0; r < runCount; r++) {
      const first = runs[2 * r] ?? 0;
      const end = runs[2 * r + 1] ?? 0;
      gl.drawArrays(gl.TRIANGLE_STRIP, first * per, (end - first) * per);
      vertices += (end - first) * per;
    }
    return vertices;
  }

  /** Segments [first, end) of `shape`'s device-px boxes, padded, as whole pixels clipped to the buffer, into `sliceBox`. */
  const sliceBox = new Int32Array(4);
  function segmentsBox(p: CurveDrawParams, shape: SlotShape, first: number, end: number): Int32Array {
    const pad = p.widthPx / 2 + 3;
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (let i = first; i < end; i++) {
      const b = segmentPx(shape, i, p.worldToClip, pad);
      x0 = Math.min(x0, b[0] ?? 0);
      y0 = Math.min(y0, b[1] ?? 0);
      x1 = Math.max(x1, b[2] ?? 0);
      y1 = Math.max(y1, b[3] ?? 0);
    }
    const W = gl.drawingBufferWidth;
    const H = gl.drawingBufferHeight;
    const left = clamp(Math.floor(x0), W);
    const bottom = clamp(Math.floor(y0), H);
    const width = clamp(Math.ceil(x1), W) - left;
    const height = clamp(Math.ceil(y1), H) - bottom;
    // A NaN box (non-finite data) paints nothing rather than everything.
    sliceBox[0] = Number.isFinite(left) ? left : 0;
    sliceBox[1] = Number.isFinite(bottom) ? bottom : 0;
    sliceBox[2] = Number.isFinite(width) ? Math.max(0, width) : 0;
    sliceBox[3] = Number.isFinite(height) ? Math.max(0, height) : 0;
    return sliceBox;
  }

  /**
   * Samples per segment for drawing: a spline gets what its bend needs at this zoom (pixelBox has
   * measured it; curveSamples.ts), at most samplesFor(n); one segment keeps samplesFor(1).
   */
  function screenSamples(p: CurveDrawParams, shape: SlotShape, n: number): number {
    if (n === 1) return samplesFor(1);
    const m = p.worldToClip;
    const scaleX = Math.abs((m[0] ?? 0) * 0.5 * gl.drawingBufferWidth);
    const scaleY = Math.abs((m[1] ?? 0) * 0.5 * gl.drawingBufferHeight);
    // Half the width plus the fringe: how far the stroke's edge lies from the centre line.
    return splineSamples(shape.bend, scaleX, scaleY, samplesFor(n), 0, p.widthPx / 2 + 1);
  }

  return {
    segments,
    samplesFor,
    damage(p, slot, rect) {
      const before = shapes[slot];
      const fresh = !before || before.drawnSamples < 0 || before.basis !== p.basis || before.n !== p.segments.length;
      const shape = updateShape(p, slot, fresh ? null : rect);
      if (fresh) return false;
      // Another tessellation moves every segment's pixels a little: draw the curve whole.
      return screenSamples(p, shape, shape.n) === shape.drawnSamples;
    },
    segmentVertices(p, slot) {
      const shape = updateShape(p, slot, null);
      if (shape.n === 0) return 0;
      return stripFor(1, shape.n === 1 ? samplesFor(1) : screenSamples(p, shape, shape.n));
    },
    drawSlice(p, slot, first, end, clip, target = null) {
      const uploaded = bind(p, slot);
      const n = slotBuffer(slot).count;
      const shape = updateShape(p, slot, null);
      const last = Math.min(end, n);
      if (n === 0) return uploaded;
      const samples = screenSamples(p, shape, n);
      shape.drawnSamples = samples;
      const b = pixelBox(p, shape);
      if ((b[2] ?? 0) <= 0 || (b[3] ?? 0) <= 0) return uploaded;
      gl.uniform1i(u.segments, samples); // the coverage program is in use (bind)
      if (clip) {
        // What the canvas shows inside the clip, the mask and `shown` made to hold it there.
        clipBox(b, clip);
        if ((b[2] ?? 0) <= 0 || (b[3] ?? 0) <= 0) return uploaded;
        findRuns(p, shape, clip, last);
        mask.beginSlice(b, b);
        drawStrips(n, samples, clip);
        mask.paintSlice(b, p.color, target);
      } else if (last > first) {
        const s = segmentsBox(p, shape, first, last);
        mask.beginSlice(s, first === 0 ? b : null);
        const per = stripFor(1, samples);
        gl.drawArrays(gl.TRIANGLE_STRIP, first * per, (last - first) * per);
        mask.paintSlice(s, p.color, target);
      }
      gl.bindVertexArray(null);
      return uploaded;
    },
    draw(p, slot = 0, target = null, clip = null, defer = null) {
      const uploaded = bind(p, slot);
      const n = slotBuffer(slot).count;
      const shape = updateShape(p, slot, null);
      if (n === 0) return uploaded;
      if (n === 1 && p.color[3] >= 1) {
        const samples = samplesFor(1);
        shape.drawnSamples = samples;
        gl.useProgram(direct.program);
        strokeUniformsFor(ud, p, samples);
        gl.uniform1f(ud.dashes, p.dashes ?? 0);
        gl.uniform4f(ud.color, p.color[0], p.color[1], p.color[2], p.color[3]);
        gl.enable(gl.BLEND);
        gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(n, samples));
        gl.bindVertexArray(null);
        return uploaded;
      }
      const b = pixelBox(p, shape);
      if (clip) clipBox(b, clip);
      const samples = screenSamples(p, shape, n);
      shape.drawnSamples = samples;
      if ((b[2] ?? 0) <= 0 || (b[3] ?? 0) <= 0) return uploaded;
      if (clip) {
        findRuns(p, shape, clip);
        if (runCount === 0) return uploaded;
      }
      gl.uniform1i(u.segments, samples); // the coverage program is in use (bind)
      // A deferred paint may cover anything the frame redraws: the mask is cleared there.
      mask.begin(b, defer ? damageBox(clip) : null);
      const vertices = drawStrips(n, samples, clip);
      if (defer) {
        mask.endCoverage(target);
        defer.pending = true;
        defer.mask = mask.texture;
        defer.box.set(b);
        for (let k = 0; k < 4; k++) defer.color[k] = p.color[k] ?? 0;
        gl.bindVertexArray(null);
        return uploaded;
      }
      // The paint pass: the strips again (one fragment per stroke pixel), unless running their
      // vertices costs more than covering the box (a long spline: 1 000 segments are ~72 000
      // vertices, ~40 ms a pass in SwiftShader, where the box costs a few ms). Same pixels: the
      // mask is 0 outside the strokes. The box needs no stencil (nor its clear).
      const strips = mask.strips && vertices * BOX_PX_PER_VERTEX < (b[2] ?? 0) * (b[3] ?? 0);
      mask.beginPaint(b, target, strips);
      if (strips) {
        gl.useProgram(paint.program);
        strokeUniformsFor(up, p, samples);
        gl.uniform1i(up.mask, 0);
        gl.uniform4f(up.color, p.color[0], p.color[1], p.color[2], p.color[3]);
        drawStrips(n, samples, clip);
      } else {
        mask.paintBox(p.color);
      }
      mask.endPaint();
      gl.bindVertexArray(null);
      return uploaded;
    },
    bindPoints(p) {
      bind(p, POINTS_SLOT, 0);
      const n = slotBuffer(POINTS_SLOT).count;
      return n * verticesFor(n);
    },
    warm(target) {
      const p: CurveDrawParams = {
        segments: WARM_SEGMENTS,
        basis: HERMITE_MATRIX,
        worldToClip: WARM_CLIP,
        widthPx: 2,
        color: [0, 0, 0, 0],
      };
      bind(p, WARM_SLOT);
      // The one opaque segment's direct pass (draw(), n = 1), into the target: the lecture's curve.
      gl.bindFramebuffer(gl.FRAMEBUFFER, target);
      gl.useProgram(direct.program);
      strokeUniformsFor(ud, p, samplesFor(1));
      gl.uniform1f(ud.dashes, 0);
      gl.uniform4f(ud.color, 0, 0, 0, 0);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(1, samplesFor(1)));
      bind(p, WARM_SLOT);
      const samples = samplesFor(WARM_SEGMENTS.length);
      gl.uniform1i(u.segments, samples);
      box[0] = 0;
      box[1] = 0;
      box[2] = 1;
      box[3] = 1;
      mask.begin(box);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(WARM_SEGMENTS.length, samples));
      // Both paint passes, as draw() picks them (strips for a short curve, the box for a long one).
      mask.beginPaint(box, target);
      if (mask.strips) {
        gl.useProgram(paint.program);
        strokeUniformsFor(up, p, samples);
        gl.uniform1i(up.mask, 0);
        gl.uniform4f(up.color, 0, 0, 0, 0);
        gl.bindVertexArray(vao);
        gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(WARM_SEGMENTS.length, samples));
      }
      mask.endPaint();
      mask.beginPaint(box, target, false);
      mask.paintBox(p.color);
      mask.endPaint();
      // And a slice of a long curve's first picture (drawSlice): its paint program and the copy.
      bind(p, WARM_SLOT);
      gl.uniform1i(u.segments, samples);
      mask.beginSlice(box, box);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, stripFor(WARM_SEGMENTS.length, samples));
      mask.paintSlice(box, p.color, target);
      gl.bindVertexArray(null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    },
    geometryTexture(slot) {
      return slots[slot]?.texture ?? null;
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

/** One slot's curve as last measured: per-segment world boxes and bends, their union and maximum. */
interface SlotShape {
  segs: readonly Geometry[] | undefined;
  basis: Mat4 | undefined;
  /** 4 per segment: world x0, y0, x1, y1 of its Bézier hull. */
  boxes: Float64Array;
  /** 3 per segment: accumulateBend's max |x″|, max |y″|, turning. */
  bends: Float64Array;
  n: number;
  all: Float64Array;
  bend: Float64Array;
  /** Samples per segment of the slot's last draw (−1: never drawn). */
  drawnSamples: number;
}

/** v clamped to 0 … max. */
const clamp = (v: number, max: number): number => Math.max(0, Math.min(max, v));
