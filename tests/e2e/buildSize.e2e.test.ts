/**
 * What the builds carry (byte counts, not timings): the KaTeX fonts as woff2 only, in the single
 * file as data: URIs and in the served build as files; the TikZ and plots writers as a chunk of
 * their own; the single file within the bench's target (scripts/buildSize.mjs).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SINGLE_FILE_TARGET_BYTES } from '../../scripts/buildSize.mjs';
import { isUnusedFace } from '../../scripts/woff2Only';

// KaTeX's faces but those no TeX of the app uses (scripts/woff2Only.ts leaves them out)
const katexFaces = (
  readFileSync('node_modules/katex/dist/katex.min.css', 'utf8').match(/@font-face\s*\{[^}]*\}/g) ?? []
).filter((face) => !isUnusedFace(face)).length;
// A woff, ttf or otf font in any of the MIME spellings Vite and others use, not woff2.
const OLD_FONT_DATA = /data:(?:font|application)\/(?:x-font-|font-)?(?:woff|ttf|truetype|otf|opentype|sfnt)(?!2)[;,]/i;
const OLD_FONT_URL = /url\([^)]*\.(?:woff|ttf|otf)(?:[?#][^)]*)?\)/i;

describe('the single file', () => {
  const html = readFileSync('dist-single/index.html', 'utf8');

  it('inlines each KaTeX face the app uses as woff2 and no woff or ttf font data', () => {
    expect(katexFaces).toBeGreaterThan(10);
    // the first match only, so a failure does not print the whole file
    expect(OLD_FONT_DATA.exec(html)?.[0] ?? null).toBeNull();
    expect(OLD_FONT_URL.exec(html)?.[0].slice(0, 80) ?? null).toBeNull();
    expect(/format\(["']?(?:woff|truetype|opentype)["']?\)/.exec(html)?.[0] ?? null).toBeNull();
    const faces = html.match(/@font-face\s*\{[^}]*\}/g) ?? [];
    expect(faces.length).toBe(katexFaces);
    for (const face of faces)
      expect(face.replace(/base64,[^)]*/, 'base64,…')).toMatch(
        /src:url\(["']?data:font\/woff2;base64,…\)\s*format\("woff2"\)[;}]/,
      );
  });

  it('is within the bench’s target', () => {
    expect(Buffer.byteLength(html)).toBeLessThanOrEqual(SINGLE_FILE_TARGET_BYTES);
  });
});

describe('the served build', () => {
  const assets = readdirSync('dist/assets');

  it('ships the KaTeX fonts as woff2 files only', () => {
    expect(assets.filter((f) => /\.(?:woff|ttf|otf)$/.test(f))).toEqual([]);
    // KaTeX's 20 faces less the 9 no TeX of the app needs (scripts/woff2Only.ts): 11, of which Vite
    // inlines the one under its 4 kB asset limit (Size3), so 10 files
    expect(assets.filter((f) => f.endsWith('.woff2')).length).toBeGreaterThanOrEqual(10);
  });

  it('keeps the TikZ and plots writers out of the chunks every page loads', () => {
    const js = assets.filter((f) => f.endsWith('.js'));
    expect(js.filter((f) => f.startsWith('figureDocs-'))).toHaveLength(1);
    const eager = js.filter((f) => f.startsWith('index-') || f.startsWith('compose-'));
    expect(eager).toHaveLength(2);
    // a boolean, so a failure names the chunk instead of printing it
    for (const f of eager)
      expect(readFileSync(`dist/assets/${f}`, 'utf8').includes('\\begin{tikzpicture}'), f).toBe(false);
  });

  it('never preloads the entry chunk the page has already run (Firefox fires `error` on that link)', () => {
    const entry = assets.find((f) => /^index-.*\.js$/.test(f));
    expect(entry).toBeDefined();
    for (const f of assets.filter((a) => a.endsWith('.js'))) {
      const deps = /__vite__mapDeps=.*?m\.f=(\[[^\]]*\])/.exec(readFileSync(`dist/assets/${f}`, 'utf8'))?.[1];
      if (deps) expect(JSON.parse(deps).includes(`./${entry}`), f).toBe(false);
    }
    // the scan found the lazy chunks' lists at all
    expect(
      assets.filter((a) => a.endsWith('.js') && readFileSync(`dist/assets/${a}`, 'utf8').includes('__vite__mapDeps=')),
    ).not.toHaveLength(0);
  });
});
