/**
 * Both renderers draw the same display list from the same maths: each is checked against the CPU
 * curve (pixels within ~2 px of it, no gaps), and against each other on the full default scene.
 * readPixels is bottom-up; getImageData is top-down: everything here is compared top-down.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../src/math/hermite';
import { fitView, type View, worldToCss } from '../../src/math/space';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../src/model/display/display';
import { MAX_KNOTS } from '../../src/model/spline/spline';
import type { AppState } from '../../src/model/state/intents';
import {
  defaultScene,
  lectureScene,
  type Mode,
  sceneSegment,
  sceneWithGeometry,
  WORLD_FRAME,
} from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { distanceToPolyline, makeCanvas, randomGeometry, seededRandom } from './glHelpers';
import { farPixels, PIXEL_VIEW, type RendererKind, renderPixels } from './renderHelpers';
import { chainPolyline, cornerSpline, makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const view: View = PIXEL_VIEW;
const W = view.cssWidth;
const H = view.cssHeight;

/** Draw `list` with one renderer in the tests' view; RGBA rows top-down. */
const render = (kind: RendererKind, list: DisplayList): Uint8ClampedArray => renderPixels(kind, list, view);

/** A list with the curve (and grid) only: marks are checked against the other renderer. */
function curveOnly(geometry: Geometry, mode: Mode, extra: Partial<AppState> = {}): DisplayList {
  const list = fillDisplayList(
    createDisplayList(),
    { ...initialState(lectureScene(geometry, 0.5, mode)), ...extra },
    view,
  );
  list.markCount = 0;
  return list;
}

/** The CPU curve in CSS px (= device px here, dpr 1), top-down. */
function cpuPolyline(g: Geometry, mode: Mode, n = 2000): Float64Array {
  const m = fillDisplayList(createDisplayList(), initialState(lectureScene(g, 0, mode)), view).curves[0]?.basis;
  if (!m) throw new Error('the display list has no curve');
  const poly = new Float64Array(2 * (n + 1));
  for (let k = 0; k <= n; k++) {
    const [x, y] = worldToCss(view, curvePoint(g, k / n, m));
    poly[2 * k] = x;
    poly[2 * k + 1] = y;
  }
  return poly;
}

/**
 * Curve ink (coverage ≳ 0.9): the curve colour #1F2430 has red 31, darker than any grid line (the
 * projector axis #4A4A44 has 74) and the background (251).
 */
const inked = (px: Uint8ClampedArray, i: number, j: number) => (px[4 * (j * W + i)] ?? 255) < 55;

function checkAgainstCpu(px: Uint8ClampedArray, poly: Float64Array, widthPx: number) {
  let ink = 0;
  let worst = 0;
  for (let j = 0; j < H; j++)
    for (let i = 0; i < W; i++) {
      if (!inked(px, i, j)) continue;
      ink++;
      worst = Math.max(worst, distanceToPolyline(i + 0.5, j + 0.5, poly) - widthPx / 2);
    }
  let gaps = 0;
  for (let k = 0; k < poly.length; k += 2) {
    const i = Math.floor(poly[k] ?? -1);
    const j = Math.floor(poly[k + 1] ?? -1);
    if (i >= 0 && j >= 0 && i < W && j < H && !inked(px, i, j)) gaps++;
  }
  return { ink, worst, gaps };
}

const rand = seededRandom(9);
const curves: Geometry[] = [sceneSegment(defaultScene()), ...Array.from({ length: 3 }, () => randomGeometry(rand))];

describe('both renderers against the CPU curve', () => {
  for (const kind of ['gl', '2d'] as const) {
    for (const mode of ['hermite', 'linear'] as const) {
      for (const projector of [false, true]) {
        it(`${kind}, ${mode}${projector ? ', projector' : ''}: ink within 2 px of the CPU curve, no gaps`, () => {
          for (const g of curves) {
            const list = curveOnly(g, mode, { projector });
            const width = list.curves[0]?.widthCss ?? 0;
            const { ink, worst, gaps } = checkAgainstCpu(render(kind, list), cpuPolyline(g, mode), width);
            expect(ink).toBeGreaterThan(20);
            expect(worst, 'farthest ink beyond the half-width, px').toBeLessThanOrEqual(2);
            expect(gaps).toBe(0);
          }
        });
      }
    }
  }
});

