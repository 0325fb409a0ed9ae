/**
 * Fuzzed scene files through the real file input of the production build (an adversarial suite
 * at a size CI can afford): valid scenes, near misses of them (a character dropped or
 * added, a value swapped for a hostile one, every kind of "version"), arbitrary JSON and text,
 * markup payloads, and files one byte over the limit. Each file is either imported exactly as the
 * reader says, or refused with the reader's own sentence while the scene stays; nothing throws,
 * no payload runs. FILE_FUZZ_N sets the size (default 100).
 */
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Geometry } from '../../src/math/hermite';
import { fileTooLarge, MAX_FILE_BYTES, sceneFromJson, sceneToJson } from '../../src/model/io/sceneFile';
import { lectureScene } from '../../src/model/state/scene';
import { type E2E, openApp, startE2E } from './harness';

const FUZZ_N = Number(process.env.FILE_FUZZ_N ?? 100);

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const coord = fc.oneof(
  fc.double({ min: -1e6, max: 1e6, noNaN: true }),
  fc.integer({ min: -5, max: 5 }),
  fc.constantFrom(1e6, -1e6, 1e-300, 0),
);
const point = fc.tuple(coord, coord);
const validText = fc
  .record({
    g: fc.record({ p0: point, p1: point, dp0: point, dp1: point }),
    t: fc.double({ min: 0, max: 1, noNaN: true }),
    mode: fc.constantFrom('hermite' as const, 'linear' as const),
  })
  .map(({ g, t, mode }) => sceneToJson(lectureScene(g as Geometry, t, mode)));

/** Payloads that would set window.__pwned if anything parsed them as HTML or ran them. */
const HOSTILE = [
  '<img src=x onerror="window.__pwned=1">',
  '"><svg onload="window.__pwned=1">',
  '</script><script>window.__pwned=1</script>',
  '__proto__',
  'constructor',
  '1e999',
  'NaN',
  '-0',
  '0x10',
  '',
];
const hostileValue = fc.oneof(
  fc.constantFrom(...HOSTILE).map((s) => JSON.stringify(s)),
  fc.constantFrom('null', '[]', '{}', 'true', '1e999', '-1e400', '[1]', '[1,2,3]', '{"__proto__":{"x":1}}'),
);

/** A near miss of a valid file: one edit to its text. */
const nearMiss = fc
  .tuple(validText, fc.nat(), fc.nat(), hostileValue, fc.string({ maxLength: 3 }))
  .map(([text, i, kind, value, junk]) => {
    const at = i % (text.length + 1);
    switch (kind % 5) {
      case 0: // a character dropped
        return text.slice(0, at) + text.slice(at + 1);
      case 1: // junk added
        return text.slice(0, at) + junk + text.slice(at);
      case 2: {
        // one value (after some ':') swapped for a hostile one
        const colons = [...text.matchAll(/:/g)].map((m) => m.index ?? 0);
        const c = colons[i % colons.length] ?? 0;
        const end = text.slice(c + 1).search(/,\s*"|\n\s*}/);
        return `${text.slice(0, c + 1)} ${value}${end < 0 ? '' : text.slice(c + 1 + end)}`;
      }
      case 3: // every kind of version
        return text.replace(
          /"version":\s*\d+/,
          `"version": ${['99', '"1"', '"2"', 'null', '0.5', '0', '1', '2', '3', '-1', '2.0', '1e0'][i % 12]}`,
        );
      default: // a key dropped
        return text.replace(/\n\s*"(mode|u|t|spline|format)":[^\n]*/, '');
    }
  });
const fuzzFile = fc.oneof(
  { arbitrary: validText, weight: 2 },
  { arbitrary: nearMiss, weight: 5 },
  { arbitrary: fc.json({ maxDepth: 3 }), weight: 1 },
  { arbitrary: fc.string({ maxLength: 200 }), weight: 1 },
  { arbitrary: fc.constantFrom(...HOSTILE), weight: 1 },
);

describe('fuzzed scene files through the file input', () => {
  it(
    `${FUZZ_N} files, valid and not: each imported as the reader says, or refused with its sentence`,
    async () => {
      const texts = fc.sample(fuzzFile, { numRuns: FUZZ_N, seed: Number(process.env.FILE_FUZZ_SEED ?? 418) });
      // one byte over the limit, in ASCII and in two-byte UTF-8
      const valid = sceneToJson(lectureScene({ p0: [0, 0], p1: [1, 0], dp0: [1, 1], dp1: [1, -1] }, 0.5, 'hermite'));
      texts.push(valid.trimEnd() + ' '.repeat(MAX_FILE_BYTES + 1 - valid.trimEnd().length));
      texts.push(`${valid.trimEnd().slice(0, -1)}, "note": "${'é'.repeat(50_000)}"}`);
      const page = await openApp(e);
      const errors: string[] = [];
      page.on('pageerror', (err) => errors.push(String(err)));
      let imported = 0;
      let refused = 0;
      const wrong: string[] = [];
      for (const [i, text] of texts.entries()) {
        const buffer = Buffer.from(text, 'utf8');
        const before = await page.evaluate(() => {
          const n = document.getElementById('notice');
          if (n) n.textContent = ''; // so this file's message is the one read below
          return JSON.stringify(window.hermiteLab?.store.state.scene);
        });
        await page.setInputFiles('#import-file', { name: `f${i}.json`, mimeType: 'application/json', buffer });
        await page.waitForFunction(() => (document.getElementById('notice')?.textContent ?? '') !== '');
        const [notice, after] = await page.evaluate(() => [
          document.getElementById('notice')?.textContent ?? '',
          JSON.stringify(window.hermiteLab?.store.state.scene),
        ]);
        const parsed =
          buffer.length > MAX_FILE_BYTES
            ? ({ ok: false, errors: [fileTooLarge(buffer.length)] } as const)
            : sceneFromJson(text);
        if (parsed.ok) {
          if (after === JSON.stringify(parsed.value) && notice.startsWith('Scene imported.')) imported++;
          else wrong.push(`#${i} not imported: ${notice} | ${text.slice(0, 80)}`);
        } else {
          const said = `That file could not be imported, so nothing changed: ${parsed.errors.join(' ')}`;
          if (after === before && notice === said) refused++;
          else wrong.push(`#${i} refused wrongly: ${notice} | ${text.slice(0, 80)}`);
        }
      }
      console.log(`file fuzz: ${texts.length} files, ${imported} imported, ${refused} refused, ${wrong.length} wrong`);
      expect(wrong.slice(0, 5)).toEqual([]);
      expect(errors).toEqual([]);
      expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();
      expect(imported).toBeGreaterThan(FUZZ_N / 10); // the mix really holds valid files
      expect(refused).toBeGreaterThan(FUZZ_N / 3);
      await page.context().close();
    },
    30_000 + FUZZ_N * 500,
  );
});
