/**
 * Vite plugin: mark the built index.html's entry module `blocking="render"`, so the browser
 * renders nothing until main.ts has drawn the first curve frame and the page's first paint has
 * the curve in it (main.ts). Vite rewrites the entry's <script> tag and drops other attributes,
 * so the attribute is added to the written file. A browser without render-blocking ignores it;
 * a module that fails to load unblocks rendering, so the "could not start" note still shows.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Plugin } from 'vite';

/** `html` with its first module script render-blocking; throws if it has none. */
export function markRenderBlocking(html: string): string {
  const tag = /<script type="module"(?![^>]*\bblocking=)/;
  if (!tag.test(html)) throw new Error('renderBlocking: the built index.html has no module script to mark');
  return html.replace(tag, '<script type="module" blocking="render"');
}

/** The plugin (build only). */
export function renderBlockingPlugin(): Plugin {
  let outDir = 'dist';
  return {
    name: 'hermite-lab-render-blocking',
    apply: 'build',
    enforce: 'post',
    configResolved(config) {
      outDir = join(config.root, config.build.outDir);
    },
    writeBundle() {
      const file = join(outDir, 'index.html');
      writeFileSync(file, markRenderBlocking(readFileSync(file, 'utf8')));
    },
  };
}
