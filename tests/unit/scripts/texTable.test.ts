/**
 * The build's tables of typeset maths (scripts/texTable.ts) against the TeX the app produces: every
 * layout of the lessons' steps and of Explore's Hermite panels is in them, each as KaTeX typesets
 * it with its slots, so a new or changed step cannot silently fall back to loading KaTeX; and each
 * layout is in exactly one of the two tables, Explore's (the opening page) or the lessons' (a chunk
 * the opening page does not wait for).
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
import {
  exploreCatalog,
  exploreTex,
  FIRST_STEP,
  lessonCatalog,
  stepInTable,
  texCatalog,
} from '../../../src/model/lessons/texCatalog';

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

  it("puts each layout in exactly one of the two tables: Explore's or the lessons'", () => {
    const explore = exploreCatalog();
    const lessons = lessonCatalog();
    const exploreKeys = new Set(explore.map(texKey));
    const lessonKeys = new Set(lessons.map(texKey));
    // each table holds each string once, and no key is in both
    expect(exploreKeys.size).toBe(explore.length);
    expect(lessonKeys.size).toBe(lessons.length);
    expect([...lessonKeys].filter((k) => exploreKeys.has(k))).toEqual([]);
    // the opening page's maths is all in Explore's table, in its first chunks, and so is the
    // first step's, where "Start the lecture" and the clicker's first press go
    expect(exploreTex().filter((tex) => !exploreKeys.has(texKey(tex)))).toEqual([]);
    expect(FIRST_STEP).toBe(stepsOf('hermite')[0]);
    for (const n of [0, FIRST_STEP])
      expect(layouts(lessonStepTex(n)).filter((tex) => !exploreKeys.has(texKey(tex)))).toEqual([]);
    // every layout of every step in the table is in one of the two, and the lessons' holds only those
    const stepLayouts = LESSONS.flatMap((l) => stepsOf(l.id))
      .filter(stepInTable)
      .flatMap((n) => layouts(lessonStepTex(n)));
    for (const tex of stepLayouts)
      expect(Number(exploreKeys.has(texKey(tex))) + Number(lessonKeys.has(texKey(tex)))).toBe(1);
    const stepKeys = new Set(stepLayouts.map(texKey));
    expect([...lessonKeys].filter((k) => !stepKeys.has(k))).toEqual([]);
    // the lessons' table is most of the maths: that is what the opening page no longer loads
    expect(lessons.length).toBeGreaterThan(explore.length);
    // the whole catalog is the two, Explore's first
    expect(texCatalog()).toEqual([...explore, ...lessons]);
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
