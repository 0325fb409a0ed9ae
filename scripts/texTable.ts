/**
 * Vite plugin: the virtual module `virtual:tex-table`, the app's fixed maths typeset at build time
 * (docs/performance.md, "Maths typeset at build time"). It imports the catalog of TeX strings
 * (src/model/lessons/texCatalog.ts) through Vite's module runner, typesets each with KaTeX in
 * Node using the panels' own options (src/model/core/texKey.ts), and exports
 * `{ [texKey(tex)]: html }`. The page then needs KaTeX's 77 kB gzip only for maths outside the
 * catalog. `empty` gives an empty table: the single-file build, where KaTeX is inlined anyway and
 * the table's ~550 kB of raw HTML would not fit the file's 1 MB.
 */
import { resolve } from 'node:path';
import katex from 'katex';
import { type Plugin, runnerImport } from 'vite';
import { TEX_OPTIONS, texKey } from '../src/model/core/texKey.ts';

/** The module id pages import. */
export const TEX_TABLE_ID = 'virtual:tex-table';
const RESOLVED = `\0${TEX_TABLE_ID}`;
const CATALOG = resolve(import.meta.dirname, '../src/model/lessons/texCatalog.ts');

/** Each TeX string typeset as KaTeX's HTML (the same markup `katex.render` builds), by key. */
export function buildTexTable(catalog: readonly string[]): Record<string, string> {
  const table: Record<string, string> = {};
  for (const tex of catalog) table[texKey(tex)] = katex.renderToString(tex, TEX_OPTIONS);
  return table;
}

/** The app's catalog, read from src/ as the app builds it, and the files it was read from. */
export async function loadCatalog(): Promise<{ catalog: string[]; files: string[] }> {
  const { module, dependencies } = await runnerImport<{ texCatalog: () => string[] }>(CATALOG);
  return { catalog: module.texCatalog(), files: [CATALOG, ...dependencies] };
}

/** The plugin. */
export function texTablePlugin(options: { empty?: boolean } = {}): Plugin {
  return {
    name: 'hermite-lab-tex-table',
    resolveId: (id) => (id === TEX_TABLE_ID ? RESOLVED : null),
    async load(id) {
      if (id !== RESOLVED) return null;
      if (options.empty) return 'export default {};';
      const { catalog, files } = await loadCatalog();
      // the dev server typesets again when a file the catalog was built from changes
      for (const f of files) if (f) this.addWatchFile(f);
      return `export default ${JSON.stringify(buildTexTable(catalog))};`;
    },
  };
}
