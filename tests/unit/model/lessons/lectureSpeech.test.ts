import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX, hermiteConditions, type Mat4 } from '../../../../src/math/hermite';
import { stepAt } from '../../../../src/model/lessons/lecture';
import { coefficientsSpeech, lerpSpeech, matrixFormSpeech } from '../../../../src/model/lessons/lectureSpeech';
import {
  coefficientsTex,
  type LectureTex,
  lerpTex,
  matrixFormTex,
  type SlotValue,
} from '../../../../src/model/lessons/lectureTex';
import {
  quantityKey,
  type Speech,
  speakLine,
  speechQuantities,
  spokenMatrix,
  spokenNumber,
  spokenPolynomial,
} from '../../../../src/model/lessons/speechWords';

/** Every live quantity the TeX typesets (sign slots belong to the |value| slot after them). */
const texQuantities = (tex: LectureTex) =>
  new Set(tex.slots.filter((s) => s.digits >= 0).map((s) => quantityKey(s.value, s.digits)));

/** A speech's text with fixed, distinguishable values: entries 1.25, everything else −0.5. */
const spoken = (speech: Speech, valueAt: (v: SlotValue) => number = () => -0.5) =>
  speech.lines.map((l) => speakLine(l, valueAt)).join('. ');

/** Lecture step n's TeX and speech from its record (the slot ids the app gives it). */
const stepTex = (n: number, m: Mat4) => stepAt(n).tex(m, `st${n}`);
const stepSpeech = (n: number, m: Mat4) => stepAt(n).speech(m);

const STEPS = [1, 2, 3, 4, 5, 6, 7, 8];

describe('lecture speech (the equations as words, from the same matrix as the TeX)', () => {
  it('speaks every number the TeX typesets, with the same decimals, and no other', () => {
    const pairs: [string, LectureTex, Speech][] = [
      ...STEPS.map((n): [string, LectureTex, Speech] => [
        `step ${n}`,
        stepTex(n, HERMITE_MATRIX),
        stepSpeech(n, HERMITE_MATRIX),
      ]),
      ['matrix form', matrixFormTex(HERMITE_MATRIX), matrixFormSpeech(HERMITE_MATRIX)],
      ['coefficients', coefficientsTex(HERMITE_MATRIX), coefficientsSpeech(HERMITE_MATRIX)],
      ['lerp', lerpTex(), lerpSpeech()],
    ];
    for (const [name, tex, speech] of pairs) {
      expect([...speechQuantities(speech)].sort(), name).toEqual([...texQuantities(tex)].sort());
    }
  });

  it('reads the Hermite matrix row by row, entries as on the slide', () => {
    expect(spokenMatrix(HERMITE_MATRIX)).toBe(
      '4 by 4: row 1: 2, minus 2, 1, 1; row 2: minus 3, 3, minus 2, minus 1; row 3: 0, 0, 1, 0; row 4: 1, 0, 0, 0',
    );
    expect(spoken(stepSpeech(7, HERMITE_MATRIX))).toContain(
      'Hermite matrix M, 4 by 4: row 1: 2, minus 2, 1, 1; row 2: minus 3, 3, minus 2, minus 1; row 3: 0, 0, 1, 0; row 4: 1, 0, 0, 0',
    );
    expect(spoken(matrixFormSpeech(HERMITE_MATRIX))).toContain('row 1: 2, minus 2, 1, 1;');
  });

  it('follows the matrix it is given (generated, not a typed copy)', () => {
    const swapped: Mat4 = [...HERMITE_MATRIX.slice(4, 8), ...HERMITE_MATRIX.slice(0, 4), ...HERMITE_MATRIX.slice(8)];
    expect(spoken(stepSpeech(7, swapped))).toContain('row 1: minus 3, 3, minus 2, minus 1; row 2: 2, minus 2, 1, 1');
    expect(spoken(stepSpeech(5, swapped))).toContain('A equals minus 3 x zero, plus 3 x one');
    expect(spoken(stepSpeech(5, HERMITE_MATRIX))).toContain('the matrix 4 by 4: row 1: 0, 0, 0, 1; row 2: 1, 1, 1, 1');
    expect(spokenMatrix(hermiteConditions())).toBe(
      '4 by 4: row 1: 0, 0, 0, 1; row 2: 1, 1, 1, 1; row 3: 0, 0, 1, 0; row 4: 3, 2, 1, 0',
    );
  });

  it('says the solve step and the basis polynomials in the lecture notation', () => {
    const s5 = spoken(stepSpeech(5, HERMITE_MATRIX), (v) => (v.kind === 'entry' ? 1.25 : -0.5));
    expect(s5).toContain(
      'A equals 2 x zero, minus 2 x one, plus x prime zero, plus x prime one; equals 2 times 1.25, minus 2 times 1.25, plus 1.25, plus 1.25; equals minus 0.50',
    );
    expect(s5).toContain('C equals x prime zero, equals minus 0.50');
    expect(s5).toContain('D equals x zero, equals minus 0.50');
    expect(spokenPolynomial([2, -3, 0, 1])).toBe('2 t cubed minus 3 t squared plus 1');
    expect(spokenPolynomial([-2, 3, 0, 0])).toBe('minus 2 t cubed plus 3 t squared');
    expect(spoken(stepSpeech(8, HERMITE_MATRIX))).toContain(
      '2 t cubed minus 3 t squared plus 1, times p zero; plus minus 2 t cubed',
    );
  });

  it('says a negative live number with the word minus and gives sums their signs', () => {
    expect(spokenNumber(-1.5, 2)).toBe('minus 1.50');
    expect(spokenNumber(-0.0001, 2)).toBe('0.00');
    const weights = [0.784, 0.216, 0.147, -0.063];
    const s8 = spoken(stepSpeech(8, HERMITE_MATRIX), (v) => (v.kind === 'basis' ? (weights[v.i] ?? 0) : 0.3));
    expect(s8).toContain(
      'p of 0.300 equals 0.784 p zero, plus 0.216 p one, plus 0.147 p prime zero, minus 0.063 p prime one',
    );
  });

  it('has no TeX, no U+2212 and no empty sentence anywhere', () => {
    for (const speech of [
      ...STEPS.map((n) => stepSpeech(n, HERMITE_MATRIX)),
      matrixFormSpeech(HERMITE_MATRIX),
      coefficientsSpeech(HERMITE_MATRIX),
      lerpSpeech(),
    ]) {
      for (const line of speech.lines) {
        const text = speakLine(line, () => -2);
        expect(text).not.toMatch(/[\\{}^_\u2212]|undefined|NaN/);
        expect(text.trim().length).toBeGreaterThan(10);
      }
    }
  });
});
