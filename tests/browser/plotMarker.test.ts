/**
 * Moving t redraws a plot's t marker only (plotMarker.ts): the basis plot and the Derivatives
 * workspace's plots put their static picture back under the last marker and draw the new one,
 * never the curves, axes and labels again — and the canvas then equals, byte for byte, a fresh
 * plot drawn whole from the same state. Counts and pixels; no timings.
 */

import { afterEach, describe, expect, it } from 'vitest';
import type { AppState } from '../../src/model/state/intents';
import { defaultScene } from '../../src/model/state/scene';
import { createStore, initialState, reduce } from '../../src/model/state/store';
import { createBasisPlot } from '../../src/ui/plots/basisPlot';
import { createDerivativePlots } from '../../src/ui/plots/derivativePlots';

afterEach(() => {
  document.body.replaceChildren();
});

function canvasOf(css: string): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = `display:block;${css};font-size:13px;--plot-stroke:1`;
  document.body.appendChild(canvas);
  return canvas;
}

function pixels(canvas: HTMLCanvasElement): Uint8ClampedArray {
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('no 2D context');
  return ctx.getImageData(0, 0, canvas.width, canvas.height).data;
}

const differing = (a: Uint8ClampedArray, b: Uint8ClampedArray): number => {
  expect(a.length).toBe(b.length);
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
  return n;
};

const setT = (s: AppState, u: number): AppState => reduce(s, { type: 'setU', u });
const lecture = (): AppState => initialState(defaultScene());
/** A spline of three segments (its joins give the derivative plots gaps and jumps). */
const spline = (): AppState => {
  let s = lecture();
  s = reduce(s, { type: 'spline', edit: { type: 'addKnot', at: [1.6, 0.4] } });
  s = reduce(s, { type: 'spline', edit: { type: 'addKnot', at: [2.4, -0.6] } });
  return s;
};

const BASIS_CSS = 'width:420px;height:230px';

describe('basis plot: t moves the marker only', () => {
  const freshBasis = (state: AppState) => {
    const canvas = canvasOf(BASIS_CSS);
    createBasisPlot(canvas, createStore(state)).update(state);
    const px = pixels(canvas);
    canvas.remove();
    return px;
  };

  it('a t-scrub draws the marker, never the picture, and equals a fresh plot at every t', () => {
    let state = setT(lecture(), 0.3);
    const canvas = canvasOf(BASIS_CSS);
    const plot = createBasisPlot(canvas, createStore(state));
    plot.update(state);
    expect(plot.paints).toEqual({ pictures: 1, markers: 1 });
    let before = pixels(canvas);
    const ts = [0.31, 0.5, 0.52, 0.9, 0.05, 1, 0];
    for (const [i, t] of ts.entries()) {
      state = setT(state, t);
      plot.update(state);
      expect(plot.paints, `t = ${t}`).toEqual({ pictures: 1, markers: 2 + i });
      const now = pixels(canvas);
      expect(differing(now, before), `t = ${t}`).toBeGreaterThan(0);
      expect(differing(now, freshBasis(state)), `t = ${t}`).toBe(0);
      before = now;
    }
    // a handle's drag changes nothing the plot shows; Linear mode is another picture
    plot.update(reduce(state, { type: 'setEntry', key: 'p0', value: [-1, 0.5] }));
    expect(plot.paints.pictures).toBe(1);
    state = reduce(state, { type: 'setMode', mode: 'linear' });
    plot.update(state);
    expect(plot.paints.pictures).toBe(2);
    expect(differing(pixels(canvas), freshBasis(state))).toBe(0);
  });
});

describe('derivative plots: t moves the marker only', () => {
  const hostsOf = () => {
    const host = (css: string) => ({
      canvas: canvasOf(css),
      text: document.body.appendChild(document.createElement('p')),
    });
    return {
      hodograph: host('width:200px;height:200px'),
      speed: host('width:320px;height:120px'),
      kappa: host('width:320px;height:120px'),
    };
  };
  const shot = (hosts: ReturnType<typeof hostsOf>) =>
    [hosts.hodograph, hosts.speed, hosts.kappa].map((h) => pixels(h.canvas));
  /** The plots once each canvas's ResizeObserver has reported its size (plotCanvas.ts), as in the app. */
  const built = async (hosts: ReturnType<typeof hostsOf>) => {
    let reports = 0;
    const plots = createDerivativePlots(hosts, () => {
      reports++;
    });
    for (let i = 0; i < 20 && reports < 3; i++) await new Promise((r) => requestAnimationFrame(r));
    expect(reports, 'each plot’s size reported').toBeGreaterThanOrEqual(3);
    return plots;
  };
  const fresh = async (state: AppState) => {
    const hosts = hostsOf();
    (await built(hosts)).update(state);
    const px = shot(hosts);
    for (const h of Object.values(hosts)) {
      h.canvas.remove();
      h.text.remove();
    }
    return px;
  };

  for (const [name, start, us] of [
    ['the lecture segment', setT(lecture(), 0.2), [0.25, 0.6, 0.95, 0.02]],
    ['three segments, t within segment 1', setT(spline(), 1.1), [1.3, 1.7, 1.95]],
  ] as const) {
    it(`${name}: pictures drawn once, a marker per update, equal to fresh plots`, async () => {
      let state = start;
      const hosts = hostsOf();
      const plots = await built(hosts);
      plots.update(state);
      expect(plots.paints.map((p) => p.pictures)).toEqual([1, 1, 1]);
      for (const [i, u] of us.entries()) {
        state = setT(state, u);
        plots.update(state);
        expect(plots.paints, `u = ${u}`).toEqual([0, 1, 2].map(() => ({ pictures: 1, markers: 2 + i })));
        const now = shot(hosts);
        const ref = await fresh(state);
        for (const k of [0, 1, 2])
          expect(
            differing(now[k] ?? new Uint8ClampedArray(), ref[k] ?? new Uint8ClampedArray()),
            `plot ${k}, u = ${u}`,
          ).toBe(0);
      }
    });
  }

  it('moving to another segment draws the hodograph picture again (its end dots are that segment’s)', async () => {
    let state = setT(spline(), 0.5);
    const hosts = hostsOf();
    const plots = await built(hosts);
    plots.update(state);
    state = setT(state, 1.5);
    plots.update(state);
    expect(plots.paints.map((p) => p.pictures)).toEqual([2, 2, 2]);
    const ref = await fresh(state);
    for (const [k, px] of shot(hosts).entries()) expect(differing(px, ref[k] ?? new Uint8ClampedArray())).toBe(0);
  });
});
