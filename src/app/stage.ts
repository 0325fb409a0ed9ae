/**
 * Part of the composition root: which renderer draws the canvas, and what happens when the GPU
 * goes away. WebGL2 when it is available; Canvas 2D when getContext('webgl2') fails, a shader
 * fails to build, the link says `renderer=2d`, or the context is lost and not restored within
 * `restoreTimeoutMs`. While the context is lost the app keeps running its frames (the panels are
 * CPU maths) and the canvas says it is reconnecting.
 *
 * The first frames can be an SVG stand-in (`standIn`: boot.ts drew it with ui/svgStandIn.ts, the
 * same display list as Save SVG) while the GL view starts: software GL (SwiftShader) compiles each
 * pipeline at its first draw, ~50 ms apiece, so a GL first frame reaches the screen ~150 ms after
 * it was drawn. The stand-in covers the GL canvas until a fence says the GL view's latest frame
 * has finished, then it goes and the GL view shows. If the GL view cannot start, Canvas 2D takes
 * over from the stand-in.
 *
 * Once the GL view shows, the renderer warms up while the page is idle (Renderer.warm: every
 * pipeline a frame can draw but the grid's, invisibly), so the frame that first draws a long
 * spline — a file import — or first shows the dots or the comb — the clicker's speed step — does
 * not build them too (docs/performance.md, the import section and "The clicker"); a
 * `hermite:gl-warmed` performance mark says the GPU has run it. It goes piece by piece, each
 * piece at an idle moment once the GPU has run the last and the stage has drawn nothing for
 * WARM_QUIET_MS: run at the first idle moment, its pipelines kept the GPU process busy for a few
 * hundred ms just when a reload or a link followed in the same tab started the next page, whose
 * first frame waited for them (docs/performance.md, "The first frame after the warm-up came in").
 * While frames come (a clicker, a drag, Play) it waits, so none of them waits for it either.
 *
 * Once on Canvas 2D the app stays there, even if the GL context comes back later: a context
 * that was lost once is likely to be lost again, and switching back and forth would flicker.
 * Reloading the page tries WebGL2 again.
 *
 * A canvas that has had getContext('webgl2') cannot give a '2d' context, so the 2D renderer
 * draws on a second canvas stacked over the first (index.html's #canvas-2d); pointer input is
 * attached to both, and only the visible one receives events.
 */

import type { View } from '../math/space';
import type { DisplayList } from '../model/display/display';
import { createCanvas2dRenderer } from '../render/canvas2d/renderer';
import { createContext } from '../render/gl/context';
import { createGlRenderer, MARKS_PER_FRAME } from '../render/gl/renderer';
import type { Renderer } from '../render/renderer';
import { foldedLog, showGlFailure } from '../ui/canvas/glError';
import { createMarkLayer } from '../ui/canvas/markLayer';

/** What draws the canvas now: WebGL2, nothing while the context is lost, Canvas 2D, or nothing at all. */
export type StageKind = 'gl' | 'lost' | '2d' | 'none';

/** The elements the stage uses (see index.html). */
export interface StageElements {
  /** The WebGL2 canvas. */
  readonly canvas: HTMLCanvasElement;
  /** The Canvas 2D canvas, stacked over `canvas`, hidden until used. */
  readonly canvas2d: HTMLCanvasElement;
  /** A message over the canvas (context lost; nothing can draw). */
  readonly glError: HTMLElement;
  /** A small persistent note: the GPU view is off, and why. */
  readonly rendererNote: HTMLElement;
}

/** How the stage starts. */
export interface StageOptions {
  /** Start on Canvas 2D without trying WebGL2 (`renderer=2d` in the link). */
  readonly force2d: boolean;
  /** Milliseconds to wait for a lost context to come back before switching to Canvas 2D. */
  readonly restoreTimeoutMs: number;
  /** Curve samples for the GL renderer. */
  readonly segments: number;
  /** The SVG stand-in that drew the first frames (boot.ts): it stays up until the GL view's first frame has finished (above). */
  readonly standIn?: Renderer | null;
  /** Ask for a frame (the stage changed what it can draw). */
  invalidate(): void;
}

