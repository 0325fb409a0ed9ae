// Diagnostic (not part of npm run bench): the import section's A/B (docs/performance.md). Serves
// two builds (AB_OLD and AB_NEW, dist directories; defaults /tmp/imp-old and dist) and runs the
// bench's rows that concern a 1 000-knot scene — the file import's longest task, the nudge after
// it, the 100-segment pointer drag and the 1 000-segment Play — AB_ROUNDS times (default 3),
// alternating the builds in one browser, so a shared machine's load falls on both. Prints each
// round, the medians, each round's ratio new / old and the load average.
import { loadavg } from 'node:os';
import { benchImport1000, open, playFrames, pointerDragKnot } from './bench-spline.mjs';
import { benchContext, launchChromium, median, SOFTWARE_COMPOSITING, serveBuild } from './harness.mjs';

const dirs = { old: process.env.AB_OLD ?? '/tmp/imp-old', new: process.env.AB_NEW ?? 'dist' };
const rounds = Number(process.env.AB_ROUNDS ?? 3);
const rows = (process.env.AB_ROWS ?? 'import,drag,play').split(',');

const servers = { old: await serveBuild({ outDir: dirs.old }), new: await serveBuild({ outDir: dirs.new }) };
const browser = await launchChromium(SOFTWARE_COMPOSITING);
const got = { old: [], new: [] };
try {
  for (let r = 0; r < rounds; r++) {
    for (const which of r % 2 === 0 ? ['old', 'new'] : ['new', 'old']) {
      const context = await benchContext(browser);
      const url = servers[which].url;
      const row = { load: loadavg()[0] };
      if (rows.includes('import')) Object.assign(row, await benchImport1000(context, url));
      if (rows.includes('drag')) {
        const page = await open(context, url, 100);
        row.drag = (await pointerDragKnot(page, 50)).frameMs.p95;
        await page.close();
      }
      if (rows.includes('play')) {
        const page = await open(context, url, 1000);
        row.play = (await playFrames(page)).p95;
        await page.close();
      }
      await context.close();
      got[which].push(row);
      console.log(
        `round ${r + 1} ${which}: ${JSON.stringify(row, (_k, v) => (typeof v === 'number' ? +v.toFixed(1) : v))}`,
      );
    }
  }
  for (const key of ['importMs', 'nudgeMs', 'drag', 'play']) {
    if (got.old[0]?.[key] === undefined) continue;
    const o = got.old.map((x) => x[key]);
    const n = got.new.map((x) => x[key]);
    const ratios = n.map((v, i) => (v / (o[i] ?? Number.NaN)).toFixed(2));
    console.log(
      `${key}: old ${median(o).toFixed(0)} (${o.map((v) => v.toFixed(0)).join(', ')}), new ${median(n).toFixed(0)} (${n.map((v) => v.toFixed(0)).join(', ')}); ratios ${ratios.join(', ')}`,
    );
  }
  const loads = [...got.old, ...got.new].map((x) => x.load);
  console.log(`load average ${Math.min(...loads).toFixed(1)}–${Math.max(...loads).toFixed(1)}`);
} finally {
  await browser.close();
  await servers.old.close();
  await servers.new.close();
}
