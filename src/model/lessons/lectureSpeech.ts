/**
 * The lecture's equations as sentences for screen readers, one function per TeX function in
 * lectureTex.ts, sentence for sentence in the same order and notation. The matrices, polynomials
 * and solve formulas come from the same matrix M; the live numbers are the same slot quantities
 * with the same decimals (a unit test checks every typeset number is also spoken).
 */
import { basisPolynomial, hermiteConditions, type Mat4 } from '../../math/hermite';
import {
  coord,
  coordWords,
  num,
  POINT_WORDS,
  pointParts,
  rowTerms,
  type Speech,
  type SpeechLine,
  type SpokenSlot,
  spokenMatrix,
  spokenPolynomial,
  spokenRow,
} from './speechWords';

const COEF_NAMES = ['A', 'B', 'C', 'D'];
const POWER_WORDS = ['t cubed', 't squared', 't', ''];
const t = (): SpokenSlot => num({ kind: 't' }, 3);
const point = (axis: 0 | 1): SpokenSlot => num({ kind: 'point', axis });
const pointAt = (i: number): SpeechLine => pointParts(coord(i, 0), coord(i, 1));
const curvePointParts = (): SpeechLine => pointParts(point(0), point(1));
const coef = (i: number, axis: 0 | 1): SpokenSlot => num({ kind: 'coef', i, axis });
const GEOMETRY_COLUMN = 'the column p zero, p one, p prime zero, p prime one';

/** "Hermite matrix M, 4 by 4: row 1: 2, minus 2, 1, 1; …". */
const matrixLine = (m: Mat4): string => `Hermite matrix M, ${spokenMatrix(m)}`;

/** G with live numbers, row by row (one row per geometry entry, x then y). */
function geometryLine(): SpeechLine {
  const rows = POINT_WORDS.flatMap(
    (name, i): SpeechLine => [`${i === 0 ? '' : '; '}row ${i + 1}, ${name}: `, coord(i, 0), ', ', coord(i, 1)],
  );
  return [`G is ${GEOMETRY_COLUMN}; G, 4 by 2: `, ...rows];
}

/** The row [t³ t² t 1] with live numbers, times M times G, and the point it gives. */
const rowLine = (lead: SpeechLine): SpeechLine => [
  ...lead,
  ' equals the row ',
  num({ kind: 'row', i: 0 }, 3),
  ', ',
  num({ kind: 'row', i: 1 }, 3),
  ', ',
  num({ kind: 'row', i: 2 }, 3),
  ', 1, times M times G; equals ',
  ...curvePointParts(),
];

/** p(t) as the sum of basis polynomials times the geometry, symbols only. */
const basisSumLine = (m: Mat4): string =>
  `p of t equals ${POINT_WORDS.map((name, j) => `${spokenPolynomial(basisPolynomial(j, m))}, times ${name}`).join('; plus ')}`;

/** The basis weights at t, live: "0.784 p zero, plus 0.216 p one, …". */
const basisNumbers = (): SpeechLine =>
  POINT_WORDS.flatMap(
    (name, j): SpeechLine => [
      j === 0 ? '' : ', ',
      { value: { kind: 'basis', i: j }, digits: 3, signed: j > 0 },
      ` ${name}`,
    ],
  );

/** The solve formula for coefficient i of x, then its numbers substituted, then its value. */
function solveLine(m: Mat4, i: number, name: string): SpeechLine {
  const symbolic = spokenRow(m, i, (j) => [coordWords(0)[j] ?? '']);
  const value = coef(i, 0);
  if (rowTerms(m, i) <= 1) return [`${name} equals `, ...symbolic, ', equals ', value];
  const numeric = spokenRow(m, i, (j) => [coord(j, 0)], ' times ');
  return [`${name} equals `, ...symbolic, '; equals ', ...numeric, '; equals ', value];
}

/** The lerp sentences for one coordinate (step 1). */
function lerpCoordLine(axis: 0 | 1): SpeechLine {
  const c = axis === 0 ? 'x' : 'y';
  return [
    `${c} of t equals ${c} zero plus t times, ${c} one minus ${c} zero; equals 1 minus t, times ${c} zero, plus t times ${c} one; equals 1 minus `,
    t(),
    ', times ',
    coord(0, axis),
    ', plus ',
    t(),
    ' times ',
    coord(1, axis),
    '; equals ',
    point(axis),
  ];
}

const LERP_SYMBOLS =
  'p of t equals p zero plus t times, p one minus p zero; equals 1 minus t, times p zero, plus t times p one';

/** Step 1 spoken, parallel to linearStepTex. */
export function linearStepSpeech(_m: Mat4): Speech {
  const lines: SpeechLine[] = [
    ['p of 0 equals p zero, equals ', ...pointAt(0)],
    ['p of 1 equals p one, equals ', ...pointAt(1)],
    ['p of t equals, x of t, y of t'],
    ['x of 0 equals x zero, and x of 1 equals x one; y of 0 equals y zero, and y of 1 equals y one'],
    [LERP_SYMBOLS],
    lerpCoordLine(0),
    lerpCoordLine(1),
  ];
  return { lines };
}

/** Step 2 spoken, parallel to hermiteStepTex. */
export function hermiteStepSpeech(_m: Mat4): Speech {
  const lines: SpeechLine[] = [
    ['p of 0 equals p zero, equals ', ...pointAt(0)],
    ['p of 1 equals p one, equals ', ...pointAt(1)],
    ['p prime of 0 equals p prime zero, equals ', ...pointAt(2)],
    ['p prime of 1 equals p prime one, equals ', ...pointAt(3)],
  ];
  return { lines };
}

