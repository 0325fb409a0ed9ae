/**
 * The documentation stays findable: every relative link in README.md, docs/ and the src/ folders'
 * README.md files resolves to a file; every src/ folder says what it owns (its README.md); and
 * docs/architecture.md maps every folder of src/ and tests/ and no folder that is gone (docs/architecture.md,
 * "The folder map").
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { STEPS } from '../../src/model/lessons/lecture';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

/** Folders under `dir` (relative to the root) that hold at least one source file, `dir` included. */
function sourceFolders(dir: string): string[] {
  const entries = readdirSync(join(root, dir), { withFileTypes: true });
  const own = entries.some((e) => e.isFile() && /\.(ts|css|vert|frag)$/.test(e.name)) ? [dir] : [];
  // Screenshots and artifacts are written by test runs (gitignored), not kept sources.
  const sub = entries.filter((e) => e.isDirectory() && !/^(__screenshots__|artifacts)$/.test(e.name));
  return [...own, ...sub.flatMap((e) => sourceFolders(`${dir}/${e.name}`))];
}

/** Every README.md under src/, relative to the root. */
function srcReadmes(dir = 'src'): string[] {
  return readdirSync(join(root, dir), { withFileTypes: true }).flatMap((e) => {
    if (e.isDirectory()) return srcReadmes(`${dir}/${e.name}`);
    return e.name === 'README.md' ? [`${dir}/${e.name}`] : [];
  });
}

/** The relative link targets of a Markdown text, outside code blocks and code spans. */
function relativeLinks(markdown: string): string[] {
  const prose = markdown.replace(/```[\s\S]*?```/g, '').replace(/`[^`\n]*`/g, '');
  const targets = [...prose.matchAll(/(?<!\\)\]\(([^)\s]+)\)/g)].map((m) => m[1] ?? '');
  return targets.filter((t) => !/^[a-z]+:/.test(t) && !t.startsWith('#')).map((t) => t.split('#')[0] ?? t);
}

const markdownFiles = [
  'README.md',
  ...readdirSync(join(root, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .map((f) => `docs/${f}`),
  ...srcReadmes(),
];

describe('documentation', () => {
  it('every relative link resolves to a file', () => {
    const broken = markdownFiles.flatMap((file) =>
      relativeLinks(readFileSync(join(root, file), 'utf8'))
        .filter((target) => !existsSync(join(root, dirname(file), target)))
        .map((target) => `${file} → ${target}`),
    );
    expect(broken).toEqual([]);
  });

  it('the README links to docs/ and stays short (two screens)', () => {
    const readme = readFileSync(join(root, 'README.md'), 'utf8');
    expect(relativeLinks(readme)).toContain('docs/architecture.md');
    expect(readme.split('\n').length).toBeLessThanOrEqual(100);
  });

  it('the README and docs/README.md link to every page of docs/', () => {
    const pages = readdirSync(join(root, 'docs')).filter((f) => f.endsWith('.md') && f !== 'README.md');
    const readme = relativeLinks(readFileSync(join(root, 'README.md'), 'utf8'));
    const index = relativeLinks(readFileSync(join(root, 'docs', 'README.md'), 'utf8'));
    expect(pages.filter((p) => !readme.includes(`docs/${p}`))).toEqual([]);
    expect(pages.filter((p) => !index.includes(p))).toEqual([]);
    expect(readme).toContain('docs/README.md');
  });

  it('docs/links.md names every step’s id in its "Step ids" list (zero-tangent was missing)', () => {
    const links = readFileSync(join(root, 'docs', 'links.md'), 'utf8');
    const section = links.slice(links.indexOf('## Step ids'), links.indexOf('## Scene files'));
    const listed = [...section.matchAll(/`([a-z][a-z-]*)`/g)].map((m) => m[1]);
    expect(STEPS.map((s) => s.id).filter((id) => !listed.includes(id))).toEqual([]);
  });

  it('every src/ folder has a README.md saying what it owns and may import', () => {
    const folders = ['src', ...sourceFolders('src')];
    const missing = [...new Set(folders)].filter((d) => {
      const path = join(root, d, 'README.md');
      if (!existsSync(path)) return true;
      const text = readFileSync(path, 'utf8');
      return d !== 'src' && !(text.includes('**Owns**') && text.includes('**May import**'));
    });
    expect(missing).toEqual([]);
  });

  it('docs/architecture.md maps every folder of src/ and tests/', () => {
    const map = readFileSync(join(root, 'docs', 'architecture.md'), 'utf8');
    const folders = [...sourceFolders('src'), ...sourceFolders('tests')].filter((d) => d !== 'src');
    const unmapped = folders.filter((d) => !map.includes(`\`${d}/\``) && !coveredByParent(map, d));
    expect(unmapped).toEqual([]);
  });

  it('docs/architecture.md maps no folder that is not there (a moved or removed folder leaves the map)', () => {
    const map = readFileSync(join(root, 'docs', 'architecture.md'), 'utf8');
    // The maps' rows: a table row whose first cell is one folder in a code span.
    const rows = [...map.matchAll(/^\| `([^`*{}<>]+\/)` +\|/gm)].map((m) => m[1] ?? '');
    expect(rows.length).toBeGreaterThan(20);
    const stale = rows.filter((d) => !existsSync(join(root, d)) || !statSync(join(root, d)).isDirectory());
    expect(stale).toEqual([]);
  });
});

/** A tests/unit or tests/perf folder mirrors src/ (or scripts/): it is mapped when the folder it mirrors is. */
function coveredByParent(map: string, folder: string): boolean {
  const mirrored = /^tests\/(?:unit|perf)\/(.+)$/.exec(folder)?.[1];
  if (mirrored === undefined) return false;
  return map.includes(`\`src/${mirrored}/\``) || (mirrored === 'scripts' && map.includes('`scripts/`'));
}

/** Every file under `dir` (relative to the root) whose name ends in one of `ends`. */
function filesUnder(dir: string, ends: RegExp): string[] {
  return readdirSync(join(root, dir), { withFileTypes: true }).flatMap((e) => {
    if (e.isDirectory())
      return /^(__screenshots__|artifacts|node_modules)$/.test(e.name) ? [] : filesUnder(`${dir}/${e.name}`, ends);
    return ends.test(e.name) ? [`${dir}/${e.name}`] : [];
  });
}

describe('code comments', () => {
  it('point to docs/, never to an issue number or a README section', () => {
    const files = ['src', 'tests', 'scripts'].flatMap((d) => filesUnder(d, /\.(ts|mts|mjs|js|css|vert|frag)$/));
    expect(files.length).toBeGreaterThan(300);
    const cites = /\bissues? #?\d+|\(#\d+\)|\bREADME ['"‘“]/i;
    const found = files.flatMap((f) =>
      readFileSync(join(root, f), 'utf8')
        .split('\n')
        .map((line, i) => ({ line, at: `${f}:${i + 1}` }))
        // a comment line, or the comment at the end of a code line
        .filter(({ line }) => /^\s*(\/\/|\/?\*)/.test(line) || /\s\/\/\s/.test(line))
        .filter(({ line }) => cites.test(line))
        .map(({ at, line }) => `${at} ${line.trim()}`),
    );
    expect(found).toEqual([]);
  });
});
