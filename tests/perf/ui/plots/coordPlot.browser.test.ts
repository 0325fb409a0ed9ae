/**
 * The lecture's coordinate plot repaints whole on every drag frame (its value range moves), so
 * that repaint must stay one pass: its lines and marks stroked once over the canvas, never
 * clipped strip by strip (coordPlot.ts `paintWhole`; docs/performance.md, "Why the misses
 * remain"). A spline keeps its strips. Counts of canvas calls; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene } from '../../../../src/model/state/scene';
import { createStore, initialState, reduce } from '../../../../src/model/state/store';
import { createCoordPlot } from '../../../../src/ui/plots/coordPlot';

afterEach(() => {
  document.body.replaceChildren();
});

/**
 * Calls of `clip` and `stroke` on the plots' pictures (2D contexts of canvases outside the
 * document: the t marker clips the page's canvas to its box, plotMarker.ts) while `run` runs.
 */
function countCalls(run: () => void): { clip: number; stroke: number } {
  const proto = CanvasRenderingContext2D.prototype;
  const { clip, stroke } = proto;
  const n = { clip: 0, stroke: 0 };
  proto.clip = function (this: CanvasRenderingContext2D, ...a: unknown[]) {
    if (!this.canvas.isConnected) n.clip++;
    return Reflect.apply(clip, this, a);
  } as typeof clip;
  proto.stroke = function (this: CanvasRenderingContext2D, ...a: unknown[]) {
    if (!this.canvas.isConnected) n.stroke++;
    return Reflect.apply(stroke, this, a);
  } as typeof stroke;
  try {
    run();
  } finally {
    proto.clip = clip;
    proto.stroke = stroke;
  }
  return n;
}

function plotOn(state: AppState) {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = 'display:block;width:467px;height:301px;font-size:13px';
  document.body.appendChild(canvas);
  const plot = createCoordPlot(canvas, createStore(state));
  plot.update(state);
  return plot;
}

const dragP0 = (s: AppState, i: number): AppState =>
  reduce(s, { type: 'setEntry', key: 'p0', value: [-1.5 + 0.05 * i, -0.2 - 0.04 * i] });

describe('the lecture coordinate plot, dragged', () => {
  it('repaints whole once a frame without clipping: two curves, four end slopes, one t line each', () => {
    let state = initialState(defaultScene());
    const plot = plotOn(state);
    const frames = 10;
    const before = plot.paints.pictures;
    const calls = countCalls(() => {
      for (let i = 1; i <= frames; i++) {
        state = dragP0(state, i);
        plot.update(state);
        expect(plot.lastPaint.strips).toBe(plot.lastPaint.of);
      }
    });
    expect(plot.paints.pictures - before).toBe(frames);
    expect(calls.clip).toBe(0);
    // per frame and axis: at most the frame, the zero line, the curve and two end slopes
    expect(calls.stroke).toBeLessThanOrEqual(frames * 2 * 5);
  });

  it('a spline still repaints by strips (clipped), so its partial repaints match whole ones', () => {
    const knots = [0, 1, 2, 3].map((i) => ({
      p: [i - 1.5, (i % 2) - 0.5] as const,
      in: [0, 0] as const,
      out: [0, 0] as const,
      join: 'C1' as const,
    }));
    const base = initialState(defaultScene());
    const state: AppState = {
      ...base,
      scene: { ...base.scene, spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 }, knots }, u: 1.5 },
    };
    const plot = plotOn(state);
    const moved = countCalls(() =>
      plot.update(
        reduce(state, { type: 'spline', edit: { type: 'setKnot', knot: 0, role: 'p', value: [-1.5, -0.6] } }),
      ),
    );
    expect(moved.clip).toBeGreaterThan(0);
  });
});
