// Diagnostic (not part of npm run bench): the first-frame row alone, A/B. Serves the dist
// directories named in AB_DIRS (comma-separated, default /tmp/ff-old,dist) and measures the
// bench's "navigation → first curve frame on screen, warm, same tab" row for each: one tab per
// build in one browser, AB_ROUNDS rounds (default 5) of AB_PAGES reloads (default 7, as the
// bench), the builds alternating each round so a shared machine's load falls on all of them.
// A page counts as the bench's does: first-contentful-paint, the next page once it is ready
// (drawn, not warming) and 300 ms later. Prints each round's median, the medians of all pages
// and the load average. An entry `dir@warmed` waits, before each next page, for the GL warm-up's
// `hermite:gl-warmed` mark as well (is the next page's first frame slowed by this page's warm-up?).
import { loadavg } from 'node:os';
import {
  benchContext,
  launchChromium,
  median,
  SOFTWARE_COMPOSITING,
  serveBuild,
  startMarks,
  waitAppReady,
} from './harness.mjs';

const entries = (process.env.AB_DIRS ?? '/tmp/ff-old,dist').split(',');
const dirs = entries.map((e) => e.replace(/@warmed$/, ''));
const waitWarmed = entries.map((e) => e.endsWith('@warmed'));
const rounds = Number(process.env.AB_ROUNDS ?? 5);
const pages = Number(process.env.AB_PAGES ?? 7);

// The bench's "ready", with a long timeout: a shared machine's load can stall one page for long.
const ready = (p) => waitAppReady(p, { painted: true, timeout: 120_000 });

const warmed = (p) =>
  p.waitForFunction(() => performance.getEntriesByName('hermite:gl-warmed').length > 0, null, { timeout: 120_000 });
const servers = await Promise.all(dirs.map((outDir) => serveBuild({ outDir })));
const browser = await launchChromium(SOFTWARE_COMPOSITING);
const got = dirs.map(() => ({ onScreen: [], drawn: [], phases: [] }));
try {
  const context = await benchContext(browser);
  const tabs = [];
  for (const s of servers) {
    const tab = await context.newPage();
    tab.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
    await tab.goto(s.url);
    await ready(tab);
    tabs.push(tab);
  }
  for (let r = 0; r < rounds; r++) {
    const order = dirs.map((_d, i) => i);
    if (r % 2 === 1) order.reverse();
    for (const i of order) {
      const tab = tabs[i];
      const url = servers[i]?.url;
      if (!tab || !url) continue;
      const round = [];
      const load = loadavg()[0];
      for (let k = 0; k < pages; k++) {
        await tab.goto(url);
        // A page that never gets ready (seen at load average 20) is left out, not the whole run.
        if (
          !(await ready(tab).then(
            () => true,
            () => false,
          ))
        ) {
          console.log(`  ${entries[i]}: a page not ready in 120 s, left out`);
          continue;
        }
        const m = await tab.evaluate(startMarks, true);
        round.push(m.onScreen);
        got[i]?.onScreen.push(m.onScreen);
        got[i]?.drawn.push(m.drawn);
        got[i]?.phases.push(m.phases);
        if (waitWarmed[i]) await warmed(tab);
        await new Promise((res) => setTimeout(res, 300));
      }
      console.log(
        `round ${r + 1} ${entries[i]}: on screen median ${median(round).toFixed(0)} ms [${round.map((x) => x.toFixed(0)).join(' ')}] (load ${load.toFixed(2)})`,
      );
    }
  }
  dirs.forEach((_d, i) => {
    const g = got[i];
    if (!g) return;
    console.log(
      `${entries[i]}: on screen median ${median(g.onScreen).toFixed(0)} ms, drawn median ${median(g.drawn).toFixed(0)} ms (${g.onScreen.length} pages); fetchStart, responseEnd, unloadEventEnd, domInteractive medians ${[0, 1, 2, 3].map((k) => median(g.phases.map((p) => p[k] ?? Number.NaN))).join(', ')} ms`,
    );
  });
  console.log(
    `load average now ${loadavg()
      .map((x) => x.toFixed(2))
      .join(' ')}`,
  );
} finally {
  await browser.close();
  await Promise.all(servers.map((s) => s.close()));
}