/** A 5-knot spline with a sharp C0 corner (manual tangents) and its CPU curve in CSS px. */
const corner = cornerSpline(
  [
    [-1.7, -0.6],
    [-0.8, 0.9],
    [0.1, -0.8],
    [0.9, 0.8],
    [1.8, -0.2],
  ],
  false,
  30,
);
const wavy = makeSpline(
  [
    [-1.8, 0],
    [-1, 0.9],
    [-0.2, -0.9],
    [0.6, 0.9],
    [1.4, -0.9],
    [1.9, 0.3],
  ],
  { kind: 'catmull-rom', alpha: 0.5 },
  true,
);

describe('both renderers draw every segment of a spline', () => {
  for (const kind of ['gl', '2d'] as const)
    for (const [name, spline] of [
      ['C0 corners, open', corner],
      ['centripetal Catmull-Rom, closed', wavy],
    ] as const)
      for (const mode of ['hermite', 'linear'] as const) {
        it(`${kind}, ${name}, ${mode}: ink within 2 px of the CPU spline, no gaps`, () => {
          const state: AppState = initialState({ spline, u: 1.5, mode, basis: HERMITE_CHOICE });
          const list = fillDisplayList(createDisplayList(), state, view);
          list.markCount = 0;
          const c = list.curves[0];
          if (!c) throw new Error('no curve');
          expect(c.segments.length).toBe(spline.closed ? 6 : 4);
          const poly = chainPolyline(c.segments, c.basis, (p) => worldToCss(view, p), 500);
          const { ink, worst, gaps } = checkAgainstCpu(render(kind, list), poly, c.widthCss);
          expect(ink).toBeGreaterThan(500);
          expect(worst, 'farthest ink beyond the half-width, px').toBeLessThanOrEqual(2);
          expect(gaps).toBe(0);
        });
      }

  it(`Canvas 2D draws a ${MAX_KNOTS}-knot spline as one path (every 20th knot inked; time reported)`, () => {
    const spiral = makeSpline(
      Array.from({ length: MAX_KNOTS }, (_, i): [number, number] => {
        const a = i * 0.045;
        const r = 0.1 + (1.1 * i) / MAX_KNOTS;
        return [r * Math.cos(a), r * Math.sin(a)];
      }),
    );
    const list = fillDisplayList(
      createDisplayList(),
      initialState({ spline: spiral, u: 0, mode: 'hermite', basis: HERMITE_CHOICE }),
      view,
    );
    list.markCount = 0;
    const canvas = makeCanvas(W, H);
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no Canvas 2D');
    const renderer = createCanvas2dRenderer(ctx);
    const ms: number[] = [];
    for (let f = 0; f < 7; f++) {
      const t0 = performance.now();
      renderer.draw(list, view);
      ctx.getImageData(0, 0, 1, 1);
      ms.push(performance.now() - t0);
    }
    ms.sort((a, b) => a - b);
    console.info(`Canvas 2D, ${MAX_KNOTS - 1} segments ${W}×${H}: median ${ms[3]?.toFixed(2)} ms`);
    const px = ctx.getImageData(0, 0, W, H).data;
    let checked = 0;
    let inkedKnots = 0;
    for (let i = 20; i < MAX_KNOTS; i += 20) {
      const k = spiral.knots[i];
      if (!k) continue;
      const [x, y] = worldToCss(view, k.p);
      checked++;
      if (inked(px, Math.floor(x), Math.floor(y))) inkedKnots++;
    }
    expect(inkedKnots).toBe(checked);
  });

  it('GL and Canvas 2D agree on a multi-segment spline scene up to anti-aliasing', () => {
    for (const spline of [corner, wavy]) {
      const list = fillDisplayList(
        createDisplayList(),
        initialState({ spline, u: 2.5, mode: 'hermite', basis: HERMITE_CHOICE }),
        view,
      );
      const a = render('gl', list);
      const b = render('2d', list);
      let far = 0;
      for (let i = 0; i < a.length; i += 4)
        if (Math.abs((a[i] ?? 0) - (b[i] ?? 0)) > 64 || Math.abs((a[i + 2] ?? 0) - (b[i + 2] ?? 0)) > 64) far++;
      expect(far).toBeLessThan(W * H * 0.003);
    }
  });
});

