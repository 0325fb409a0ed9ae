/** The app as a whole in a real browser: first frame, sizing, context loss and restore, the 2D fallback. */

import { afterEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import { type App, finishApp } from '../../src/app/compose';
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../src/math/hermite';
import { type View, worldToCss, worldToDeviceBottomUp } from '../../src/math/space';
import { LECTURE_CANVAS_NAME } from '../../src/model/canvas/canvasName';
import { formatNumber, formatPoint } from '../../src/model/core/format';
import { CANVAS_COLOR, rgb } from '../../src/model/display/palette';
import { splineFromGeometry } from '../../src/model/spline/splineEdit';
import { defaultScene, sceneSegment } from '../../src/model/state/scene';
import { attachEmbedApi } from '../../src/ui/session/embedApi';
import { mountApp, mountBoot } from './appHarness';
import { frames, nextEvent } from './glHelpers';

const INK = rgb(CANVAS_COLOR.curve).map((c) => Math.round(c * 255));
/** Is this RGB(A) pixel the curve's colour (within anti-aliasing of its centre)? */
const isInk = (px: ArrayLike<number>, o = 0) =>
  Math.abs((px[o] ?? 0) - (INK[0] ?? 0)) +
    Math.abs((px[o + 1] ?? 0) - (INK[1] ?? 0)) +
    Math.abs((px[o + 2] ?? 0) - (INK[2] ?? 0)) <
  12;

/** The GL canvas's pixel under the CPU curve point p(t). */
function glPixelAt(gl: WebGL2RenderingContext, view: View, g: Geometry, t: number): Uint8Array {
  const [x, y] = worldToDeviceBottomUp(view, curvePoint(g, t, HERMITE_MATRIX));
  const px = new Uint8Array(4);
  gl.readPixels(Math.floor(x), Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/** The Canvas 2D canvas's pixel under the CPU curve point p(t) (getImageData is top-down). */
function canvas2dPixelAt(canvas: HTMLCanvasElement, view: View, g: Geometry, t: number): Uint8ClampedArray {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D context on the fallback canvas');
  const [x, y] = worldToCss(view, curvePoint(g, t, HERMITE_MATRIX));
  return ctx.getImageData(Math.floor(x * view.dpr), Math.floor(y * view.dpr), 1, 1).data;
}

/** Lose the context with WEBGL_lose_context; returns the extension to restore it. */
async function loseContext(gl: WebGL2RenderingContext): Promise<WEBGL_lose_context> {
  const ext = gl.getExtension('WEBGL_lose_context');
  if (!ext) throw new Error('WEBGL_lose_context is missing');
  const lost = nextEvent(gl.canvas as HTMLCanvasElement, 'webglcontextlost');
  ext.loseContext();
  await lost;
  // restoreContext() fails if called before the lost event has finished dispatching
  await new Promise((r) => setTimeout(r, 0));
  return ext;
}

/** Wait (in frames) until `ok()` or fail after `ms`. */
async function until(ok: () => boolean, ms: number, what: string): Promise<void> {
  const end = performance.now() + ms;
  while (!ok()) {
    if (performance.now() > end) throw new Error(`timed out waiting for ${what}`);
    await frames(1);
  }
}

/** While the context is lost, edit: t, a table entry; the panels must follow (frames run). */
async function editWhileLost(a: App): Promise<Geometry> {
  await until(() => (document.querySelector('#matrix-tex')?.textContent ?? '').includes('1.50'), 10_000, 'KaTeX');
  const framesBefore = a.loop.frames;
  a.store.dispatch({ type: 'setU', u: 0.2 });
  a.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.25, 0.35] });
  await frames(3);
  expect(a.loop.frames, 'frames run while the context is lost').toBeGreaterThan(framesBefore);
  const g = sceneSegment(a.store.state.scene);
  expect(document.getElementById('pt')?.textContent).toBe(formatPoint(curvePoint(g, 0.2, HERMITE_MATRIX)));
  expect(document.querySelector<HTMLInputElement>('input[data-key="p0.x"]')?.value).toBe(formatNumber(-1.25));
  expect(document.getElementById('matrix-tex')?.textContent).toContain(formatNumber(0.35));
  return g;
}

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
    app.store.dispatch({ type: 'setU', u: 0.1 }); // keep the p(t) marker away from p(0.5)
    await frames(2);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    const canvas = gl.canvas as HTMLCanvasElement;
    expect(canvas.width).toBe(Math.round(canvas.clientWidth * devicePixelRatio));
    expect(app.firstCurveFrameAt).toBeGreaterThan(0);
    const [x, y] = worldToDeviceBottomUp(
      app.view,
      curvePoint(sceneSegment(app.store.state.scene), 0.5, HERMITE_MATRIX),
    );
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

  it('while the context is lost the panels stay live and the canvas says so; restored, GL draws the edits', async () => {
    app = mountApp({ restoreTimeoutMs: 60_000 });
    await frames(2);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    const ext = await loseContext(gl);
    expect(app.renderer).toBe('lost');
    const message = document.getElementById('gl-error');
    expect(message?.hidden).toBe(false);
    expect(message?.textContent).toContain('The GPU view was lost; reconnecting');
    const g = await editWhileLost(app);
    const restored = nextEvent(gl.canvas as HTMLCanvasElement, 'webglcontextrestored');
    ext.restoreContext();
    await restored;
    await frames(2);
    expect(app.renderer).toBe('gl');
    expect(app.gl).toBe(gl);
    expect(message?.hidden).toBe(true);
    expect(document.getElementById('renderer-note')?.hidden).toBe(true);
    // the curve drawn after the restore is the edited one
    expect(isInk(glPixelAt(gl, app.view, g, 0.6)), 'GL pixel on the edited curve').toBe(true);
  });

  it('a context that does not come back: Canvas 2D takes over, says why, and draws the edited curve', async () => {
    app = mountApp({ restoreTimeoutMs: 300 });
    await frames(2);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    await loseContext(gl);
    const g = await editWhileLost(app);
    const a = app;
    await until(() => a.renderer === '2d', 5_000, 'the Canvas 2D fallback');
    await frames(2);
    expect(app.gl).toBeNull();
    const canvas2d = document.getElementById('canvas-2d') as HTMLCanvasElement;
    expect(app.canvas).toBe(canvas2d);
    expect(canvas2d.hidden).toBe(false);
    expect(canvas2d.width).toBe(Math.round(canvas2d.clientWidth * devicePixelRatio));
    const note = document.getElementById('renderer-note');
    expect(note?.hidden).toBe(false);
    expect(note?.textContent).toMatch(/GPU view off: the WebGL context was lost and did not come back/);
    expect(document.getElementById('gl-error')?.hidden).toBe(true);
    expect(isInk(canvas2dPixelAt(canvas2d, app.view, g, 0.6)), '2D pixel on the edited curve').toBe(true);
    // and it keeps following edits
    app.store.dispatch({ type: 'setEntry', key: 'p1', value: [1.2, -0.6] });
    await frames(2);
    const g2 = sceneSegment(app.store.state.scene);
    expect(isInk(canvas2dPixelAt(canvas2d, app.view, g2, 0.85)), '2D pixel after a later edit').toBe(true);
  });

  it('a shader that fails to build: Canvas 2D takes over and the note says why', async () => {
    const proto = WebGL2RenderingContext.prototype;
    const getShaderParameter = proto.getShaderParameter;
    const getShaderInfoLog = proto.getShaderInfoLog;
    // Every shader "fails" with a driver-style log (the real sources compile fine here).
    proto.getShaderParameter = function (this: WebGL2RenderingContext, shader: WebGLShader, pname: GLenum) {
      return pname === this.COMPILE_STATUS ? false : getShaderParameter.call(this, shader, pname);
    };
    proto.getShaderInfoLog = () => "ERROR: 0:12: 'u_basis' : undeclared identifier";
    const errors: unknown[] = [];
    const consoleError = console.error;
    console.error = (...args: unknown[]) => errors.push(args.join(' '));
    try {
      app = mountApp();
    } finally {
      proto.getShaderParameter = getShaderParameter;
      proto.getShaderInfoLog = getShaderInfoLog;
      console.error = consoleError;
    }
    await frames(2);
    expect(app.renderer).toBe('2d');
    expect(document.getElementById('renderer-note')?.textContent).toContain(
      'GPU view off: the WebGL2 renderer failed to build (grid vertex shader failed to compile)',
    );
    // the full message, with the source line, goes to the console
    expect(String(errors[0])).toContain('12 |');
    app.store.dispatch({ type: 'setU', u: 0.1 });
    await frames(2);
    const canvas2d = document.getElementById('canvas-2d') as HTMLCanvasElement;
    expect(isInk(canvas2dPixelAt(canvas2d, app.view, sceneSegment(app.store.state.scene), 0.5))).toBe(true);
  });

  it('the canvas is named for what it shows: the lecture segment, a spline, the Linear step', async () => {
    app = mountApp();
    await frames(1);
    const names = () => ['canvas', 'canvas-2d'].map((id) => document.getElementById(id)?.getAttribute('aria-label'));
    expect(names()).toEqual([LECTURE_CANVAS_NAME, LECTURE_CANVAS_NAME]);
    const knot = (x: number, y: number) => ({
      p: [x, y] as const,
      in: [1, 0] as const,
      out: [1, 0] as const,
      join: 'C1' as const,
    });
    const spline = {
      closed: false,
      rule: { kind: 'catmull-rom' as const, alpha: 0.5 },
      knots: [knot(-1, 0), knot(0, 1), knot(1, 0)],
    };
    app.store.dispatch({ type: 'setScene', scene: { ...app.store.state.scene, spline, u: 0.5 } });
    await frames(1);
    for (const n of names()) expect(n).toContain('a spline of 2 Hermite segments through knots 0 to 2');
    app.store.dispatch({
      type: 'setScene',
      scene: { ...app.store.state.scene, spline: splineFromGeometry(sceneSegment(defaultScene())), mode: 'linear' },
    });
    await frames(1);
    for (const n of names()) expect(n).toContain('the line p(t)');
  });

  it('renderer 2d: no WebGL context at all, the note says why, the curve is drawn in 2D', async () => {
    app = mountApp({ renderer: '2d' });
    await frames(2);
    expect(app.renderer).toBe('2d');
    expect(app.gl).toBeNull();
    expect(document.getElementById('renderer-note')?.textContent).toContain('renderer=2d');
    const canvas2d = document.getElementById('canvas-2d') as HTMLCanvasElement;
    expect(getComputedStyle(document.getElementById('canvas') as HTMLElement).visibility).toBe('hidden');
    app.store.dispatch({ type: 'setU', u: 0.1 }); // keep the p(t) marker away from p(0.5)
    await frames(2);
    expect(isInk(canvas2dPixelAt(canvas2d, app.view, sceneSegment(app.store.state.scene), 0.5))).toBe(true);
    expect(app.firstCurveFrameAt).toBeGreaterThan(0);
  });
});

