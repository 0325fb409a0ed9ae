/**
 * Vite plugin: mark the built index.html's entry module `blocking="render"`, so the browser
 * renders nothing until main.ts has drawn the first curve frame and the page's first paint has
 * the curve in it (main.ts). Vite rewrites the entry's <script> tag and drops other attributes,
 * so the attribute is added to the written file. A browser without render-blocking ignores it;
 * a module that fails to load unblocks rendering, so the "could not start" note still shows.
 */
import type { Plugin } from 'vite';
import { rewriteBuiltHtml } from './builtHtml.ts';

/** `html` with its first module script render-blocking; throws if it has none. */
export function markRenderBlocking(html: string): string {
  const tag = /<script type="module"(?![^>]*\bblocking=)/;
  if (!tag.test(html)) throw new Error('renderBlocking: the built index.html has no module script to mark');
  return html.replace(tag, '<script type="module" blocking="render"');
}

/** The plugin (build only). */
export const renderBlockingPlugin = (): Plugin => rewriteBuiltHtml('hermite-lab-render-blocking', markRenderBlocking);
