/**
 * The Explore panels' TeX in the active basis (docs/bases.md): the matrix form
 * p(t) = [t³ t² t 1] · M · G with M's exact fractions (⅙ · […]) and G's row names of the basis,
 * the coefficients A–D = M·G (the same cubic in any basis), and the four forms of the segment with
 * their exact conversions — each in the chosen convention, with live slots (basisSlots.ts).
 * In the lecture's Hermite basis and convention the panels are lectureTex.ts's, unchanged.
 *
 * Allocation convention: fresh strings every call; typeset once per basis and convention.
 */
import { GEOMETRY_KEYS, HERMITE_MATRIX } from '../../math/hermite';
import type { Rational, RatMat4 } from '../../math/rational';
import { ENTRY_COLOR } from '../display/palette';
import { coefficientsTex, type LectureTex, matrixFormTex, type SlotValue, slotter } from '../lessons/lectureTex';
import { type BasisChoice, choiceExact } from './basisChoice';
import { curveForms, FORM_IDS, type FormId } from './basisForms';
import { basisValueSlot, formSlot, rowSlot } from './basisSlots';
import {
  type Convention,
  conventionMatrix,
  matrixTex as exactMatrixTex,
  functionLetter,
  polynomialTex,
  powerTex,
  rowNameTex,
} from './basisTex';

/**
 * A matrix with its common factor at full size (\frac, not basisTex's \tfrac): ⅙ in front of a
 * 4×4 must read from the back of a lecture hall.
 */
export const matrixTex = (m: RatMat4): string => exactMatrixTex(m).replace(/^\\tfrac/, '\\frac');

/** The lecture's own panels are shown for Hermite in the lecture's convention. */
export const isLectureForm = (choice: BasisChoice, convention: Convention): boolean =>
  choice.id === 'hermite' && convention === 'lecture';

/** A key that changes exactly when the typeset panels must change. */
export const panelKey = (choice: BasisChoice, convention: Convention): string =>
  `${choice.id}|${choice.entries.join(',')}|${convention}`;

const colored = (i: number, tex: string) => `\\textcolor{${ENTRY_COLOR[GEOMETRY_KEYS[i] ?? 'p0']}}{${tex}}`;

/** A row name as a bold symbol: p0 → \mathbf{p}_{0}, p′1 → \mathbf{p}'_{1}, P2 → \mathbf{P}_{2}, A → \mathbf{A}. */
export const rowSymbolTex = (name: string): string => rowNameTex(name).replace(/^([A-Za-z])/, '\\mathbf{$1}');

const bm = (rows: readonly (readonly string[])[]) =>
  `\\begin{bmatrix}${rows.map((r) => r.join(' & ')).join(' \\\\ ')}\\end{bmatrix}`;

/** The live value of row i's coordinate: the lecture's entry slots for Hermite (click to type), else the row slots. */
function rowValue(choice: BasisChoice, i: number, axis: 0 | 1): SlotValue {
  const key = GEOMETRY_KEYS[i];
  return choice.id === 'hermite' && key ? { kind: 'entry', key, axis } : rowSlot(i, axis);
}

/** The name each convention gives the typeset matrix: M, M′ (rows reversed), Mᵀ. */
export const matrixNameTex = (convention: Convention): string =>
  convention === 'reversed' ? "M'" : convention === 'column' ? 'M^{\\mathsf{T}}' : 'M';

const column = (m: RatMat4, j: number): Rational[] =>
  [0, 1, 2, 3].map((r) => m[r * 4 + j]).filter((x): x is Rational => x !== undefined);

