/**
 * The basis panels' equations as sentences for screen readers, sentence for sentence parallel to
 * basisPanelTex.ts, from the same exact matrices: "B-spline matrix M equals 1/6 times the 4 by 4
 * matrix: row 1: minus 1, 3, minus 3, 1; …". Fractions are read as written ("1/6", "minus 2/3"),
 * the live numbers are the same slot quantities with the same decimals. In the lecture's Hermite
 * basis and convention they are lectureSpeech.ts's, unchanged.
 *
 * Allocation convention: fresh lines every call (once per basis and convention).
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import {
  type Rational,
  type RatMat4,
  ratCommonDenominator,
  ratFractionText,
  ratIsZero,
  ratNeg,
} from '../../math/rational';
import { coefficientsSpeech, matrixFormSpeech } from '../lessons/lectureSpeech';
import type { SlotValue } from '../lessons/lectureTex';
import { num, pointParts, type Speech, type SpeechLine, type SpokenSlot } from '../lessons/speechWords';
import { type BasisChoice, choiceExact } from './basisChoice';
import { curveForms, FORM_IDS, type FormId } from './basisForms';
import { isLectureForm } from './basisPanelTex';
import { basisValueSlot, formSlot, rowSlot } from './basisSlots';
import { type Convention, conventionMatrix, functionLetter } from './basisTex';

const DIGIT_WORDS = ['zero', 'one', 'two', 'three'];

/** A row name as said: P0 → "P zero", p′1 → "p prime one", A → "A", G2 → "G two". */
export const spokenRowName = (name: string): string =>
  name.replace(/′/g, ' prime').replace(/([0-9])$/, (d) => ` ${DIGIT_WORDS[Number(d)] ?? d}`);

/** A rational as read: "3", "minus 1/6". */
export const spokenRational = (r: Rational): string =>
  r.num < 0n ? `minus ${ratFractionText(ratNeg(r))}` : ratFractionText(r);

const spokenBig = (k: bigint): string => (k < 0n ? `minus ${-k}` : String(k));

/** "1/6 times the 4 by 4 matrix: row 1: minus 1, 3, …" (no factor when the entries are integers). */
export function spokenRatMatrix(m: RatMat4): string {
  const { numerators, denominator } = ratCommonDenominator(m);
  const rows = [0, 1, 2, 3].map(
    (r) => `row ${r + 1}: ${[0, 1, 2, 3].map((c) => spokenBig(numerators[r * 4 + c] ?? 0n)).join(', ')}`,
  );
  const body = `4 by 4: ${rows.join('; ')}`;
  return denominator === 1n ? body : `1/${denominator} times the matrix, ${body}`;
}

const POWER_WORDS = ['t cubed', 't squared', 't', ''];

/** A cubic with exact [t³ t² t 1] weights as read: "minus 1/6 t cubed plus 1/2 t squared …". */
export function spokenRatPolynomial(weights: readonly Rational[], ascending: boolean): string {
  let out = '';
  for (const k of ascending ? [3, 2, 1, 0] : [0, 1, 2, 3]) {
    const w = weights[k];
    if (!w || ratIsZero(w)) continue;
    const size = w.num < 0n ? ratNeg(w) : w;
    const power = POWER_WORDS[k] ?? '';
    const unit = size.num === 1n && size.den === 1n;
    const body = power === '' ? ratFractionText(size) : unit ? power : `${ratFractionText(size)} ${power}`;
    out += out === '' ? `${w.num < 0n ? 'minus ' : ''}${body}` : ` ${w.num < 0n ? 'minus' : 'plus'} ${body}`;
  }
  return out === '' ? '0' : out;
}

const value = (choice: BasisChoice, i: number, axis: 0 | 1): SpokenSlot => {
  const key = (['p0', 'p1', 'dp0', 'dp1'] as const)[i];
  const v: SlotValue = choice.id === 'hermite' && key ? { kind: 'entry', key, axis } : rowSlot(i, axis);
  return num(v);
};

const names = (rows: readonly string[]): string => rows.map(spokenRowName).join(', ');

/** "the row t cubed, t squared, t, 1, times M times G" in each convention. */
export const PRODUCT_WORDS: Readonly<Record<Convention, string>> = {
  lecture: 'p of t equals the row t cubed, t squared, t, 1, times M times G',
  reversed:
    'p of t equals the row 1, t, t squared, t cubed, times M prime times G, where M prime is M with its rows reversed',
  column: 'p of t equals G transposed, a row, times M transposed, times the column t cubed, t squared, t, 1',
};

const MATRIX_NAME: Readonly<Record<Convention, string>> = {
  lecture: 'M',
  reversed: 'M prime',
  column: 'M transposed',
};

