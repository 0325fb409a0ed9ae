/**
 * The curvature overlays on the GPU and in Canvas 2D (docs/derivatives.md, "Overlays"): comb.vert's
 * teeth against the CPU maths by transform feedback, each overlay's pixels against its CPU
 * geometry in the GL renderer, and Canvas 2D drawing the same pixels up to anti-aliasing.
 * readPixels is bottom-up; getImageData is top-down: everything here is compared top-down.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { combToothInto } from '../../src/math/comb';
import { derivativeOf, pointAt } from '../../src/math/derivative';
import { type Geometry, HERMITE_MATRIX } from '../../src/math/hermite';
import { fitView, type View, worldToCss } from '../../src/math/space';
import { vec2 } from '../../src/math/vec';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import { type DerivOverlays, NO_OVERLAYS, withOverlays } from '../../src/model/derivatives/overlays';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../src/model/display/display';
import {
  COMB_SAMPLE_FLOATS,
  COMB_SAMPLES,
  combSamplesInto,
  createDisplayOverlays,
  type DisplayComb,
} from '../../src/model/display/overlays';
import type { AppState } from '../../src/model/state/intents';
import { defaultScene, lectureScene, WORLD_FRAME } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { COMB_CAPTURE_STRIDE, captureComb } from '../../src/render/gl/combCapture';
import { combVertexSample, combVertices, createCombRenderer } from '../../src/render/gl/combRenderer';
import { createGlRenderer } from '../../src/render/gl/renderer';
import { makeCanvas, randomGeometry, seededRandom, webgl2 } from './glHelpers';
import { farPixels, type RendererKind, renderPixels } from './renderHelpers';
import { makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const W = 480;
const H = 320;
const view: View = fitView(WORLD_FRAME, W, H, 1);

/** A comb over `segs` (Hermite), as the display list describes it. */
function combOf(segs: readonly Geometry[], scale: number, maxTooth: number): DisplayComb {
  const c = createDisplayOverlays(HERMITE_MATRIX).comb;
  c.on = true;
  c.segments = segs;
  c.scale = scale;
  c.maxTooth = maxTooth;
  return c;
}

describe('comb parity (transform feedback)', () => {
  it('comb.vert’s p and tooth tip equal the CPU maths (math/comb.ts) for 60 random curves × 129 samples and a spline', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCombRenderer(gl);
    const worldToClip = new Float32Array([0.4, 0.4, 0, 0]);
    const rand = seededRandom(2718);
    const cases: (readonly Geometry[])[] = Array.from({ length: 60 }, () => [randomGeometry(rand)]);
    const spline = makeSpline(
      [
        [-1.8, 0],
        [-1, 0.9],
        [-0.2, -0.9],
        [0.6, 0.9],
        [1.4, -0.9],
      ],
      { kind: 'catmull-rom', alpha: 0.5 },
      true,
    );
    const { segments } = fillDisplayList(
      createDisplayList(),
      initialState({ spline, u: 0, mode: 'hermite', basis: HERMITE_CHOICE }),
      view,
    ).overlays.comb;
    cases.push(segments);
    const p = vec2();
    const tooth = vec2();
    let maxBase = 0;
    let maxTip = 0;
    let compared = 0;
    for (const segs of cases) {
      // A clamp some teeth reach (the near-cusps of random curves) and a scale of order 1.
      const comb = combOf(segs, 0.5, 0.8);
      const out = captureComb(gl, renderer, comb, worldToClip);
      const S = comb.samples;
      expect(S).toBe(COMB_SAMPLES);
      expect(out.length).toBe(combVertices(segs.length, S) * COMB_CAPTURE_STRIDE);
      const perSegment = combVertices(1, S);
      segs.forEach((g, i) => {
        const d = derivativeOf(g, HERMITE_MATRIX);
        for (let v = 0; v < perSegment; v++) {
          const k = combVertexSample(v, S);
          const t = k / S;
          pointAt(d, t, p);
          combToothInto(d, t, comb.scale, comb.maxTooth, tooth);
          const o = (i * perSegment + v) * COMB_CAPTURE_STRIDE;
          const at = (j: number) => out[o + j] ?? Number.NaN;
          maxBase = Math.max(maxBase, Math.abs(at(0) - p[0]), Math.abs(at(1) - p[1]));
          maxTip = Math.max(maxTip, Math.abs(at(2) - p[0] - tooth[0]), Math.abs(at(3) - p[1] - tooth[1]));
          compared++;
        }
      });
    }
    console.info(
      `comb parity: ${compared} vertices, max |Δp| = ${maxBase.toExponential(2)}, max |Δtip| = ${maxTip.toExponential(2)}`,
    );
    expect(compared).toBeGreaterThan(60 * combVertices(1, COMB_SAMPLES));
    expect(maxBase).toBeLessThan(1e-5);
    // float32 κ near a cusp: the tooth's direction there rests on a small p′.
    expect(maxTip).toBeLessThan(5e-5);
    renderer.dispose();
  });
});

type Kind = RendererKind;

