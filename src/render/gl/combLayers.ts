/**
 * The curvature comb's two coverage layers (R8, the drawing buffer's size; docs/performance.md,
 * "The comb during a drag"): `rest` holds every segment's comb but the few a drag is changing
 * (the hot ones), `all` is `rest` with the hot ones drawn over it (MAX blending, as one layer
 * would hold them). A drag frame copies `rest` into `all` over the damage and draws only the hot
 * segments there, instead of clearing one layer and redrawing every comb that reaches in (in a
 * dense comb, 30-odd segments for a 4-segment change). Copying R8 texels and MAX-blending
 * quantised coverage give the same bytes as drawing everything into one layer, so the paint pass
 * (curveComposite.frag, through whichever layer is current) paints the pixels a whole frame would.
 *
 * When nothing is drawn between the curve and the comb (no dots: renderer.ts), the curve's paint
 * is deferred to this one (coverageMask.ts `DeferredPaint`): one pass over the union of the two
 * boxes reads both masks and paints comb over curve (combOverCurve.frag), the two blends' result
 * up to one 8-bit rounding — one box pass fewer a drag frame (docs/performance.md, "Fourth pass").
 *
 * Allocation convention: each layer's texture and framebuffer are made at its first use and
 * again only when the drawing buffer's size changes (its contents are then undefined: the
 * caller redraws it whole).
 */
import combOverCurveFragment from './combOverCurve.frag?raw';
import {
  compositeFragment,
  compositeVertex,
  createDeferredPaint,
  type DeferredPaint,
  type PixelBox,
} from './coverageMask';
import { must } from './must';
import { createProgram } from './program';

/** Texture unit of a deferred curve paint's mask while the comb's paint reads it (0 is the layer's). */
const UNDER_UNIT = 2;

/** Which layer: 0 `rest`, 1 `all`. */
export type CombLayer = 0 | 1;

/** The comb's layers and their paint pass. */
export interface CombLayers {
  /** Draw into `layer`: bind it, scissor to `box`, clear the box to 0 when `clear`, MAX blending. */
  begin(layer: CombLayer, box: PixelBox, clear: boolean): void;
  /** Copy `rest` into `all` over `box` (texel for texel); leaves the canvas bound, no scissor. */
  copyRest(box: PixelBox): void;
  /**
   * Paint straight RGBA `color` through `layer` onto the canvas over `box`; leaves no scissor on.
   * With `under` pending (a curve's paint deferred to this one), one pass paints both, the comb
   * over the curve, over the union of the two boxes (combOverCurve.frag), and clears `under`:
   * the layer and `under`'s mask must both be right over that union (the layer is right
   * everywhere once brought up to date; `under`'s mask is cleared over the whole damage).
   */
  paint(
    layer: CombLayer,
    box: PixelBox,
    color: readonly [number, number, number, number],
    under?: DeferredPaint | null,
  ): void;
  /**
   * The layers' pipelines, built before a frame needs them (renderer.ts `warm`): `coverage`
   * draws into a 1 px layer of their own (MAX blending), copied to another, which is painted
   * transparent onto `target`; the two layers in use are not touched.
   */
  warm(target: WebGLFramebuffer, coverage: () => void): void;
  dispose(): void;
}

interface Layer {
  texture: WebGLTexture | null;
  fbo: WebGLFramebuffer | null;
  w: number;
  h: number;
}

