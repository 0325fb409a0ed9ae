/**
 * An off-screen copy of the canvas's static part (grid, curves and the marks under the ones that
 * move): when only u moves (Play), the spline's thousands of vertices are not drawn again — the
 * layer is copied to the canvas (blitFramebuffer) and just the marks that changed are drawn over
 * it. An RGBA8 colour texture plus a stencil (the curve's once-per-pixel paint pass needs one),
 * the drawing buffer's size.
 *
 * Allocation convention: the attachments are reallocated only when the drawing buffer's size
 * changes.
 */
import { must } from './must';

/** The layer's framebuffer. */
export interface LayerCache {
  /** Bind the layer as the draw target, sized to the drawing buffer (viewport set). */
  bind(): WebGLFramebuffer;
  /** Copy the layer onto the canvas (the default framebuffer, left bound). */
  blitToCanvas(): void;
  dispose(): void;
}

/** Create the layer (attachments allocated on the first bind). */
export function createLayerCache(gl: WebGL2RenderingContext): LayerCache {
  let fbo: WebGLFramebuffer | null = must(gl.createFramebuffer(), 'could not create a framebuffer');
  let color: WebGLTexture | null = null;
  let stencil: WebGLRenderbuffer | null = null;
  let w = 0;
  let h = 0;

  const ensureSize = () => {
    const bw = gl.drawingBufferWidth;
    const bh = gl.drawingBufferHeight;
    if (color && bw === w && bh === h) return;
    if (color) gl.deleteTexture(color);
    if (stencil) gl.deleteRenderbuffer(stencil);
    w = bw;
    h = bh;
    color = must(gl.createTexture(), 'could not create the layer texture');
    gl.bindTexture(gl.TEXTURE_2D, color);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, w, h);
    gl.bindTexture(gl.TEXTURE_2D, null);
    stencil = must(gl.createRenderbuffer(), 'could not create the layer stencil');
    gl.bindRenderbuffer(gl.RENDERBUFFER, stencil);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH24_STENCIL8, w, h);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, stencil);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost())
      throw new Error(`the curve layer is not renderable (framebuffer status 0x${status.toString(16)})`);
  };

  return {
    bind() {
      const f = must(fbo, 'layer used after dispose');
      ensureSize();
      gl.bindFramebuffer(gl.FRAMEBUFFER, f);
      gl.viewport(0, 0, w, h);
      return f;
    },
    blitToCanvas() {
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fbo);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.blitFramebuffer(0, 0, w, h, 0, 0, w, h, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    },
    dispose() {
      if (fbo) gl.deleteFramebuffer(fbo);
      if (color) gl.deleteTexture(color);
      if (stencil) gl.deleteRenderbuffer(stencil);
      fbo = null;
      color = null;
      stencil = null;
    },
  };
}
