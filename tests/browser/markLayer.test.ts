/**
 * The moving marks' layer (ui/canvas/markLayer.ts, render/markSplit.ts; docs/performance.md,
 * "Where a t-scrub update goes"): while t is scrubbed, the WebGL canvas is not drawn into (draw
 * calls counted on the app's own context, wrapped from outside), and the canvas with the layer
 * over it shows the pixels of the list drawn whole, which the canvas holds again once the scrub
 * pauses. No timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../src/app/compose';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { worldToCss } from '../../src/math/space';
import { CANVAS_COLOR, rgb } from '../../src/model/display/palette';
import { sceneSegment, sceneT } from '../../src/model/state/scene';
import { SETTLE_MS } from '../../src/ui/canvas/markLayer';
import { mountApp } from './appHarness';
import { farPixels } from './renderHelpers';

let app: App | undefined;
afterEach(() => {
  app?.dispose();
  app = undefined;
  document.body.replaceChildren();
});

const frame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));
async function until(ok: () => boolean, ms: number, what: string): Promise<void> {
  const end = performance.now() + ms;
  while (!ok()) {
    if (performance.now() > end) throw new Error(`timed out waiting for ${what}`);
    await frame();
  }
}

/** Count the draw calls and clears `gl` runs from now on. */
function countDraws(gl: WebGL2RenderingContext): { readonly n: number } {
  const counter = { n: 0 };
  const wrap = <K extends 'drawArrays' | 'drawElements' | 'drawArraysInstanced' | 'clear'>(name: K) => {
    const original = gl[name].bind(gl) as (...args: unknown[]) => void;
    Object.defineProperty(gl, name, {
      configurable: true,
      value: (...args: unknown[]) => {
        counter.n++;
        original(...args);
      },
    });
  };
  wrap('drawArrays');
  wrap('drawElements');
  wrap('drawArraysInstanced');
  wrap('clear');
  return counter;
}

const layerCanvas = (): HTMLCanvasElement | null => document.querySelector<HTMLCanvasElement>('canvas.stage__marks');

const ringSvg = (): SVGSVGElement | null => document.querySelector<SVGSVGElement>('svg.stage__ring');
const ringShown = (): boolean => {
  const svg = ringSvg();
  return svg !== null && svg.style.display !== 'none';
};

