/** The lint step's circle finder (scripts/lint-imports.mjs): it must see a circle, type imports included. */
import { describe, expect, it } from 'vitest';
import { circles, specifiers } from '../../../scripts/lint-imports.mjs';

describe('import circles', () => {
  it('reads static, type-only, re-exported and dynamic imports, not ones in comments or strings', () => {
    const text = [
      "import { a } from './a';",
      "import type { B } from '../b';",
      "export { c } from './c';",
      "const d = import('./d');",
      "// import { e } from './e';",
      'const s = "import { f } from \'./f\'";',
      "import x from 'katex';",
    ].join('\n');
    expect(specifiers(text)).toEqual(['./a', '../b', './c', './d']);
  });
  it('finds a circle of three files and none in a chain', () => {
    const g = new Map([
      ['a', ['b']],
      ['b', ['c']],
      ['c', ['a', 'd']],
      ['d', []],
    ]);
    expect(circles(g)).toEqual([['a', 'b', 'c']]);
    g.set('c', ['d']);
    expect(circles(g)).toEqual([]);
  });
  it('finds a file that imports itself', () => {
    expect(circles(new Map([['a', ['a']]]))).toEqual([['a']]);
  });
});
