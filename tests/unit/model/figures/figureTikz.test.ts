import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierFromBasis } from '../../../../src/math/bezier';
import { fitView, type View } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { figureTexts } from '../../../../src/model/figures/figureText';
import { FIGURE_WIDTH_CM, sceneTikz } from '../../../../src/model/figures/figureTikz';
import { splineOf } from '../../../../src/model/spline/spline';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene, sceneWithGeometry, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbGeometry, noSegment, WAVE_KNOTS } from '../../helpers';

const view = fitView(WORLD_FRAME, 960, 640, 2);

function atStep(step: number, extra: Partial<AppState> = {}): AppState {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return { ...store.state, ...extra };
}

const tikzOf = (state: AppState, v: View = view, title = 'Hermite Lab') => {
  const list = fillDisplayList(createDisplayList(), state, v);
  return { list, tex: sceneTikz(list, v, figureTexts(state, v), { title }) };
};

/** World → the figure's cm (origin bottom-left, y up), as the writer promises. */
const toCm = (v: View, x: number, y: number) => {
  const k = FIGURE_WIDTH_CM / v.cssWidth;
  return [
    (v.cssWidth / 2 + (x - v.centerX) * v.cssPerUnit) * k,
    (v.cssHeight / 2 + (y - v.centerY) * v.cssPerUnit) * k,
  ];
};

const N = String.raw`(-?[\d.]+)`;
const SEGMENT = new RegExp(
  String.raw`\(${N},${N}\) \.\. controls \(${N},${N}\) and \(${N},${N}\) \.\. \(${N},${N}\)`,
  'g',
);

/** The lines drawing Bézier segments, each with its segments' 8 numbers. */
const bezierLines = (tex: string) =>
  tex
    .split('\n')
    .filter((l) => l.includes('controls'))
    .map((l) => ({ line: l, segs: [...l.matchAll(SEGMENT)].map((m) => m.slice(1, 9).map(Number)) }));