/** Draw `list` with one renderer in this file's view (renderHelpers.ts); RGBA rows top-down. */
const render = (kind: Kind, list: DisplayList): Uint8ClampedArray => renderPixels(kind, list, view);

// A curve with a clear bend both ways, an inflection and a tight turn near its end.
const bent: Geometry = { p0: [-1.6, -0.4], p1: [1.5, 0.3], dp0: [2.5, 4], dp1: [3, -3.5] };

/** The scene's list with `change` overlays on, without marks (the overlays are what is checked). */
function listWith(change: Partial<DerivOverlays>, extra: Partial<AppState> = {}, g: Geometry = bent): DisplayList {
  const state: AppState = {
    ...initialState(lectureScene(g, 0.35, 'hermite')),
    overlays: withOverlays(NO_OVERLAYS, change),
    ...extra,
  };
  const list = fillDisplayList(createDisplayList(), state, view);
  list.markCount = 0;
  return list;
}

/** Pixels that an overlay changed: the colour moved by more than `min` on any channel. */
function changed(on: Uint8ClampedArray, off: Uint8ClampedArray, min = 48): number[] {
  const idx: number[] = [];
  for (let i = 0; i < W * H; i++) {
    const o = 4 * i;
    const d = Math.max(
      Math.abs((on[o] ?? 0) - (off[o] ?? 0)),
      Math.abs((on[o + 1] ?? 0) - (off[o + 1] ?? 0)),
      Math.abs((on[o + 2] ?? 0) - (off[o + 2] ?? 0)),
    );
    if (d > min) idx.push(i);
  }
  return idx;
}

/** Distance from (x, y) to the segment (ax, ay)–(bx, by). */
function toSegment(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax;
  const ey = by - ay;
  const len2 = ex * ex + ey * ey;
  const u = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / len2)) : 0;
  return Math.hypot(x - ax - u * ex, y - ay - u * ey);
}

/** The comb's CPU pieces in CSS px (= device px here): teeth, then outline, as [ax, ay, bx, by]. */
function combPiecesPx(list: DisplayList): number[][] {
  const c = list.overlays.comb;
  const s = combSamplesInto(c, new Float64Array(0));
  const pieces: number[][] = [];
  const px = (i: number, tip: boolean) =>
    worldToCss(view, [s[i * COMB_SAMPLE_FLOATS + (tip ? 2 : 0)] ?? 0, s[i * COMB_SAMPLE_FLOATS + (tip ? 3 : 1)] ?? 0]);
  const per = c.samples + 1;
  for (let i = 0; i < per * c.segments.length; i++) {
    const [ax, ay] = px(i, false);
    const [bx, by] = px(i, true);
    pieces.push([ax, ay, bx, by]);
    if (i % per < c.samples) {
      const [cx, cy] = px(i + 1, true);
      pieces.push([bx, by, cx, cy]);
    }
  }
  return pieces;
}

const nearest = (x: number, y: number, pieces: number[][]) =>
  Math.min(...pieces.map(([ax = 0, ay = 0, bx = 0, by = 0]) => toSegment(x, y, ax, ay, bx, by)));

