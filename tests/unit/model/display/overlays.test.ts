/**
 * The curvature overlays in the display list (model/display/overlays.ts): the comb describes the
 * drawn curve (its segments, 128 samples, the clamp in the view), the circle sits at p + n/κ with
 * radius 1/|κ| at the scene's t and hides where κ ≈ 0 or p′ = 0, the box is the tight one; Save
 * SVG and TikZ write all three from the same numbers.
 */
import { describe, expect, it } from 'vitest';
import { combToothInto } from '../../../../src/math/comb';
import { curvatureAt, derivativeOf, pointAt, velocityAt } from '../../../../src/math/derivative';
import { tightBoundsInto } from '../../../../src/math/features';
import { type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { vec2 } from '../../../../src/math/vec';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { type DerivOverlays, NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import {
  COMB_MAX_TOOTH_CSS,
  COMB_SAMPLE_FLOATS,
  COMB_SAMPLES,
  combSamplesFor,
  combSamplesInto,
} from '../../../../src/model/display/overlays';
import { stateSvg } from '../../../../src/model/figures/figures';
import { figureTexts } from '../../../../src/model/figures/figureText';
import { sceneTikz } from '../../../../src/model/figures/figureTikz';
import { splineOf } from '../../../../src/model/spline/spline';
import type { AppState } from '../../../../src/model/state/intents';
import { lectureScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';

const view = fitView(WORLD_FRAME, 800, 500, 1);
const bent: Geometry = { p0: [-1.6, -0.4], p1: [1.5, 0.3], dp0: [2.5, 4], dp1: [3, -3.5] };
const stateWith = (change: Partial<DerivOverlays>, g: Geometry = bent, t = 0.35, extra: Partial<AppState> = {}) => ({
  ...initialState(lectureScene(g, t, 'hermite')),
  overlays: withOverlays(NO_OVERLAYS, change),
  ...extra,
});

describe('the overlays in the display list', () => {
  it('are all off by default', () => {
    const o = fillDisplayList(createDisplayList(), stateWith({}), view).overlays;
    expect([o.comb.on, o.osc.on, o.bbox.on]).toEqual([false, false, false]);
  });

  it('toggles left on in Explore draw nothing over a lecture step (the toggles are not there), dots included', () => {
    const on = { ...stateWith({ comb: true, osc: true, bbox: true }), dots: { on: true, count: 16 } };
    const explore = fillDisplayList(createDisplayList(), on, view);
    expect([explore.overlays.comb.on, explore.overlays.osc.on, explore.overlays.bbox.on]).toEqual([true, true, true]);
    expect(explore.dots.params).not.toBeNull();
    for (const step of [1, 7, 8]) {
      const list = fillDisplayList(createDisplayList(), { ...on, step }, view);
      expect(
        [list.overlays.comb.on, list.overlays.osc.on, list.overlays.bbox.on, list.dots.params],
        `step ${step}`,
      ).toEqual([false, false, false, null]);
    }
  });

  it('the comb is the drawn curve’s, 128 samples per segment, clamped at 120 CSS px in the view', () => {
    const list = fillDisplayList(createDisplayList(), stateWith({ comb: true, combScale: 1.5 }), view);
    const c = list.overlays.comb;
    expect(c.on).toBe(true);
    expect(c.segments).toBe(list.curves[list.curveCount - 1]?.segments);
    expect(c.samples).toBe(COMB_SAMPLES);
    expect(c.scale).toBe(1.5);
    expect(c.maxTooth).toBeCloseTo(COMB_MAX_TOOTH_CSS / view.cssPerUnit, 12);
    // the CPU teeth are the maths' (math/comb.ts) at t = k/128
    const s = combSamplesInto(c, new Float64Array(0));
    expect(s.length).toBe(COMB_SAMPLE_FLOATS * (COMB_SAMPLES + 1));
    const d = derivativeOf(bent, HERMITE_MATRIX);
    for (const k of [0, 17, 64, 128]) {
      const p = pointAt(d, k / COMB_SAMPLES);
      const tooth = combToothInto(d, k / COMB_SAMPLES, 1.5, c.maxTooth, vec2());
      const f = k * COMB_SAMPLE_FLOATS;
      expectClosePoint([s[f] ?? 0, s[f + 1] ?? 0], p, 1e-12);
      expectClosePoint([s[f + 2] ?? 0, s[f + 3] ?? 0], [p[0] + tooth[0], p[1] + tooth[1]], 1e-12);
      expect(Math.hypot(tooth[0], tooth[1])).toBeLessThanOrEqual(c.maxTooth * (1 + 1e-12));
    }
  });

  it('every segment of a long spline gets the 128 samples (1, 64, 100 and 1 000 segments)', () => {
    for (const n of [1, 64, 65, 100, 1000]) {
      // Closed: n knots are n segments (a spline holds at most 1 000 knots).
      const knots = Array.from({ length: Math.max(n, 2) }, (_, i) => ({
        p: [2 * Math.cos((2 * Math.PI * i) / n), Math.sin((2 * Math.PI * i) / n) + 0.1 * Math.sin(i * 0.9)] as [
          number,
          number,
        ],
        in: [0, 0] as [number, number],
        out: [0, 0] as [number, number],
        join: 'C1' as const,
      }));
      const made = splineOf(knots, { kind: 'catmull-rom', alpha: 0.5 }, n > 1);
      if (!made.ok) throw new Error(made.errors.join(' '));
      const state: AppState = {
        ...initialState({ spline: made.value, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE }),
        overlays: withOverlays(NO_OVERLAYS, { comb: true }),
      };
      const c = fillDisplayList(createDisplayList(), state, view).overlays.comb;
      expect(c.segments.length, `${n} segments`).toBe(n);
      expect(c.samples, `${n} segments`).toBeGreaterThanOrEqual(128);
      expect(combSamplesFor(n)).toBeGreaterThanOrEqual(128);
      // The CPU's teeth (Canvas 2D, SVG, TikZ) as many: samples + 1 per segment.
      expect(combSamplesInto(c, new Float64Array(0)).length).toBe(COMB_SAMPLE_FLOATS * (c.samples + 1) * n);
    }
  });

  it('the circle sits at p + n/κ with radius 1/|κ| at the scene’s t, and follows t', () => {
    for (const t of [0.1, 0.35, 0.8]) {
      const c = fillDisplayList(createDisplayList(), stateWith({ osc: true }, bent, t), view).overlays.osc;
      const d = derivativeOf(bent, HERMITE_MATRIX);
      const kappa = curvatureAt(d, t);
      const p = pointAt(d, t);
      const v = velocityAt(d, t);
      const s = Math.hypot(v[0], v[1]);
      expect(c.on).toBe(true);
      expect(c.r).toBeCloseTo(1 / Math.abs(kappa), 9);
      expectClosePoint([c.cx, c.cy], [p[0] - v[1] / s / kappa, p[1] + v[0] / s / kappa], 1e-9);
    }
  });

  it('the circle hides on a straight line (κ = 0) and at a zero tangent (p′ = 0)', () => {
    const line: Geometry = { p0: [-1, 0], p1: [1, 0.5], dp0: [2, 0.5], dp1: [2, 0.5] };
    expect(fillDisplayList(createDisplayList(), stateWith({ osc: true }, line), view).overlays.osc.on).toBe(false);
    const cusp: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] };
    expect(fillDisplayList(createDisplayList(), stateWith({ osc: true }, cusp, 0.5), view).overlays.osc.on).toBe(false);
  });

  it('the box is the tight one (extrema, not the control points)', () => {
    const b = fillDisplayList(createDisplayList(), stateWith({ bbox: true }), view).overlays.bbox;
    const want = tightBoundsInto(derivativeOf(bent, HERMITE_MATRIX), new Float64Array(4));
    expect([b.x0, b.y0, b.x1, b.y1]).toEqual([...want]);
    // tighter than the Bézier hull: its top is p1 − p′1/3, at y = 1.47
    expect(b.y1).toBeLessThan(1.2);
  });

  it('projector mode widens every overlay’s lines', () => {
    const a = fillDisplayList(createDisplayList(), stateWith({ comb: true, osc: true, bbox: true }), view).overlays;
    const b = fillDisplayList(
      createDisplayList(),
      stateWith({ comb: true, osc: true, bbox: true }, bent, 0.35, { projector: true }),
      view,
    ).overlays;
    expect(b.comb.outlineWidthCss).toBeGreaterThan(a.comb.outlineWidthCss);
    expect(b.osc.widthCss).toBeGreaterThan(a.osc.widthCss);
    expect(b.bbox.widthCss).toBeGreaterThan(a.bbox.widthCss);
  });
});

describe('the overlays in Save SVG and TikZ', () => {
  it('SVG: the comb’s 129 teeth and outline, the circle and its centre, the box', () => {
    const state = stateWith({ comb: true, osc: true, bbox: true });
    const svg = stateSvg(state, view);
    const teeth = /class="comb-teeth" d="([^"]*)"/.exec(svg)?.[1] ?? '';
    expect(teeth.match(/M/g)?.length).toBe(COMB_SAMPLES + 1);
    expect(svg).toContain('class="comb-outline"');
    const list = fillDisplayList(createDisplayList(), state, view);
    const r = /<g class="overlay overlay--osculating">\s*<circle cx="[^"]*" cy="[^"]*" r="([^"]*)"/.exec(svg)?.[1];
    expect(Number(r)).toBeCloseTo(list.overlays.osc.r * view.cssPerUnit, 2);
    expect(svg).toContain('class="overlay overlay--bbox"');
    // under the marks: the overlays' group comes before the marks'
    expect(svg.indexOf('class="overlays"')).toBeLessThan(svg.indexOf('class="marks"'));
    expect(stateSvg(stateWith({}), view)).not.toContain('overlay');
  });

  it('TikZ: the comb per segment, the circle with its radius in cm, the box as a rectangle', () => {
    const state = stateWith({ comb: true, osc: true, bbox: true });
    const list = fillDisplayList(createDisplayList(), state, view);
    const tex = sceneTikz(list, view, figureTexts(state, view), { title: 't' });
    expect(tex).toMatch(/\\draw\[color7A4A3A, line width=[\d.]+cm, line cap=rect\] \(/);
    const r = /circle\[radius=([\d.]+)cm\];/.exec(tex)?.[1];
    expect(Number(r)).toBeCloseTo((list.overlays.osc.r * view.cssPerUnit * 12) / view.cssWidth, 4);
    expect(tex).toMatch(/\\draw\[color5F5F58, line width=[\d.]+cm\] \([\d.-]+,[\d.-]+\) rectangle \(/);
    expect(tex).toContain('\\definecolor{color4B3B8F}{HTML}{4B3B8F}');
  });
});