describe('sceneTikz', () => {
  it('is one standalone tikzpicture document: class, begin/end in order, balanced braces', () => {
    const { tex } = tikzOf(atStep(0));
    const lines = tex.split('\n');
    const at = (s: string) => lines.indexOf(s);
    expect(lines.some((l) => l.startsWith('\\documentclass[tikz') && l.endsWith('{standalone}'))).toBe(true);
    expect(at('\\begin{document}')).toBeGreaterThan(0);
    expect(at('\\begin{tikzpicture}')).toBeGreaterThan(at('\\begin{document}'));
    expect(at('\\end{tikzpicture}')).toBeGreaterThan(at('\\begin{tikzpicture}'));
    expect(at('\\end{document}')).toBe(at('\\end{tikzpicture}') + 1);
    const body = lines.slice(at('\\begin{tikzpicture}') + 1, at('\\end{tikzpicture}'));
    let depth = 0;
    for (const ch of body.join('\n')) {
      depth += ch === '{' ? 1 : ch === '}' ? -1 : 0;
      expect(depth).toBeGreaterThanOrEqual(0);
    }
    expect(depth).toBe(0);
    // every drawing command ends its statement
    for (const l of body)
      if (l.startsWith('\\draw') || l.startsWith('\\fill') || l.startsWith('\\node'))
        expect(l.endsWith(';')).toBe(true);
    expect(body.filter((l) => l === '\\begin{scope}[transparency group, opacity=1]').length).toBe(
      body.filter((l) => l === '\\end{scope}').length,
    );
  });

  it('draws the curve as one controls segment equal to the CPU Bézier conversion (5 decimals of a cm)', () => {
    fc.assert(
      fc.property(arbGeometry, fc.constantFrom(0, 1, 4), (geometry, step) => {
        const s = atStep(step);
        const state = { ...s, scene: sceneWithGeometry(s.scene, geometry) };
        const v = fitView({ xMin: -120, xMax: 120, yMin: -110, yMax: 110 }, 800, 600, 1);
        const { list, tex } = tikzOf(state, v);
        const solid = bezierLines(tex).filter((l) => l.line.includes('line cap=round'));
        expect(solid).toHaveLength(1);
        expect(solid[0]?.segs).toHaveLength(1);
        const curve = list.curves[0];
        if (!curve) throw new Error('no curve');
        const b = bezierFromBasis(curve.segments[0] ?? noSegment(), curve.basis);
        const got = solid[0]?.segs[0] ?? [];
        for (let i = 0; i < 4; i++) {
          const [x, y] = toCm(v, b[2 * i] ?? 0, b[2 * i + 1] ?? 0);
          expect(Math.abs((got[2 * i] ?? Number.NaN) - (x ?? 0))).toBeLessThanOrEqual(5.1e-6);
          expect(Math.abs((got[2 * i + 1] ?? Number.NaN) - (y ?? 0))).toBeLessThanOrEqual(5.1e-6);
        }
      }),
      { numRuns: 60 },
    );
  });

  it("dashes an exercise's target into one segment per dash", () => {
    const { list, tex } = tikzOf(atStep(0, { exercise: 'match' }));
    const dashed = bezierLines(tex).filter((l) => l.line.includes('line cap=butt'));
    expect(dashed).toHaveLength(1);
    expect(dashed[0]?.segs).toHaveLength(list.curves[0]?.dashes ?? -1);
    expect(dashed[0]?.line).toContain('colorTarget');
  });

  it('defines every colour it uses, from the palette', () => {
    const { tex } = tikzOf(atStep(0, { exercise: 'match', showWeights: true }));
    const defined = new Set([...tex.matchAll(/\\definecolor\{(\w+)\}\{HTML\}\{[0-9A-F]{6}\}/g)].map((m) => m[1]));
    expect(defined).toContain('colorPzero');
    expect(tex).toContain('\\definecolor{colorPzero}{HTML}{0072B2}');
    expect(tex).toContain('\\definecolor{colorTangentZero}{HTML}{008060}');
    const used = new Set(
      [...tex.matchAll(/(?:\[|text=|fill=)(color\w+)/g)].map((m) => m[1]).filter((n): n is string => n !== undefined),
    );
    expect(used.size).toBeGreaterThan(5);
    for (const u of used) expect(defined).toContain(u);
  });

  it("labels the handles in the lecture's notation, in math mode, and draws the marks", () => {
    const { list, tex } = tikzOf(atStep(0));
    for (const l of ['$\\mathbf{p}_0$', '$\\mathbf{p}_1$', "$\\mathbf{p}'_0$", "$\\mathbf{p}'_1$", '$\\mathbf{p}(t)$'])
      expect(tex).toContain(`{${l}};`);
    expect(tex).toMatch(/\{\$-1\$\};/); // axis numbers with TeX's minus, never U+2212
    expect(tex).not.toContain('\u2212');
    // handles: a white disc under a coloured one; arrows: shaft + triangular head
    expect(tex).toMatch(/\\fill\[colorPzero, opacity=1\] \([\d.]+,[\d.]+\) circle\[radius=[\d.]+cm\];/);
    const arrows = tex.split('\n').filter((l) => / -- cycle;$/.test(l) && l.startsWith('\\fill[color'));
    expect(arrows.length).toBe(3); // p′0, p′1 and p′(t)
    expect(list.markCount).toBe(8);
  });

  it('keeps a hostile title inside its comment line', () => {
    const { tex } = tikzOf(atStep(0), view, 'x\n\\end{document}\r\n\\input{/etc/passwd}');
    const lines = tex.split('\n');
    expect(lines[0]?.startsWith('% ')).toBe(true);
    expect(lines.filter((l) => l.includes('\\input'))).toEqual([lines[0]]);
    expect(lines.filter((l) => l === '\\end{document}')).toHaveLength(1);
  });
});

describe('sceneTikz of a spline', () => {
  const knots = WAVE_KNOTS;
  for (const closed of [false, true])
    it(`${closed ? 'closed' : 'open'}: one \\draw, one exact .. controls .. per segment${closed ? ', -- cycle' : ''}`, () => {
      const made = splineOf(knots, { kind: 'natural' }, closed);
      if (!made.ok) throw new Error(made.errors.join());
      const { list, tex } = tikzOf(
        initialState({ spline: made.value, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE }),
      );
      const lines = tex.split('\n').filter((l) => l.includes('controls'));
      expect(lines).toHaveLength(1);
      const line = lines[0] ?? '';
      expect(line).toContain('line join=round');
      expect(line.trimEnd().endsWith(closed ? '-- cycle;' : ');')).toBe(true);
      const pts = [...line.matchAll(/\((-?[\d.]+),(-?[\d.]+)\)/g)].map((m) => [Number(m[1]), Number(m[2])]);
      const curve = list.curves[0];
      if (!curve) throw new Error('no curve');
      expect(pts).toHaveLength(1 + 3 * curve.segments.length);
      curve.segments.forEach((g, i) => {
        const b = bezierFromBasis(g, curve.basis);
        for (let k = 0; k < 4; k++) {
          const [x, y] = toCm(view, b[2 * k] ?? 0, b[2 * k + 1] ?? 0);
          const got = pts[3 * i + k] ?? [];
          expect(Math.abs((got[0] ?? Number.NaN) - (x ?? 0))).toBeLessThanOrEqual(5.1e-6);
          expect(Math.abs((got[1] ?? Number.NaN) - (y ?? 0))).toBeLessThanOrEqual(5.1e-6);
        }
      });
    });
});
