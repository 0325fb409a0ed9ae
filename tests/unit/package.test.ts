/**
 * package.json's `engines` against package-lock.json: every locked package must run on the Node the
 * README promises, so `npm ci` on that Node never warns (EBADENGINE) and `.npmrc`'s engine-strict
 * never refuses it. The ranges are read with `semver`, the reader npm itself uses.
 */
import { readFileSync } from 'node:fs';
import semver from 'semver';
import { describe, expect, it } from 'vitest';

const pkg = JSON.parse(readFileSync('package.json', 'utf8')) as { engines: { node: string } };
const lock = JSON.parse(readFileSync('package-lock.json', 'utf8')) as {
  packages: Record<string, { engines?: { node?: string } | string[] }>;
};
const minimum = /^>=(\d+\.\d+\.\d+)$/.exec(pkg.engines.node)?.[1] ?? '';

describe('package.json engines', () => {
  it('states the minimum Node as >=x.y.z, a Node 20', () => {
    expect(semver.valid(minimum)).toBe(minimum);
    expect(semver.major(minimum)).toBe(20);
  });
  it('every locked package supports the minimum Node', () => {
    const bad: string[] = [];
    for (const [name, p] of Object.entries(lock.packages)) {
      const range = Array.isArray(p.engines) ? undefined : p.engines?.node;
      if (!range || name === '') continue;
      if (!semver.satisfies(minimum, range)) bad.push(`${name} needs ${range}`);
    }
    expect(bad).toEqual([]);
  });
});
