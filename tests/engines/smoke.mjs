// `npm run test:engines`: the smoke scenario (scenario.mjs) in Firefox ESR headless (no WebGL2:
// the Canvas 2D fallback), Firefox under a private Xvfb display (WebGL2 on llvmpipe) and WebKitGTK
// under it (WebGL2; WebKit masks the renderer's name), one engine at a time (2 shared cores).
// Builds dist/ first. `node tests/engines/smoke.mjs firefox-x` runs one setup.
import { build } from 'vite';
import { launchFirefox } from './firefox.mjs';
import { smoke } from './scenario.mjs';
import { serveWithRecorder, startXvfb } from './serve.mjs';
import { launchWebKit } from './webkit.mjs';

/** The size the projector overflow was reported at: the scenario sees it in every engine. */
const VIEWPORT = { width: 1400, height: 862 };

const SETUPS = {
  'firefox-headless': {
    launch: (x) => launchFirefox({ display: null, viewport: VIEWPORT, x }),
    x: false,
    renderer: '2d',
    // the engine's one note that WebGL2 is unavailable (the app then draws with Canvas 2D)
    allowOnce: /WebGL/i,
  },
  'firefox-x': {
    launch: (x) => launchFirefox({ display: x, viewport: VIEWPORT }),
    x: true,
    renderer: { version: /^WebGL 2\.0/, renderer: /llvmpipe/i },
  },
  webkit: {
    launch: (x) => launchWebKit({ display: x, viewport: VIEWPORT }),
    x: true,
    // WebKit reports "WebKit WebGL" for every GPU: the version is what can be checked
    renderer: { version: /^WebGL 2\.0/, renderer: /^WebKit WebGL$/ },
  },
};

/** A promise that fails after `ms` (a hung driver must not hang CI). */
const within = (ms, what, p) => {
  let timer;
  return Promise.race([
    p,
    new Promise((_, reject) => {
      timer = setTimeout(() => reject(new Error(`${what} took over ${ms / 1000} s`)), ms);
    }),
  ]).finally(() => clearTimeout(timer));
};

const names = process.argv.slice(2);
for (const n of names)
  if (!(n in SETUPS)) throw new Error(`unknown setup ${n}; known: ${Object.keys(SETUPS).join(', ')}`);
const chosen = names.length > 0 ? names : Object.keys(SETUPS);

const t0 = Date.now();
await build({ logLevel: 'warn' });
const built = Date.now() - t0;
const server = await serveWithRecorder();
const x = chosen.some((n) => SETUPS[n].x) ? await startXvfb() : null;
const rows = [];
try {
  for (const name of chosen) {
    const setup = SETUPS[name];
    const start = Date.now();
    let b = null;
    let version = '';
    try {
      b = await within(120_000, `${name}: starting the browser`, setup.launch(x?.display ?? null));
      version = b.version;
      const launched = Date.now() - start;
      const errors = await within(180_000, `${name}: the scenario`, smoke(b, server.url, setup));
      const allowed = errors.filter((e) => setup.allowOnce?.test(e.text));
      const bad = errors.filter((e) => !setup.allowOnce?.test(e.text));
      for (const source of ['page', 'driver'])
        if (allowed.filter((e) => e.source === source).length > 1)
          bad.push(...allowed.filter((e) => e.source === source));
      if (bad.length > 0)
        throw new Error(`errors in the page:\n  ${bad.map((e) => `${e.source}: ${e.text}`).join('\n  ')}`);
      rows.push({ name, version, ok: true, launched, total: Date.now() - start, allowed: allowed.length });
    } catch (e) {
      rows.push({
        name,
        version,
        ok: false,
        total: Date.now() - start,
        error: e instanceof Error ? e.message : String(e),
      });
    } finally {
      await b?.close().catch(() => {});
    }
  }
} finally {
  await server.close();
  await x?.close();
}

console.log(`engines: built in ${(built / 1000).toFixed(1)} s`);
for (const r of rows)
  console.log(
    `engines: ${r.ok ? 'ok  ' : 'FAIL'} ${r.name.padEnd(17)} ${r.version.padEnd(18)} ${(r.total / 1000).toFixed(1).padStart(5)} s` +
      (r.ok
        ? ` (browser up in ${(r.launched / 1000).toFixed(1)} s${r.allowed ? `, ${r.allowed} allowed WebGL note` : ''})`
        : `\n  ${r.error}`),
  );
console.log(`engines: ${rows.filter((r) => r.ok).length}/${rows.length} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
process.exitCode = rows.every((r) => r.ok) ? 0 : 1;
