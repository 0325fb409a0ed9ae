/**
 * The composition root's second stage: takes over what boot.ts started (the store, the sizes, the
 * stand-in), builds the canvas renderer and the panels, wires events, and runs one demand-driven
 * rAF loop: intent → store → invalidate() → one frame draws the canvas and updates the panels.
 * The page loads it as its own chunk after the first paint (main.ts). Importable without side
 * effects (tests mount it themselves, with createApp).
 */

import { fitView, type View } from '../math/space';
import { clearFrame, handlesClear, sceneClearFrame } from '../model/canvas/clearView';
import { nextPlayU } from '../model/derivatives/constantSpeed';
import { fillDisplayList } from '../model/display/display';
import { playByShown } from '../model/lessons/stepViews';
import { segments } from '../model/spline/spline';
import { basisFor } from '../model/state/scene';
import type { Store } from '../model/state/store';
import { DEFAULT_CURVE_SEGMENTS } from '../render/gl/renderer';
import { attachCanvasInput } from '../ui/canvas/canvasInput';
import { cachedCanvasOverlays } from '../ui/canvas/overlays';
import { createViewControls } from '../ui/canvas/viewControls';
import { byId } from '../ui/kit/dom';
import { createNotice, type Notice } from '../ui/kit/notice';
import { onKatexLoaded } from '../ui/kit/texPanel';
import { createPanels, type Panels } from '../ui/panels/panels';
import { attachKeyboard } from '../ui/session/keyboard';
import { createSession, type Session } from '../ui/session/session';
import { createSessionBar } from '../ui/session/sessionBar';
import { createSafeStorage } from '../ui/session/storage';
import { type AppBoot, type AppElements, type AppOptions, bootApp } from './boot';
import { createFrameLoop, type FrameLoop } from './frameLoop';
import { createStage, RESTORE_TIMEOUT_MS, type StageKind } from './stage';

export type { AppBoot, AppElements, AppOptions } from './boot';
export { bootApp, findElements } from './boot';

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
  /** True while the SVG stand-in covers a GL view that is still starting (`firstFramesSvg`). */
  readonly warming: boolean;
  /** The canvas on screen (the GL one, or the Canvas 2D fallback's). */
  readonly canvas: HTMLCanvasElement;
  /** The view used by the last frame. */
  readonly view: View;
  /** Draw now, synchronously and whole (bench and tests; the app itself only draws from rAF). */
  drawNow(): void;
  /** Rebuild the renderer with `n` curve segments (the bench's N). */
  setCurveSegments(n: number): void;
  /** performance.now() when the first frame with a curve was drawn, or NaN. */
  readonly firstCurveFrameAt: number;
  /** Watch every frame's phases (null: stop); the bench's recorder attaches here (frameRecorder.ts). */
  observe(observer: FrameObserver | null): void;
  /**
   * Wait until the last frame is rasterised: a 1-pixel readback of the canvas on screen (GL
   * readPixels, Canvas 2D getImageData), the same for both renderers (Stage.sync).
   */
  sync(): void;
  dispose(): void;
}

/**
 * Told where each frame has got to, so a bench can time frames from outside; the app keeps no
 * clocks for it. Each drawn frame calls the four in order.
 */
export interface FrameObserver {
  /** A frame starts: sizing, the display list and the canvas's draw calls come first. */
  frameStart(): void;
  /** The canvas's draw calls are issued (the GPU runs them while the panels update). */
  drawIssued(): void;
  /** The panels and bars are up to date. */
  panelsDone(): void;
  /** The frame is done (not called when nothing could draw, e.g. while the context is lost). */
  frameDrawn(): void;
}

/** Seconds for t to run from 0 to 1 when playing. */
const PLAY_PERIOD_S = 4;

/** Start Hermite Lab on the given elements, synchronously (tests; main.ts boots first, then finishes). */
export function createApp(el: AppElements, options: AppOptions = {}): App {
  return finishApp(bootApp(el, options));
}

const finished = new WeakSet<AppBoot>();

/**
 * The second stage of starting: the renderer (taking over from the stand-in, if the boot drew
 * one), the panels, the session and the input, and the frame loop. Call once per boot.
 */
