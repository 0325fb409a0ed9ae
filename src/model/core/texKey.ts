/**
 * What the build-time table of typeset maths (docs/performance.md, "Maths typeset at build time")
 * and the page agree on: KaTeX's options, and the key a TeX string is looked up by. The key is the
 * string's length and a 53-bit hash (cyrb53), not the string itself: the TeX is several kB per
 * panel and the page builds it anyway, so shipping it again as the key would cost ~5 kB gzip.
 * Two of the app's strings sharing length and hash is beyond any practical chance; the table's
 * unit test checks its own entries are distinct.
 */

/** KaTeX's options for every panel: the same at build time (Node) and in the browser. */
export const TEX_OPTIONS = {
  displayMode: true,
  throwOnError: false,
  strict: 'ignore',
  output: 'html',
  trust: (ctx: { command?: string }) => ctx.command === '\\htmlId' || ctx.command === '\\htmlClass',
} as const;

/** The table's key of a TeX string: "length:hash" (hash in base 36). */
export function texKey(tex: string): string {
  let h1 = 0xdeadbeef;
  let h2 = 0x41c6ce57;
  for (let i = 0; i < tex.length; i++) {
    const c = tex.charCodeAt(i);
    h1 = Math.imul(h1 ^ c, 2654435761);
    h2 = Math.imul(h2 ^ c, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  const hash = 4294967296 * (2097151 & h2) + (h1 >>> 0);
  return `${tex.length}:${hash.toString(36)}`;
}