/** The ring's SVG as an image (it is drawn by the browser, not into a canvas). */
async function ringImage(svg: SVGSVGElement): Promise<HTMLImageElement> {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.removeAttribute('style');
  const img = new Image();
  img.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(new XMLSerializer().serializeToString(copy))}`;
  await img.decode();
  return img;
}

/**
 * The GL canvas, with the ring and the layer (when shown) drawn over it where they sit on the
 * page, in that order: RGBA, rows top-down.
 */
async function composite(a: App): Promise<Uint8ClampedArray> {
  const gl = a.gl;
  if (!gl) throw new Error('no WebGL2');
  const canvas = gl.canvas as HTMLCanvasElement;
  const out = document.createElement('canvas');
  out.width = canvas.width;
  out.height = canvas.height;
  const ctx = out.getContext('2d');
  if (!ctx) throw new Error('no 2D context');
  ctx.drawImage(canvas, 0, 0);
  const svg = ringSvg();
  if (svg && ringShown()) {
    const c = canvas.getBoundingClientRect();
    const dpr = canvas.width / c.width;
    ctx.drawImage(await ringImage(svg), 0, 0, svg.width.baseVal.value * dpr, svg.height.baseVal.value * dpr);
  }
  const layer = layerCanvas();
  if (layer && !layer.hidden) {
    const c = canvas.getBoundingClientRect();
    const l = layer.getBoundingClientRect();
    const dpr = canvas.width / c.width;
    ctx.drawImage(layer, Math.round((l.left - c.left) * dpr), Math.round((l.top - c.top) * dpr));
  }
  return ctx.getImageData(0, 0, out.width, out.height).data;
}

/** Pixels of `a` and `b` (RGBA) whose colour differs at all (by more than 2 levels) and by more than 100. */
const differing = (a: Uint8ClampedArray, b: Uint8ClampedArray) => ({
  edges: farPixels(a, b, 2),
  far: farPixels(a, b, 100),
});

async function mountGl(): Promise<App> {
  const a = mountApp();
  await until(() => !a.warming, 10_000, 'the GL view');
  if (a.renderer !== 'gl' || !a.gl) throw new Error('WebGL2 is unavailable: this test cannot run');
  await frame();
  return a;
}

/**
 * Scrub t from `from` in `frames` steps, each drawn at once (synchronously, as the bench's frames
 * are: no pause between them lets the layer settle); the draw calls of each frame.
 */
function scrub(a: App, from: number, frames: number, draws: { readonly n: number }): number[] {
  const per: number[] = [];
  for (let i = 0; i < frames; i++) {
    const before = draws.n;
    a.store.dispatch({ type: 'setU', u: from + 0.01 * i });
    a.drawNow();
    per.push(draws.n - before);
  }
  return per;
}

/** As scrub, from `from` by `step`: per frame, the draw calls and whether the ring shows. */
function scrubRing(a: App, from: number, step: number, frames: number, draws: { readonly n: number }) {
  const per: number[] = [];
  const ring: boolean[] = [];
  for (let i = 0; i < frames; i++) {
    const before = draws.n;
    a.store.dispatch({ type: 'setU', u: from + step * i });
    a.drawNow();
    per.push(draws.n - before);
    ring.push(ringShown());
  }
  return { per, ring };
}

describe('the moving marks’ layer', () => {
  it('a t-scrub draws into the WebGL canvas only while it starts; the layer moves p(t)', async () => {
    app = await mountGl();
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    const draws = countDraws(gl);
    const per = scrub(app, 0.3, 12, draws);
    // The first change draws whole, the second the base (p(t) and p′(t) transparent); then none.
    expect(per.slice(3), `draw calls per frame: ${per.join(', ')}`).toEqual(new Array(per.length - 3).fill(0));
    const layer = layerCanvas();
    expect(layer?.hidden).toBe(false);
    // A change that is not t's (the curve moves) draws the canvas whole again and the layer goes.
    const before = draws.n;
    app.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.2, 0.1] });
    app.drawNow();
    expect(draws.n).toBeGreaterThan(before);
    expect(layer?.hidden).toBe(true);
  });

  it('the canvas with the layer over it shows the pixels of the list drawn whole', async () => {
    app = await mountGl();
    const a = app;
    scrub(a, 0.35, 8, { n: 0 });
    expect(layerCanvas()?.hidden).toBe(false);
    const layered = await composite(a);
    // Once t rests the canvas is drawn whole again and holds every mark itself.
    await new Promise((r) => setTimeout(r, SETTLE_MS + 50));
    await until(() => layerCanvas()?.hidden === true, 5000, 'the layer to settle');
    const whole = await composite(a);
    // The layer's marks are the Canvas 2D painter's (render/canvas2d/marks.ts), so their
    // anti-aliased edges differ from marks.frag's by up to ~70 levels (as the renderers' own
    // agreement tests allow), and where the canvas's CSS size is fractional (its backing store
    // rounded to whole pixels) an edge pixel may differ by a little more; a mark missing or
    // doubled differs by far more over its whole area (p(t)'s disc alone is ~100 px).
    const { edges, far } = differing(layered, whole);
    expect(far, 'pixels off by more than 100 levels: a few edge pixels at most').toBeLessThan(8);
    expect(edges, 'pixels off at all: only the moving marks’ edges').toBeLessThan(1500);
    // …and p(t) is there, on the canvas itself now (Save PNG reads the canvas).
    const v = a.view;
    const scene = a.store.state.scene;
    const [x, y] = worldToCss(v, curvePoint(sceneSegment(scene), sceneT(scene), HERMITE_MATRIX));
    const at = 4 * (Math.floor(y * v.dpr) * Math.round(v.cssWidth * v.dpr) + Math.floor(x * v.dpr));
    const ink = rgb(CANVAS_COLOR.point).map((c) => Math.round(c * 255));
    for (let c = 0; c < 3; c++) expect(Math.abs((whole[at + c] ?? 0) - (ink[c] ?? 0))).toBeLessThan(12);
  });

  it('with the osculating circle, the comb and de Casteljau on, a t-scrub moves the circle and the construction in the layer: the canvas is not drawn, and the picture is the list drawn whole', async () => {
    app = await mountGl();
    const a = app;
    const gl = a.gl;
    if (!gl) throw new Error('no WebGL2');
    a.store.dispatch({ type: 'overlays', change: { osc: true, comb: true } });
    // and de Casteljau's construction, whose 33 marks move with t too
    a.store.dispatch({ type: 'casteljau', on: true });
    a.drawNow();
    const draws = countDraws(gl);
    const per = scrub(a, 0.3, 12, draws);
    expect(per.slice(3), `draw calls per frame: ${per.join(', ')}`).toEqual(new Array(per.length - 3).fill(0));
    expect(layerCanvas()?.hidden).toBe(false);
    expect(ringShown(), 'the ring over the canvas').toBe(true);
    // The layer canvas holds the marks, not the ring (markLayer.ts): points of the ring on the
    // canvas lie outside it (a layer that held the ring covered the ring's box whole).
    const layer = layerCanvas();
    const ring = ringSvg()?.querySelector('circle');
    const v = a.view;
    const [cx, cy, r] = [ring?.cx.baseVal.value ?? 0, ring?.cy.baseVal.value ?? 0, ring?.r.baseVal.value ?? 0];
    const c = a.canvas.getBoundingClientRect();
    const l = layer?.getBoundingClientRect();
    let onCanvas = 0;
    let outside = 0;
    for (let k = 0; k < 256; k++) {
      const x = cx + r * Math.cos((k / 256) * 2 * Math.PI);
      const y = cy + r * Math.sin((k / 256) * 2 * Math.PI);
      if (x < 0 || y < 0 || x > v.cssWidth || y > v.cssHeight) continue;
      onCanvas++;
      const px = c.left + x;
      const py = c.top + y;
      if (!l || px < l.left || px > l.right || py < l.top || py > l.bottom) outside++;
    }
    console.info(`ring: ${onCanvas} of 256 points on the canvas, ${outside} outside the layer`);
    expect(onCanvas).toBeGreaterThan(8);
    expect(outside, 'ring points on the canvas outside the layer canvas').toBeGreaterThan(onCanvas / 4);
    const layered = await composite(a);
    await new Promise((r) => setTimeout(r, SETTLE_MS + 50));
    await until(() => layerCanvas()?.hidden === true, 5000, 'the layer to settle');
    expect(ringShown(), 'the ring goes with the layer').toBe(false);
    const whole = await composite(a);
    // The ring is the Canvas 2D painter's in the layer and shape.frag's on the canvas: they agree
    // up to anti-aliasing along its edges (overlays.test.ts); a ring missing or drawn twice, or a
    // mark under it, differs along its whole length by far more.
    const { edges, far } = differing(layered, whole);
    console.info(`circle in the layer: ${edges} pixels off at all, ${far} by more than 100 levels`);
    expect(far, 'pixels off by more than 100 levels').toBeLessThan(40);
    expect(edges, 'pixels off at all: the edges of the ring and the ~35 moving marks').toBeLessThan(6000);
  });
  it('across an inflection, where the circle is hidden (κ ≈ 0) and comes back, the canvas is not drawn either', async () => {
    app = await mountGl();
    const a = app;
    const gl = a.gl;
    if (!gl) throw new Error('no WebGL2');
    a.store.dispatch({ type: 'overlays', change: { osc: true } });
    a.drawNow();
    const draws = countDraws(gl);
    // the lecture's curve has its inflection at t ≈ 0.519
    const { per, ring } = scrubRing(a, 0.44, 0.004, 40, draws);
    expect(ring.slice(3).includes(false), `the ring hides near the inflection: ${ring.join(' ')}`).toBe(true);
    expect(ring.at(-1), 'and is back after it').toBe(true);
    expect(per.slice(3), `draw calls per frame: ${per.join(', ')}`).toEqual(new Array(per.length - 3).fill(0));
  });
  it('de Casteljau’s construction alone, over much of the canvas, moves in the layer too: the canvas is not drawn', async () => {
    app = await mountGl();
    const a = app;
    const gl = a.gl;
    if (!gl) throw new Error('no WebGL2');
    a.store.dispatch({ type: 'casteljau', on: true });
    a.drawNow();
    const draws = countDraws(gl);
    const per = scrub(a, 0.3, 12, draws);
    const layer = layerCanvas();
    const c = a.canvas;
    console.info(`construction's layer ${layer?.width}×${layer?.height} of the canvas's ${c.width}×${c.height}`);
    expect(per.slice(3), `draw calls per frame: ${per.join(', ')}`).toEqual(new Array(per.length - 3).fill(0));
    expect(layer?.hidden).toBe(false);
  });
});
