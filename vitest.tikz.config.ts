import { defineConfig } from 'vitest/config';

// `npm run test:tikz`: compiles the TikZ export with pdflatex (needs TeX; not part of `npm test`).
export default defineConfig({
  test: { include: ['tests/tikz/**/*.test.ts'], environment: 'node', testTimeout: 60_000 },
});
