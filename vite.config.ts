import { readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { cspPlugin } from './scripts/csp.ts';
import { glslCommentsPlugin } from './scripts/glslComments.ts';
import { renderBlockingPlugin } from './scripts/renderBlocking.ts';
import { texTablePlugin } from './scripts/texTable.ts';
import { woff2OnlyPlugin } from './scripts/woff2Only.ts';

/** In the single-file build the favicon travels inside the HTML too (a data: URI). */
const inlineFavicon: Plugin = {
  name: 'hermite-lab-inline-favicon',
  transformIndexHtml(html) {
    const svg = readFileSync('public/favicon.svg', 'utf8');
    return html.replace('href="./favicon.svg"', `href="data:image/svg+xml,${encodeURIComponent(svg)}"`);
  },
};

// Relative base: the build works from any sub-path and from file://.
// `vite build --mode single` writes one self-contained dist-single/index.html.
export default defineConfig(({ mode }) => ({
  base: './',
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  plugins:
    mode === 'single'
      ? [
          woff2OnlyPlugin(),
          glslCommentsPlugin(),
          texTablePlugin({ empty: true }),
          inlineFavicon,
          viteSingleFile(),
          renderBlockingPlugin(),
          cspPlugin(),
        ]
      : [woff2OnlyPlugin(), glslCommentsPlugin(), texTablePlugin(), renderBlockingPlugin(), cspPlugin()],
  // the single file needs nothing from public/
  publicDir: mode === 'single' ? false : 'public',
  build: {
    target: 'es2022',
    sourcemap: mode !== 'single',
    outDir: mode === 'single' ? 'dist-single' : 'dist',
    // compose's chunk carries Explore's typeset maths (~283 kB of KaTeX markup, ~8 kB gzip) and the
    // lessons' chunk the rest (~352 kB, docs/performance.md): compose is ~460 kB, close to the
    // default 500 kB warning
    chunkSizeWarningLimit: 800,
    // The lazy chunks (compose, panels) list the entry chunk and its CSS among their dependencies;
    // the page has loaded both already (the entry by its <script>, which Vite's preload helper does
    // not look for), so a <link rel=modulepreload> for the entry is a second fetch at best, and
    // Firefox fires `error` on it. Preload only what the page does not hold yet.
    modulePreload: {
      resolveDependencies: (_file, deps) => deps.filter((d) => !/(^|\/)index-[\w-]+\.(js|css)$/.test(d)),
    },
  },
}));
