/**
 * The composition root: builds the store, the canvas renderer and the panels, wires events, and
 * runs one demand-driven rAF loop: intent → store → invalidate() → one frame draws the canvas and
 * updates the panels. Importable without side effects (tests mount it themselves).
 */
import { DEFAULT_CURVE_SEGMENTS } from './gl/sceneRenderer';
import { fitView, type View } from './math/space';
import { fitFrame, handlesInView } from './model/camera';
import { createDisplayList, fillDisplayList } from './model/display';
import type { LinkState } from './model/link';
import { defaultScene, sceneSegment, sceneSegmentCount } from './model/scene';
import { createStore, initialState, reduce, type Store } from './model/store';
import { createStage, RESTORE_TIMEOUT_MS, type StageKind } from './stage';
import { attachCanvasInput } from './ui/canvasInput';
import { byId } from './ui/dom';
import { createFrameLoop, type FrameLoop } from './ui/frameLoop';
import { attachKeyboard } from './ui/keyboard';
import { createNotice, type Notice } from './ui/notice';
import { createPanels, type Panels } from './ui/panels';
import { createSession, type Session } from './ui/session';
import { createSessionBar } from './ui/sessionBar';
import { createSafeStorage, type SafeStorage } from './ui/storage';
import { whenKatexReady } from './ui/texPanel';
import { createViewControls } from './ui/viewControls';

/** The DOM the app needs (see index.html). */
export interface AppElements {
  readonly doc: Document;
  readonly canvas: HTMLCanvasElement;
  /** The Canvas 2D fallback's canvas, stacked over `canvas`. */
  readonly canvas2d: HTMLCanvasElement;
  /** A message over the canvas (the GPU view was lost; nothing can draw). */
  readonly glError: HTMLElement;
  /** A small note shown while the GPU view is off, saying why. */
  readonly rendererNote: HTMLElement;
}

/** A running app, exposed to tests and the bench as `window.hermiteLab`. */
export interface App {
  readonly store: Store;
  readonly session: Session;
  readonly notice: Notice;
  readonly loop: FrameLoop;
  readonly panels: Panels;
  /** The WebGL2 context while it draws (or is lost and awaited), else null (Canvas 2D). */
  readonly gl: WebGL2RenderingContext | null;
  /** What draws the canvas: 'gl', 'lost' (waiting for the context), '2d' or 'none'. */
  readonly renderer: StageKind;
  /** True while the Canvas 2D stand-in covers a GL view that is still starting (`firstFrames2d`). */
  readonly warming: boolean;
  /** The canvas on screen (the GL one, or the Canvas 2D fallback's). */
  readonly canvas: HTMLCanvasElement;
  /** The view used by the last frame. */
  readonly view: View;
  /** Draw now, synchronously (bench and tests; the app itself only draws from rAF). */
  drawNow(): void;
  /** Rebuild the renderer with `n` curve segments (the bench's N). */
  setCurveSegments(n: number): void;
  /** performance.now() when the first frame with a curve was drawn, or NaN. */
  readonly firstCurveFrameAt: number;
  /**
   * Record per-frame timings (ms) until `stopRecording`; with `syncGpu` each frame ends in a
   * 1-pixel readback of the canvas on screen (Stage.sync: GL readPixels, Canvas 2D getImageData)
   * so draw time includes rasterisation, the same for both renderers. For the bench only.
   */
  startRecording(syncGpu: boolean): void;
  stopRecording(): FrameRecord;
  dispose(): void;
}

/** Per-frame timings recorded for the bench. */
export interface FrameRecord {
  readonly frameMs: number[];
  readonly panelsMs: number[];
  readonly drawMs: number[];
  /** Summed ms per panel part (see Panels.breakdown) over the recorded frames. */
  readonly partsMs: number[];
}

/** Find the app's elements in a document built from index.html. */
export function findElements(doc: Document): AppElements {
  return {
    doc,
    canvas: byId(doc, 'canvas', HTMLCanvasElement),
    canvas2d: byId(doc, 'canvas-2d', HTMLCanvasElement),
    glError: byId(doc, 'gl-error', HTMLElement),
    rendererNote: byId(doc, 'renderer-note', HTMLElement),
  };
}

