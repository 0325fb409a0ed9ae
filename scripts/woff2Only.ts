/**
 * Vite plugin: KaTeX's stylesheet lists each font as woff2, woff and ttf; keep only the woff2
 * source. Every browser that has WebGL2 reads woff2, so the other two were never fetched, but the
 * single-file build inlined all three as data: URIs (1.1 MB of its 2.06 MB). Applied in both
 * builds, so the served build also stops shipping font files nobody loads (docs/performance.md).
 */
import type { Plugin } from 'vite';

/** One `src:` list entry: `url(…) format("…")`, its format read from the hint or the extension. */
const SRC_ENTRY = /url\(\s*(["']?)([^"')]+)\1\s*\)(?:\s*format\(\s*(["']?)([^"')]+)\3\s*\))?/g;

/**
 * KaTeX's faces for \mathcal, \mathfrak and \mathscr, which no TeX of the app uses (a unit test
 * scans src/ for them): left out, they save 61 kB of the single file's inlined fonts.
 */
export const UNUSED_FACES: readonly string[] = ['KaTeX_Caligraphic', 'KaTeX_Fraktur', 'KaTeX_Script'];

/**
 * Single faces of families the app does use, left out too: KaTeX_SansSerif's bold and italic
 * (the app's only sans-serif is an upright \mathsf{T}, the transpose; bold or italic sans needs
 * \textsf with \textbf or \textit, or \mathsf inside \mathbf, which a unit test looks for in src/).
 * 33 kB of the single file. Bold italic likewise (below): 44 kB.
 */
export const UNUSED_STYLED_FACES: readonly { family: string; weight: string; style: string }[] = [
  { family: 'KaTeX_SansSerif', weight: '700', style: 'normal' },
  { family: 'KaTeX_SansSerif', weight: '400', style: 'italic' },
  // bold italic: \boldsymbol / \bm (KaTeX_Math) and \textbf with \textit (KaTeX_Main); the app's
  // bold is upright \mathbf (KaTeX_Main bold) and .katex resets the weight of the page around it
  { family: 'KaTeX_Math', weight: '700', style: 'italic' },
  { family: 'KaTeX_Main', weight: '700', style: 'italic' },
];

/** Is the @font-face rule `face` one the app leaves out (UNUSED_FACES, UNUSED_STYLED_FACES)? */
export function isUnusedFace(face: string): boolean {
  const family = (f: string) => new RegExp(`font-family:\\s*["']?${f}["']?[;}]`).test(face);
  const prop = (name: string) => face.match(new RegExp(`font-${name}:\\s*([^;}]+)`))?.[1]?.trim();
  return (
    UNUSED_FACES.some(family) ||
    UNUSED_STYLED_FACES.some((f) => family(f.family) && prop('weight') === f.weight && prop('style') === f.style)
  );
}

/** The TeX commands that would need one of the faces left out. */
export const UNUSED_FACE_COMMANDS =
  /\\(?:mathcal|mathfrak|mathscr|frak|cal|textsf|sf|boldsymbol|bm|pmb)\b|\\mathbf\{[^}]*\\mathsf|\\textbf\{[^}]*\\textit|\\textit\{[^}]*\\textbf/;

/**
 * `css` with every @font-face `src` list cut down to its woff2 entries (a face without one is kept as
 * it was), and the faces of UNUSED_FACES left out.
 */
export function woff2OnlyCss(css: string): string {
  const used = css.replace(/@font-face\s*\{[^}]*\}/g, (face) => (isUnusedFace(face) ? '' : face));
  return used.replace(/(@font-face\s*\{[^}]*?\bsrc\s*:\s*)([^;}]+)/g, (whole, head: string, list: string) => {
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