export function finishApp(boot: AppBoot): App {
  if (finished.has(boot)) throw new Error('Hermite Lab: finishApp() was called twice');
  finished.add(boot);
  const { el, options, store, list, force2d } = boot;
  let layoutW = boot.layoutW;
  let layoutH = boot.layoutH;
  let view = boot.view;
  let viewFrame = store.state.frame;
  let requestFrame = () => {};
  const stage = createStage(el, {
    force2d,
    restoreTimeoutMs: options.restoreTimeoutMs ?? RESTORE_TIMEOUT_MS,
    segments: DEFAULT_CURVE_SEGMENTS,
    standIn: boot.standIn,
    invalidate: () => requestFrame(),
  });

  // Size from the element's layout size × devicePixelRatio, checked every frame. The layout size
  // is what the ResizeObserver below last reported: reading clientWidth each frame would force a
  // synchronous layout of everything the panels changed (~2 ms a drag frame).
  const syncSize = () => {
    const dpr = window.devicePixelRatio || 1;
    const canvas = stage.canvas;
    const gl = stage.gl;
    const w = Math.max(1, Math.round(layoutW * dpr));
    const h = Math.max(1, Math.round(layoutH * dpr));
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    // A lost context's drawing buffer is 0×0: that is no new size (the view stays for the restore).
    const live = gl !== null && !gl.isContextLost();
    const bw = live ? gl.drawingBufferWidth : w;
    const bh = live ? gl.drawingBufferHeight : h;
    const frame = store.state.frame;
    if (view.cssWidth !== bw / dpr || view.cssHeight !== bh / dpr || view.dpr !== dpr || frame !== viewFrame) {
      const resized = view.cssWidth !== bw / dpr || view.cssHeight !== bh / dpr;
      const was = view;
      viewFrame = frame;
      view = fitView(frame, bw / dpr, bh / dpr, dpr);
      if (resized && !store.state.active) keepReachable(was);
    }
  };
  // The overlays' boxes, read again only when they may have moved (reading them forces a layout).
  const overlayBoxes = cachedCanvasOverlays(el.canvas);
  // A new canvas size (the panels built beside it, a window resized) never leaves a handle that
  // was clear of the overlays under one: the view is nudged (clearView.ts), in the next frame.
  const keepReachable = (was: View) => {
    const s = store.state;
    const overlays = overlayBoxes.read();
    if (handlesClear(s.scene, view, overlays) || !handlesClear(s.scene, was, [])) return;
    store.dispatch({ type: 'setFrame', frame: clearFrame(s.scene, s.frame, view.cssWidth, view.cssHeight, overlays) });
  };

  let firstCurveFrameAt = boot.firstCurveFrameAt;
  /** After each drawn frame: the first is the one the bench times from navigation. */
  const noteCurveFrame = () => {
    if (!Number.isNaN(firstCurveFrameAt)) return;
    firstCurveFrameAt = performance.now();
    performance.mark('hermite:first-curve-frame');
  };
  // The GL view draws first, so its pipelines compile while the panels are built.
  syncSize();
  if (stage.draw(fillDisplayList(list, store.state, view), view)) noteCurveFrame();
  let lastFrameAt = Number.NaN;
  let observer: FrameObserver | null = null;

  const notice = createNotice(byId(el.doc, 'notice', HTMLElement));
  const storage = options.persist ? (options.storage ?? createSafeStorage(() => window.localStorage)) : null;
  const panels = createPanels(el.doc, store, {
    invalidate: () => loop.invalidate(),
    notice,
    // the whole picture, the moving marks' layer drawn in and a long list's marks all drawn (stage.ts)
    canvas: () => stage.whole(),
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
      // through requestFrame: a link that came while the app was starting is opened as the session
      // is made, before the frame loop below exists (its first frame draws that scene anyway)
      onHistory: () => requestFrame(),
      onDisplaced: (on) => bar.showRestore(on),
      onStorageFailure: (reason) => bar.showStorageWarning(reason),
      // On the root element, where anything outside the app (tests, an embedding page's probe)
      // can wait for the autosave to settle instead of sleeping past its debounce.
      onSaveState: (state) => {
        el.doc.documentElement.dataset.saveState = state;
      },
    },
    storage,
    // A link that asked for Canvas 2D keeps asking (the hash follows the work).
    force2d ? { renderer: '2d' } : {},
    boot.openedHash,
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
      // Play runs at one segment per PLAY_PERIOD_S and loops over the whole spline, by t or at
      // constant speed along it (constantSpeed.ts); a lesson step's record sets the pace (stepViews.ts).
      const segs = segments(s.scene.spline);
      store.dispatch({
        type: 'setU',
        u: nextPlayU(segs, basisFor(s.scene.mode), s.scene.u, dt, PLAY_PERIOD_S, playByShown(s)),
      });
      lastFrameAt = now;
      loop.invalidate();
    } else {
      lastFrameAt = Number.NaN;
    }
    observer?.frameStart();
    syncSize();
    // The display list first: the canvas labels keep clear of the arrows it holds (memoised, so
    // the panels below reuse it).
    const drawList = fillDisplayList(list, store.state, view);
    // Then the canvas, its GL work flushed (stage.ts): software GL rasterises it on other
    // threads while this one updates the panels, instead of after them (docs/performance.md,
    // "The canvas before the panels").
    const drawn = stage.draw(drawList, view);
    observer?.drawIssued();
    panels.update(store.state, view, drawList);
    bar.update(store.state);
    viewControls.update(store.state);
    observer?.panelsDone();
    // While the GL context is lost nothing draws, but the panels above stayed live.
    if (!drawn) return;
    observer?.frameDrawn();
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
    // A new scene that is not a drag (a preset, a link, a typed value, undo, an exercise's start)
    // with a handle off the view or under an overlay: fit the view to it, clear of the overlays,
    // so a 1000-long tangent or a loop never leaves a handle unseen or out of the pointer's reach.
    // The curve itself, not the segment under u: Play and the t slider cross knots (another
    // segment, the same curve), and a zoomed-in view must not jump to Fit there.
    const same =
      s.scene.spline === prev.scene.spline && s.scene.mode === prev.scene.mode && s.scene.basis === prev.scene.basis;
    if (same || s.active || prev.active || s.playing) return;
    const overlays = overlayBoxes.read();
    if (!handlesClear(s.scene, view, overlays))
      store.dispatch({
        type: 'setFrame',
        frame: sceneClearFrame(s.scene, s.frame, view.cssWidth, view.cssHeight, overlays),
      });
  });
  // Both canvases listen; only the visible one (see stage.ts) receives pointer events.
  const detachInput = attachCanvasInput(el.canvas, store, () => view, { notice });
  const detachInput2d = attachCanvasInput(el.canvas2d, store, () => view, { notice });
  const viewControls = createViewControls(el.doc, store, () => view);

  performance.mark('hermite:panels-built');
  frame();
  // The opening scene again once the view bar and the notes are laid out: boot fitted it while
  // they had no box (main.ts shows them when this returns, so in the next frame).
  requestAnimationFrame(() => {
    const s = store.state;
    const overlays = overlayBoxes.read();
    if (!handlesClear(s.scene, view, overlays))
      store.dispatch({
        type: 'setFrame',
        frame: sceneClearFrame(s.scene, s.frame, view.cssWidth, view.cssHeight, overlays),
      });
  });
  // Maths outside the build's table is typeset when KaTeX's chunk arrives: draw the panels again then.
  onKatexLoaded(() => loop.invalidate());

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
    drawNow: () => {
      frame();
      stage.settle();
    },
    setCurveSegments(n) {
      stage.setSegments(Math.max(1, Math.floor(n)));
      loop.invalidate();
    },
    get firstCurveFrameAt() {
      return firstCurveFrameAt;
    },
    observe(o) {
      observer = o;
    },
    sync: () => stage.sync(),
    dispose() {
      loop.stop();
      mustSession().dispose();
      detachKeys();
      unsubscribe();
      detachInput();
      viewControls.dispose();
      detachInput2d();
      resize.disconnect();
      overlayBoxes.dispose();
      window.removeEventListener('resize', loop.invalidate);
      panels.shaderExercise.dispose();
      stage.dispose();
    },
  };
}
