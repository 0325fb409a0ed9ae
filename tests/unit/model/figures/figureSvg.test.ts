import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierFromBasis, bezierPiece } from '../../../../src/math/bezier';
import { cssPt, cssToWorld, fitView, type View, worldToCss } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { sceneSvg } from '../../../../src/model/figures/figureSvg';
import { escapeXml, figureTexts } from '../../../../src/model/figures/figureText';
import { splineOf } from '../../../../src/model/spline/spline';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene, sceneSegment, sceneWithGeometry, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbGeometry, expectClosePoint, noSegment, WAVE_KNOTS } from '../../helpers';
import { checkXml, unescapeXml, type XmlElement } from '../../xmlCheck';

const view = fitView(WORLD_FRAME, 960, 640, 2);

function atStep(step: number, extra: Partial<AppState> = {}): AppState {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return { ...store.state, ...extra };
}

const svgOf = (state: AppState, v: View = view, title = 'Hermite Lab') => {
  const list: DisplayList = fillDisplayList(createDisplayList(), state, v);
  const svg = sceneSvg(list, v, figureTexts(state, v), { title });
  return { list, svg, ...checkXml(svg) };
};

/** The `M x y C x y x y x y` segments of a path's d, as CSS-px control points. */
function segments(d: string): number[][] {
  return d
    .split('M')
    .filter((s) => s !== '')
    .map((s) => {
      expect(s).toMatch(/^[-\d.e]+ [-\d.e]+C[-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+$/);
      return s.split(/[ C]/).map(Number);
    });
}

/** Control points (CSS px) back in world units. */
const toWorld = (v: View, seg: number[]) =>
  [0, 1, 2, 3].map((k) => cssToWorld(v, cssPt(seg[2 * k] ?? Number.NaN, seg[2 * k + 1] ?? Number.NaN)));

const curvePaths = (els: XmlElement[]) => els.filter((e) => e.name === 'path' && e.attrs.class === 'curve');

describe('sceneSvg', () => {
  it('is a well-formed standalone SVG with xmlns, viewBox, width and height in CSS px', () => {
    const { svg, problems, elements } = svgOf(atStep(0));
    expect(problems).toEqual([]);
    const root = elements.find((e) => e.name === 'svg');
    expect(root?.attrs.xmlns).toBe('http://www.w3.org/2000/svg');
    expect(root?.attrs.viewBox).toBe('0 0 960 640');
    expect([root?.attrs.width, root?.attrs.height]).toEqual(['960', '640']);
    expect(svg.startsWith('<?xml')).toBe(true);
  });

  it('draws the curve as one C segment whose control points are the CPU Bézier conversion (1e-9)', () => {
    fc.assert(
      fc.property(arbGeometry, fc.constantFrom(0, 1, 3), (geometry, step) => {
        const s = atStep(step);
        const state = { ...s, scene: sceneWithGeometry(s.scene, geometry) };
        const v = fitView({ xMin: -120, xMax: 120, yMin: -110, yMax: 110 }, 800, 600, 1);
        const { list, elements, problems } = svgOf(state, v);
        expect(problems).toEqual([]);
        const paths = curvePaths(elements);
        expect(paths).toHaveLength(1);
        const segs = segments(paths[0]?.attrs.d ?? '');
        expect(segs).toHaveLength(1);
        const curve = list.curves[0];
        if (!curve) throw new Error('no curve');
        const expected = bezierFromBasis(curve.segments[0] ?? noSegment(), curve.basis);
        for (const [k, p] of toWorld(v, segs[0] ?? []).entries())
          expectClosePoint(
            p,
            [expected[2 * k] ?? 0, expected[2 * k + 1] ?? 0],
            1e-9 * (1 + Math.abs(p[0]) + Math.abs(p[1])),
          );
        expect(paths[0]?.attrs['stroke-linecap']).toBe('round');
        expect(paths[0]?.attrs['stroke-width']).toBe(String(curve.widthCss));
      }),
      { numRuns: 60 },
    );
  });

  it('linear mode (step 1) is the straight segment p0 → p1 as a Bézier (controls at thirds)', () => {
    const state = atStep(1);
    expect(state.scene.mode).toBe('linear');
    const { elements } = svgOf(state);
    const seg = segments(curvePaths(elements)[0]?.attrs.d ?? '')[0] ?? [];
    const [a, b, c, d] = toWorld(view, seg);
    const g = sceneSegment(state.scene);
    expectClosePoint(a ?? [0, 0], g.p0);
    expectClosePoint(d ?? [0, 0], g.p1);
    expectClosePoint(b ?? [0, 0], [(2 * g.p0[0] + g.p1[0]) / 3, (2 * g.p0[1] + g.p1[1]) / 3]);
    expectClosePoint(c ?? [0, 0], [(g.p0[0] + 2 * g.p1[0]) / 3, (g.p0[1] + 2 * g.p1[1]) / 3]);
  });

  it('y is flipped: a higher world point has a smaller SVG y', () => {
    const state = atStep(0);
    const g = sceneSegment(state.scene);
    const { elements } = svgOf(state);
    const seg = segments(curvePaths(elements)[0]?.attrs.d ?? '')[0] ?? [];
    expect(seg[1]).toBeCloseTo(worldToCss(view, g.p0)[1], 9);
    expect(Math.sign((seg[7] ?? 0) - (seg[1] ?? 0))).toBe(-Math.sign(g.p1[1] - g.p0[1]));
  });

  it("an exercise's target is dashed along t: one exact piece of the target per dash, butt ends", () => {
    const { list, elements } = svgOf(atStep(0, { exercise: 'match' }));
    expect(list.curveCount).toBe(2);
    const target = list.curves[0];
    if (!target) throw new Error('no target');
    const dashed = elements.filter((e) => e.name === 'path' && e.attrs['stroke-linecap'] === 'butt');
    expect(dashed).toHaveLength(1);
    const segs = segments(dashed[0]?.attrs.d ?? '');
    expect(segs).toHaveLength(target.dashes);
    const ctrl = bezierFromBasis(target.segments[0] ?? noSegment(), target.basis);
    const piece = bezierPiece(ctrl, 5 / target.dashes, 5.6 / target.dashes, new Float64Array(8));
    toWorld(view, segs[5] ?? []).forEach((p, k) => {
      expectClosePoint(p, [piece[2 * k] ?? 0, piece[2 * k + 1] ?? 0]);
    });
    expect(Number(dashed[0]?.attrs['stroke-opacity'])).toBeCloseTo(target.color[3], 3);
    expect(curvePaths(elements)).toHaveLength(1); // and the curve itself, solid
  });

  it('has one SVG mark per display-list mark: outlined discs for handles, arrows with heads', () => {
    for (const step of [0, 1, 2, 8]) {
      const state = atStep(step, step === 8 ? { showWeights: true } : {});
      const { list, elements } = svgOf(state);
      const marks = elements.filter((e) => e.attrs.class?.startsWith('mark '));
      expect(marks).toHaveLength(list.markCount);
      const discs = marks.filter((e) => e.name === 'circle');
      for (const d of discs) if (d.attrs['fill-opacity'] === '1') expect(d.attrs.stroke).toBe('#FFFFFF');
      const arrows = marks.filter((e) => e.attrs.class === 'mark mark--arrow');
      if (step !== 1) expect(arrows.length).toBeGreaterThanOrEqual(2);
    }
    // the p0 handle: a disc centred on p0 in p0's colour
    const state = atStep(0);
    const { elements } = svgOf(state);
    const at = worldToCss(view, sceneSegment(state.scene).p0);
    const p0 = elements.find((e) => e.name === 'circle' && e.attrs.fill === '#0072B2');
    expect(Number(p0?.attrs.cx)).toBeCloseTo(at[0], 2);
    expect(Number(p0?.attrs.cy)).toBeCloseTo(at[1], 2);
  });

  it('draws the grid (minor, major, axes) and labels as text: p₀ p₁ p′₀ p′₁ p(t) and axis numbers', () => {
    const { elements } = svgOf(atStep(0));
    for (const k of ['grid-minor', 'grid-major', 'grid-axis'])
      expect(elements.some((e) => e.name === 'path' && e.attrs.class === k)).toBe(true);
    const labels = elements.filter((e) => e.name === 'text' && e.attrs.class === 'label').map((e) => e.text);
    expect(labels.sort()).toEqual(['p(t)', 'p₀', 'p₁', 'p′₀', 'p′₁'].sort());
    const numbers = elements.filter((e) => e.name === 'text' && e.attrs.class === 'axis-number').map((e) => e.text);
    expect(numbers).toContain('1');
    expect(numbers).toContain('−1');
    // step 1 (linear): no tangent labels
    const linear = svgOf(atStep(1))
      .elements.filter((e) => e.attrs.class === 'label')
      .map((e) => e.text);
    expect(linear.sort()).toEqual(['p(t)', 'p₀', 'p₁'].sort());
  });

  it('escapes every text: a hostile title stays text and the document stays well-formed', () => {
    const hostile = `</title><script>alert("x")</script> & 'q' <![CDATA[`;
    const { svg, problems, elements } = svgOf(atStep(0), view, hostile);
    expect(problems).toEqual([]);
    expect(svg).not.toContain('<script');
    expect(unescapeXml(elements.find((e) => e.name === 'title')?.text ?? '')).toBe(hostile);
    expect(escapeXml('a<b>&"\'')).toBe('a&lt;b&gt;&amp;&quot;&apos;');
  });
});

describe('sceneSvg of a spline', () => {
  const knots = WAVE_KNOTS;
  for (const closed of [false, true])
    for (const mode of ['hermite', 'linear'] as const)
      it(`${closed ? 'closed' : 'open'}, ${mode}: one path, one exact C per segment${closed ? ', closed with Z' : ''}`, () => {
        const made = splineOf(knots, { kind: 'catmull-rom', alpha: 0 }, closed);
        if (!made.ok) throw new Error(made.errors.join());
        const { list, elements, problems } = svgOf(
          initialState({ spline: made.value, u: 1.5, mode, basis: HERMITE_CHOICE }),
        );
        expect(problems).toEqual([]);
        const paths = curvePaths(elements);
        expect(paths).toHaveLength(1);
        const d = paths[0]?.attrs.d ?? '';
        const num = String.raw`(-?[\d.e]+)`;
        expect(d).toMatch(new RegExp(String.raw`^M${num} ${num}(C[-\d.e ]+)+${closed ? 'Z' : ''}$`));
        expect(paths[0]?.attrs['stroke-linejoin']).toBe('round');
        const curve = list.curves[0];
        if (!curve) throw new Error('no curve');
        const cs = d.replace(/Z$/, '').split('C').slice(1);
        expect(cs).toHaveLength(closed ? 4 : 3);
        const start = d.slice(1).split('C')[0]?.split(' ').map(Number) ?? [];
        curve.segments.forEach((g, i) => {
          const b = bezierFromBasis(g, curve.basis);
          const nums = [
            ...(i === 0 ? start : (cs[i - 1]?.split(' ').slice(4).map(Number) ?? [])),
            ...(cs[i]?.split(' ').map(Number) ?? []),
          ];
          toWorld(view, nums).forEach((p, k) => {
            expectClosePoint(p, [b[2 * k] ?? 0, b[2 * k + 1] ?? 0], 1e-9);
          });
        });
      });
});
