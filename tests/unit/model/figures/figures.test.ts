/** De Casteljau's construction in Save SVG and TikZ: its marks and its level names, placed clear of the others. */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../../src/math/space';
import { stateTikz } from '../../../../src/model/figures/figureDocs';
import { figureMeta, stateSvg } from '../../../../src/model/figures/figures';
import { figureTexts } from '../../../../src/model/figures/figureText';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 960, 640, 1);
const off = initialState(defaultScene());
const on = { ...off, casteljau: true, casteljauHalves: true };

describe('the construction in the figures', () => {
  it('names Q0 … Q2, R0, R1 only while it is on, overlapping no other label', () => {
    expect(figureTexts(off, view).filter((t) => t.kind === 'casteljau')).toEqual([]);
    const texts = figureTexts(on, view);
    const names = texts.filter((t) => t.kind === 'casteljau');
    expect(names.map((t) => t.text)).toEqual(['Q₀', 'Q₁', 'Q₂', 'R₀', 'R₁']);
    const labels = texts.filter((t) => t.kind !== 'axis');
    for (let i = 0; i < labels.length; i++)
      for (let j = i + 1; j < labels.length; j++) {
        const a = labels[i];
        const b = labels[j];
        if (!a || !b) continue;
        const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
        const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
        expect(w > 1 && h > 1, `${a.text} overlaps ${b.text}`).toBe(false);
      }
  });

  it('SVG and TikZ carry the construction’s marks and names', () => {
    const svgOff = stateSvg(off, view);
    const svg = stateSvg(on, view);
    expect(svg.length).toBeGreaterThan(svgOff.length);
    expect(svg).toContain('Q₁');
    expect(svg).toContain('R₀');
    expect(svg).toContain('#6B6B00'); // level 1's olive marks
    expect(svgOff).not.toContain('#6B6B00');
    const tikz = stateTikz(on, view);
    expect(tikz).toContain('$Q_1$');
    expect(tikz.length).toBeGreaterThan(stateTikz(off, view).length);
  });
});

describe('a figure’s title and description', () => {
  it('write t as the readout does, three decimals, whatever Play left in it', () => {
    const played = { ...off, scene: { ...off.scene, u: 0.9291749999999998 } };
    const meta = figureMeta(played);
    expect(meta.desc).toMatch(/^t = 0\.929; /);
    expect(stateTikz(played, view)).toContain('% t = 0.929;');
  });

  it('name the step as the lesson bar counts it', () => {
    expect(figureMeta(off).title).toBe('Hermite Lab — Explore');
    const lerp = stepNumber('repeated-lerp') ?? -1;
    expect(figureMeta({ ...off, step: lerp }).title).toBe('Hermite Lab — Other bases 3 / 7: Bézier as repeated lerp');
    expect(figureMeta({ ...off, step: stepNumber('solve') ?? -1 }).title).toBe(
      'Hermite Lab — Step 5 / 8: Solve for A, B, C, D',
    );
  });
});
