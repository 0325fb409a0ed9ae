/**
 * The canvas overlays' spoken twins (model/derivatives/overlaySpeech.ts): the comb's sides from
 * the inflections and its largest |κ|, the osculating circle at t, the tight box, the dots' count,
 * and nothing when the overlays are off or a lecture step hides them.
 */
import { describe, expect, it } from 'vitest';
import { curvatureAt, derivativeOf, pointAt, velocityAt } from '../../../../src/math/derivative';
import { inflectionsOf, tightBoundsInto } from '../../../../src/math/features';
import { type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { formatNumber } from '../../../../src/model/core/format';
import { dotsSpeech, overlaysSpeech } from '../../../../src/model/derivatives/overlaySpeech';
import { NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import type { AppState } from '../../../../src/model/state/intents';
import { lectureScene } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

// A curve bending one way (no inflection).
const bent: Geometry = { p0: [-1.6, -0.4], p1: [1.5, 0.3], dp0: [2.5, 4], dp1: [3, -3.5] };
// An S: up from p0 turning right, then left into p1.
const s: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [2, 3], dp1: [2, 3] };
const cusp: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] };
const line: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [2, 0], dp1: [2, 0] };
const on = (g: Geometry, t: number, change = {}, extra: Partial<AppState> = {}): AppState => ({
  ...initialState(lectureScene(g, t, 'hermite')),
  overlays: withOverlays(NO_OVERLAYS, change),
  ...extra,
});
/** As spoken: three decimals, minus as a word. */
const say = (x: number) => formatNumber(x, 3).replace('\u2212', 'minus ');

describe('the overlays’ spoken twins', () => {
  it('say nothing when every overlay is off, or in a lecture step', () => {
    expect(overlaysSpeech(on(bent, 0.4))).toBe('');
    expect(overlaysSpeech(on(bent, 0.4, { comb: true, osc: true, bbox: true }, { step: 3 }))).toBe('');
    expect(dotsSpeech(on(bent, 0.4))).toBe('');
  });

  it('the comb: the side it bends to, switching at the inflection, and its largest |κ| and where', () => {
    const d = derivativeOf(s, HERMITE_MATRIX);
    const found = inflectionsOf(d);
    expect(found).toHaveLength(1);
    const ti = found[0] ?? 0;
    // Independently: κ's sign either side of the inflection, its largest |κ| over a fine grid.
    expect(curvatureAt(d, ti / 2)).toBeLessThan(0);
    expect(curvatureAt(d, (1 + ti) / 2)).toBeGreaterThan(0);
    let most = 0;
    let at = 0;
    for (let k = 0; k <= 12800; k++) {
      const kappa = Math.abs(curvatureAt(d, k / 12800));
      if (kappa > most) [most, at] = [kappa, k / 12800];
    }
    const said = overlaysSpeech(on(s, 0.4, { comb: true }));
    expect(said).toContain(`Curvature comb on: the curve bends right from t = 0.000 to ${say(ti)}, left after;`);
    const m = /largest \|κ\| ([\d.]+) at t = ([\d.]+)\./.exec(said);
    expect(m, said).not.toBeNull();
    expect(Math.abs(Number(m?.[1]) - most) / most).toBeLessThan(0.01);
    expect(Math.abs(Number(m?.[2]) - at)).toBeLessThan(1 / 128);
  });

  it('the comb of a cusp says |κ| grows without bound there; a line is straight all along', () => {
    expect(overlaysSpeech(on(cusp, 0.2, { comb: true }))).toContain('|κ| grows without bound at the cusp, t = 0.500');
    expect(overlaysSpeech(on(line, 0.2, { comb: true }))).toContain('the curve is straight all along');
  });

  it('the osculating circle at t: radius 1/|κ|, centre p + n/κ; none where κ ≈ 0 or p′ = 0', () => {
    const d = derivativeOf(bent, HERMITE_MATRIX);
    const t = 0.4;
    const k = curvatureAt(d, t);
    const p = pointAt(d, t);
    const v = velocityAt(d, t);
    const sp = Math.hypot(v[0], v[1]);
    const c = [p[0] - v[1] / sp / k, p[1] + v[0] / sp / k];
    expect(overlaysSpeech(on(bent, t, { osc: true }))).toBe(
      `Osculating circle at t = 0.400: radius ${say(1 / Math.abs(k))}, centre (${say(c[0] ?? 0)}, ${say(c[1] ?? 0)}).`,
    );
    expect(overlaysSpeech(on(line, 0.4, { osc: true }))).toContain('none, the curve is straight there');
    expect(overlaysSpeech(on(cusp, 0.5, { osc: true }))).toContain('none, p′ is 0 there');
  });

  it('the box: the tight box’s extent; all three in the toggles’ order', () => {
    const b = tightBoundsInto(derivativeOf(bent, HERMITE_MATRIX), new Float64Array(4));
    const box = `Bounding box: x from ${say(b[0] ?? 0)} to ${say(b[2] ?? 0)}, y from ${say(b[1] ?? 0)} to ${say(b[3] ?? 0)}.`;
    expect(overlaysSpeech(on(bent, 0.4, { bbox: true }))).toBe(box);
    const all = overlaysSpeech(on(bent, 0.4, { comb: true, osc: true, bbox: true }));
    expect(all.indexOf('Curvature comb')).toBe(0);
    expect(all.indexOf('Osculating circle')).toBeGreaterThan(0);
    expect(all.endsWith(box)).toBe(true);
  });

  it('the dots: how many of each', () => {
    expect(dotsSpeech(on(bent, 0.4, {}, { dots: { on: true, count: 16 } }))).toMatch(
      /^16 equal-t dots and 16 equal-distance dots on the curve/,
    );
    expect(dotsSpeech(on(bent, 0.4, {}, { dots: { on: true, count: 16 }, step: 2 }))).toBe('');
  });
});