/** The matrix form as sentences, parallel to basisMatrixFormTex. */
export function basisMatrixFormSpeech(choice: BasisChoice, convention: Convention): Speech {
  if (isLectureForm(choice, convention)) return matrixFormSpeech(HERMITE_MATRIX);
  const exact = choiceExact(choice);
  const name = MATRIX_NAME[convention];
  const letter = functionLetter(choice.id);
  const geometry: SpeechLine = [
    `G is ${convention === 'column' ? 'the row' : 'the column'} ${names(choice.rows)}; G, 4 by 2: `,
    ...choice.rows.flatMap(
      (r, i): SpeechLine => [
        `${i === 0 ? '' : '; '}row ${i + 1}, ${spokenRowName(r)}: `,
        value(choice, i, 0),
        ', ',
        value(choice, i, 1),
      ],
    ),
  ];
  const row = (i: number) => num({ kind: 'row', i }, 3);
  const powers: SpeechLine =
    convention === 'reversed'
      ? ['the row 1, ', row(2), ', ', row(1), ', ', row(0)]
      : [`the ${convention === 'column' ? 'column' : 'row'} `, row(0), ', ', row(1), ', ', row(2), ', 1'];
  const product: SpeechLine =
    convention === 'column'
      ? ['p of t equals G transposed times M transposed times ', ...powers, '; equals ']
      : ['p of t equals ', ...powers, `, times ${name} times G; equals `];
  const column = (j: number) => [0, 1, 2, 3].map((r) => exact[r * 4 + j]).filter((x): x is Rational => !!x);
  const sum = choice.rows
    .map((r, j) => `${spokenRatPolynomial(column(j), convention === 'reversed')}, times ${spokenRowName(r)}`)
    .join('; plus ');
  const values = choice.rows.flatMap(
    (r, j): SpeechLine => [
      j === 0 ? '' : ', ',
      { value: basisValueSlot(j), digits: 3, signed: j > 0 },
      ` ${spokenRowName(r)}`,
    ],
  );
  return {
    lines: [
      [PRODUCT_WORDS[convention]],
      [`${choice.name} matrix ${name}, ${spokenRatMatrix(conventionMatrix(exact, convention))}`],
      geometry,
      [...product, ...pointParts(num({ kind: 'point', axis: 0 }), num({ kind: 'point', axis: 1 }))],
      [`p of t equals ${sum}`],
      [`equals ${letter} 0 to ${letter} 3 of t times the rows: `, ...values, ', at t equals ', num({ kind: 't' }, 3)],
    ],
  };
}

const COEF = ['A', 'B', 'C', 'D'];

/** The coefficients as sentences, parallel to basisCoefficientsTex. */
export function basisCoefficientsSpeech(choice: BasisChoice, convention: Convention): Speech {
  if (isLectureForm(choice, convention)) return coefficientsSpeech(HERMITE_MATRIX);
  const coef = (i: number, axis: 0 | 1): SpokenSlot => num({ kind: 'coef', i, axis });
  const table = COEF.flatMap((c, i): SpeechLine => [`${i === 0 ? '' : '; '}row ${c}: `, coef(i, 0), ', ', coef(i, 1)]);
  const poly = (axis: 0 | 1): SpeechLine => [
    `${axis === 0 ? 'x' : 'y'} of t equals `,
    ...COEF.flatMap(
      (_, i): SpeechLine => [
        i === 0 ? '' : ', ',
        { value: { kind: 'coef', i, axis }, digits: 2, signed: i > 0 },
        POWER_WORDS[i] ? ` ${POWER_WORDS[i]}` : '',
      ],
    ),
  ];
  return {
    lines: [
      [
        `The coefficients A to D, x and y, equal ${MATRIX_NAME[convention]} times ${names(choice.rows)}; the same cubic in every basis; 4 by 2: `,
        ...table,
      ],
      poly(0),
      poly(1),
    ],
  };
}

/** One form as a sentence, parallel to formTex. */
export function formSpeech(choice: BasisChoice, form: FormId): Speech {
  const target = curveForms([ZERO, ZERO, ZERO, ZERO], choice).find((f) => f.id === form);
  const rows = target?.rows ?? choice.rows;
  const numbers = rows.flatMap(
    (r, i): SpeechLine => [
      `${i === 0 ? '' : '; '}row ${i + 1}, ${spokenRowName(r)}: `,
      num(formSlot(form, i, 0)),
      ', ',
      num(formSlot(form, i, 1)),
    ],
  );
  const lead =
    choice.id === form || !target
      ? `${target?.name ?? choice.name}, the active basis: ${names(rows)} are `
      : `${target.name}: ${names(rows)} equal ${spokenRatMatrix(target.conversion)}, times ${names(choice.rows)}; equals `;
  return { lines: [[lead, ...numbers]] };
}

const ZERO = [0, 0] as const;

/** Every form's sentence, in the panel's order. */
export const formsSpeech = (choice: BasisChoice): Speech[] => FORM_IDS.map((f) => formSpeech(choice, f));