/** Create the layers (textures made lazily, from the drawing buffer's size). */
export function createCombLayers(gl: WebGL2RenderingContext): CombLayers {
  const program = createProgram(gl, compositeVertex, compositeFragment, { label: 'comb composite' });
  const u = { mask: program.uniform('u_mask'), color: program.uniform('u_color') };
  const fused = createProgram(gl, compositeVertex, combOverCurveFragment, { label: 'comb over curve' });
  const uf = {
    mask: fused.uniform('u_mask'),
    color: fused.uniform('u_color'),
    under: fused.uniform('u_under'),
    underColor: fused.uniform('u_underColor'),
  };
  const union = new Int32Array(4);
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const layers: [Layer, Layer] = [
    { texture: null, fbo: null, w: 0, h: 0 },
    { texture: null, fbo: null, w: 0, h: 0 },
  ];

  const ready = (which: CombLayer): Layer => {
    const l = layers[which];
    const bw = gl.drawingBufferWidth;
    const bh = gl.drawingBufferHeight;
    if (l.texture && l.fbo && l.w === bw && l.h === bh) return l;
    return make(l, bw, bh);
  };

  /** (Re)make `l`'s texture at bw × bh, and its framebuffer if it has none. */
  const make = (l: Layer, bw: number, bh: number): Layer => {
    if (l.texture) gl.deleteTexture(l.texture);
    l.texture = must(gl.createTexture(), 'could not create a comb layer');
    l.fbo ??= must(gl.createFramebuffer(), 'could not create a framebuffer');
    l.w = bw;
    l.h = bh;
    gl.bindTexture(gl.TEXTURE_2D, l.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R8, bw, bh);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, l.fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, l.texture, 0);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost())
      throw new Error(`the comb's layer is not renderable (framebuffer status 0x${status.toString(16)})`);
    return l;
  };

  const box1 = new Int32Array(4); // the warm-up's 1 px box
  const warmUnder = createDeferredPaint(); // the warm-up's curve under the comb
  const scissor = (box: PixelBox) => {
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(box[0] ?? 0, box[1] ?? 0, box[2] ?? 0, box[3] ?? 0);
  };

  const drop = (l: Layer) => {
    if (l.texture) gl.deleteTexture(l.texture);
    if (l.fbo) gl.deleteFramebuffer(l.fbo);
    l.texture = null;
    l.fbo = null;
    l.w = 0;
    l.h = 0;
  };

  /** Blend coverage into a layer's channel: MAX, so a joint is not darker. */
  const coverageBlend = () => {
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.MAX);
    gl.blendFunc(gl.ONE, gl.ONE);
  };

  /** A paint onto `target` within `box`: the whole buffer's viewport, premultiplied over. */
  const beginPaint = (target: WebGLFramebuffer | null, box: PixelBox) => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    scissor(box);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  };

  /** Paint `color` through `texture` onto the canvas (or `target`), scissored to `box`. */
  const paintThrough = (
    texture: WebGLTexture | null,
    target: WebGLFramebuffer | null,
    box: PixelBox,
    color: readonly [number, number, number, number],
  ) => {
    beginPaint(target, box);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
    gl.uniform1i(u.mask, 0);
    gl.uniform4f(u.color, color[0], color[1], color[2], color[3]);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.disable(gl.SCISSOR_TEST);
  };

  /** Paint `color` through `texture` and `under`'s colour through its mask (combOverCurve.frag) onto `target`. */
  const paintOver = (
    texture: WebGLTexture | null,
    target: WebGLFramebuffer | null,
    box: PixelBox,
    color: readonly [number, number, number, number],
    under: DeferredPaint,
  ) => {
    const b = under.box;
    const bx0 = box[0] ?? 0;
    const by0 = box[1] ?? 0;
    const bx1 = bx0 + (box[2] ?? 0);
    const by1 = by0 + (box[3] ?? 0);
    const ux0 = b[0] ?? 0;
    const uy0 = b[1] ?? 0;
    const ux1 = ux0 + (b[2] ?? 0);
    const uy1 = uy0 + (b[3] ?? 0);
    const empty = bx1 <= bx0 || by1 <= by0;
    union[0] = empty ? ux0 : Math.min(bx0, ux0);
    union[1] = empty ? uy0 : Math.min(by0, uy0);
    union[2] = (empty ? ux1 : Math.max(bx1, ux1)) - (union[0] ?? 0);
    union[3] = (empty ? uy1 : Math.max(by1, uy1)) - (union[1] ?? 0);
    beginPaint(target, union);
    gl.activeTexture(gl.TEXTURE0 + UNDER_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, under.mask);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.useProgram(fused.program);
    gl.bindVertexArray(vao);
    gl.uniform1i(uf.mask, 0);
    gl.uniform1i(uf.under, UNDER_UNIT);
    gl.uniform4f(uf.color, color[0], color[1], color[2], color[3]);
    gl.uniform4f(uf.underColor, under.color[0], under.color[1], under.color[2], under.color[3]);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.activeTexture(gl.TEXTURE0 + UNDER_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.disable(gl.SCISSOR_TEST);
    under.pending = false;
  };

  return {
    begin(which, box, clear) {
      const l = ready(which);
      gl.bindFramebuffer(gl.FRAMEBUFFER, l.fbo);
      gl.viewport(0, 0, l.w, l.h);
      scissor(box);
      if (clear) {
        gl.clearColor(0, 0, 0, 0);
        gl.clear(gl.COLOR_BUFFER_BIT);
      }
      coverageBlend();
    },
    copyRest(box) {
      const from = ready(0);
      const to = ready(1);
      const x0 = box[0] ?? 0;
      const y0 = box[1] ?? 0;
      const x1 = x0 + (box[2] ?? 0);
      const y1 = y0 + (box[3] ?? 0);
      // The blit takes its rectangle from its arguments; a scissor would cut it again.
      gl.disable(gl.SCISSOR_TEST);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, from.fbo);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, to.fbo);
      gl.blitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    },
    paint(which, box, color, under = null) {
      if (under?.pending) paintOver(ready(which).texture, null, box, color, under);
      else paintThrough(ready(which).texture, null, box, color);
    },
    warm(target, coverage) {
      const a = make({ texture: null, fbo: null, w: 0, h: 0 }, 1, 1);
      const b = make({ texture: null, fbo: null, w: 0, h: 0 }, 1, 1);
      gl.bindFramebuffer(gl.FRAMEBUFFER, a.fbo);
      gl.viewport(0, 0, 1, 1);
      coverageBlend();
      coverage();
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, a.fbo);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, b.fbo);
      gl.blitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      box1[2] = 1;
      box1[3] = 1;
      paintThrough(b.texture, target, box1, [0, 0, 0, 0]);
      // and the paint with a curve's under it (its mask: `a`, transparent)
      warmUnder.mask = a.texture;
      warmUnder.box.set(box1);
      warmUnder.pending = true;
      paintOver(b.texture, target, box1, [0, 0, 0, 0], warmUnder);
      warmUnder.mask = null;
      drop(a);
      drop(b);
    },
    dispose() {
      program.dispose();
      fused.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      for (const l of layers) drop(l);
    },
  };
}
