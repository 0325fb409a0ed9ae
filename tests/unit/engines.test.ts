/**
 * Every installed package must run on the Node docs/development.md promises (package.json `engines`), so
 * `npm ci` on Node 20 never warns (EBADENGINE) and `.npmrc`'s engine-strict never refuses it.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

type Version = readonly [number, number, number];
const parse = (v: string): Version => {
  const [a = 0, b = 0, c = 0] = v.split('.').map((x) => Number.parseInt(x, 10) || 0);
  return [a, b, c];
};
const cmp = (a: Version, b: Version) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2];

/** Does `version` satisfy a range made of `||` alternatives of `>=x`, `>x`, `^x`, `x`, `a - b`? */
function satisfies(version: string, range: string): boolean {
  const v = parse(version);
  return range.split('||').some((alt) => {
    const parts = alt
      .trim()
      .replace(/([<>=^~]+)\s+/g, '$1')
      .split(/\s+/)
      .filter(Boolean);
    if (parts.length === 3 && parts[1] === '-')
      return cmp(v, parse(parts[0] ?? '')) >= 0 && cmp(v, parse(parts[2] ?? '')) <= 0;
    return parts.every((p) => {
      const m = /^(>=|>|<=|<|\^|~|=)?v?([\d.x*]+)$/.exec(p);
      if (!m) throw new Error(`unreadable engines range ${range}`);
      const w = parse((m[2] ?? '').replace(/[x*]/g, '0'));
      switch (m[1]) {
        case '>=':
          return cmp(v, w) >= 0;
        case '>':
          return cmp(v, w) > 0;
        case '<=':
          return cmp(v, w) <= 0;
        case '<':
          return cmp(v, w) < 0;
        case '^':
          return v[0] === w[0] && cmp(v, w) >= 0;
        case '~':
          return v[0] === w[0] && v[1] === w[1] && cmp(v, w) >= 0;
        default:
          // "*" is any version (buffer-crc32, under puppeteer-core, says so); "20.x" is that major
          if (p === '*') return true;
          return (m[2] ?? '').includes('x') ? v[0] === w[0] : cmp(v, w) === 0;
      }
    });
  });
}

const pkg = JSON.parse(readFileSync('package.json', 'utf8')) as { engines: { node: string } };
const lock = JSON.parse(readFileSync('package-lock.json', 'utf8')) as {
  packages: Record<string, { engines?: { node?: string } | string[] }>;
};
const minimum = /^>=(\d+\.\d+\.\d+)$/.exec(pkg.engines.node)?.[1] ?? '';

describe('Node version', () => {
  it('package.json states the minimum Node as >=x.y.z', () => {
    expect(minimum).toMatch(/^20\./);
  });
  it('the range reader agrees with hand-worked cases', () => {
    expect(satisfies('20.19.0', '>=22.12.0')).toBe(false);
    expect(satisfies('20.19.0', '^20.19.0 || >=22.12.0')).toBe(true);
    expect(satisfies('20.19.0', '>= 12.0.0')).toBe(true);
    expect(satisfies('20.18.9', '^20.19.0 || >=22.12.0')).toBe(false);
    expect(satisfies('20.19.0', '*')).toBe(true);
    expect(satisfies('20.19.0', '20.x')).toBe(true);
    expect(satisfies('20.19.0', '22.x')).toBe(false);
  });
  it('every locked package supports the minimum Node (and the Node running this test)', () => {
    const bad: string[] = [];
    for (const [name, p] of Object.entries(lock.packages)) {
      const range = Array.isArray(p.engines) ? undefined : p.engines?.node;
      if (!range || name === '') continue;
      for (const v of [minimum, process.versions.node])
        if (!satisfies(v, range)) bad.push(`${name} needs ${range} (${v})`);
    }
    expect(bad).toEqual([]);
  });
});
