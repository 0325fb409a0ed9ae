/**
 * The composition root: builds the store, the canvas renderer and the panels, wires events, and
 * runs one demand-driven rAF loop: intent → store → invalidate() → one frame draws the canvas and
 * updates the panels. Importable without side effects (tests mount it themselves).
 */
import { createContext } from './gl/context';
import {
  createSceneRenderer,
  DEFAULT_CURVE_SEGMENTS,
  DEFAULT_STYLE,
  type DrawStyle,
  type SceneRenderer,
} from './gl/sceneRenderer';
import { fitView, type View } from './math/space';
import { fitFrame, handlesInView } from './model/camera';
import type { LinkState } from './model/link';
import { defaultScene } from './model/scene';
import { createStore, initialState, reduce, type Store } from './model/store';
import { attachCanvasInput } from './ui/canvasInput';
import { byId } from './ui/dom';
import { createFrameLoop, type FrameLoop } from './ui/frameLoop';
import { showGlFailure } from './ui/glError';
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
  /** Shown with a message when WebGL2 is unavailable or a shader fails. */
  readonly glError: HTMLElement;
}

/** A running app, exposed to tests and the bench as `window.hermiteLab`. */
export interface App {
  readonly store: Store;
  readonly session: Session;
  readonly notice: Notice;
  readonly loop: FrameLoop;
  readonly panels: Panels;
  /** The context, or null when WebGL2 is unavailable. */
  readonly gl: WebGL2RenderingContext | null;
  /** The view used by the last frame. */
  readonly view: View;
  /** Draw now, synchronously (bench and tests; the app itself only draws from rAF). */
  drawNow(): void;
  /** Rebuild the renderer with `n` curve segments (the bench's N). */
  setCurveSegments(n: number): void;
  /** performance.now() when the first frame with a curve was drawn, or NaN. */
  readonly firstCurveFrameAt: number;
  /**
   * Record per-frame timings (ms) until `stopRecording`; with `syncGpu` each frame waits for the
   * GPU (a 1-pixel readPixels) so draw time includes rasterisation. For the bench only.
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
  return { doc, canvas: byId(doc, 'canvas', HTMLCanvasElement), glError: byId(doc, 'gl-error', HTMLElement) };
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
}

/** Projector mode: a thicker curve, bigger handles. */
const PROJECTOR_STYLE: DrawStyle = { curveWidthCss: 8, scale: 1.5, strong: true };

/** Start Hermite Lab on the given elements. */
export function createApp(el: AppElements, options: AppOptions = {}): App {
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
  const context = createContext(el.canvas);
  performance.measure('hermite:getContext', 'hermite:start');
  const gl = context.ok ? context.gl : null;
  let renderer: SceneRenderer | null = null;
  let view = fitView(store.state.frame, el.canvas.clientWidth, el.canvas.clientHeight, 1);
  let viewFrame = store.state.frame;
  let firstCurveFrameAt = Number.NaN;
  let segments = DEFAULT_CURVE_SEGMENTS;
  let lastFrameAt = Number.NaN;
  let record: (FrameRecord & { syncGpu: boolean }) | null = null;
  const syncPixel = new Uint8Array(4);

  const showError = (message: string) => {
    el.glError.textContent = message;
    el.glError.hidden = false;
  };

  const build = () => {
    if (!gl) return;
    try {
      renderer?.dispose();
      renderer = createSceneRenderer(gl, segments);
      el.glError.hidden = true;
    } catch (e) {
      renderer = null;
      showGlFailure(el.glError, e); // a sentence for the student; the compiler log folded away
    }
  };

  // Size from the element's layout size × devicePixelRatio, checked every frame.
  const syncSize = () => {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(el.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(el.canvas.clientHeight * dpr));
    if (el.canvas.width !== w) el.canvas.width = w;
    if (el.canvas.height !== h) el.canvas.height = h;
    const bw = gl ? gl.drawingBufferWidth : w;
    const bh = gl ? gl.drawingBufferHeight : h;
    const frame = store.state.frame;
    if (view.cssWidth !== bw / dpr || view.cssHeight !== bh / dpr || view.dpr !== dpr || frame !== viewFrame) {
      viewFrame = frame;
      view = fitView(frame, bw / dpr, bh / dpr, dpr);
    }
  };

  const notice = createNotice(byId(el.doc, 'notice', HTMLElement));
  const panels = createPanels(el.doc, store, { invalidate: () => loop.invalidate(), notice, canvas: el.canvas });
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
    options.persist ? (options.storage ?? createSafeStorage(() => window.localStorage)) : null,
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
  );