describe('starting in two stages (main.ts: firstFramesSvg)', () => {
  const canvas2d = () => document.getElementById('canvas-2d') as HTMLCanvasElement;
  const standIn = () => document.getElementById('stand-in') as HTMLElement;
  const contextsMade = () => performance.getEntriesByName('hermite:getContext-start').length;

  /** The stand-in's SVG, rasterised as an image, at the CPU curve points p(t). */
  async function standInPixels(view: View, g: Geometry, ts: readonly number[]): Promise<Uint8ClampedArray[]> {
    const svg = standIn().querySelector('svg');
    if (!svg) throw new Error('the stand-in has no SVG');
    const img = new Image();
    img.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(new XMLSerializer().serializeToString(svg))}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = Math.round(view.cssWidth);
    c.height = Math.round(view.cssHeight);
    const ctx = c.getContext('2d', { willReadFrequently: true });
    if (!ctx) throw new Error('no 2D context');
    ctx.drawImage(img, 0, 0);
    return ts.map((t) => {
      const [x, y] = worldToCss(view, curvePoint(g, t, HERMITE_MATRIX));
      return ctx.getImageData(Math.floor(x), Math.floor(y), 1, 1).data;
    });
  }

  it('draws the first frame as an SVG stand-in before any GL context exists; the GL view takes over once its frame is done', async () => {
    performance.clearMarks('hermite:getContext-start');
    const boot = mountBoot({ firstFramesSvg: true });
    expect(Number.isFinite(boot.firstCurveFrameAt), 'the first frame is drawn at once').toBe(true);
    expect(contextsMade(), 'no GL context before finish()').toBe(0);
    expect(standIn().hidden).toBe(false);
    expect(canvas2d().hidden, 'no canvas is the stand-in').toBe(true);
    // a picture of the GL canvas, which keeps the canvas's name for assistive tech
    expect(standIn().getAttribute('aria-hidden')).toBe('true');
    const svg = standIn().querySelector('svg');
    expect(svg?.getAttribute('width')).toBe(String(Math.round(boot.view.cssWidth * 100) / 100));
    const box = standIn().getBoundingClientRect();
    const canvasBox = (document.getElementById('canvas') as HTMLCanvasElement).getBoundingClientRect();
    expect([box.left, box.top, box.width, box.height]).toEqual([
      canvasBox.left,
      canvasBox.top,
      canvasBox.width,
      canvasBox.height,
    ]);
    const g = sceneSegment(boot.store.state.scene);
    const ts = [0.2, 0.85];
    const px = await standInPixels(boot.view, g, ts);
    for (const [i, p] of px.entries()) expect(isInk(p), `stand-in at t=${ts[i]}`).toBe(true);
    // and not everywhere: a point well off the curve is background
    const off = await standInPixels(
      boot.view,
      { ...g, p0: [g.p0[0], g.p0[1] + 1.5], p1: [g.p1[0], g.p1[1] + 1.5] },
      [0.5],
    );
    expect(isInk(off[0] ?? []), 'background off the curve').toBe(false);

    app = finishApp(boot);
    expect(contextsMade()).toBe(1);
    expect(app.renderer).toBe('gl');
    const a = app;
    await until(() => !a.warming, 10_000, 'the GL view to replace the stand-in');
    expect(standIn().hidden).toBe(true);
    expect(standIn().childElementCount, 'the stand-in is emptied').toBe(0);
    expect(document.getElementById('renderer-note')?.hidden, 'no "GPU view off" note').toBe(true);
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    for (const t of ts) expect(isInk(glPixelAt(gl, app.view, g, t)), `GL view at t=${t}`).toBe(true);
  });

  it('the idle warm-up waits after the view shows, then goes piece by piece, each sent at once (a fence and a flush); gl-warmed waits for the last fence', async () => {
    performance.clearMarks('hermite:gl-warmed');
    const boot = mountBoot({ firstFramesSvg: true });
    const a = finishApp(boot);
    app = a;
    const gl = a.gl;
    if (!gl) throw new Error('no WebGL2');
    // The order of the calls that matter, and a fence held unsignalled for its first 5 polls.
    const calls: string[] = [];
    let fence: WebGLSync | null = null;
    let polls = 0;
    let warmFences = 0; // the stand-in's fences come while it shows; the warm-up's pieces' after
    const fenceSync = gl.fenceSync.bind(gl);
    const flush = gl.flush.bind(gl);
    const status = gl.getSyncParameter.bind(gl);
    const drawArrays = gl.drawArrays.bind(gl);
    gl.fenceSync = (c, f) => {
      const made = fenceSync(c, f);
      if (!a.warming) warmFences++;
      if (!fence && !a.warming) fence = made;
      calls.push('fence');
      return made;
    };
    gl.flush = () => {
      calls.push('flush');
      flush();
    };
    gl.drawArrays = (m, first, n) => {
      if (calls.at(-1) !== 'draw') calls.push('draw');
      drawArrays(m, first, n);
    };
    gl.getSyncParameter = (s, p) => {
      if (s !== fence || p !== gl.SYNC_STATUS) return status(s, p);
      polls++;
      return polls <= 5 ? gl.UNSIGNALED : status(s, p);
    };
    const warmed = () => performance.getEntriesByName('hermite:gl-warmed').length > 0;
    // Not at the first idle moment after the view shows, but once no frame has come for a while
    // (a reload then finds the GPU idle): with the page's clock held, idle moments pass and no
    // piece is sent; the clock let go, the first piece comes.
    await until(() => !a.warming, 10_000, 'the GL view to replace the stand-in');
    const now = performance.now.bind(performance);
    const held = now();
    performance.now = () => held;
    try {
      for (let i = 0; i < 3; i++) await new Promise((r) => requestIdleCallback(r));
      expect(warmFences, 'no warm-up at the idle moments after the view showed').toBe(0);
    } finally {
      performance.now = now;
    }
    await until(() => polls > 0, 10_000, 'the warm-up');
    // the first piece's draws, then at once its fence and a flush, in one task
    expect(calls.join(' ')).toMatch(/draw fence flush$/);
    // the next piece waits for the GPU to have run this one
    await until(() => polls > 5, 5_000, 'the held fence');
    expect(warmFences, 'one piece while its fence is held').toBe(1);
    expect(warmed(), 'no mark while the GPU has not run it').toBe(false);
    await until(warmed, 5_000, 'the gl-warmed mark');
    expect(warmFences, 'four pieces: the curve, the marks, the dots and shapes, the comb').toBe(4);
  });

  it('a GL view that cannot start: Canvas 2D replaces the stand-in in the same task, and the note says why', async () => {
    const boot = mountBoot({ firstFramesSvg: true });
    const proto = HTMLCanvasElement.prototype;
    const getContext = proto.getContext;
    proto.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      if (kind === 'webgl2') return null;
      return (getContext as (k: string, ...r: unknown[]) => RenderingContext | null).call(this, kind, ...rest);
    } as typeof proto.getContext;
    try {
      app = finishApp(boot);
    } finally {
      proto.getContext = getContext;
    }
    expect(app.renderer).toBe('2d');
    expect(app.warming).toBe(false);
    expect(standIn().hidden).toBe(true);
    expect(canvas2d().hidden).toBe(false);
    // drawn already, before any animation frame: no blank frame between the stand-in and Canvas 2D
    const g = sceneSegment(app.store.state.scene);
    expect(isInk(canvas2dPixelAt(canvas2d(), app.view, g, 0.5)), 'Canvas 2D drawn in the same task').toBe(true);
    expect(document.getElementById('renderer-note')?.textContent).toContain('did not provide WebGL2');
    app.store.dispatch({ type: 'setEntry', key: 'p1', value: [1.2, -0.6] });
    await frames(2);
    expect(isInk(canvas2dPixelAt(canvas2d(), app.view, sceneSegment(app.store.state.scene), 0.85))).toBe(true);
  });

  it('embed: messages the parent posted while the app was starting are read first, in order, by the same rules', () => {
    app = mountApp();
    expect(window.parent, 'the test page runs in an iframe, so it has a parent').not.toBe(window);
    // Answers go to the parent at this (wrong) origin, so the browser drops them: nothing reaches the runner.
    const from = (data: unknown, source: Window | null = window.parent) =>
      new MessageEvent('message', { data, origin: 'https://lms.example', source });
    const early = [
      from({ hermiteLab: 1, type: 'setStep', id: 1, step: 3 }),
      from({ hermiteLab: 1, type: 'setStep', id: 2, step: 5 }, window), // not the parent: ignored
      from({ hermiteLab: 1, type: 'getScene', id: 3 }),
    ];
    const api = attachEmbedApi(window, app.store, app.panels.tools, { panels: [] }, early);
    try {
      expect(app.store.state.step).toBe(3);
      expect(api.answered).toBe(2);
      expect(api.ignored).toBe(1);
    } finally {
      api.dispose();
    }
  });
});
