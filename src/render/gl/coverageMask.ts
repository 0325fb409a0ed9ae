/**
 * The curve's coverage mask: an R8 texture the size of the drawing buffer into which a curve's
 * segments draw their anti-aliased coverage with MAX blending; then the colour is painted through
 * it once per pixel. This is how joins stay seamless: every segment keeps round caps (so a C0
 * corner gets a round join and nothing gaps), and where two segments' caps and fringes overlap the
 * mask keeps the larger coverage instead of blending twice, so joins are never darker. It also
 * makes a translucent curve (an exercise's target) or a self-overlapping loop read as one stroke,
 * as Canvas 2D and SVG stroke a path.
 *
 * The paint pass: with a stencil buffer, the caller draws the same strips again with
 * curveComposite.frag under a stencil test that lets only the first fragment of each pixel through
 * (cost: the stroke's area, twice). Without one, a triangle over the curve's box (cost: the box's
 * area, ~15 ms at 1080p in SwiftShader — the fallback only). Both are scissored to the box; the
 * box paint runs without the stencil, so its clear is not paid either. Or the paint is deferred
 * (`DeferredPaint`): the comb's paint pass paints the curve with the comb (combLayers.ts), and the
 * mask is then cleared over the whole damage, which that pass may cover.
 *
 * A long curve's first picture may come in slices over several frames (renderer.ts): the mask
 * then keeps the coverage of the segments drawn so far across frames, a second R8 texture
 * (`shown`) the coverage the canvas already shows, and each slice paints only what its segments
 * add (curveSlice.frag), then copies the mask into `shown` over its box — so the last slice
 * leaves what one whole paint leaves (docs/performance.md, the import section).
 *
 * Allocation convention: the textures are reallocated only when the drawing buffer's size changes.
 */
import compositeFragment from './curveComposite.frag?raw';
import compositeVertex from './curveComposite.vert?raw';
import sliceFragment from './curveSlice.frag?raw';
import { must } from './must';
import { createProgram } from './program';

export { compositeFragment, compositeVertex };

/** Texture unit of `shown` while a slice paints (0 is the mask's, 1 the segments'). */
const SHOWN_UNIT = 2;

/** A device-pixel box [x, y, w, h] (bottom-up, as gl.scissor takes it). */
export type PixelBox = Int32Array;

/**
 * A curve's paint left for a later pass to do with its own (`CurveRenderer.draw`'s `defer`): the
 * comb's paint (combLayers.ts) paints the curve's colour through this mask and the comb's through
 * its layer in one pass over the damage, comb over curve, when nothing is drawn between them.
 */
export interface DeferredPaint {
  /** Is a paint waiting? Set by the curve renderer, cleared by the pass that paints it. */
  pending: boolean;
  /** The curve's coverage (R8, the drawing buffer's size). */
  mask: WebGLTexture | null;
  /**
   * The curve's box (its pixels are inside), whole device px [x, y, w, h] bottom-up; the mask is
   * the curve's coverage (0 outside its strokes) over the whole damage the frame redraws.
   */
  readonly box: PixelBox;
  /** Straight RGBA. */
  readonly color: [number, number, number, number];
}

/** A deferred paint with none waiting. */
export function createDeferredPaint(): DeferredPaint {
  return { pending: false, mask: null, box: new Int32Array(4), color: [0, 0, 0, 0] };
}

/** The mask and its paint pass. */
export interface CoverageMask {
  /** Does the paint pass redraw the strips (true: stencil) or cover the box (false)? */
  readonly strips: boolean;
  /** The mask's texture (null before a first `begin`): what a deferred paint reads. */
  readonly texture: WebGLTexture | null;
  /**
   * Bind the mask as the target, clear `box` (or `clear`, a box holding it) to 0, scissor to
   * `box` and set MAX blending for coverage.
   */
  begin(box: PixelBox, clear?: PixelBox | null): void;
  /**
   * Back to the canvas (or `target`, a framebuffer of the same size with a stencil), ready to
   * paint over `box`: the mask bound to texture unit 0, blending premultiplied, and with
   * `withStrips` (default: `strips`) the stencil cleared and set to pass each pixel once. The
   * caller then draws the strips with a program using curveComposite.frag — or, without strips,
   * calls `paintBox` (no stencil: its clear, a pass over the box, is not paid).
   */
  beginPaint(box: PixelBox, target?: WebGLFramebuffer | null, withStrips?: boolean): void;
  /** The fallback paint: straight RGBA `color` through the mask over the whole box. */
  paintBox(color: readonly [number, number, number, number]): void;
  /**
   * Back to the canvas (or `target`) without painting (the paint is deferred): blending
   * premultiplied, no scissor, as endPaint leaves it; the mask keeps the coverage.
   */
  endCoverage(target?: WebGLFramebuffer | null): void;
  /** Restore the state the rest of the frame expects (no scissor, no stencil test). */
  endPaint(): void;
  /**
   * Bind the mask for a slice's coverage over `box` with MAX blending, keeping what earlier slices
   * drew; `clear` (a box, or null) is first cleared to 0 in the mask and in `shown` (a curve's first
   * slice clears its whole box, a partial redraw its damage).
   */
  beginSlice(box: PixelBox, clear: PixelBox | null): void;
  /**
   * Paint what the slice added over `box` into the canvas (or `target`), straight RGBA `color`,
   * then copy the mask into `shown` there; leaves the state as endPaint does.
   */
  paintSlice(box: PixelBox, color: readonly [number, number, number, number], target?: WebGLFramebuffer | null): void;
  dispose(): void;
}

