/**
 * Vite plugin: the app's fixed maths typeset at build time (docs/performance.md, "Maths typeset at
 * build time"), as two virtual modules: `virtual:tex-table`, Explore's (the opening page's maths,
 * imported by src/ui/kit/texPanel.ts), and `virtual:tex-table-lessons`, the lesson steps' layouts
 * Explore's lacks (a chunk of its own, src/ui/kit/lessonTexTable.ts). Explore's also exports
 * `lessonKeys`, the other table's keys, so a panel knows which maths to wait for that chunk for and
 * which to ask KaTeX for at once. It imports the catalog of
 * TeX strings (src/model/lessons/texCatalog.ts) through Vite's module runner, typesets each with
 * KaTeX in Node using the panels' own options (src/model/core/texKey.ts), and exports
 * `{ [texKey(tex)]: html }`. The page then needs KaTeX's 77 kB gzip only for maths outside the
 * catalog. `empty` gives empty tables: the single-file build, where KaTeX is inlined anyway and
 * the tables' ~550 kB of raw HTML would not fit the file's 1 MB.
 */
import { resolve } from 'node:path';
import katex from 'katex';
import { type Plugin, runnerImport } from 'vite';
import { TEX_OPTIONS, texKey } from '../src/model/core/texKey.ts';

/** The module id of Explore's table. */
export const TEX_TABLE_ID = 'virtual:tex-table';
/** The module id of the lessons' table. */
export const LESSON_TEX_TABLE_ID = 'virtual:tex-table-lessons';
const RESOLVED = `\0${TEX_TABLE_ID}`;
const RESOLVED_LESSONS = `\0${LESSON_TEX_TABLE_ID}`;
const CATALOG = resolve(import.meta.dirname, '../src/model/lessons/texCatalog.ts');

/** Each TeX string typeset as KaTeX's HTML (the same markup `katex.render` builds), by key. */
export function buildTexTable(catalog: readonly string[]): Record<string, string> {
  const table: Record<string, string> = {};
  for (const tex of catalog) table[texKey(tex)] = katex.renderToString(tex, TEX_OPTIONS);
  return table;
}

/** The app's two catalogs, read from src/ as the app builds them, and the files they were read from. */
export async function loadCatalog(): Promise<{ explore: string[]; lessons: string[]; files: string[] }> {
  const { module, dependencies } = await runnerImport<{
    exploreCatalog: () => string[];
    lessonCatalog: () => string[];
  }>(CATALOG);
  return { explore: module.exploreCatalog(), lessons: module.lessonCatalog(), files: [CATALOG, ...dependencies] };
}

/** The plugin. */
export function texTablePlugin(options: { empty?: boolean } = {}): Plugin {
  return {
    name: 'hermite-lab-tex-table',
    resolveId: (id) => (id === TEX_TABLE_ID ? RESOLVED : id === LESSON_TEX_TABLE_ID ? RESOLVED_LESSONS : null),
    async load(id) {
      if (id !== RESOLVED && id !== RESOLVED_LESSONS) return null;
      if (options.empty)
        return id === RESOLVED ? 'export default {};\nexport const lessonKeys = [];' : 'export default {};';
      const { explore, lessons, files } = await loadCatalog();
      // the dev server typesets again when a file the catalog was built from changes
      for (const f of files) if (f) this.addWatchFile(f);
      if (id === RESOLVED_LESSONS) return `export default ${JSON.stringify(buildTexTable(lessons))};`;
      return `export default ${JSON.stringify(buildTexTable(explore))};\nexport const lessonKeys = ${JSON.stringify(lessons.map(texKey))};`;
    },
  };
}