  const frame = (now: number = performance.now()) => {
    const s = store.state;
    if (s.playing) {
      const dt = Number.isNaN(lastFrameAt) ? 0 : Math.min(0.1, (now - lastFrameAt) / 1000);
      const t = s.scene.t + dt / PLAY_PERIOD_S;
      store.dispatch({ type: 'setT', t: t >= 1 ? t - 1 : t });
      lastFrameAt = now;
      loop.invalidate();
    } else {
      lastFrameAt = Number.NaN;
    }
    const t0 = performance.now();
    syncSize();
    panels.update(store.state, view);
    bar.update(store.state);
    viewControls.update(store.state);
    const t1 = performance.now();
    if (!gl || !renderer || gl.isContextLost()) return;
    renderer.draw(store.state, view, store.state.projector ? PROJECTOR_STYLE : DEFAULT_STYLE);
    if (record) {
      if (record.syncGpu) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, syncPixel);
      const t2 = performance.now();
      record.frameMs.push(t2 - t0);
      record.panelsMs.push(t1 - t0);
      record.drawMs.push(t2 - t1);
      for (let i = 0; i < panels.breakdown.length; i++)
        record.partsMs[i] = (record.partsMs[i] ?? 0) + (panels.breakdown[i] ?? 0);
    }
    if (Number.isNaN(firstCurveFrameAt)) {
      firstCurveFrameAt = performance.now();
      performance.mark('hermite:first-curve-frame');
    }
  };
  const loop = createFrameLoop(frame);

  const onLost = (e: Event) => {
    e.preventDefault(); // lets the browser restore the context
    loop.stop();
    renderer = null; // its handles died with the context
  };
  const onRestored = () => {
    build();
    loop.start();
  };
  el.canvas.addEventListener('webglcontextlost', onLost);
  el.canvas.addEventListener('webglcontextrestored', onRestored);
  const resize = new ResizeObserver(() => loop.invalidate());
  resize.observe(el.canvas);
  window.addEventListener('resize', loop.invalidate);
  const unsubscribe = store.subscribe((s, prev) => {
    loop.invalidate();
    // A new scene that is not a drag (a preset, a link, a typed value, undo) with a handle off
    // the view: fit the view to it, so a 1000-long tangent or a loop never leaves handles unseen.
    if (s.scene.geometry !== prev.scene.geometry && !s.active && !prev.active && !handlesInView(s.scene, view, 4))
      store.dispatch({ type: 'setFrame', frame: fitFrame(s.scene) });
  });
  const detachInput = attachCanvasInput(el.canvas, store, () => view);
  const viewControls = createViewControls(el.doc, store, () => view);

  performance.mark('hermite:panels-built');
  if (context.ok) build();
  else showError(context.message);
  performance.mark('hermite:renderer-built');
  // The first frame is drawn now, not one rAF later, so the curve is there at first paint —
  // fitted first if the opening scene (a link, the autosave) has a handle off the lecture's view.
  syncSize();
  if (!handlesInView(store.state.scene, view, 4))
    store.dispatch({ type: 'setFrame', frame: fitFrame(store.state.scene) });
  frame();
  // Typeset panels fill in when KaTeX's chunk arrives.
  whenKatexReady(() => loop.invalidate());

  return {
    store,
    session: mustSession(),
    notice,
    loop,
    panels,
    gl,
    get view() {
      return view;
    },
    drawNow: () => frame(),
    setCurveSegments(n) {
      segments = Math.max(1, Math.floor(n));
      build();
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
      resize.disconnect();
      window.removeEventListener('resize', loop.invalidate);
      el.canvas.removeEventListener('webglcontextlost', onLost);
      el.canvas.removeEventListener('webglcontextrestored', onRestored);
      renderer?.dispose();
      renderer = null;
    },
  };
}
