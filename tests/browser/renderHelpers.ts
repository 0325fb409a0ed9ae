/**
 * Drawing a display list with either renderer on a fresh canvas and reading its pixels back, for
 * the tests that compare renderers with the CPU maths and with each other.
 */
import { fitView, type View } from '../../src/math/space';
import type { DisplayList } from '../../src/model/display/display';
import { WORLD_FRAME } from '../../src/model/state/scene';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { createGlRenderer } from '../../src/render/gl/renderer';
import type { Renderer } from '../../src/render/renderer';
import { makeCanvas, webgl2 } from './glHelpers';

/** The canvas the pixel tests draw on: the lecture's world frame on 480×320 CSS px, ratio 1. */
export const PIXEL_VIEW: View = fitView(WORLD_FRAME, 480, 320, 1);

/** Which renderer draws: WebGL2 or the Canvas 2D fallback. */
export type RendererKind = 'gl' | '2d';

/**
 * Draw `list` in `view` (device pixel ratio 1) with one renderer on a fresh canvas of the view's
 * size; RGBA rows top-down (readPixels' bottom-up rows are flipped).
 */
export function renderPixels(kind: RendererKind, list: DisplayList, view: View): Uint8ClampedArray {
  const w = view.cssWidth;
  const h = view.cssHeight;
  const canvas = makeCanvas(w, h);
  let renderer: Renderer;
  let read: () => Uint8ClampedArray;
  if (kind === 'gl') {
    const gl = webgl2(canvas);
    renderer = createGlRenderer(gl);
    read = () => {
      const bottomUp = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
      const out = new Uint8ClampedArray(w * h * 4);
      for (let j = 0; j < h; j++) out.set(bottomUp.subarray((h - 1 - j) * w * 4, (h - j) * w * 4), j * w * 4);
      return out;
    };
  } else {
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no Canvas 2D');
    renderer = createCanvas2dRenderer(ctx);
    read = () => ctx.getImageData(0, 0, w, h).data;
  }
  renderer.draw(list, view);
  const px = read();
  renderer.dispose();
  canvas.remove();
  return px;
}

/**
 * How many pixels of two same-sized RGBA images differ by more than `tolerance` in a colour
 * channel: the renderer-agreement tests allow only anti-aliased edges to differ.
 */
export function farPixels(a: ArrayLike<number>, b: ArrayLike<number>, tolerance = 64): number {
  let far = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.max(
      Math.abs((a[i] ?? 0) - (b[i] ?? 0)),
      Math.abs((a[i + 1] ?? 0) - (b[i + 1] ?? 0)),
      Math.abs((a[i + 2] ?? 0) - (b[i + 2] ?? 0)),
    );
    if (d > tolerance) far++;
  }
  return far;
}
