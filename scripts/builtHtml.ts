/** Vite plugins that edit the built index.html as written (after Vite and the other plugins). */
import { readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Plugin } from 'vite';

/** A build-only plugin named `name` that rewrites the written index.html with `transform`. */
export function rewriteBuiltHtml(name: string, transform: (html: string) => string): Plugin {
  let outDir = 'dist';
  return {
    name,
    apply: 'build',
    enforce: 'post',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir); // outDir may be absolute (scripts/chunk-sizes.mjs)
    },
    writeBundle() {
      const file = join(outDir, 'index.html');
      writeFileSync(file, transform(readFileSync(file, 'utf8')));
    },
  };
}