describe('the two renderers agree', () => {
  it('the full default scene (grid, curve, arrows, handles, p(t), weights) matches pixel for pixel up to anti-aliasing', () => {
    for (const extra of [
      {},
      { projector: true },
      { showWeights: true, hover: 'k0.out' as const },
      { exercise: 'match' as const },
    ]) {
      const list = fillDisplayList(createDisplayList(), { ...initialState(defaultScene()), ...extra }, view);
      const a = render('gl', list);
      const b = render('2d', list);
      const far = farPixels(a, b);
      // Only edge pixels may differ (each API anti-aliases its own way): < 0.2 % of the canvas.
      expect(far, `pixels differing by > 64 for ${JSON.stringify(extra)}`).toBeLessThan(W * H * 0.002);
    }
  });

  it('the dashed target is dashed along t in both: on at t = (k + 0.3)/24, off at (k + 0.8)/24', () => {
    const target: Geometry = { p0: [-1.2, -0.7], p1: [1.3, 0.5], dp0: [0.6, 4.2], dp1: [3, -1.5] };
    const list = curveOnly(target, 'hermite');
    const dashes = 24;
    // Make the target the only curve: same slot, dashed.
    const c = list.curves[0];
    if (!c) throw new Error('no curve slot');
    c.dashes = dashes;
    for (const kind of ['gl', '2d'] as const) {
      const px = render(kind, list);
      let on = 0;
      let off = 0;
      for (let k = 1; k < dashes - 1; k++) {
        const [x1, y1] = worldToCss(view, curvePoint(target, (k + 0.3) / dashes, HERMITE_MATRIX));
        const [x2, y2] = worldToCss(view, curvePoint(target, (k + 0.8) / dashes, HERMITE_MATRIX));
        if (inked(px, Math.floor(x1), Math.floor(y1))) on++;
        if (!inked(px, Math.floor(x2), Math.floor(y2))) off++;
      }
      expect([kind, on, off]).toEqual([kind, dashes - 2, dashes - 2]);
    }
  });

  it('Canvas 2D draws the default scene in a few ms (reported)', () => {
    const canvas = makeCanvas(W * 2, H * 2);
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no Canvas 2D');
    const renderer = createCanvas2dRenderer(ctx);
    const big = fitView(WORLD_FRAME, W * 2, H * 2, 1);
    const list = createDisplayList();
    const ms: number[] = [];
    const base = initialState(defaultScene());
    for (let i = 0; i < 80; i++) {
      const a = (i / 60) * Math.PI * 2;
      const state = { ...base, scene: { ...base.scene, u: (i % 50) / 50 }, showWeights: i % 2 === 0 };
      state.scene = sceneWithGeometry(state.scene, {
        ...sceneSegment(state.scene),
        p0: [-1.5 + 0.3 * Math.cos(a), -0.2],
      });
      const t0 = performance.now();
      renderer.draw(fillDisplayList(list, state, big), big);
      ctx.getImageData(0, 0, 1, 1); // wait for the raster, as readPixels does for GL
      if (i >= 20) ms.push(performance.now() - t0);
    }
    ms.sort((x, y) => x - y);
    const median = ms[Math.floor(ms.length / 2)] ?? Number.NaN;
    console.info(
      `Canvas 2D full scene ${W * 2}×${H * 2}: median ${median.toFixed(2)} ms, p95 ${ms[Math.floor(ms.length * 0.95)]?.toFixed(2)} ms`,
    );
    expect(ms.length).toBe(60);
    expect(Number.isFinite(median)).toBe(true);
  });
});
