/**
 * The composition root: builds the store, the canvas renderer and the panels, wires events, and
 * runs one demand-driven rAF loop. Importable without side effects (tests mount it themselves).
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
import { defaultScene, type Scene, WORLD_FRAME } from './model/scene';
import { createStore, type Store } from './model/store';
import { createFrameLoop, type FrameLoop } from './ui/frameLoop';

/** The DOM the app needs (see index.html). */
export interface AppElements {
  readonly canvas: HTMLCanvasElement;
  /** Shown with a message when WebGL2 is unavailable or a shader fails. */
  readonly glError: HTMLElement;
}

/** A running app, exposed to tests and the bench as `window.hermiteLab`. */
export interface App {
  readonly store: Store;
  readonly loop: FrameLoop;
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
  dispose(): void;
}

/** Find the app's elements in a document built from index.html. */
export function findElements(doc: Document): AppElements {
  const canvas = doc.getElementById('canvas');
  const glError = doc.getElementById('gl-error');
  if (!(canvas instanceof HTMLCanvasElement) || !glError) throw new Error('Hermite Lab: page markup is missing');
  return { canvas, glError };
}

/** Start Hermite Lab on the given elements. */
export function createApp(el: AppElements, initial: Scene = defaultScene()): App {
  const store = createStore(initial);
  const style: DrawStyle = DEFAULT_STYLE;
  performance.mark('hermite:start');
  const context = createContext(el.canvas);
  performance.measure('hermite:getContext', 'hermite:start');
  const gl = context.ok ? context.gl : null;
  let renderer: SceneRenderer | null = null;
  let view = fitView(WORLD_FRAME, el.canvas.clientWidth, el.canvas.clientHeight, 1);
  let firstCurveFrameAt = Number.NaN;
  let segments = DEFAULT_CURVE_SEGMENTS;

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
      showError(e instanceof Error ? e.message : String(e));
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
    view = fitView(WORLD_FRAME, bw / dpr, bh / dpr, dpr);
  };

  const frame = () => {
    syncSize();
    if (!gl || !renderer || gl.isContextLost()) return;
    renderer.draw(store.state, view, style);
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
  const unsubscribe = store.subscribe(() => loop.invalidate());

  if (context.ok) build();
  else showError(context.message);
  loop.invalidate();

  return {
    store,
    loop,
    gl,
    get view() {
      return view;
    },
    drawNow: frame,
    setCurveSegments(n) {
      segments = Math.max(1, Math.floor(n));
      build();
      loop.invalidate();
    },
    get firstCurveFrameAt() {
      return firstCurveFrameAt;
    },
    dispose() {
      loop.stop();
      unsubscribe();
      resize.disconnect();
      window.removeEventListener('resize', loop.invalidate);
      el.canvas.removeEventListener('webglcontextlost', onLost);
      el.canvas.removeEventListener('webglcontextrestored', onRestored);
      renderer?.dispose();
      renderer = null;
    },
  };
}
