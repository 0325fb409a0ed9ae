import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { STEPS } from '../../../../src/model/lessons/lecture';

/** TeX's subscript, superscript and command marks: typeset in a step's TeX, read raw anywhere else. */
const RAW_TEX = /[_^\\]/;

/**
 * The curve shader's uniforms (u_basis…): a step may name one as the code spells it, which is
 * not TeX. Read from the shader itself, so a name it no longer has is no longer let through.
 */
const SHADER_NAMES = [...readFileSync('src/render/gl/curve.vert', 'utf8').matchAll(/^uniform\b[^;]*\b(u_\w+);/gm)].map(
  (m) => m[1] ?? '',
);

const withoutShaderNames = (w: string): string => SHADER_NAMES.reduce((s, n) => s.replaceAll(n, ''), w);

describe('a lesson step’s words', () => {
  it('write no raw TeX outside the TeX: its title, its sentence and its spoken twin', () => {
    const raw: string[] = [];
    for (const step of STEPS) {
      const words = [step.title, step.say];
      for (const line of step.speech(HERMITE_MATRIX).lines)
        for (const part of line) if (typeof part === 'string') words.push(part);
      for (const w of words) if (RAW_TEX.test(withoutShaderNames(w))) raw.push(`${step.id}: ${w}`);
    }
    expect(raw).toEqual([]);
  });

  it('reads the steps and the shader it means to (the check above is not vacuous)', () => {
    expect(STEPS.some((s) => s.tex(HERMITE_MATRIX, 'x').tex.includes('_'))).toBe(true);
    expect(STEPS.length).toBeGreaterThan(20);
    expect(SHADER_NAMES).toContain('u_basis');
  });
});
