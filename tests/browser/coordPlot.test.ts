/**
 * The coordinate plot paints again only the strips of columns that changed (plotStrips.ts): a knot
 * drag of a long spline, or t moving within a segment. Each partial frame must equal, byte for
 * byte, the plot drawn whole and fresh (a new plot on a new canvas) from the same state.
 */

import { afterEach, describe, expect, it } from 'vitest';
import type { AppState } from '../../src/model/state/intents';
import { type Scene, segmentIndex } from '../../src/model/state/scene';
import { createStore, initialState, reduce } from '../../src/model/state/store';
import { createCoordPlot } from '../../src/ui/plots/coordPlot';

afterEach(() => {
  document.body.replaceChildren();
});

/** A wave of n + 1 knots (Catmull-Rom α = ½), as the bench's scene. */
function wave(n: number, amplitude: number, u: number): Scene {
  const knots = [];
  for (let i = 0; i <= n; i++) {
    knots.push({
      p: [-2 + (4 * i) / n, amplitude * Math.sin(i * 0.9)] as const,
      in: [0, 0] as const,
      out: [0, 0] as const,
      join: 'C1' as const,
    });
  }
  const base = initialState({ ...initialState(defaultSceneLike()).scene });
  return { ...base.scene, spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 }, knots }, u };
}
const defaultSceneLike = (): Scene => createStore(initialState(freshDefault())).state.scene;

import { defaultScene as freshDefault } from '../../src/model/state/scene';

// the plot's stroke scale (CSS --plot-stroke: 1, or 2 in projector mode)
let stroke = 1;

function plotCanvas(): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.style.cssText = `display:block;width:467px;height:301px;font-size:13px;--plot-stroke:${stroke}`;
  document.body.appendChild(canvas);
  return canvas;
}

function pixels(canvas: HTMLCanvasElement): Uint8ClampedArray {
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('no 2D context');
  return ctx.getImageData(0, 0, canvas.width, canvas.height).data;
}

/** The plot of `state` drawn whole by a fresh plot. */
function fresh(state: AppState): Uint8ClampedArray {
  const canvas = plotCanvas();
  const plot = createCoordPlot(canvas, createStore(state));
  plot.update(state);
  expect(plot.lastPaint.strips).toBe(plot.lastPaint.of);
  const px = pixels(canvas);
  canvas.remove();
  return px;
}

const differing = (a: Uint8ClampedArray, b: Uint8ClampedArray): number => {
  expect(a.length).toBe(b.length);
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
  return n;
};

const moveKnot = (s: AppState, knot: number, dx: number, dy: number): AppState => {
  const p = s.scene.spline.knots[knot]?.p ?? [0, 0];
  return reduce(s, { type: 'spline', edit: { type: 'setKnot', knot, role: 'p', value: [p[0] + dx, p[1] + dy] } });
};

/**
 * Run `steps` on one plot; after each, it painted some strips, not all — none when only t moved
 * within the segment (then only the t marker is drawn: plotMarker.ts) — and equals a fresh plot.
 */
function checkPartial(start: AppState, steps: ((s: AppState) => AppState)[]): void {
  const canvas = plotCanvas();
  const plot = createCoordPlot(canvas, createStore(start));
  plot.update(start);
  let state = start;
  let before = pixels(canvas);
  for (const [i, step] of steps.entries()) {
    const last = state;
    state = step(state);
    const tOnly = state.scene.spline === last.scene.spline && segmentIndex(state.scene) === segmentIndex(last.scene);
    const { pictures, markers } = plot.paints;
    plot.update(state);
    if (tOnly) {
      expect(plot.lastPaint.strips, `step ${i}`).toBe(0);
      expect(plot.paints, `step ${i}`).toEqual({ pictures, markers: markers + 1 });
    } else {
      expect(plot.lastPaint.strips, `step ${i}`).toBeGreaterThan(0);
      expect(plot.lastPaint.strips, `step ${i}`).toBeLessThan(plot.lastPaint.of);
    }
    const now = pixels(canvas);
    expect(differing(now, before)).toBeGreaterThan(0); // the step changed the plot
    expect(differing(now, fresh(state))).toBe(0);
    before = now;
  }
}

