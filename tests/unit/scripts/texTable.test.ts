/**
 * The build's table of typeset maths (scripts/texTable.ts) against the TeX the app produces: every
 * layout of the lessons' steps and of Explore's Hermite panels is in it, each as KaTeX typesets it
 * with its slots, so a new or changed step cannot silently fall back to loading KaTeX.
 */
import { describe, expect, it } from 'vitest';
import { buildTexTable } from '../../../scripts/texTable';
import { HERMITE_MATRIX } from '../../../src/math/hermite';
import { HERMITE_CHOICE, REGISTERED_CHOICES } from '../../../src/model/bases/basisChoice';
import { basisMatrixFormTex, formsGridTex, formsTex } from '../../../src/model/bases/basisPanelTex';
import { texKey } from '../../../src/model/core/texKey';
import { LESSONS, stepAt } from '../../../src/model/lessons/lecture';
import { coefficientsTex, type LectureTex, lerpTex, matrixFormTex } from '../../../src/model/lessons/lectureTex';
import { lessonStepTex } from '../../../src/model/lessons/lessonContent';
import { texCatalog } from '../../../src/model/lessons/texCatalog';

const catalog = texCatalog();
const table = buildTexTable(catalog);
const layouts = (t: LectureTex) => (t.narrow === undefined ? [t.tex] : [t.tex, t.narrow]);
/** The steps whose layouts are missing from the table, by id. */
const missing = (steps: readonly number[]) =>
  steps.flatMap((n) =>
    layouts(lessonStepTex(n))
      .filter((tex) => table[texKey(tex)] === undefined)
      .map(() => stepAt(n).id),
  );
const stepsOf = (id: string) => {
  const l = LESSONS.find((x) => x.id === id);
  if (!l) throw new Error(`no lesson ${id}`);
  return Array.from({ length: l.last - l.first + 1 }, (_, k) => l.first + k);
};

describe('the build-time TeX table', () => {
  it('holds every layout of every step of the Hermite and splines lessons', () => {
    expect(stepsOf('hermite').length).toBe(8);
    expect(missing(stepsOf('hermite'))).toEqual([]);
    expect(missing(stepsOf('splines'))).toEqual([]);
  });

  it("holds the bases lesson's steps that keep the Hermite basis (the others load KaTeX for their basis panels)", () => {
    const hermiteSteps = stepsOf('bases').filter((n) => ['hermite', 'any', undefined].includes(stepAt(n).basis));
    expect(hermiteSteps.length).toBeGreaterThan(0);
    expect(missing(hermiteSteps)).toEqual([]);
  });

  it("holds Explore's Hermite panels: matrix form, coefficients, lerp, the four forms and their grid", () => {
    const explore = [
      matrixFormTex(HERMITE_MATRIX),
      coefficientsTex(HERMITE_MATRIX),
      lerpTex(),
      ...formsTex(HERMITE_CHOICE),
      formsGridTex(HERMITE_CHOICE),
      lessonStepTex(0),
    ].flatMap(layouts);
    expect(explore.filter((tex) => table[texKey(tex)] === undefined)).toEqual([]);
  });

  it('leaves out what varies (another basis): that is typeset by KaTeX in the browser', () => {
    const bezier = REGISTERED_CHOICES.find((b) => b.id === 'bezier');
    if (!bezier) throw new Error('no Bézier basis');
    expect(table[texKey(basisMatrixFormTex(bezier, 'lecture').tex)]).toBeUndefined();
  });

  it('gives each TeX string its own key, typeset without errors, with every slot id', () => {
    expect(Object.keys(table).length).toBe(catalog.length);
    const panels = [matrixFormTex(HERMITE_MATRIX), lerpTex(), ...stepsOf('hermite').map(lessonStepTex)];
    for (const p of panels)
      for (const tex of layouts(p)) {
        const html = table[texKey(tex)] ?? '';
        expect(html).toMatch(/^<span class="katex-display">/);
        for (const s of p.slots) expect(html).toContain(`id="${s.id}"`);
      }
    for (const html of Object.values(table)) expect(html).not.toContain('katex-error');
  });
});
