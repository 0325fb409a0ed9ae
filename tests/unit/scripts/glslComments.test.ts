import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { stripGlslComments } from '../../../scripts/glslComments';

const GL = join(import.meta.dirname, '../../../src/render/gl');

describe('the shaders without their comments (scripts/glslComments.ts)', () => {
  it('drops line and block comments, keeps every line break and the code', () => {
    const src =
      '#version 300 es\n// what it draws\nuniform vec4 u_a; // a\n/** two\n lines */\nvoid main() {\n  gl_Position = u_a; /* inline */\n}\n';
    const out = stripGlslComments(src);
    expect(out).toBe('#version 300 es\n\nuniform vec4 u_a;\n\n\nvoid main() {\ngl_Position = u_a;\n}\n');
    expect(out.split('\n').length, 'a compiler line number points to the same line').toBe(src.split('\n').length);
  });

  it('leaves no comment and the same lines in every shader of the app', () => {
    for (const f of readdirSync(GL).filter((n) => /\.(vert|frag)$/.test(n))) {
      const src = readFileSync(join(GL, f), 'utf8');
      const out = stripGlslComments(src);
      expect(out.includes('//') || out.includes('/*'), f).toBe(false);
      expect(out.split('\n').length, f).toBe(src.split('\n').length);
      expect(out.startsWith('#version 300 es\n'), f).toBe(true);
      expect(out.length, f).toBeLessThan(src.length);
    }
  });
});
