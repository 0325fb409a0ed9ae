/**
 * The first stage of starting (main.ts): the store, the canvases' size, and the first curve
 * frame drawn as an SVG stand-in, before any panel exists and before a GL context is asked for.
 * Small on purpose: it is main.ts's first chunk with what it imports; the rest of the app
 * (app.ts: the stage, the panels, the session, the input) is a second chunk that `finishApp`
 * comes from. Importable without side effects.
 */
import { fitView, type View } from '../math/space';
import { handlesClear, sceneClearFrame } from '../model/canvas/clearView';
import { createDisplayList, type DisplayList, fillDisplayList } from '../model/display/display';
import type { LinkState } from '../model/io/link';
import { defaultScene } from '../model/state/scene';
import { createStore, initialState, reduce, type Store } from '../model/state/store';
import type { Renderer } from '../render/renderer';
import { canvasOverlays } from '../ui/canvas/overlays';
import { createSvgStandIn } from '../ui/canvas/svgStandIn';
import { byId } from '../ui/kit/dom';
import { showProjector } from '../ui/session/projector';
import type { SafeStorage } from '../ui/session/storage';

/** The DOM the app needs (see index.html). */
export interface AppElements {
  readonly doc: Document;
  readonly canvas: HTMLCanvasElement;
  /** The Canvas 2D fallback's canvas, stacked over `canvas`. */
  readonly canvas2d: HTMLCanvasElement;
  /** The first frames' SVG stand-in, stacked over both (`firstFramesSvg`). */
  readonly standIn: HTMLElement;
  /** A message over the canvas (the GPU view was lost; nothing can draw). */
  readonly glError: HTMLElement;
  /** A small note shown while the GPU view is off, saying why. */
  readonly rendererNote: HTMLElement;
}

/** Find the app's elements in a document built from index.html. */
export function findElements(doc: Document): AppElements {
  return {
    doc,
    canvas: byId(doc, 'canvas', HTMLCanvasElement),
    canvas2d: byId(doc, 'canvas-2d', HTMLCanvasElement),
    standIn: byId(doc, 'stand-in', HTMLElement),
    glError: byId(doc, 'gl-error', HTMLElement),
    rendererNote: byId(doc, 'renderer-note', HTMLElement),
  };
}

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
   * Draw the first frames as an SVG stand-in while the GL view starts (stage.ts); main.ts does,
   * so the curve is on screen before software GL has compiled its pipelines.
   */
  readonly firstFramesSvg?: boolean;
  /** Milliseconds to wait for a lost GL context before switching to Canvas 2D (tests shorten it). */
  readonly restoreTimeoutMs?: number;
}

/**
 * The first stage's result, which `finishApp` (app.ts) takes over: the panels (≈4 700 elements,
 * their first typesetting and layout) are built there, once main.ts has seen the first frame
 * painted, so the curve is on screen before them.
 */
export interface AppBoot {
  readonly el: AppElements;
  readonly options: AppOptions;
  readonly store: Store;
  /** Refilled in place each frame (see display.ts); the renderers draw it. */
  readonly list: DisplayList;
  /** The canvas's layout size (whole CSS px) at start. */
  readonly layoutW: number;
  readonly layoutH: number;
  /** The view the first frame was drawn in (fitted to the opening scene if a handle was off it). */
  readonly view: View;
  /** The stand-in that drew the first frame, for the stage to hand over from; null without `firstFramesSvg`. */
  readonly standIn: Renderer | null;
  /** Start on Canvas 2D (the options', else the link's `renderer=2d`). */
  readonly force2d: boolean;
  /** performance.now() when the stand-in drew the first curve frame, or NaN. */
  readonly firstCurveFrameAt: number;
  /** The address's hash when the app started (the session reads a newer one at once). */
  readonly openedHash: string;
}

/** Start Hermite Lab: the store and sizes now, and with `firstFramesSvg` the first curve frame. */
export function bootApp(el: AppElements, options: AppOptions = {}): AppBoot {
  const openedHash = window.location.hash;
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
      ...(start?.view !== undefined ? { workspace: start.view } : {}),
      ...(start?.lessons ? { lessons: start.lessons } : {}),
      casteljau: start?.casteljau ?? false,
      ...(start?.dots ? { dots: start.dots } : {}),
      ...(start?.playBy ? { playBy: start.playBy } : {}),
      ...(start?.overlays ? { overlays: start.overlays } : {}),
    }),
  );
  performance.mark('hermite:start');
  // Projector mode sizes the page (a wider side column, a taller toolbar): set before the
  // canvas is measured, so the first frame is drawn at the size the app then keeps.
  showProjector(el.doc, store.state.projector);
  const force2d = (options.renderer ?? start?.renderer) === '2d';
  // The layout size is read once here; afterwards a ResizeObserver reports it (app.ts).
  const layoutW = el.canvas.clientWidth;
  const layoutH = el.canvas.clientHeight;
  // Sized before any context exists: resizing a 1920×1080 page's drawing buffer afterwards costs
  // as much again as creating it (~40 ms in SwiftShader). The 2D canvas has the same layout box.
  const dpr = window.devicePixelRatio || 1;
  const deviceW = Math.max(1, Math.round(layoutW * dpr));
  const deviceH = Math.max(1, Math.round(layoutH * dpr));
  for (const c of [el.canvas, el.canvas2d]) {
    c.width = deviceW;
    c.height = deviceH;
  }
  const fitted = () => fitView(store.state.frame, deviceW / dpr, deviceH / dpr, dpr);
  let view = fitted();
  // Fitted first if the opening scene (a link, the autosave) has a handle off the lecture's view
  // or under the view bar or a note (#dp1=6,-3 put p′1 under "Snap to grid").
  const overlays = canvasOverlays(el.canvas);
  if (!handlesClear(store.state.scene, view, overlays)) {
    store.dispatch({
      type: 'setFrame',
      frame: sceneClearFrame(store.state.scene, store.state.frame, view.cssWidth, view.cssHeight, overlays),
    });
    view = fitted();
  }
  const list = createDisplayList();
  let standIn: Renderer | null = null;
  let firstCurveFrameAt = Number.NaN;
  if (options.firstFramesSvg) {
    standIn = createSvgStandIn(el.standIn);
    standIn.draw(fillDisplayList(list, store.state, view), view);
    firstCurveFrameAt = performance.now();
    performance.mark('hermite:first-curve-frame');
  }
  return { el, options, store, list, layoutW, layoutH, view, standIn, force2d, firstCurveFrameAt, openedHash };
}