/** Seconds for t to run from 0 to 1 when playing. */
const PLAY_PERIOD_S = 4;

/** How to start. */
export interface AppOptions {
  /** The state to open with (from the link or the autosave); default scene when absent. */
  readonly start?: LinkState | null;
  /** Follow the URL hash and autosave to localStorage (off in tests that mount several apps). */
  readonly persist?: boolean;
  /** The storage to autosave to when persisting (default: localStorage). */
  readonly storage?: SafeStorage;
  /** Which renderer to start with (default: the link's `renderer`, else WebGL2). */
  readonly renderer?: 'gl' | '2d';
  /**
   * Draw the first frames with Canvas 2D while the GL view starts (stage.ts); main.ts does, so
   * the curve is on screen before software GL has compiled its pipelines.
   */
  readonly firstFrames2d?: boolean;
  /** Milliseconds to wait for a lost GL context before switching to Canvas 2D (tests shorten it). */
  readonly restoreTimeoutMs?: number;
}

/**
 * The first stage of starting: the store and the canvas, with the first curve frame drawn. The
 * panels (≈4 700 elements, their first typesetting and layout) are built by `finish`, which
 * main.ts calls once that frame has been painted, so the curve is on screen before them.
 */
export interface AppBoot {
  readonly store: Store;
  /** The view the first frame was drawn in. */
  readonly view: View;
  /** performance.now() when the first curve frame was drawn. */
  readonly firstCurveFrameAt: number;
  /** Build the panels, the session and the input, and run the app (call once). */
  finish(): App;
}

/** Start Hermite Lab on the given elements, synchronously (tests; main.ts uses `bootApp`). */
export function createApp(el: AppElements, options: AppOptions = {}): App {
  return bootApp(el, options).finish();
}