/** The matrix form in the active basis and convention, with live numbers. */
export function basisMatrixFormTex(choice: BasisChoice, convention: Convention): LectureTex {
  if (isLectureForm(choice, convention)) return matrixFormTex(HERMITE_MATRIX);
  const { slots, slot, signed } = slotter(`bmf${convention[0]}`);
  const exact = choiceExact(choice);
  const M = matrixTex(conventionMatrix(exact, convention));
  const name = matrixNameTex(convention);
  const symbols = choice.rows.map((r, i) => colored(i, rowSymbolTex(r)));
  const numbers = [0, 1, 2, 3].map((i) => ([0, 1] as const).map((axis) => colored(i, slot(rowValue(choice, i, axis)))));
  const live = (k: number) => slot({ kind: 'row', i: k }, 3, 't');
  const result = [slot({ kind: 'point', axis: 0 }), slot({ kind: 'point', axis: 1 })];
  const letter = functionLetter(choice.id);
  const polys = [0, 1, 2, 3].map(
    (j) => `(${polynomialTex(column(exact, j), convention === 'reversed')})\\,${symbols[j] ?? ''}`,
  );
  const values = [0, 1, 2, 3].map(
    (j) => `${j === 0 ? slot(basisValueSlot(j), 3, 'i') : signed(basisValueSlot(j), 3)}\\,${symbols[j] ?? ''}`,
  );
  let lines: string[];
  if (convention === 'column') {
    lines = [
      `\\mathbf{p}(t) &= \\mathbf{G}^{\\mathsf{T}} \\underbrace{${M}}_{${name}} ${powerTex('column')} \\\\[4pt]`,
      `\\mathbf{G}^{\\mathsf{T}} &= ${bm([symbols])} = ${bm([0, 1].map((a) => numbers.map((n) => n[a] ?? '')))} \\\\[4pt]`,
      `\\mathbf{p}(t) &= \\mathbf{G}^{\\mathsf{T}} ${name} ${bm([[live(0)], [live(1)], [live(2)], ['1']])} \\\\ &= ${bm([[result[0] ?? ''], [result[1] ?? '']])} \\\\[6pt]`,
    ];
  } else {
    const row = convention === 'reversed' ? ['1', live(2), live(1), live(0)] : [live(0), live(1), live(2), '1'];
    lines = [
      `\\mathbf{p}(t) &= ${powerTex(convention)} \\underbrace{${M}}_{${name}} \\, \\mathbf{G} \\\\[4pt]`,
      `\\mathbf{G} &= ${bm(symbols.map((s) => [s]))} = ${bm(numbers)} \\\\[4pt]`,
      `\\mathbf{p}(t) &= ${bm([row])}\\, ${name} \\, \\mathbf{G} \\\\ &= ${bm([result])} \\\\[6pt]`,
    ];
  }
  lines.push(
    `\\mathbf{p}(t) &= ${polys[0]} \\\\ &\\quad + ${polys[1]} \\\\ &\\quad + ${polys[2]} \\\\ &\\quad + ${polys[3]} \\\\[4pt]`,
    `&= ${values.join(' ')} \\\\[2pt]`,
    `&\\phantom{=} ${[0, 1, 2, 3].map((j) => `${letter}_${j}`).join(',\\ ')} \\text{ at } t = ${slot({ kind: 't' }, 3, 'i')}`,
  );
  return { tex: ['\\begin{aligned}', ...lines, '\\end{aligned}'].join('\n'), slots };
}

const COEF = ['A', 'B', 'C', 'D'];

/** A–D = M·G in the active basis and convention, and x(t), y(t) with them: the same cubic in every basis. */
export function basisCoefficientsTex(choice: BasisChoice, convention: Convention): LectureTex {
  if (isLectureForm(choice, convention)) return coefficientsTex(HERMITE_MATRIX);
  const { slots, slot, signed } = slotter(`bcf${convention[0]}`);
  const M = matrixTex(conventionMatrix(choiceExact(choice), convention));
  const symbols = choice.rows.map((r, i) => colored(i, rowSymbolTex(r)));
  const coef = (i: number, axis: 0 | 1) => slot({ kind: 'coef', i, axis });
  const order = convention === 'reversed' ? [3, 2, 1, 0] : [0, 1, 2, 3];
  let head: string;
  if (convention === 'column') {
    const names = bm([0, 1].map((a) => COEF.map((c) => `${c}_${a === 0 ? 'x' : 'y'}`)));
    head = `\\begin{aligned} ${names} &= ${bm([symbols])} ${M} \\\\ &= ${bm([0, 1].map((a) => [0, 1, 2, 3].map((i) => coef(i, a as 0 | 1))))} \\end{aligned}`;
  } else {
    const names = bm(order.map((i) => [`${COEF[i]}_x`, `${COEF[i]}_y`]));
    head = `\\begin{aligned} ${names} &= ${M} ${bm(symbols.map((s) => [s]))} \\\\ &= ${bm(order.map((i) => [coef(i, 0), coef(i, 1)]))} \\end{aligned}`;
  }
  const powers = ['t^3', 't^2', 't', ''];
  const poly = (axis: 0 | 1) => {
    const c = axis === 0 ? 'x' : 'y';
    const terms = order.map((i, k) => {
      const v = { kind: 'coef', i, axis } as const;
      return `${k === 0 ? slot(v, 2, 'i') : signed(v, 2)}${powers[i] ?? ''}`;
    });
    return `${c}(t) &= ${terms.join(' ')}`;
  };
  const tex = [`${head}`, '\\\\[8pt]', `\\begin{aligned}${poly(0)} \\\\ ${poly(1)}\\end{aligned}`].join('\n');
  return { tex: `\\begin{gathered}${tex}\\end{gathered}`, slots };
}