/** The canvas area. */
export interface Stage {
  readonly kind: StageKind;
  /** The WebGL2 context while it is the renderer (also while it is lost), else null. */
  readonly gl: WebGL2RenderingContext | null;
  /** The canvas on screen (size it, export it). */
  readonly canvas: HTMLCanvasElement;
  /** Why the GPU view is off ('' while it is on). */
  readonly reason: string;
  /** Draw the list; false when nothing could be drawn (context lost, no renderer). */
  draw(list: DisplayList, view: View): boolean;
  /** True while the SVG stand-in covers a GL view that is still starting. */
  readonly warming: boolean;
  /**
   * Wait until the last frame is rasterised: a 1-pixel readback of the canvas on screen (GL
   * readPixels, Canvas 2D getImageData). The bench's per-frame sync, the same for both renderers.
   */
  sync(): void;
  /** Draw now what the last frame left for the next ones (Renderer.settle), before the canvas is read. */
  settle(): void;
  /** Rebuild the GL renderer with `segments` curve samples (the bench's N). */
  setSegments(segments: number): void;
  /**
   * The canvas on screen holding the whole picture: while the moving marks' layer shows
   * (ui/canvas/markLayer.ts), the last list is first drawn whole into the canvas, at once (Save PNG).
   */
  whole(): HTMLCanvasElement;
  /** The moving marks' layer canvas while it shows, else null (tests). */
  readonly markLayer: HTMLCanvasElement | null;
  dispose(): void;
}

/** Default wait for a lost context (ms): long enough for a driver reset, short enough to notice. */
export const RESTORE_TIMEOUT_MS = 2500;
/** Longest wait (ms) for an idle moment to warm the GL renderer in. */
const WARM_TIMEOUT_MS = 3000;
/**
 * Time (ms) without a frame before a warm-up piece is sent: a page reopened within it of its
 * last frame (a reload, a link followed) finds the GPU idle. A file import, which the warm-up is
 * for, takes a file picker first.
 */
const WARM_QUIET_MS = 1500;

const firstLine = (s: string) => (s.split('\n')[0] ?? s).replace(/:\s*$/, '');