describe('coordinate plot: partial repaints equal whole ones', () => {
  it('1 000 segments: drags of a middle knot, and knots near either end, equal a fresh plot byte for byte', () => {
    const start = initialState(wave(1000, 0.4, 700.5));
    const circle = (k: number, i: number) => (s: AppState) => moveKnot(s, k, 0.03 * Math.cos(i), 0.03 * Math.sin(i));
    checkPartial(start, [
      ...[0, 1, 2, 3, 4].map((i) => circle(500, i)),
      circle(3, 0), // the first strips
      circle(995, 1), // the last ones
    ]);
  });

  it('100 segments (joins drawn): a knot drag, and t moving within a segment', () => {
    const start = initialState(wave(100, 0.6, 70.5));
    checkPartial(start, [
      (s) => moveKnot(s, 42, 0.02, -0.03),
      (s) => moveKnot(s, 42, -0.01, 0.02),
      (s) => reduce(s, { type: 'setU', u: 70.8 }),
      (s) => reduce(s, { type: 'setU', u: 70.2 }),
    ]);
  });

  it('300 segments: 60 knots in turn, whose changed columns end all along the strips', () => {
    // a segment is ~1.4 px wide here: the changes' edges land within a pixel of every strip edge
    const start = initialState(wave(300, 0.6, 250.5));
    const knots = Array.from({ length: 60 }, (_, j) => 100 + j).filter((k) => Math.abs(Math.sin(k * 0.9)) < 0.8);
    checkPartial(
      start,
      knots.map((k) => (s: AppState) => moveKnot(s, k, 0.004, 0.01)),
    );
  });

  it('10 segments: t sweeping segment 3 across a strip edge', () => {
    const start = initialState(wave(10, 0.6, 3.02));
    checkPartial(
      start,
      Array.from({ length: 24 }, (_, j) => (s: AppState) => reduce(s, { type: 'setU', u: 3.06 + 0.04 * j })),
    );
  });

  it('projector strokes (--plot-stroke: 2): 300 segments, 40 knots in turn', () => {
    stroke = 2;
    try {
      const start = initialState(wave(300, 0.6, 250.5));
      const knots = Array.from({ length: 40 }, (_, j) => 100 + j).filter((k) => Math.abs(Math.sin(k * 0.9)) < 0.8);
      checkPartial(
        start,
        knots.map((k) => (s: AppState) => moveKnot(s, k, 0.004, 0.01)),
      );
    } finally {
      stroke = 1;
    }
  });

  it('a change of value range paints every strip', () => {
    const start = initialState(wave(10, 0.8, 0.5));
    const canvas = plotCanvas();
    const plot = createCoordPlot(canvas, createStore(start));
    plot.update(start);
    const lowest = moveKnot(start, 5, 0, -0.5); // knot 5 is the lowest: y's range grows
    plot.update(lowest);
    expect(plot.lastPaint.strips).toBe(plot.lastPaint.of);
    expect(differing(pixels(canvas), fresh(lowest))).toBe(0);
  });
});

describe('coordinate plot: the marks are painted only in the strips they reach', () => {
  // A whole repaint skips the end slopes, end dots and t's line and dot in the strips they cannot
  // reach; it must give the pixels of painting them in every strip.
  const same = (state: AppState) => {
    const canvas = plotCanvas();
    const plot = createCoordPlot(canvas, createStore(state), () => {}, { marksInEveryStrip: true });
    plot.update(state);
    const reference = pixels(canvas);
    canvas.remove();
    expect(differing(fresh(state), reference)).toBe(0);
  };
  const lecture = (edit: (s: AppState) => AppState = (s) => s) => edit(initialState(freshDefault()));
  const setT = (t: number) => (s: AppState) => reduce(s, { type: 'setU', u: t });
  const steep = (s: AppState) => reduce(s, { type: 'setEntry', key: 'dp1', value: [0.2, -9] });

  for (const k of [1, 2]) {
    it(`the lecture's segment at t = 0, 0.3, 1, with a steep end tangent and in Linear mode (stroke ${k})`, () => {
      stroke = k;
      try {
        for (const t of [0, 0.3, 1]) same(lecture(setT(t)));
        same(lecture((s) => setT(0.5)(steep(s))));
        same(lecture((s) => reduce(s, { type: 'setMode', mode: 'linear' })));
        same({ ...initialState(wave(10, 1, 3.4)) });
      } finally {
        stroke = 1;
      }
    });
  }
});
