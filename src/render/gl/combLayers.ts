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
 * Allocation convention: each layer's texture and framebuffer are made at its first use and
 * again only when the drawing buffer's size changes (its contents are then undefined: the
 * caller redraws it whole).
 */
import { compositeFragment, compositeVertex, type PixelBox } from './coverageMask';
import { must } from './must';
import { createProgram } from './program';

/** Which layer: 0 `rest`, 1 `all`. */
export type CombLayer = 0 | 1;

/** The comb's layers and their paint pass. */
export interface CombLayers {
  /** Draw into `layer`: bind it, scissor to `box`, clear the box to 0 when `clear`, MAX blending. */
  begin(layer: CombLayer, box: PixelBox, clear: boolean): void;
  /** Copy `rest` into `all` over `box` (texel for texel); leaves the canvas bound, no scissor. */
  copyRest(box: PixelBox): void;
  /** Paint straight RGBA `color` through `layer` onto the canvas over `box`; leaves no scissor on. */
  paint(layer: CombLayer, box: PixelBox, color: readonly [number, number, number, number]): void;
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

  /** Paint `color` through `texture` onto the canvas (or `target`), scissored to `box`. */
  const paintThrough = (
    texture: WebGLTexture | null,
    target: WebGLFramebuffer | null,
    box: PixelBox,
    color: readonly [number, number, number, number],
  ) => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    scissor(box);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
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
    paint(which, box, color) {
      paintThrough(ready(which).texture, null, box, color);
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
      drop(a);
      drop(b);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
      for (const l of layers) drop(l);
    },
  };
}
