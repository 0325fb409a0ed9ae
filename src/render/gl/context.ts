/** WebGL2 context creation and the reason when there is none. */

/** The attributes every Hermite Lab context uses: no MSAA (≈9× slower in software GL; the
 * shaders anti-alias), no depth, a stencil (so a curve paints each pixel once), opaque,
 * premultiplied, and a buffer kept for readPixels/PNG export. */
export const CONTEXT_ATTRIBUTES: WebGLContextAttributes = {
  alpha: false,
  antialias: false,
  depth: false,
  stencil: true, // the curve's once-per-pixel composite (gl/coverageMask.ts)
  premultipliedAlpha: true,
  preserveDrawingBuffer: true,
  powerPreference: 'high-performance',
};

/** A context, or a sentence for the user explaining why there is none. */
export type ContextResult =
  | { readonly ok: true; readonly gl: WebGL2RenderingContext }
  | { readonly ok: false; readonly message: string };

/** Get a WebGL2 context for `canvas`. */
export function createContext(canvas: HTMLCanvasElement): ContextResult {
  let gl: WebGL2RenderingContext | null = null;
  try {
    gl = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
  } catch {
    gl = null;
  }
  if (!gl) {
    return {
      ok: false,
      message:
        'Hermite Lab needs WebGL2 to draw the curve, and this browser did not provide it. ' +
        'Try a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration is on.',
    };
  }
  return { ok: true, gl };
}

/** The unmasked renderer string (e.g. "ANGLE (Google, Vulkan … SwiftShader …)"), when exposed. */
export function rendererName(gl: WebGL2RenderingContext): string {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const name = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  return String(name);
}
