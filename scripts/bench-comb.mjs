// The curvature comb's bench rows (docs/derivatives.md, "Overlays"; method: docs/performance.md):
// `npx vite build && node scripts/bench-comb.mjs`. The same browser and page size as the full
// bench (scripts/bench.mjs), on its own because the full bench takes both cores for minutes.
// Each run also measures the same drag with the comb off, in the same browser, so the comb's
// rows are read against the spline drag's budget on the machine's load of the moment.
//
// To compare builds on a shared machine, give their folders and a round count:
// `node scripts/bench-comb.mjs --rounds 3 /tmp/old-dist dist` runs old, new, old, new, … and
// prints every run's rows, then each build's medians over its rounds, with the load average.
import { loadavg } from 'node:os';
import { preview } from 'vite';
import { benchCombRows, benchSplineDragRows } from './bench-spline.mjs';
import { launchChromium } from './harness.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--rounds');
const rounds = at >= 0 ? Number(args[at + 1]) : 1;
// Without --rounds, `at + 1` is 0: only a value that follows --rounds is skipped.
const dirs = args.filter((a, i) => a !== '--rounds' && !(at >= 0 && i === at + 1));
if (dirs.length === 0) dirs.push('dist');
const load = () =>
  loadavg()
    .map((x) => x.toFixed(2))
    .join(' ');

/** One run of every row on the build in `dir`: [metric, value, target, met] plus the numbers. */
async function run(dir) {
  const server = await preview({
    build: { outDir: dir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'silent',
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  const browser = await launchChromium(['--disable-gpu-compositing']);
  try {
    const context = await browser.newContext({ viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 });
    const before = load();
    const rows = [...(await benchSplineDragRows(context, url, 'comb off: ')), ...(await benchCombRows(context, url))];
    return { rows, load: `${before} → ${load()}` };
  } finally {
    await browser.close();
    await server.close();
  }
}

/** "a / b …" → [a, b] (the numbers a row's value starts with). */
const numbers = (value) => (String(value).match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

const results = new Map(dirs.map((d) => [d, []]));
for (let r = 0; r < rounds; r++) {
  for (const dir of dirs) {
    const { rows, load: l } = await run(dir);
    results.get(dir).push(rows);
    console.log(`${dir}, round ${r + 1} (load average ${l}):`);
    for (const [metric, value, target, met] of rows)
      console.log(`${metric}: ${value}${target ? `  [${target}: ${met ? 'met' : 'MISSED'}]` : ''}`);
  }
}
if (rounds > 1 || dirs.length > 1) {
  for (const [dir, runs] of results) {
    console.log(`${dir}: medians of ${runs.length} runs`);
    const first = runs[0] ?? [];
    first.forEach(([metric, , target], i) => {
      const each = runs.map((rows) => numbers(rows[i]?.[1]));
      const cols = Math.min(...each.map((xs) => xs.length), 4);
      const med = Array.from({ length: cols }, (_, c) => median(each.map((xs) => xs[c])));
      // A target "p95 ≤ N" is read against the row's second number (the p95), as the rows do.
      const limit = Number(String(target).match(/≤\s*([\d.]+)/)?.[1]);
      const met = target ? med[1] <= limit : null;
      console.log(
        `${metric}: ${med.map((x) => x.toFixed(3)).join(' / ')}${target ? `  [${target}: ${met ? 'met' : 'MISSED'}]` : ''}`,
      );
    });
  }
}
