/** The bench's build-size rows (scripts/buildSize.mjs) on a made-up build: bytes, not timings. */
import { randomBytes } from 'node:crypto';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import {
  buildSizeRows,
  gzipBytes,
  JS_GZIP_TARGET_BYTES,
  SINGLE_FILE_TARGET_BYTES,
} from '../../../scripts/buildSize.mjs';

const root = mkdtempSync(join(tmpdir(), 'build-size-'));
afterAll(() => rmSync(root, { recursive: true, force: true }));

/** A build with two chunks (`late` random, so incompressible, bytes in the second) and a single file of `single` bytes. */
function fakeBuild(name: string, single: number, late: number) {
  const dist = join(root, name);
  mkdirSync(join(dist, 'assets'), { recursive: true });
  writeFileSync(join(dist, 'assets', 'index-AbCd1234.js'), 'export const a = 1;\n'.repeat(50));
  writeFileSync(join(dist, 'assets', 'shader-Xy_z-987.js'), randomBytes(late));
  writeFileSync(join(dist, 'assets', 'style-AbCd1234.css'), 'body{}');
  const singleFile = join(dist, 'single.html');
  writeFileSync(singleFile, 'x'.repeat(single));
  return { distDir: dist, singleFile };
}

const verdicts = (rows: ReturnType<typeof buildSizeRows>['rows']) =>
  Object.fromEntries(rows.filter((r) => r[2] !== '').map((r) => [r[0].trim(), r[3]]));

describe('build-size rows', () => {
  it('counts the single file, every chunk and only the chunks the page loaded', () => {
    const b = fakeBuild('small', 1234, 1000);
    const { rows, results } = buildSizeRows(['http://127.0.0.1:4173/assets/index-AbCd1234.js?v=1'], b);
    const first = gzipBytes(join(b.distDir, 'assets', 'index-AbCd1234.js'));
    const later = gzipBytes(join(b.distDir, 'assets', 'shader-Xy_z-987.js'));
    expect(results.singleFileBytes).toBe(1234);
    expect(results.jsGzipBytes).toBe(first + later);
    expect(results.jsGzipBytesAtStart).toBe(first);
    expect(results.loadedAtStart).toEqual(['index-AbCd1234.js']);
    expect(Object.values(verdicts(rows))).toEqual([true, true, true]);
    expect(rows.find((r) => r[0].includes('loaded when opened'))?.[1]).toMatch(/^shader /);
  });

  it('says missed when the single file or the JavaScript is over its target', () => {
    const b = fakeBuild('big', SINGLE_FILE_TARGET_BYTES + 1, JS_GZIP_TARGET_BYTES + 10_000);
    const loaded = ['/assets/index-AbCd1234.js', '/assets/shader-Xy_z-987.js'];
    expect(Object.values(verdicts(buildSizeRows(loaded, b).rows))).toEqual([false, false, false]);
    expect(Object.values(verdicts(buildSizeRows(loaded.slice(0, 1), b).rows))).toEqual([false, false, true]);
  });

  it('refuses a page that loaded none of the chunks (a zero would read as met)', () => {
    expect(() => buildSizeRows(['/assets/other.js'], fakeBuild('none', 10, 10))).toThrow(/none of the build/);
    expect(() => buildSizeRows([], { distDir: join(root, 'small'), singleFile: join(root, 'absent.html') })).toThrow(
      /missing/,
    );
  });
});
