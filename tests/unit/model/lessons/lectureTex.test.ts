import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX, type Mat4 } from '../../../../src/math/hermite';
import { stepAt } from '../../../../src/model/lessons/lecture';
import {
  coefficientsTex,
  lerpTex,
  matrixFormTex,
  matrixTex,
  polynomialTex,
} from '../../../../src/model/lessons/lectureTex';

/** Lecture step n's TeX from its record, with the slot ids the app gives it. */
const stepTex = (n: number, m: Mat4) => stepAt(n).tex(m, `st${n}`);

describe('lecture TeX (generated from the matrix)', () => {
  it('writes the basis polynomials as the lecture does', () => {
    const cols = [0, 1, 2, 3].map((j) => [0, 1, 2, 3].map((i) => HERMITE_MATRIX[i * 4 + j] ?? 0));
    expect(cols.map(polynomialTex)).toEqual(['2t^3 - 3t^2 + 1', '-2t^3 + 3t^2', 't^3 - 2t^2 + t', 't^3 - t^2']);
  });

  it('shows the matrix exactly as the slide', () => {
    expect(matrixTex(HERMITE_MATRIX)).toBe(
      '\\begin{bmatrix}2 & -2 & 1 & 1 \\\\ -3 & 3 & -2 & -1 \\\\ 0 & 0 & 1 & 0 \\\\ 1 & 0 & 0 & 0\\end{bmatrix}',
    );
  });

  it('has the solve formulas A = 2x0 − 2x1 + x′0 + x′1 and B = −3x0 + 3x1 − 2x′0 − x′1', () => {
    const strip = (s: string) => s.replace(/\\textcolor\{#[0-9A-F]+\}\{([^}]*)\}/g, '$1');
    const tex = strip(coefficientsTex(HERMITE_MATRIX).tex);
    expect(tex).toContain("A_x &= 2x_0 - 2x_1 + x'_0 + x'_1");
    expect(tex).toContain("B_x &= -3x_0 + 3x_1 - 2x'_0 - x'_1");
    expect(tex).toContain("C_x &= x'_0");
    expect(tex).toContain('D_x &= x_0');
  });

  it('every slot id is unique across the panels and appears in its TeX once', () => {
    const all = [matrixFormTex(HERMITE_MATRIX), coefficientsTex(HERMITE_MATRIX), lerpTex()];
    const ids = all.flatMap((p) => p.slots.map((s) => s.id));
    expect(new Set(ids).size).toBe(ids.length);
    for (const p of all) {
      for (const s of p.slots) expect(p.tex.split(`{${s.id}}`).length - 1, s.id).toBe(1);
    }
  });
});

describe('copyable text', () => {
  it('LaTeX and plain text carry the lecture matrix and the live coefficients', async () => {
    const { sceneLatex, sceneText } = await import('../../../../src/model/figures/exportText');
    const { defaultScene } = await import('../../../../src/model/state/scene');
    const latex = sceneLatex(defaultScene());
    expect(latex).toContain('2 & -2 & 1 & 1 \\\\ -3 & 3 & -2 & -1');
    expect(latex).toContain('-3.0000 & 5.2000'); // A_x, A_y of the default S-curve
    const text = sceneText(defaultScene());
    expect(text).toContain('x(t) = -3.0000 t^3 + 4.5000 t^2 + 1.5000 t - 1.5000');
    expect(text).not.toMatch(/\+ -/);
  });

  it('in linear mode the exports print the linear curve’s own numbers, not the Hermite ones', async () => {
    const { sceneLatex, sceneText } = await import('../../../../src/model/figures/exportText');
    const { defaultScene } = await import('../../../../src/model/state/scene');
    const scene = { ...defaultScene(), u: 0.5, mode: 'linear' as const };
    // lerp of p0 = (−1.5, −0.2) and p1 = (1.5, 0.2) at t = ½ is the origin; the Hermite p(½) is too,
    // so use t = 0.25: lerp gives (−0.75, −0.1), Hermite gives something else
    const quarter = { ...scene, u: 0.25 };
    expect(sceneText(quarter)).toContain('p(t) = (-0.7500, -0.1000)');
    expect(sceneLatex(quarter)).toContain('\\mathbf{p}(0.250) = (-0.7500, -0.1000)');
    expect(sceneText(quarter)).toContain('x(t) = 0.0000 t^3 + 0.0000 t^2 + 3.0000 t - 1.5000');
    expect(sceneText(quarter)).not.toContain("p'0 =");
  });
});

describe('each lecture step shows its slide, in order, with nothing from later slides', () => {
  const strip = (s: string) =>
    s
      .replace(/\\textcolor\{#[0-9A-Fa-f]+\}\{((?:[^{}]|\{[^{}]*\})*)\}/g, '$1')
      .replace(/\\htmlClass\{[^}]*\}\{\\htmlId\{[^}]*\}\{0\.00\}\}/g, '#')
      .replace(/\\mathbin\{\\htmlId\{[^}]*\}\{\+\}\}/g, '±');
  const step = (n: number) => strip(stepTex(n, HERMITE_MATRIX).tex);
  const usesM = (tex: string) => /(^|[^A-Za-z\\])M([^A-Za-z]|$)/.test(tex);

  it('step 1 separates p(t) into coordinate functions and interpolates each', () => {
    const s = step(1);
    expect(s).toContain('\\mathbf{p}(t) &= (x(t),\\ y(t))');
    expect(s).toContain('x(0) &= x_0, \\quad x(1) = x_1');
    expect(s).toContain('y(0) &= y_0, \\quad y(1) = y_1');
    expect(s).toContain('x(t) &= x_0 + t(x_1 - x_0) = (1-t)\\,x_0 + t\\,x_1');
    expect(s).toContain('y(t) &= y_0 + t(y_1 - y_0) = (1-t)\\,y_0 + t\\,y_1');
    expect(s).toContain(
      '\\mathbf{p}(t) &= \\mathbf{p}_0 + t(\\mathbf{p}_1 - \\mathbf{p}_0) = (1-t)\\,\\mathbf{p}_0 + t\\,\\mathbf{p}_1',
    );
  });

  it('step 4 writes x(t) and x′(t) = 3At² + 2Bt + C, live', () => {
    const s = step(4);
    expect(s).toContain('x(t) &= At^3 + Bt^2 + Ct + D');
    expect(s).toContain("x'(t) &= 3At^2 + 2Bt + C");
    expect(stepTex(4, HERMITE_MATRIX).slots.some((x) => x.value.kind === 'tangent')).toBe(true);
  });

  it('step 5 shows the four conditions as a 4×4 system in A, B, C, D, then its solution', () => {
    const s = step(5);
    expect(s).toContain(
      '\\begin{bmatrix}0 & 0 & 0 & 1 \\\\ 1 & 1 & 1 & 1 \\\\ 0 & 0 & 1 & 0 \\\\ 3 & 2 & 1 & 0\\end{bmatrix}',
    );
    expect(s).toContain("\\begin{matrix}x(0) \\\\ x(1) \\\\ x'(0) \\\\ x'(1)\\end{matrix}");
    expect(s).toContain("A &= 2x_0 - 2x_1 + x'_0 + x'_1");
    expect(s).toContain("B &= -3x_0 + 3x_1 - 2x'_0 - x'_1");
  });

  it('M and G first appear in step 7 (as the inverse of step 5’s matrix); the basis form first in step 8', () => {
    for (let n = 1; n <= 6; n++) {
      expect(usesM(step(n)), `step ${n}`).toBe(false);
      expect(step(n), `step ${n}`).not.toContain('\\mathbf{G}');
    }
    expect(usesM(step(7))).toBe(true);
    expect(step(7)).toContain('M &= \\begin{bmatrix}2 & -2 & 1 & 1');
    expect(step(7)).toContain('\\mathbf{G} &= \\begin{bmatrix}\\mathbf{p}_0');
    expect(step(7)).toContain('\\end{bmatrix}^{-1}');
    for (let n = 1; n <= 7; n++) expect(step(n), `step ${n}`).not.toContain('2t^3 - 3t^2 + 1');
    expect(step(8)).toContain('(2t^3 - 3t^2 + 1)\\,\\mathbf{p}_0');
    expect(step(8)).toContain('H_0(t)');
  });

  it('steps 1–4 have a narrow layout: the same equations, order, notation and slots, on more lines', () => {
    // what is read, without the line breaks, alignment points and spacing
    const flat = (tex: string) =>
      strip(tex)
        .replace(/\\\\(\[[^\]]*\])?/g, '')
        .replace(/\\(begin|end)\{(aligned|gathered)\}/g, '')
        .replace(/\\quad|&|\s+/g, '');
    const lines = (tex: string) => tex.split(/\\\\(?:\[[^\]]*\])?/).length;
    for (let n = 1; n <= 8; n++) {
      const { tex, slots, narrow } = stepTex(n, HERMITE_MATRIX);
      if (n > 4) {
        expect(narrow, `step ${n}`).toBeUndefined(); // the other steps keep their one layout
        continue;
      }
      expect(narrow, `step ${n}`).toBeDefined();
      if (narrow === undefined) continue;
      expect(flat(narrow), `step ${n}`).toBe(flat(tex));
      for (const s of slots) expect(narrow.split(`{${s.id}}`).length - 1, s.id).toBe(1);
      expect(lines(narrow), `step ${n}`).toBeGreaterThan(lines(tex));
    }
  });

  it('every step typesets its own live numbers (slots are unique)', () => {
    for (let n = 1; n <= 8; n++) {
      const { tex, slots } = stepTex(n, HERMITE_MATRIX);
      expect(slots.length, `step ${n}`).toBeGreaterThan(0);
      for (const s of slots) expect(tex.split(`{${s.id}}`).length - 1, s.id).toBe(1);
    }
  });
});