/** Create the mask (its texture sized lazily from the drawing buffer). */
export function createCoverageMask(gl: WebGL2RenderingContext): CoverageMask {
  const strips = (gl.getContextAttributes()?.stencil ?? false) && gl.getParameter(gl.STENCIL_BITS) > 0;
  const program = createProgram(gl, compositeVertex, compositeFragment, { label: 'curve composite' });
  const u = { mask: program.uniform('u_mask'), color: program.uniform('u_color') };
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  let fbo: WebGLFramebuffer | null = must(gl.createFramebuffer(), 'could not create a framebuffer');
  let texture: WebGLTexture | null = null;
  // What the canvas shows of a curve drawn in slices (see the top), and the program that paints a slice.
  const slice = createProgram(gl, compositeVertex, sliceFragment, { label: 'curve slice' });
  const us = { mask: slice.uniform('u_mask'), shown: slice.uniform('u_shown'), color: slice.uniform('u_color') };
  let shownFbo: WebGLFramebuffer | null = must(gl.createFramebuffer(), 'could not create a framebuffer');
  let shown: WebGLTexture | null = null;
  let w = 0;
  let h = 0;

  const ensureSize = () => {
    const bw = gl.drawingBufferWidth;
    const bh = gl.drawingBufferHeight;
    if (texture && bw === w && bh === h) return;
    if (texture) gl.deleteTexture(texture);
    if (shown) gl.deleteTexture(shown);
    w = bw;
    h = bh;
    texture = r8Target(fbo);
    shown = r8Target(shownFbo);
  };
  /** A new w × h R8 texture attached to `to`. */
  const r8Target = (to: WebGLFramebuffer | null): WebGLTexture => {
    const t = must(gl.createTexture(), 'could not create the coverage mask');
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R8, w, h);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, to);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t, 0);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost())
      throw new Error(`the curve's coverage mask is not renderable (framebuffer status 0x${status.toString(16)})`);
    return t;
  };

  const scissor = (box: PixelBox) => {
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(box[0] ?? 0, box[1] ?? 0, box[2] ?? 0, box[3] ?? 0);
  };

  return {
    strips,
    get texture() {
      return texture;
    },
    begin(box, clear = null) {
      ensureSize();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      gl.viewport(0, 0, w, h);
      scissor(clear ?? box);
      gl.clearColor(0, 0, 0, 0);
      gl.clear(gl.COLOR_BUFFER_BIT);
      if (clear) scissor(box);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.MAX);
      gl.blendFunc(gl.ONE, gl.ONE);
    },
    beginPaint(box, target = null, withStrips = strips) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, target);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      scissor(box);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      if (!strips || !withStrips) return;
      gl.stencilMask(0xff);
      gl.clearStencil(0);
      gl.clear(gl.STENCIL_BUFFER_BIT);
      gl.enable(gl.STENCIL_TEST);
      // The first fragment at a pixel passes (0) and marks it (1); later ones fail.
      gl.stencilFunc(gl.EQUAL, 0, 0xff);
      gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR);
    },
    paintBox(color) {
      gl.useProgram(program.program);
      gl.bindVertexArray(vao);
      gl.uniform1i(u.mask, 0);
      gl.uniform4f(u.color, color[0], color[1], color[2], color[3]);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    },
    endCoverage(target = null) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, target);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.disable(gl.SCISSOR_TEST);
    },
    endPaint() {
      gl.bindTexture(gl.TEXTURE_2D, null);
      gl.disable(gl.STENCIL_TEST);
      gl.disable(gl.SCISSOR_TEST);
    },
    beginSlice(box, clear) {
      ensureSize();
      gl.viewport(0, 0, w, h);
      gl.clearColor(0, 0, 0, 0);
      if (clear) {
        scissor(clear);
        gl.bindFramebuffer(gl.FRAMEBUFFER, shownFbo);
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
        gl.clear(gl.COLOR_BUFFER_BIT);
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      scissor(box);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.MAX);
      gl.blendFunc(gl.ONE, gl.ONE);
    },
    paintSlice(box, color, to = null) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, to);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      scissor(box);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.useProgram(slice.program);
      gl.bindVertexArray(vao);
      gl.activeTexture(gl.TEXTURE0 + SHOWN_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, shown);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.uniform1i(us.mask, 0);
      gl.uniform1i(us.shown, SHOWN_UNIT);
      gl.uniform4f(us.color, color[0], color[1], color[2], color[3]);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      // Unbound before the copy: a texture a draw samples must not be the copy's target.
      gl.activeTexture(gl.TEXTURE0 + SHOWN_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, null);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, null);
      // `shown` := the mask over the box (the scissor trims the copy to it).
      const x0 = box[0] ?? 0;
      const y0 = box[1] ?? 0;
      const x1 = x0 + (box[2] ?? 0);
      const y1 = y0 + (box[3] ?? 0);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fbo);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, shownFbo);
      gl.blitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, to);
      gl.disable(gl.SCISSOR_TEST);
    },
    dispose() {
      program.dispose();
      slice.dispose();
      if (vao) gl.deleteVertexArray(vao);
      if (fbo) gl.deleteFramebuffer(fbo);
      if (shownFbo) gl.deleteFramebuffer(shownFbo);
      if (texture) gl.deleteTexture(texture);
      if (shown) gl.deleteTexture(shown);
      vao = null;
      fbo = null;
      shownFbo = null;
      texture = null;
      shown = null;
    },
  };
}