describe('each overlay’s pixels lie on its CPU geometry (GL renderer)', () => {
  it('the comb: every changed pixel within 2 px of a tooth or the outline, every outline tip inked', () => {
    const list = listWith({ comb: true, combScale: 0.6 });
    const on = render('gl', list);
    const off = render('gl', listWith({}));
    const ink = changed(on, off);
    const pieces = combPiecesPx(list);
    let worst = 0;
    for (const i of ink) worst = Math.max(worst, nearest((i % W) + 0.5, Math.floor(i / W) + 0.5, pieces));
    expect(ink.length).toBeGreaterThan(300);
    expect(worst, 'farthest changed pixel from the CPU comb, px').toBeLessThanOrEqual(2);
    // The outline's tips (every 8th) are inked (in the canvas; the comb colour's red channel is 122).
    const s = combSamplesInto(list.overlays.comb, new Float64Array(0));
    let tips = 0;
    let missed = 0;
    for (let k = 0; k <= COMB_SAMPLES; k += 8) {
      const [x, y] = worldToCss(view, [s[4 * k + 2] ?? 0, s[4 * k + 3] ?? 0]);
      const i = Math.floor(y) * W + Math.floor(x);
      if (x < 1 || y < 1 || x >= W - 1 || y >= H - 1) continue;
      tips++;
      if (!ink.includes(i)) missed++;
    }
    expect(tips).toBeGreaterThan(10);
    expect(missed).toBe(0);
  });

  it('the osculating circle: changed pixels on the circle of radius 1/|κ| about p + n/κ, and round it', () => {
    const list = listWith({ osc: true });
    const c = list.overlays.osc;
    expect(c.on).toBe(true);
    const on = render('gl', list);
    const off = render('gl', listWith({}));
    const ink = changed(on, off);
    const [cx, cy] = worldToCss(view, [c.cx, c.cy]);
    const r = c.r * view.cssPerUnit;
    let worst = 0;
    for (const i of ink) {
      const x = (i % W) + 0.5;
      const y = Math.floor(i / W) + 0.5;
      const d = Math.hypot(x - cx, y - cy);
      // on the ring or in the centre's dot
      worst = Math.max(worst, Math.min(Math.abs(d - r) - c.widthCss / 2, d - c.dotCss));
    }
    expect(ink.length).toBeGreaterThan(100);
    expect(worst, 'farthest changed pixel beyond the ring, px').toBeLessThanOrEqual(1.5);
    let round = 0;
    let missed = 0;
    for (let a = 0; a < 64; a++) {
      const x = cx + r * Math.cos((a / 64) * 2 * Math.PI);
      const y = cy + r * Math.sin((a / 64) * 2 * Math.PI);
      if (x < 1 || y < 1 || x >= W - 1 || y >= H - 1) continue;
      round++;
      if (!ink.includes(Math.floor(y) * W + Math.floor(x))) missed++;
    }
    expect(round).toBeGreaterThan(16);
    expect(missed).toBe(0);
  });

  it('the osculating circle is not drawn on a straight line (κ = 0)', () => {
    const line: Geometry = { p0: [-1, -0.5], p1: [1, 0.5], dp0: [2, 1], dp1: [2, 1] };
    const list = listWith({ osc: true }, {}, line);
    expect(list.overlays.osc.on).toBe(false);
    expect(changed(render('gl', list), render('gl', listWith({}, {}, line))).length).toBe(0);
  });

  it('the bounding box: changed pixels on the tight box’s outline, every side inked', () => {
    const list = listWith({ bbox: true });
    const b = list.overlays.bbox;
    const on = render('gl', list);
    const off = render('gl', listWith({}));
    const ink = changed(on, off);
    const [x0, y1] = worldToCss(view, [b.x0, b.y0]);
    const [x1, y0] = worldToCss(view, [b.x1, b.y1]);
    const sides = [
      [x0, y0, x1, y0],
      [x1, y0, x1, y1],
      [x1, y1, x0, y1],
      [x0, y1, x0, y0],
    ];
    let worst = 0;
    for (const i of ink) worst = Math.max(worst, nearest((i % W) + 0.5, Math.floor(i / W) + 0.5, sides));
    expect(worst - b.widthCss / 2, 'farthest changed pixel beyond the box, px').toBeLessThanOrEqual(1.5);
    for (const [ax = 0, ay = 0, bx = 0, by = 0] of sides) {
      let missed = 0;
      for (let k = 1; k < 16; k++) {
        const x = ax + ((bx - ax) * k) / 16;
        const y = ay + ((by - ay) * k) / 16;
        if (!ink.includes(Math.floor(y) * W + Math.floor(x))) missed++;
      }
      expect(missed).toBeLessThanOrEqual(1); // where the curve itself touches the side
    }
  });
});

describe('Canvas 2D draws the same overlays', () => {
  for (const [name, change, extra] of [
    ['comb', { comb: true, combScale: 0.6 }, {}],
    ['osculating circle', { osc: true }, {}],
    ['bounding box', { bbox: true }, {}],
    ['all three, projector mode', { comb: true, osc: true, bbox: true }, { projector: true }],
  ] as const) {
    it(`${name}: GL and Canvas 2D agree up to anti-aliasing`, () => {
      const list = listWith(change, extra);
      const a = render('gl', list);
      const b = render('2d', list);
      const inkA = changed(a, render('gl', listWith({}, extra)));
      const inkB = changed(b, render('2d', listWith({}, extra)));
      expect(inkA.length).toBeGreaterThan(50);
      const far = farPixels(a, b);
      // Only edge pixels may differ: a small share of the overlay's own ink.
      expect(far, `pixels differing by > 64 (overlay ink ${inkA.length} GL, ${inkB.length} 2D)`).toBeLessThan(
        Math.max(40, inkA.length * 0.25),
      );
      expect(Math.abs(inkA.length - inkB.length)).toBeLessThan(inkA.length * 0.3);
    });
  }
});

describe('no per-frame vertex upload', () => {
  it('a frame that only moves t uploads no comb data; a drag uploads the segment that changed (32 bytes)', () => {
    const canvas = makeCanvas(W, H);
    const gl = webgl2(canvas);
    let curveBytes = 0;
    const renderer = createGlRenderer(gl, undefined, {
      uploaded: (kind, bytes) => {
        if (kind === 'curve') curveBytes += bytes;
      },
      drawn: () => {},
    });
    const base: AppState = { ...initialState(defaultScene()), overlays: withOverlays(NO_OVERLAYS, { comb: true }) };
    const list = createDisplayList();
    renderer.draw(fillDisplayList(list, base, view), view);
    curveBytes = 0;
    renderer.draw(fillDisplayList(list, { ...base, scene: { ...base.scene, u: 0.8 } }, view), view);
    expect(curveBytes).toBe(0);
    const moved = lectureScene({ ...bent }, 0.8, 'hermite');
    renderer.draw(fillDisplayList(list, { ...base, scene: moved }, view), view);
    // the curve's own texture and the comb's each take the changed segment
    expect(curveBytes).toBe(2 * 32);
    renderer.dispose();
  });
});