/** Choose and build the renderer for the canvas area. */
export function createStage(el: StageElements, options: StageOptions): Stage {
  let kind: StageKind = 'none';
  let gl: WebGL2RenderingContext | null = null;
  let renderer: Renderer | null = null;
  let segments = options.segments;
  let reason = '';
  let timer = 0;
  // The SVG stand-in while the GL view starts, the fence of the GL view's latest frame then, and
  // the timer that polls it.
  let warm: Renderer | null = options.standIn ?? null;
  let fence: WebGLSync | null = null;
  let poll = 0;
  let ctx2d: CanvasRenderingContext2D | null = null;
  const pixel = new Uint8Array(4);
  // The moving marks' layer over the GL canvas (markLayer.ts), and the last list and view drawn.
  const layer = createMarkLayer(el.canvas, () => options.invalidate());
  let lastList: DisplayList | null = null;
  let lastView: View | null = null;
  // The idle callback (or, without requestIdleCallback, the timer) that will warm the GL renderer.
  let warmIdle = 0;
  let warmTimer = 0;
  // The warm-up's next piece, the fence of the last one and the timer that polls it.
  let warmPiece = 0;
  let warmFence: WebGLSync | null = null;
  let warmPoll = 0;
  // When the stage last drew, or the GL view showed (performance.now()): a warm-up piece waits
  // WARM_QUIET_MS after it.
  let lastDrawAt = 0;
  const cancelWarmUp = () => {
    if (warmIdle) window.cancelIdleCallback(warmIdle);
    clearTimeout(warmTimer);
    clearTimeout(warmPoll);
    warmIdle = 0;
    warmTimer = 0;
    warmPoll = 0;
    if (warmFence && gl && !gl.isContextLost()) gl.deleteSync(warmFence);
    warmFence = null;
  };
  const checkWarmFence = () => {
    warmPoll = 0;
    if (!warmFence || !gl) return;
    if (gl.getSyncParameter(warmFence, gl.SYNC_STATUS) !== gl.SIGNALED) {
      warmPoll = window.setTimeout(checkWarmFence, 16);
      return;
    }
    gl.deleteSync(warmFence);
    warmFence = null;
    warmPiece++;
    whenIdle(runWarmPiece);
  };
  /** Run `f` at the next idle moment (or, without requestIdleCallback, after a timer). */
  const whenIdle = (f: () => void) => {
    if (typeof window.requestIdleCallback === 'function')
      warmIdle = window.requestIdleCallback(f, { timeout: WARM_TIMEOUT_MS });
    else warmTimer = window.setTimeout(f, 250);
  };
  /** Warm-up piece `warmPiece`, or the mark once none is left (see the top). */
  const runWarmPiece = () => {
    warmIdle = 0;
    warmTimer = 0;
    if (warm) return warmUpSoon(); // the GL view's first frame is still on its way
    const rest = WARM_QUIET_MS - (performance.now() - lastDrawAt);
    if (rest > 1) {
      warmTimer = window.setTimeout(() => whenIdle(runWarmPiece), rest);
      return;
    }
    if (kind !== 'gl' || !gl || gl.isContextLost() || !renderer?.warm) return;
    if (!renderer.warm(warmPiece)) {
      performance.mark('hermite:gl-warmed');
      return;
    }
    // A fence and a flush make the GPU run the piece now, while the page is idle: without them
    // ANGLE keeps its draws queued until the next frame's readback, and that frame — the first
    // step change, often — waits ~130 ms for the pipelines (docs/performance.md).
    warmFence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    checkWarmFence();
  };
  /** Warm the GL renderer from its first piece, once the stand-in has gone and the stage is quiet (see the top). */
  const warmUpSoon = () => {
    cancelWarmUp();
    warmPiece = 0;
    whenIdle(runWarmPiece);
  };

  const message = (text: string | null) => {
    el.glError.textContent = text ?? '';
    el.glError.hidden = text === null;
  };

  /** The stand-in's time is over: the GL view shows, or Canvas 2D takes over (to2d). */
  const endWarm = () => {
    clearTimeout(poll);
    poll = 0;
    if (fence && gl && !gl.isContextLost()) gl.deleteSync(fence);
    fence = null;
    if (!warm) return;
    warm.dispose();
    warm = null;
  };
  const checkFence = () => {
    poll = 0;
    if (!warm || !gl || !fence) return;
    if (gl.getSyncParameter(fence, gl.SYNC_STATUS) === gl.SIGNALED) {
      endWarm();
      lastDrawAt = performance.now(); // the GL view's first frame reaches the screen now
      performance.mark('hermite:gl-view-shown');
    } else poll = window.setTimeout(checkFence, 16);
  };

  /** Switch to Canvas 2D because of `why`; `error` (a shader's log) is kept, folded, under the note. */
  const to2d = (why: string, error?: unknown) => {
    endWarm();
    clearTimeout(timer);
    if (renderer && gl && !gl.isContextLost()) renderer.dispose();
    renderer = null;
    reason = why;
    const ctx = el.canvas2d.getContext('2d', { alpha: false });
    if (!ctx) {
      kind = 'none';
      if (error !== undefined) showGlFailure(el.glError, error);
      else message(`Hermite Lab cannot draw the curve: ${why}, and Canvas 2D is unavailable too.`);
      return;
    }
    kind = '2d';
    ctx2d = ctx;
    renderer = createCanvas2dRenderer(ctx);
    layer.dispose();
    el.canvas2d.hidden = false;
    el.canvas.style.visibility = 'hidden';
    message(null);
    el.rendererNote.textContent = `GPU view off: ${why}. Drawing with Canvas 2D.`;
    if (error !== undefined) el.rendererNote.append(foldedLog(el.rendererNote.ownerDocument, error));
    el.rendererNote.hidden = false;
    options.invalidate();
  };

  const buildGl = (context: WebGL2RenderingContext) => {
    try {
      renderer?.dispose();
      layer.reset(); // a new renderer draws its first list whole
      renderer = createGlRenderer(context, segments, null, MARKS_PER_FRAME);
      kind = 'gl';
      message(null);
      warmUpSoon();
    } catch (e) {
      const text = e instanceof Error ? e.message : String(e);
      console.error(`Hermite Lab: ${text}`);
      renderer = null;
      to2d(`the WebGL2 renderer failed to build (${firstLine(text)})`, e);
    }
  };

  const onLost = (e: Event) => {
    e.preventDefault(); // lets the browser restore the context
    endWarm();
    if (kind !== 'gl') return;
    kind = 'lost';
    renderer = null; // its handles died with the context
    message('The GPU view was lost; reconnecting…');
    const seconds = (options.restoreTimeoutMs / 1000).toFixed(1);
    timer = window.setTimeout(
      () => to2d(`the WebGL context was lost and did not come back within ${seconds} s`),
      options.restoreTimeoutMs,
    );
    options.invalidate();
  };
  const onRestored = () => {
    if (kind !== 'lost' || !gl) return; // already on Canvas 2D: stay there (see the top)
    clearTimeout(timer);
    buildGl(gl);
    options.invalidate();
  };

  const startGl = () => {
    performance.mark('hermite:getContext-start');
    const context = createContext(el.canvas);
    performance.measure('hermite:getContext', 'hermite:getContext-start');
    if (context.ok) {
      gl = context.gl;
      el.canvas.addEventListener('webglcontextlost', onLost);
      el.canvas.addEventListener('webglcontextrestored', onRestored);
      buildGl(gl);
    } else {
      to2d('this browser did not provide WebGL2');
    }
  };

  /**
   * Draw the GL view: the list, or (while only some marks move, markLayer.ts) its base into the
   * canvas and the moving marks into their layer. While the stand-in shows, fence this frame and
   * poll until it is done.
   */
  const drawGl = (list: DisplayList, view: View): boolean => {
    if (!renderer || kind === 'lost' || kind === 'none') {
      layer.hide();
      return false;
    }
    if (kind === 'gl' && gl?.isContextLost()) {
      layer.hide();
      return false; // the lost event is on its way
    }
    lastList = list;
    lastView = view;
    if (kind === 'gl' && !warm) {
      renderer.draw(layer.split(list, view), view);
      layer.show(list, view);
      // to the GPU now: ANGLE would keep the draws queued until the frame's end, after the
      // panels' work (app/compose.ts draws the canvas first for this)
      gl?.flush();
    } else renderer.draw(list, view);
    if (renderer.pending?.()) options.invalidate(); // the rest of a long list's marks, next frame
    if (warm && gl && kind === 'gl') {
      if (fence) gl.deleteSync(fence);
      fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      gl.flush();
      if (!poll) poll = window.setTimeout(checkFence, 16);
    }
    return true;
  };

  if (options.force2d) to2d('the link asks for the Canvas 2D view (renderer=2d)');
  else startGl();

  return {
    get kind() {
      return kind;
    },
    get gl() {
      return kind === 'gl' || kind === 'lost' ? gl : null;
    },
    get canvas() {
      return kind === '2d' ? el.canvas2d : el.canvas;
    },
    get reason() {
      return reason;
    },
    get warming() {
      return warm !== null;
    },
    draw(list, view) {
      lastDrawAt = performance.now();
      if (!warm) return drawGl(list, view);
      warm.draw(list, view);
      drawGl(list, view);
      return true;
    },
    sync() {
      if (kind === '2d') ctx2d?.getImageData(0, 0, 1, 1);
      else if (kind === 'gl' && gl) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    },
    settle() {
      if (kind === 'gl' && gl?.isContextLost()) return;
      renderer?.settle?.();
    },
    setSegments(n) {
      segments = n;
      if (kind === 'gl' && gl) buildGl(gl);
    },
    whole() {
      if (kind === 'gl' && layer.on && lastList && lastView) {
        layer.reset();
        drawGl(lastList, lastView);
      }
      // with every mark of a long list's first picture on it (Renderer.settle)
      if (!(kind === 'gl' && gl?.isContextLost())) renderer?.settle?.();
      return kind === '2d' ? el.canvas2d : el.canvas;
    },
    get markLayer() {
      return layer.on ? layer.element : null;
    },
    dispose() {
      endWarm();
      cancelWarmUp();
      clearTimeout(timer);
      el.canvas.removeEventListener('webglcontextlost', onLost);
      el.canvas.removeEventListener('webglcontextrestored', onRestored);
      if (!(kind === 'gl' && gl?.isContextLost())) renderer?.dispose();
      renderer = null;
      layer.dispose();
    },
  };
}
