/**
 * The dots in the display list and in Save SVG / Copy TikZ (docs/derivatives.md): 2N dots when on
 * and none when off, at the curve's points at the dots' parameter values, over the curve and under
 * the marks, larger in projector mode, in the palette's two colours.
 */
import { describe, expect, it } from 'vitest';
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView, worldToCss } from '../../../../src/math/space';
import { dotParameters } from '../../../../src/model/derivatives/dots';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { DOT_RADIUS_S, DOT_RADIUS_T } from '../../../../src/model/display/dotsDisplay';
import { CANVAS_COLOR } from '../../../../src/model/display/palette';
import { stateTikz } from '../../../../src/model/figures/figureDocs';
import { stateSvg } from '../../../../src/model/figures/figures';
import type { AppState } from '../../../../src/model/state/intents';
import { lectureScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 960, 640, 1);
const g: Geometry = { p0: [-1.7, -0.8], p1: [1.6, 0.6], dp0: [0.3, 0.6], dp1: [0.3, 0.6] };
const state = (on: boolean, count = 12, projector = false): AppState => ({
  ...initialState(lectureScene(g, 0.4, 'hermite')),
  dots: { on, count },
  projector,
});

describe('the dots in the display list and the figures', () => {
  it('the list holds the memoised values, sized by the style (projector 1.5×)', () => {
    const list = fillDisplayList(createDisplayList(), state(true), view);
    expect(list.dots.params).toBe(dotParameters(list.curves[list.dots.curve]?.segments ?? [], HERMITE_MATRIX, 12));
    expect(list.dots.radiusT).toBe(DOT_RADIUS_T);
    const big = fillDisplayList(createDisplayList(), state(true, 12, true), view);
    expect(big.dots.radiusT).toBe(DOT_RADIUS_T * 1.5);
    expect(big.dots.radiusS).toBe(DOT_RADIUS_S * 1.5);
    expect(fillDisplayList(createDisplayList(), state(false), view).dots.params).toBeNull();
  });

  it('Save SVG draws 2N dots at the curve’s points, between the curves and the marks', () => {
    const svg = stateSvg(state(true, 12), view);
    const t = [
      ...svg.matchAll(
        /<circle class="dot dot--t" data-u="([^"]+)" cx="([^"]+)" cy="([^"]+)" r="([^"]+)" fill="([^"]+)"/g,
      ),
    ];
    const s = [
      ...svg.matchAll(/<circle class="dot dot--s" data-u="([^"]+)" cx="([^"]+)" cy="([^"]+)"[^>]*fill="([^"]+)"/g),
    ];
    expect(t).toHaveLength(12);
    expect(s).toHaveLength(12);
    const d = dotParameters([g], HERMITE_MATRIX, 12);
    s.forEach((m, k) => {
      const [x, y] = worldToCss(view, curvePoint(g, d.equalS[k] ?? 0, HERMITE_MATRIX) as unknown as [number, number]);
      expect(Number(m[2])).toBeCloseTo(x, 2);
      expect(Number(m[3])).toBeCloseTo(y, 2);
      expect(m[4]).toBe(CANVAS_COLOR.dotEqualS);
    });
    expect(t[0]?.[5]).toBe(CANVAS_COLOR.dotEqualT);
    expect(svg.indexOf('class="curves"')).toBeLessThan(svg.indexOf('class="dots"'));
    expect(svg.indexOf('class="dots"')).toBeLessThan(svg.indexOf('class="marks"'));
    expect(stateSvg(state(false), view)).not.toContain('class="dot');
  });

  it('Copy TikZ draws them too', () => {
    const tex = stateTikz(state(true, 7), view);
    expect(tex.match(/% dot, equal t$/gm)).toHaveLength(7);
    expect(tex.match(/% dot, equal arc length$/gm)).toHaveLength(7);
    expect(tex).toContain(`{HTML}{${CANVAS_COLOR.dotEqualS.slice(1)}}`);
    expect(stateTikz(state(false), view)).not.toContain('% dot,');
  });
});
