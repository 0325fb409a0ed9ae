// The bench's "build size" section: what the two builds weigh. Bytes are counted, not timed, so
// these rows are the same on every machine for the same build. gzip is zlib at level 9 (what a
// static server's precompressed files use); 1 kB = 1 000 B, 1 MB = 1 000 000 B.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, join } from 'node:path';
import { gzipSync } from 'node:zlib';

/** The single file may weigh this much (bytes): it is mailed and put on USB sticks. */
export const SINGLE_FILE_TARGET_BYTES = 1_000_000;
/** The JavaScript may weigh this much gzipped (bytes). */
export const JS_GZIP_TARGET_BYTES = 150_000;

/** gzip bytes of one file. */
export const gzipBytes = (file) => gzipSync(readFileSync(file), { level: 9 }).length;

/** The served build's JavaScript chunks: file name → gzip bytes. */
export function jsChunks(distDir = 'dist') {
  const dir = join(distDir, 'assets');
  return Object.fromEntries(
    readdirSync(dir)
      .filter((f) => f.endsWith('.js'))
      .sort()
      .map((f) => [f, gzipBytes(join(dir, f))]),
  );
}

/** Bytes of the single-file build; throws if it was not built (npm run bench builds both). */
export function singleFileBytes(file = 'dist-single/index.html') {
  try {
    return statSync(file).size;
  } catch {
    throw new Error(`${file} is missing: build it with \`vite build --mode single\` (npm run bench does)`);
  }
}

const kB = (b) => `${(b / 1000).toFixed(1)} kB`;

/**
 * The section's rows in the bench's style ([metric, value, target, met]) and its results.
 * `loaded` lists the chunk file names the served page fetched by the time it was ready.
 */
export function buildSizeRows(loaded, { distDir = 'dist', singleFile = 'dist-single/index.html' } = {}) {
  const chunks = jsChunks(distDir);
  const single = singleFileBytes(singleFile);
  const total = Object.values(chunks).reduce((a, b) => a + b, 0);
  const names = [...new Set(loaded.map((u) => basename(new URL(u, 'http://x/').pathname)))].filter((f) => f in chunks);
  if (names.length === 0) throw new Error("buildSize: the page loaded none of the build's chunks");
  const atStart = names.reduce((a, f) => a + (chunks[f] ?? 0), 0);
  const list = (fs) => fs.map((f) => `${f.replace(/-[\w-]{8}\.js$/, '')} ${kB(chunks[f] ?? 0)}`).join(', ');
  const later = Object.keys(chunks).filter((f) => !names.includes(f));
  // KaTeX is loaded only for maths outside the build's table (docs/performance.md)
  const katex = Object.keys(chunks).filter((f) => f.startsWith('katex-'));
  const rows = [
    ['BUILD SIZE', '', ''],
    [
      '  single file (dist-single/index.html), bytes',
      String(single),
      `≤ ${SINGLE_FILE_TARGET_BYTES}`,
      single <= SINGLE_FILE_TARGET_BYTES,
    ],
    ['  JavaScript, all chunks, gzip bytes', String(total), `≤ ${JS_GZIP_TARGET_BYTES}`, total <= JS_GZIP_TARGET_BYTES],
    [
      '  JavaScript the opening page loads (Explore), gzip bytes',
      String(atStart),
      `≤ ${JS_GZIP_TARGET_BYTES}`,
      atStart <= JS_GZIP_TARGET_BYTES,
    ],
    ['    loaded at start', list(names), ''],
    ['    loaded when opened', list(later), ''],
    [
      "    KaTeX's chunk (only for maths outside the build's table)",
      katex.length === 0
        ? 'none'
        : `${list(katex)}, ${katex.some((f) => names.includes(f)) ? 'loaded at start' : 'not loaded at start'}`,
      '',
    ],
  ];
  return {
    rows,
    results: { singleFileBytes: single, jsGzipBytes: total, jsGzipBytesAtStart: atStart, chunks, loadedAtStart: names },
  };
}
