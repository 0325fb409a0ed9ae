/**
 * The TeX strings the build typesets in Node (scripts/texTable.ts), so the page needs no KaTeX for
 * them (docs/performance.md, "Maths typeset at build time"): everything Explore's Hermite
 * workspace and the lesson steps typeset (stepInTable), each layout of each, in two tables:
 * Explore's (exploreCatalog) and the lessons' (lessonCatalog). Anything else —
 * another basis's panels, a typed matrix, a cardinal s, a spline formula — is typeset in the browser by KaTeX,
 * loaded on demand. Other bases' panels are left out on purpose: 66 layouts, ~47 kB gzip, more
 * than half of KaTeX itself, for a workspace most sessions never open.
 *
 * Allocation convention: fresh arrays every call (build time and tests only).
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import { HERMITE_CHOICE } from '../bases/basisChoice';
import { formsGridTex, formsTex } from '../bases/basisPanelTex';
import { derivativeLinearTex, derivativeTex } from '../derivatives/derivativeTex';
import { LAST_STEP, stepAfter, stepAt } from './lecture';
import { coefficientsTex, type LectureTex, lerpTex, matrixFormTex } from './lectureTex';
import { lessonStepTex } from './lessonContent';

/** A panel's TeX layouts: the wide one, and the narrow one when it has one. */
export const texLayouts = (t: LectureTex): string[] => (t.narrow === undefined ? [t.tex] : [t.tex, t.narrow]);

/**
 * Explore's Hermite workspace (the first page): the lecture's matrix form, coefficients and lerp,
 * the four forms of the segment (as Explore shows them, and as the one grid a step shows), and the
 * Derivatives workspace's matrix form (its panel is a chunk loaded when first shown, ui/panels/panelChunks.ts;
 * its maths is here so that opening it does not load KaTeX too).
 */
export function exploreTex(): string[] {
  return [
    matrixFormTex(HERMITE_MATRIX),
    coefficientsTex(HERMITE_MATRIX),
    lerpTex(),
    ...formsTex(HERMITE_CHOICE),
    formsGridTex(HERMITE_CHOICE),
    derivativeTex(HERMITE_MATRIX),
    derivativeLinearTex(),
  ].flatMap(texLayouts);
}

/**
 * Whether step n's maths is in the table: every step but those that switch to another basis (the
 * bases lesson's Bézier, B-spline, Catmull-Rom and typed-matrix steps), whose basis panels load
 * KaTeX on entering them anyway; left out, they save ~2.5 kB gzip.
 */
export function stepInTable(n: number): boolean {
  const basis = stepAt(n).basis;
  return basis === undefined || basis === 'hermite' || basis === 'any';
}

/** The layouts of every step in the table, steps 1 … LAST_STEP (step 0, Explore, is exploreTex's matrix form). */
export function lessonTex(): string[] {
  const out: string[] = [];
  for (let n = 1; n <= LAST_STEP; n++) if (stepInTable(n)) out.push(...texLayouts(lessonStepTex(n)));
  return out;
}

/**
 * The step Explore leads to: "Start the lecture", the clicker's first press and de Casteljau's
 * "step 1" button all go there, so its maths is in Explore's table and that first step never
 * waits for the lessons' chunk.
 */
export const FIRST_STEP = stepAfter(0, 1);

/**
 * Explore's table, each string once: the opening page's maths and the first step's, in the page's
 * first chunks.
 */
export const exploreCatalog = (): string[] => [...new Set([...exploreTex(), ...texLayouts(lessonStepTex(FIRST_STEP))])];

/**
 * The lessons' table, each string once: the steps' layouts Explore's table lacks. It is a chunk of
 * its own (ui/kit/lessonTexTable.ts), fetched when a step is shown, when a page opens on one, or
 * when the Export menu (Print all steps) opens; Explore, the opening page, never asks for it
 * (docs/performance.md, "Maths typeset at build time").
 */
export function lessonCatalog(): string[] {
  const explore = new Set(exploreCatalog());
  return [...new Set(lessonTex())].filter((tex) => !explore.has(tex));
}

/** The whole catalog, each TeX string once, in a stable order: Explore's table, then the lessons'. */
export const texCatalog = (): string[] => [...exploreCatalog(), ...lessonCatalog()];
