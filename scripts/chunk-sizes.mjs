// node scripts/chunk-sizes.mjs [rows]: build the app into a scratch folder and list what each
// JavaScript chunk carries, module by module, minified and gzipped (module by module, so the sum
// is a little more than the chunk's own gzip). For deciding what to load later (docs/performance.md).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const rows = [];
const outDir = mkdtempSync(join(tmpdir(), 'hermite-chunks-'));
try {
  await build({
    logLevel: 'silent',
    build: { outDir, emptyOutDir: true, sourcemap: false },
    plugins: [
      {
        name: 'chunk-sizes',
        generateBundle(_, bundle) {
          for (const c of Object.values(bundle)) {
            if (c.type !== 'chunk') continue;
            for (const [id, m] of Object.entries(c.modules)) {
              rows.push({
                chunk: c.name,
                module: id.replace(/^.*?\/(src|node_modules)\//, '$1/'),
                gzip: gzipSync(m.code ?? '').length,
              });
            }
          }
        },
      },
    ],
  });
} finally {
  rmSync(outDir, { recursive: true, force: true });
}
const perChunk = {};
for (const r of rows) perChunk[r.chunk] = (perChunk[r.chunk] ?? 0) + r.gzip;
for (const [chunk, bytes] of Object.entries(perChunk)) console.log(`${chunk}\t${bytes} B gzip (sum of modules)`);
rows.sort((a, b) => b.gzip - a.gzip);
for (const r of rows.slice(0, Number(process.argv[2] ?? 40))) console.log(`${r.gzip}\t${r.chunk}\t${r.module}`);
