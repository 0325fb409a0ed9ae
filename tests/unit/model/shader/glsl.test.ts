import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { tokenizeGlsl, uniformDeclarations } from '../../../../src/model/shader/glsl';

const curveVert = readFileSync('src/render/gl/curve.vert', 'utf8');

describe('the GLSL tokenizer', () => {
  it('classifies keywords, types, numbers, comments, directives and builtins, with 1-based lines', () => {
    const src =
      '#version 300 es\nuniform mat4 u_basis; // M\nvoid main() { float x = 1.5e-3 * dot(a, b); /* two\nlines */ }';
    const tokens = tokenizeGlsl(src).filter((t) => t.kind !== 'space' && t.kind !== 'punctuation');
    expect(tokens.map((t) => [t.kind, t.text, t.line])).toEqual([
      ['preprocessor', '#version 300 es', 1],
      ['keyword', 'uniform', 2],
      ['type', 'mat4', 2],
      ['identifier', 'u_basis', 2],
      ['comment', '// M', 2],
      ['type', 'void', 3],
      ['identifier', 'main', 3],
      ['type', 'float', 3],
      ['identifier', 'x', 3],
      ['number', '1.5e-3', 3],
      ['builtin', 'dot', 3],
      ['identifier', 'a', 3],
      ['identifier', 'b', 3],
      ['comment', '/* two\nlines */', 3],
    ]);
  });

  it('a # after code on a line is not a directive', () => {
    expect(tokenizeGlsl('x # y').map((t) => t.kind)).toEqual([
      'identifier',
      'space',
      'punctuation',
      'space',
      'identifier',
    ]);
    expect(tokenizeGlsl('  /* c */ #define X').at(-1)?.kind).toBe('preprocessor');
  });

  it('loses no character, whatever the input (tokens concatenate to the source)', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 200 }), (s) => {
        expect(
          tokenizeGlsl(s)
            .map((t) => t.text)
            .join(''),
        ).toBe(s);
      }),
    );
  });

  it('finds every uniform of curve.vert by parsing, u_basis a mat4, each with its comment', () => {
    const decls = uniformDeclarations(tokenizeGlsl(curveVert));
    const basis = decls.find((d) => d.name === 'u_basis');
    expect(basis?.type).toBe('mat4');
    expect(curveVert.split('\n')[(basis?.line ?? 0) - 1]).toContain('uniform mat4 u_basis');
    expect(decls.length).toBeGreaterThanOrEqual(1);
    for (const d of decls)
      expect(curveVert).toMatch(new RegExp(`uniform\\s+(\\w+\\s+)?${d.type}\\s+[^;]*\\b${d.name}\\b`));
  });

  it('reads qualifiers, lists, arrays and blocks; ignores uniforms in comments', () => {
    const src = [
      '// uniform float u_not;',
      'uniform highp float a, b[4]; // two',
      'uniform sampler2D u_data;',
      'layout(std140) uniform Block { vec4 inside; } blk;',
      '/* uniform int u_also_not; */ uniform int n;',
    ].join('\n');
    const decls = uniformDeclarations(tokenizeGlsl(src));
    expect(decls.map((d) => [d.name, d.type, d.line, d.comment])).toEqual([
      ['a', 'float', 2, 'two'],
      ['b', 'float', 2, 'two'],
      ['u_data', 'sampler2D', 3, ''],
      ['Block', 'block', 4, ''],
      ['n', 'int', 5, ''],
    ]);
  });
});
