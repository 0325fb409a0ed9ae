/** The app as a whole in a real browser: first frame, sizing, context loss and restore. */
import { afterEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import type { App } from '../../src/app';
import { curvePoint } from '../../src/math/hermite';
import { worldToDeviceBottomUp } from '../../src/math/space';
import { CANVAS_COLOR, rgb } from '../../src/model/palette';
import { mountApp } from './appHarness';
import { frames, nextEvent } from './glHelpers';

let app: App | undefined;
afterEach(() => {
  app?.dispose();
  app = undefined;
});

function pixels(gl: WebGL2RenderingContext): Uint8Array {
  const px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

describe('app', () => {
  it('draws the default curve: the pixel at the CPU p(0.5) is curve-coloured', async () => {
    app = mountApp();
    app.store.dispatch({ type: 'setT', t: 0.1 }); // keep the p(t) marker away from p(0.5)
    await frames(2);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    const canvas = gl.canvas as HTMLCanvasElement;
    expect(canvas.width).toBe(Math.round(canvas.clientWidth * devicePixelRatio));
    expect(app.firstCurveFrameAt).toBeGreaterThan(0);
    const [x, y] = worldToDeviceBottomUp(app.view, curvePoint(app.store.state.scene.geometry, 0.5));
    const px = new Uint8Array(4);
    gl.readPixels(Math.floor(x), Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const ink = rgb(CANVAS_COLOR.curve).map((c) => Math.round(c * 255));
    expect(Math.abs(px[0]! - ink[0]!) + Math.abs(px[1]! - ink[1]!) + Math.abs(px[2]! - ink[2]!)).toBeLessThan(12);
  });

  it('follows the element size', async () => {
    app = mountApp();
    await frames(2);
    await page.viewport(900, 700);
    await frames(3);
    const canvas = app.gl?.canvas as HTMLCanvasElement;
    expect(canvas.width).toBe(Math.round(canvas.clientWidth * devicePixelRatio));
    expect(canvas.height).toBe(Math.round(canvas.clientHeight * devicePixelRatio));
    await page.viewport(1280, 800);
  });

  it('survives context loss: lose + restore gives identical pixels', async () => {
    app = mountApp();
    await frames(2);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    const before = pixels(gl);
    const ext = gl.getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('WEBGL_lose_context is missing');
    const canvas = gl.canvas as HTMLCanvasElement;
    const lost = nextEvent(canvas, 'webglcontextlost');
    ext.loseContext();
    await lost;
    // restoreContext() fails if called before the lost event has finished dispatching
    await new Promise((r) => setTimeout(r, 0));
    expect(gl.isContextLost()).toBe(true);
    const restored = nextEvent(canvas, 'webglcontextrestored');
    ext.restoreContext();
    await restored;
    const framesBefore = app.loop.frames;
    await frames(2);
    expect(app.loop.frames).toBeGreaterThan(framesBefore);
    const after = pixels(gl);
    expect(after.length).toBe(before.length);
    let differing = 0;
    for (let i = 0; i < after.length; i++) if (after[i] !== before[i]) differing++;
    expect(differing).toBe(0);
    // and the curve is really there again (not two identical blank frames)
    let dark = 0;
    for (let i = 0; i < after.length; i += 4) if (after[i]! < 80) dark++;
    expect(dark).toBeGreaterThan(500);
  });
});
