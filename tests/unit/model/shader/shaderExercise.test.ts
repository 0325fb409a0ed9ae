import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  assembleShader,
  EXERCISE_MAX_CHARS,
  EXERCISE_MAX_LINES,
  mapCompileLog,
  parseTemplate,
  validateBody,
} from '../../../../src/model/shader/shaderExercise';

const TEMPLATE = parseTemplate(readFileSync('src/render/gl/shaderExercise.vert', 'utf8'));
const CORRECT = 'vec4 T = vec4(t * t * t, t * t, t, 1.0);\nreturn T * M;';

const problemsOf = (text: string) => {
  const r = validateBody(text);
  return r.ok ? [] : r.problems;
};

describe('validating the student’s body', () => {
  it('accepts a plain body, and the template’s own starter', () => {
    expect(validateBody(CORRECT).ok).toBe(true);
    expect(validateBody(TEMPLATE.starter).ok).toBe(true);
    expect(TEMPLATE.starter).toContain('return T * M;');
  });

  it('bounds the length and the lines, with the limit in the sentence', () => {
    const long = `${CORRECT}\n// ${'x'.repeat(EXERCISE_MAX_CHARS)}`;
    expect(problemsOf(long)[0]?.message).toMatch(/at most 4000/);
    expect(validateBody('x'.repeat(EXERCISE_MAX_CHARS)).ok).toBe(true); // the limit itself is fine
    expect(problemsOf('\n'.repeat(EXERCISE_MAX_LINES) + CORRECT)[0]?.message).toMatch(/at most 120/);
    // a megabyte is refused by the length check, before any tokenizing (the message says which
    // check; how long it takes is a bench row, scripts/bench-model.mjs)
    expect(validateBody('a'.repeat(1_000_000)).ok).toBe(false);
    expect(problemsOf('a'.repeat(1_000_000))[0]?.message).toMatch(/1000000 characters long; .* at most 4000/);
  });

  it('refuses the preprocessor on the line it is on', () => {
    for (const text of ['#define X 1\nreturn T * M;', 'float a = 1.0; # pragma', '  #line 1']) {
      const p = problemsOf(text);
      expect(p[0]?.message, text).toMatch(/preprocessor/);
    }
    expect(problemsOf('float a;\n#define X')[0]?.line).toBe(2);
    // in a comment it is only text
    expect(validateBody('// #define is refused\nreturn T * M;').ok).toBe(true);
  });

  it('refuses loops, as keywords only (not inside names or comments)', () => {
    for (const kw of ['for', 'while', 'do']) {
      const p = problemsOf(
        `float a = 0.0;\n${kw === 'for' ? 'for (int i = 0; i < 3; i++) {}' : kw === 'while' ? 'while (true) {}' : 'do { } while (false);'}`,
      );
      expect(p[0]?.line).toBe(2);
      expect(p[0]?.message).toMatch(/Loops .* not allowed.*freeze the page/);
    }
    expect(validateBody('float done = 1.0; float format = 2.0; // while true\nreturn T * M;').ok).toBe(true);
  });

  it('refuses unclosed and nested comments, backslashes, non-ASCII and control characters in code', () => {
    expect(problemsOf('return T * M; /* open')[0]?.message).toMatch(/never closed/);
    expect(problemsOf('/*/ return T * M;')[0]?.message).toMatch(/never closed/);
    // "nested": the first */ closes, so the rest is code; the compiler reports it, nothing is refused here
    expect(validateBody('/* a /* b */ return T * M;').ok).toBe(true);
    expect(problemsOf('float a = 1.0; \\\nreturn T * M;')[0]?.message).toMatch(/backslash/);
    const accent = problemsOf('float é = 1.0;');
    expect(accent[0]?.message).toMatch(/“é” \(U\+00E9\) cannot be used/);
    expect(problemsOf('float a\u0000 = 1.0;')[0]?.message).toMatch(/invisible control character \(U\+0000\)/);
    expect(problemsOf('float a = 1.0; // 😀\nreturn T * M;')).toEqual([]); // anything goes in comments
    expect(problemsOf('float \u{1F600} = 1.0;')[0]?.message).toMatch(/U\+1F600/);
  });

  it('refuses nesting deeper than 32', () => {
    expect(problemsOf(`return ${'('.repeat(40)}t${')'.repeat(40)} * M;`)[0]?.message).toMatch(/nest more than 32/);
    expect(validateBody(`return vec4(${'('.repeat(20)}t${')'.repeat(20)}) * M;`).ok).toBe(true);
  });

  it('blanks comments but keeps every line break (line numbers stay)', () => {
    const text = 'float a = 1.0; // café\n/* two\nlines */ return T * M;';
    const r = validateBody(text);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.body.split('\n')).toHaveLength(3);
    expect(r.body).not.toMatch(/café|two|lines/);
    expect(r.body.length).toBe(text.length);
  });

  it('never throws, and any refusal names a line inside the text (fuzzed)', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (s) => {
        const r = validateBody(s);
        if (r.ok) return;
        const lines = s.replace(/\r\n?/g, '\n').split('\n').length;
        for (const p of r.problems) {
          expect(p.message.length).toBeGreaterThan(10);
          if (p.line !== null) expect(p.line).toBeGreaterThanOrEqual(1);
          if (p.line !== null) expect(p.line).toBeLessThanOrEqual(lines);
        }
      }),
    );
  });
});

describe('assembling the template', () => {
  it('puts the body between the markers, and firstLine is where its first line lands', () => {
    const body = 'float a = 1.0;\nfloat b = 2.0;\nreturn T * M;';
    const s = assembleShader(TEMPLATE, body);
    const lines = s.source.split('\n');
    expect(lines[0]).toBe('#version 300 es');
    expect(lines[s.firstLine - 1]).toBe('float a = 1.0;');
    expect(lines[s.firstLine + 1]).toBe('return T * M;');
    expect(s.lines).toBe(3);
    expect(lines[s.firstLine - 2]?.trim()).toBe('// <student>');
    expect(lines[s.firstLine + 2]?.trim()).toBe('// </student>');
    expect(s.source).toContain('vec4 basis(float t, mat4 M) {');
  });

  it('refuses a template without its markers', () => {
    expect(() => parseTemplate('#version 300 es\nvoid main() {}')).toThrow(/<student>/);
  });
});

describe('mapping compiler messages to the student’s lines', () => {
  const shader = { firstLine: 20, lines: 3 };
  it('maps ANGLE’s "ERROR: 0:N:" to line N − firstLine + 1 of the student’s text', () => {
    const log =
      "ERROR: 0:21: 'x' : undeclared identifier\nERROR: 0:21: '' : compilation terminated\n2 compilation errors.  No code generated.\n\0";
    expect(mapCompileLog(log, shader)).toEqual([
      { line: 2, message: "'x' : undeclared identifier", severity: 'error' },
    ]);
  });

  it('puts messages after the body on its last line, before it on none, and keeps unparsed lines', () => {
    const log = [
      "ERROR: 0:25: '}' : syntax error",
      'WARNING: 0:3: something in the template',
      'ERROR: too many errors',
    ].join('\n');
    expect(mapCompileLog(log, shader)).toEqual([
      { line: 3, message: "after your last line: '}' : syntax error", severity: 'error' },
      { line: null, message: 'in the template: something in the template', severity: 'warning' },
      { line: null, message: 'ERROR: too many errors', severity: 'error' },
    ]);
  });
});