/** Step 3 spoken, parallel to coordinatesStepTex. */
export function coordinatesStepSpeech(_m: Mat4): Speech {
  const lines: SpeechLine[] = ([0, 1] as const).flatMap((axis): SpeechLine[] => {
    const c = axis === 0 ? 'x' : 'y';
    return [
      [`${c} of 0 equals ${c} zero, equals `, coord(0, axis), `; ${c} of 1 equals ${c} one, equals `, coord(1, axis)],
      [
        `${c} prime of 0 equals ${c} prime zero, equals `,
        coord(2, axis),
        `; ${c} prime of 1 equals ${c} prime one, equals `,
        coord(3, axis),
      ],
    ];
  });
  return { lines };
}

/** Step 4 spoken, parallel to cubicStepTex. */
export function cubicStepSpeech(_m: Mat4): Speech {
  const lines: SpeechLine[] = [
    ['x of t equals A t cubed plus B t squared plus C t plus D'],
    ['x prime of t equals 3 A t squared plus 2 B t plus C'],
    [
      'x of t equals ',
      coef(0, 0),
      ' t cubed, plus ',
      coef(1, 0),
      ' t squared, plus ',
      coef(2, 0),
      ' t, plus ',
      coef(3, 0),
    ],
    ['x prime of t equals 3 times ', coef(0, 0), ', t squared, plus 2 times ', coef(1, 0), ', t, plus ', coef(2, 0)],
    ['x of ', t(), ' equals ', point(0), '; x prime of ', t(), ' equals ', num({ kind: 'tangent', axis: 0 })],
  ];
  return { lines };
}

/** Step 5 spoken, parallel to solveStepTex. */
export function solveStepSpeech(m: Mat4): Speech {
  const lines: SpeechLine[] = [
    [
      `The conditions x of 0, x of 1, x prime of 0, x prime of 1: the column x zero, x one, x prime zero, x prime one equals the matrix ${spokenMatrix(hermiteConditions())}; times the column A, B, C, D`,
    ],
    ...COEF_NAMES.map((name, i) => solveLine(m, i, name)),
  ];
  return { lines };
}

/** Step 6 spoken, parallel to polynomialStepTex. */
export function polynomialStepSpeech(m: Mat4): Speech {
  const terms = COEF_NAMES.map((_, i) => {
    const comb = spokenRow(m, i, (j) => [POINT_WORDS[j] ?? '']);
    const power = POWER_WORDS[i] ?? '';
    if (rowTerms(m, i) === 1) return power === '' ? comb : [...comb, `, times ${power}`];
    return [...comb, `, all times ${power}`];
  });
  const nums = COEF_NAMES.flatMap(
    (_, i): SpeechLine => [
      i === 0 ? '' : ', plus ',
      ...pointParts(coef(i, 0), coef(i, 1)),
      POWER_WORDS[i] ? ` ${POWER_WORDS[i]}` : '',
    ],
  );
  const lines: SpeechLine[] = [
    ['p of t equals ', ...terms.flatMap((x, i): SpeechLine => [i === 0 ? '' : '; plus ', ...x])],
    ['equals ', ...nums],
    ['p of ', t(), ' equals ', ...curvePointParts()],
  ];
  return { lines };
}

/** Step 7 spoken, parallel to matrixStepTex. */
export function matrixStepSpeech(m: Mat4): Speech {
  const lines: SpeechLine[] = [
    ['p of t equals the row t cubed, t squared, t, 1, times M times G'],
    [`${matrixLine(m)}; M is the inverse of the matrix ${spokenMatrix(hermiteConditions())}`],
    geometryLine(),
    rowLine(['p of ', t()]),
  ];
  return { lines };
}

/** Step 8 spoken, parallel to basisStepTex. */
export function basisStepSpeech(m: Mat4): Speech {
  const lines: SpeechLine[] = [
    [basisSumLine(m)],
    [
      'equals H 0 of t times p zero, plus H 1 of t times p one, plus H 2 of t times p prime zero, plus H 3 of t times p prime one',
    ],
    ['p of ', t(), ' equals ', ...basisNumbers()],
  ];
  return { lines };
}

/** The Explore matrix panel as sentences, parallel to matrixFormTex(). */
export function matrixFormSpeech(m: Mat4): Speech {
  return {
    lines: [
      ['p of t equals the row t cubed, t squared, t, 1, times M times G'],
      [matrixLine(m)],
      geometryLine(),
      rowLine(['p of t']),
      [basisSumLine(m)],
      ['equals ', ...basisNumbers()],
    ],
  };
}

/** The coefficients panel as sentences, parallel to coefficientsTex(). */
export function coefficientsSpeech(m: Mat4): Speech {
  const table = COEF_NAMES.flatMap(
    (name, i): SpeechLine => [`${i === 0 ? '' : '; '}row ${name}: `, coef(i, 0), ', ', coef(i, 1)],
  );
  return {
    lines: [
      [`The coefficients A to D, x and y, equal M times ${GEOMETRY_COLUMN}; 4 by 2: `, ...table],
      ...COEF_NAMES.map((name, i) => solveLine(m, i, `${name} x`)),
    ],
  };
}

/** The linear interpolation panel as sentences, parallel to lerpTex(). */
export function lerpSpeech(): Speech {
  return {
    lines: [
      [LERP_SYMBOLS],
      ['equals 1 minus ', t(), ', times ', ...pointAt(0), ', plus ', t(), ' times ', ...pointAt(1)],
      ['equals ', ...curvePointParts()],
    ],
  };
}
