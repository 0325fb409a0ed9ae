/**
 * Vite plugin: KaTeX's stylesheet lists each font as woff2, woff and ttf; keep only the woff2
 * source. Every browser that has WebGL2 reads woff2, so the other two were never fetched, but the
 * single-file build inlined all three as data: URIs (1.1 MB of its 2.06 MB). Applied in both
 * builds, so the served build also stops shipping font files nobody loads (README, Performance).
 */
import type { Plugin } from 'vite';

/** One `src:` list entry: `url(…) format("…")`, its format read from the hint or the extension. */
const SRC_ENTRY = /url\(\s*(["']?)([^"')]+)\1\s*\)(?:\s*format\(\s*(["']?)([^"')]+)\3\s*\))?/g;

/** `css` with every @font-face `src` list cut down to its woff2 entries; a face without one is kept as it was. */
export function woff2OnlyCss(css: string): string {
  return css.replace(/(@font-face\s*\{[^}]*?\bsrc\s*:\s*)([^;}]+)/g, (whole, head: string, list: string) => {
    const woff2 = [...list.matchAll(SRC_ENTRY)]
      .filter((m) => (m[4] ?? '').toLowerCase() === 'woff2' || /\.woff2(?:[?#]|$)/i.test(m[2] ?? ''))
      .map((m) => m[0]);
    return woff2.length > 0 ? `${head}${woff2.join(',')}` : whole;
  });
}

/** The plugin: rewrites KaTeX's CSS before Vite resolves (and, in the single build, inlines) its url()s. */
export const woff2OnlyPlugin = (): Plugin => ({
  name: 'hermite-lab-woff2-only',
  enforce: 'pre',
  transform(code, id) {
    if (!/[\\/]katex[\\/].*\.css(?:\?|$)/.test(id)) return null;
    return { code: woff2OnlyCss(code), map: null };
  },
});
