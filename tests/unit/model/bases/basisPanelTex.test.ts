/**
 * Basis panels (basisPanelTex.ts, with basisPanelSpeech.ts): TeX in the active basis, exact
 * fractions, each convention's matrix, unique live slots, and speech with the same numbers.
 */
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { ratOf } from '../../../../src/math/rational';
import { choiceExact } from '../../../../src/model/bases/basisChoice';
import { FORM_IDS } from '../../../../src/model/bases/basisForms';
import {
  basisCoefficientsSpeech,
  basisMatrixFormSpeech,
  formSpeech,
  formsSpeech,
  spokenRational,
  spokenRatMatrix,
  spokenRowName,
} from '../../../../src/model/bases/basisPanelSpeech';
import {
  basisCoefficientsTex,
  basisMatrixFormTex,
  formsGridTex,
  formTex,
  matrixTex,
  panelKey,
  rowSymbolTex,
} from '../../../../src/model/bases/basisPanelTex';
import { CONVENTIONS, type Convention, conventionMatrix } from '../../../../src/model/bases/basisTex';
import { coefficientsSpeech, matrixFormSpeech } from '../../../../src/model/lessons/lectureSpeech';
import { coefficientsTex, matrixFormTex } from '../../../../src/model/lessons/lectureTex';
import { speechQuantities } from '../../../../src/model/lessons/speechWords';
import { ALL, cardinal, choice, inBasis, spoken, texQuantities, typed } from './basisFixtures';

const bspline = choice('bspline');
const bezier = choice('bezier');

