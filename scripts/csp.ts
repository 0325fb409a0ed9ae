/**
 * Vite plugin: write a Content-Security-Policy <meta> into the built index.html. No 'unsafe-eval'
 * and no 'unsafe-inline' scripts: the normal build loads only its own files; the single-file build
 * allows exactly its inline script(s) by SHA-256 hash. Styles may be inline (KaTeX sets style
 * attributes); fonts and images may be data: URIs (the single file inlines them).
 */
import { createHash } from 'node:crypto';
import type { Plugin } from 'vite';
import { rewriteBuiltHtml } from './builtHtml.ts';

/** The policy for a page whose inline scripts have these hashes. */
export function cspFor(scriptHashes: readonly string[]): string {
  const scripts = ["'self'", ...scriptHashes.map((h) => `'sha256-${h}'`)].join(' ');
  return [
    "default-src 'self'",
    `script-src ${scripts}`,
    "style-src 'self' 'unsafe-inline'",
    "img-src 'self' data: blob:",
    "font-src 'self' data:",
    "connect-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/** Hashes of the inline <script> bodies in an HTML document. */
export function inlineScriptHashes(html: string): string[] {
  const out: string[] = [];
  for (const m of html.matchAll(/<script\b(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/gi)) {
    out.push(
      createHash('sha256')
        .update(m[1] ?? '', 'utf8')
        .digest('base64'),
    );
  }
  return out;
}

/** The plugin (build only). */
export const cspPlugin = (): Plugin =>
  rewriteBuiltHtml('hermite-lab-csp', (html) => {
    const meta = `<meta http-equiv="Content-Security-Policy" content="${cspFor(inlineScriptHashes(html))}" />`;
    return html.replace(/<meta charset="utf-8" \/>/i, (m) => `${m}\n    ${meta}`);
  });