/** Start Hermite Lab: draw the first curve frame now; `finish()` builds the rest. */
export function bootApp(el: AppElements, options: AppOptions = {}): AppBoot {
  const start = options.start;
  // Opened like any link is applied, so the step's invariants (its mode, its weights) hold.
  const scene = start?.scene ?? defaultScene();
  const store = createStore(
    reduce(initialState(scene), {
      type: 'load',
      scene,
      step: start?.step ?? 0,
      projector: start?.projector ?? false,
      exercise: start?.exercise ?? null,
    }),
  );
  performance.mark('hermite:start');
  const force2d = (options.renderer ?? start?.renderer) === '2d';
  // Size from the element's layout size × devicePixelRatio, checked every frame. The 2D canvas is
  // stacked over the GL one with the same layout box. The layout size is what the ResizeObserver
  // below last reported (read once here at start): reading clientWidth each frame would force a
  // synchronous layout of everything the panels changed (~2 ms a drag frame).
  let layoutW = el.canvas.clientWidth;
  let layoutH = el.canvas.clientHeight;
  // Sized before its context exists: resizing a 1920×1080 page's drawing buffer afterwards costs
  // as much again as creating it (~40 ms in SwiftShader).
  const deviceW = Math.max(1, Math.round(layoutW * (window.devicePixelRatio || 1)));
  const deviceH = Math.max(1, Math.round(layoutH * (window.devicePixelRatio || 1)));
  for (const c of [el.canvas, el.canvas2d]) {
    c.width = deviceW;
    c.height = deviceH;
  }
  // The loop is built in finish(); until then the stage's requests are moot (finish draws a frame).
  let requestFrame = () => {};
  const stage = createStage(el, {
    force2d,
    restoreTimeoutMs: options.restoreTimeoutMs ?? RESTORE_TIMEOUT_MS,
    segments: DEFAULT_CURVE_SEGMENTS,
    firstFrames2d: options.firstFrames2d ?? false,
    invalidate: () => requestFrame(),
  });
  // Refilled in place each frame (see display.ts); the renderers draw it.
  const list = createDisplayList();
  let view = fitView(store.state.frame, layoutW, layoutH, 1);
  let viewFrame = store.state.frame;

  const syncSize = () => {
    const dpr = window.devicePixelRatio || 1;
    const canvas = stage.canvas;
    const gl = stage.gl;
    const w = Math.max(1, Math.round(layoutW * dpr));
    const h = Math.max(1, Math.round(layoutH * dpr));
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    const bw = gl ? gl.drawingBufferWidth : w;
    const bh = gl ? gl.drawingBufferHeight : h;
    const frame = store.state.frame;
    if (view.cssWidth !== bw / dpr || view.cssHeight !== bh / dpr || view.dpr !== dpr || frame !== viewFrame) {
      viewFrame = frame;
      view = fitView(frame, bw / dpr, bh / dpr, dpr);
    }
  };

  // The first curve frame, fitted first if the opening scene (a link, the autosave) has a handle
  // off the lecture's view. Only the canvas: the panels are not built yet.
  syncSize();
  if (!handlesInView(store.state.scene, view, 4))
    store.dispatch({ type: 'setFrame', frame: fitFrame(store.state.scene) });
  syncSize();
  let firstCurveFrameAt = Number.NaN;
  /** After each drawn frame: the first is the one the bench times from navigation. */
  const noteCurveFrame = () => {
    if (!Number.isNaN(firstCurveFrameAt)) return;
    firstCurveFrameAt = performance.now();
    performance.mark('hermite:first-curve-frame');
  };
  if (stage.draw(fillDisplayList(list, store.state, view), view)) noteCurveFrame();
  let finished = false;

  const finish = (): App => {
    if (finished) throw new Error('Hermite Lab: finish() was called twice');
    finished = true;
    // The GL view starts drawing first, so its pipelines compile while the panels are built.
    stage.startGl(fillDisplayList(list, store.state, view), view);
    let lastFrameAt = Number.NaN;
    let record: (FrameRecord & { syncGpu: boolean }) | null = null;

    const notice = createNotice(byId(el.doc, 'notice', HTMLElement));
    const storage = options.persist ? (options.storage ?? createSafeStorage(() => window.localStorage)) : null;
    const panels = createPanels(el.doc, store, {
      invalidate: () => loop.invalidate(),
      notice,
      canvas: () => stage.canvas,
      // the shader exercise runs only while the GPU view draws (not while lost, not on Canvas 2D)
      gl: () => (stage.kind === 'gl' ? stage.gl : null),
      storage,
    });
    let session: Session | null = null;
    const bar = createSessionBar(el.doc, store, () => mustSession(), notice);
    session = createSession(
      store,
      notice,
      {
        onHistory: () => loop.invalidate(),
        onDisplaced: (on) => bar.showRestore(on),
        onStorageFailure: (reason) => bar.showStorageWarning(reason),
      },
      storage,
      // A link that asked for Canvas 2D keeps asking (the hash follows the work).
      force2d ? { renderer: '2d' } : {},
    );
    const mustSession = (): Session => {
      if (!session) throw new Error('Hermite Lab: session not ready');
      return session;
    };
    const detachKeys = attachKeyboard(
      el.doc,
      store,
      { undo: () => mustSession().undo(), redo: () => mustSession().redo() },
      byId(el.doc, 'blank', HTMLElement),
      notice,
    );

    const frame = (now: number = performance.now()) => {
      const s = store.state;
      if (s.playing) {
        const dt = Number.isNaN(lastFrameAt) ? 0 : Math.min(0.1, (now - lastFrameAt) / 1000);
        // Play runs at one segment per PLAY_PERIOD_S and loops over the whole spline.
        const n = sceneSegmentCount(s.scene);
        const u = s.scene.u + dt / PLAY_PERIOD_S;
        store.dispatch({ type: 'setU', u: u >= n ? u - n : u });
        lastFrameAt = now;
        loop.invalidate();
      } else {
        lastFrameAt = Number.NaN;
      }
      const t0 = performance.now();
      syncSize();
      // The display list first: the canvas labels keep clear of the arrows it holds (memoised, so
      // the draw below reuses it).
      const drawList = fillDisplayList(list, store.state, view);
      panels.update(store.state, view, drawList);
      bar.update(store.state);
      viewControls.update(store.state);
      const t1 = performance.now();
      // While the GL context is lost nothing draws, but the panels above stayed live.
      if (!stage.draw(drawList, view)) return;
      if (record) {
        if (record.syncGpu) stage.sync();
        const t2 = performance.now();
        record.frameMs.push(t2 - t0);
        record.panelsMs.push(t1 - t0);
        record.drawMs.push(t2 - t1);
        for (let i = 0; i < panels.breakdown.length; i++)
          record.partsMs[i] = (record.partsMs[i] ?? 0) + (panels.breakdown[i] ?? 0);
      }
      noteCurveFrame();
    };
    const loop = createFrameLoop(frame);
    requestFrame = () => loop.invalidate();

    const resize = new ResizeObserver((entries) => {
      for (const e of entries) {
        if (e.target !== el.canvas) continue;
        // clientWidth's whole CSS px, as syncSize used to read them
        layoutW = Math.round(e.contentRect.width);
        layoutH = Math.round(e.contentRect.height);
      }
      loop.invalidate();
    });
    resize.observe(el.canvas);
    window.addEventListener('resize', loop.invalidate);
    const unsubscribe = store.subscribe((s, prev) => {
      loop.invalidate();
      // A new scene that is not a drag (a preset, a link, a typed value, undo) with a handle off
      // the view: fit the view to it, so a 1000-long tangent or a loop never leaves handles unseen.
      if (
        sceneSegment(s.scene) !== sceneSegment(prev.scene) &&
        !s.active &&
        !prev.active &&
        !handlesInView(s.scene, view, 4)
      )
        store.dispatch({ type: 'setFrame', frame: fitFrame(s.scene) });
    });
    // Both canvases listen; only the visible one (see stage.ts) receives pointer events.
    const detachInput = attachCanvasInput(el.canvas, store, () => view, { notice });
    const detachInput2d = attachCanvasInput(el.canvas2d, store, () => view, { notice });
    const viewControls = createViewControls(el.doc, store, () => view);

    performance.mark('hermite:panels-built');
    frame();
    // Typeset panels fill in when KaTeX's chunk arrives.
    whenKatexReady(() => loop.invalidate());

    return {
      store,
      session: mustSession(),
      notice,
      loop,
      panels,
      get gl() {
        return stage.gl;
      },
      get renderer() {
        return stage.kind;
      },
      get warming() {
        return stage.warming;
      },
      get canvas() {
        return stage.canvas;
      },
      get view() {
        return view;
      },
      drawNow: () => frame(),
      setCurveSegments(n) {
        stage.setSegments(Math.max(1, Math.floor(n)));
        loop.invalidate();
      },
      get firstCurveFrameAt() {
        return firstCurveFrameAt;
      },
      startRecording(syncGpu) {
        record = { frameMs: [], panelsMs: [], drawMs: [], partsMs: [], syncGpu };
      },
      stopRecording() {
        const r = record ?? { frameMs: [], panelsMs: [], drawMs: [], partsMs: [] };
        record = null;
        return { frameMs: r.frameMs, panelsMs: r.panelsMs, drawMs: r.drawMs, partsMs: r.partsMs };
      },
      dispose() {
        loop.stop();
        mustSession().dispose();
        detachKeys();
        unsubscribe();
        detachInput();
        viewControls.dispose();
        detachInput2d();
        resize.disconnect();
        window.removeEventListener('resize', loop.invalidate);
        panels.shaderExercise.dispose();
        stage.dispose();
      },
    };
  };
  return {
    store,
    get view() {
      return view;
    },
    get firstCurveFrameAt() {
      return firstCurveFrameAt;
    },
    finish,
  };
}