describe('basis panels (TeX in the active basis, exact, with live slots)', () => {
  it('is the lecture’s own panel for Hermite in the lecture’s convention (today’s look, unchanged)', () => {
    const h = choice('hermite');
    expect(basisMatrixFormTex(h, 'lecture')).toEqual(matrixFormTex(HERMITE_MATRIX));
    expect(basisCoefficientsTex(h, 'lecture')).toEqual(coefficientsTex(HERMITE_MATRIX));
    expect(basisMatrixFormSpeech(h, 'lecture')).toEqual(matrixFormSpeech(HERMITE_MATRIX));
    expect(basisCoefficientsSpeech(h, 'lecture')).toEqual(coefficientsSpeech(HERMITE_MATRIX));
  });

  it('writes M with its common factor as an exact fraction, never a decimal', () => {
    const tex = basisMatrixFormTex(bspline, 'lecture').tex;
    expect(tex).toContain(
      '\\frac{1}{6}\\begin{bmatrix} -1 & 3 & -3 & 1 \\\\ 3 & -6 & 3 & 0 \\\\ -3 & 0 & 3 & 0 \\\\ 1 & 4 & 1 & 0 \\end{bmatrix}',
    );
    expect(tex).not.toMatch(/0\.1666|0\.333|0\.666/);
    expect(basisMatrixFormTex(choice('catmull-rom'), 'lecture').tex).toContain('\\frac{1}{2}\\begin');
    expect(basisMatrixFormTex(bezier, 'lecture').tex).toContain('\\mathbf{P}_{3}');
  });

  it('typesets each convention’s matrix (rows reversed, transposed) and names it', () => {
    for (const conv of CONVENTIONS) {
      const tex = basisMatrixFormTex(bspline, conv).tex;
      const exact = choiceExact(bspline);
      expect(tex).toContain(matrixTex(conventionMatrix(exact, conv)));
    }
    expect(basisMatrixFormTex(bspline, 'reversed').tex).toContain('\\begin{bmatrix} 1 & 4 & 1 & 0 \\\\ -3 & 0 & 3 & 0');
    expect(basisMatrixFormTex(bspline, 'reversed').tex).toContain("_{M'}");
    expect(basisMatrixFormTex(bspline, 'column').tex).toContain('\\mathbf{G}^{\\mathsf{T}}');
    // Hermite in another convention is rewritten too
    expect(basisMatrixFormTex(choice('hermite'), 'reversed').tex).toContain(
      '\\begin{bmatrix} 1 & 0 & 0 & 0 \\\\ 0 & 0 & 1 & 0 \\\\ -3 & 3 & -2 & -1 \\\\ 2 & -2 & 1 & 1 \\end{bmatrix}',
    );
  });

  it('gives every slot a unique id that the TeX contains exactly once', () => {
    for (const b of ALL)
      for (const conv of CONVENTIONS) {
        const panels = [
          basisMatrixFormTex(b, conv),
          basisCoefficientsTex(b, conv),
          ...FORM_IDS.map((f) => formTex(b, f)),
        ];
        const ids = panels.flatMap((p) => p.slots.map((s) => s.id));
        expect(new Set(ids).size).toBe(ids.length);
        for (const p of panels)
          for (const s of p.slots)
            expect(p.tex.split(`\\htmlId{${s.id}}`).length - 1, `${b.id} ${conv} ${s.id}`).toBe(1);
      }
  });

  it('makes no slot it does not typeset (compact forms: the conversions only)', () => {
    for (const b of ALL)
      for (const f of FORM_IDS) {
        const p = formTex(b, f, true);
        for (const s of p.slots) expect(p.tex.split(`\\htmlId{${s.id}}`).length - 1, `${b.id} ${f}`).toBe(1);
        if (b.id !== f) expect(p.slots).toEqual([]);
      }
    for (const b of ALL) {
      const grid = formsGridTex(b);
      expect(grid.slots).toHaveLength(32);
      for (const s of grid.slots) expect(grid.tex.split(`\\htmlId{${s.id}}`).length - 1).toBe(1);
      expect(speechQuantities({ lines: formsSpeech(b).flatMap((x) => x.lines) })).toEqual(texQuantities(grid));
    }
  });

  it('speaks every number its TeX typesets, with the same decimals', () => {
    for (const b of ALL)
      for (const conv of CONVENTIONS) {
        expect(speechQuantities(basisMatrixFormSpeech(b, conv))).toEqual(texQuantities(basisMatrixFormTex(b, conv)));
        expect(speechQuantities(basisCoefficientsSpeech(b, conv))).toEqual(
          texQuantities(basisCoefficientsTex(b, conv)),
        );
        for (const f of FORM_IDS) expect(speechQuantities(formSpeech(b, f))).toEqual(texQuantities(formTex(b, f)));
      }
  });

  it('reads the matrix row by row with exact fractions', () => {
    const bez = spoken(basisMatrixFormSpeech(bezier, 'lecture'), inBasis(bezier));
    expect(bez).toContain(
      '4 by 4: row 1: minus 1, 3, minus 3, 1; row 2: 3, minus 6, 3, 0; row 3: minus 3, 3, 0, 0; row 4: 1, 0, 0, 0',
    );
    expect(bez).toContain('row 1, P zero: minus 1.50, minus 0.20');
    const bsp = spoken(basisMatrixFormSpeech(bspline, 'lecture'), inBasis(bspline));
    expect(bsp).toContain('1/6 times the matrix, 4 by 4: row 1: minus 1, 3, minus 3, 1');
    expect(bsp).toContain('minus 1/6 t cubed plus 1/2 t squared minus 1/2 t plus 1/6, times P zero');
    expect(spoken(basisMatrixFormSpeech(bspline, 'reversed'), inBasis(bspline))).toContain('row 1: 1, 4, 1, 0');
    expect(
      spokenRatMatrix(
        conventionMatrix(
          cardinal.entries.map(() => ratOf(1) ?? { num: 1n, den: 1n }),
          'lecture',
        ),
      ),
    ).toMatch(/^4 by 4: row 1: 1, 1, 1, 1/);
  });

  it('names rows and fractions as they are read', () => {
    expect(spokenRowName('p′1')).toBe('p prime one');
    expect(spokenRowName('P2')).toBe('P two');
    expect(spokenRowName('A')).toBe('A');
    expect(spokenRational(ratOf(-2, 3) ?? { num: 0n, den: 1n })).toBe('minus 2/3');
    expect(rowSymbolTex('p′0')).toBe("\\mathbf{p}'_{0}");
    expect(rowSymbolTex('G3')).toBe('\\mathbf{G}_{3}');
  });

  it('keys the typesetting on the basis and the convention only', () => {
    expect(panelKey(bspline, 'lecture')).toBe(panelKey(choice('bspline'), 'lecture'));
    expect(panelKey(bspline, 'lecture')).not.toBe(panelKey(bspline, 'reversed'));
    expect(panelKey(typed, 'lecture')).not.toBe(panelKey(choice('hermite'), 'lecture')); // custom is custom
    const conv: Convention = 'column';
    expect(panelKey(cardinal, conv)).toContain('cardinal');
  });
});