/** The panel's heading for each form. */
export const FORM_TITLES: Readonly<Record<FormId, string>> = {
  hermite: 'Hermite [p0 p1 p′0 p′1]',
  bezier: 'Bézier [P0 P1 P2 P3]',
  monomial: 'Monomial [A B C D]',
  bspline: 'B-spline control points [P0 P1 P2 P3]',
};

/**
 * One form of the segment: G_form = (M_form⁻¹ · M_active) · G_active = live rows. The active
 * basis's own form is just its rows. The conversion is exact (1/3, not 0.333…).
 */
export function formTex(choice: BasisChoice, form: FormId, compact = false): LectureTex {
  const { slots, slot } = slotter(`fm-${form}`);
  const target = curveForms([ZERO, ZERO, ZERO, ZERO], choice).find((f) => f.id === form);
  const rows = target?.rows ?? choice.rows;
  // Only the active basis's rows wear the entry colours (they are the rows on the canvas).
  const same = choice.id === form;
  const paint = (i: number, tex: string) => (same ? colored(i, tex) : tex);
  const names = bm(rows.map((r, i) => [paint(i, rowSymbolTex(r))]));
  const activeNames = bm(choice.rows.map((r, i) => [colored(i, rowSymbolTex(r))]));
  // built only where typeset: every slot made must be in the TeX
  const numbers = () =>
    bm([0, 1, 2, 3].map((i) => ([0, 1] as const).map((axis) => paint(i, slot(formSlot(form, i, axis))))));
  const c = target ? matrixTex(target.conversion) : '';
  // Two lines, so the widest form (a 4×4 conversion and a 4×2 of numbers) fits a projector's column;
  // compact (a lecture step, whose own maths carries the numbers): the conversion alone.
  const tex = same
    ? `${names} = ${numbers()}`
    : compact
      ? `${names} = ${c} ${activeNames}`
      : `\\begin{aligned} ${names} &= ${c} ${activeNames} \\\\ &= ${numbers()} \\end{aligned}`;
  return { tex, slots };
}

const ZERO = [0, 0] as const;

/**
 * The four forms' live rows side by side, two by two, without their conversions: a lecture step's
 * own maths typesets the conversion it teaches, and the four 4×2 tables fit a projector's column.
 */
export function formsGridTex(choice: BasisChoice): LectureTex {
  const { slots, slot } = slotter('fm-grid');
  const forms = curveForms([ZERO, ZERO, ZERO, ZERO], choice);
  const cell = (id: FormId) => {
    const paint = (i: number, tex: string) => (choice.id === id ? colored(i, tex) : tex);
    return bm([0, 1, 2, 3].map((i) => ([0, 1] as const).map((axis) => paint(i, slot(formSlot(id, i, axis))))));
  };
  // the rows' names in the title (the tables carry only numbers, to fit two abreast)
  const title = (id: FormId) => {
    const rows = forms.find((f) => f.id === id)?.rows ?? choice.rows;
    return `\\text{${FORM_SHORT[id]} } ${rowNameTex(rows[0])}\\ldots ${rowNameTex(rows[3])}`;
  };
  const tex = [
    '\\begin{array}{cc}',
    `${title('hermite')} & ${title('bezier')} \\\\`,
    `${cell('hermite')} & ${cell('bezier')} \\\\[6pt]`,
    `${title('monomial')} & ${title('bspline')} \\\\`,
    `${cell('monomial')} & ${cell('bspline')}`,
    '\\end{array}',
  ].join('\n');
  return { tex, slots };
}

const FORM_SHORT: Readonly<Record<FormId, string>> = {
  hermite: 'Hermite',
  bezier: 'Bézier',
  monomial: 'monomial',
  bspline: 'B-spline',
};

/** Every form, in the panel's order. */
export const formsTex = (choice: BasisChoice, compact = false): LectureTex[] =>
  FORM_IDS.map((f) => formTex(choice, f, compact));
