// Diagnostic (not part of npm run bench): an interleaved A/B of builds on the update bench's
// t-scrub (scripts/bench-update.mjs scrubInPage, 1920×1080, software compositing, 200 updates).
// `node scripts/ab-scrub.mjs ROUNDS dirA dirB …` runs A, B, …, A, B, … in a fresh browser each
// and prints per update: the main thread's busy (wall) and CPU ms, the display compositor's (viz)
// CPU ms, and the main thread's exclusive CPU by trace event, medians over the rounds.
// HASH=… opens that link instead of the bench's every-capability one (HASH= for none).
import { preview } from 'vite';
import { EVERYTHING, scrubInPage } from './bench-update.mjs';
import { launchChromium, SOFTWARE_COMPOSITING } from './harness.mjs';

const [rounds, ...dirs] = process.argv.slice(2);
const HASH = process.env.HASH ?? EVERYTHING;
const N = 200,
  W = 20;
function read(buf) {
  const ev = JSON.parse(buf.toString()).traceEvents;
  const a = ev.find((e) => e.name === 'scrub:start'),
    b = ev.find((e) => e.name === 'scrub:end');
  const top = ev.filter(
    (e) =>
      e.pid === a.pid &&
      e.tid === a.tid &&
      e.ph === 'X' &&
      e.ts >= a.ts &&
      e.ts + e.dur <= b.ts &&
      e.cat.includes('toplevel'),
  );
  let busy = 0,
    cpu = 0;
  for (const t of top) {
    busy += t.dur;
    cpu += t.tdur ?? 0;
  }
  // viz thread cpu
  const viz = ev.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'VizCompositorThread');
  let vcpu = 0;
  for (const v of viz)
    for (const e of ev)
      if (
        e.pid === v.pid &&
        e.tid === v.tid &&
        e.ph === 'X' &&
        e.ts >= a.ts &&
        e.ts + e.dur <= b.ts &&
        e.cat.includes('toplevel')
      )
        vcpu += e.tdur ?? 0;
  // exclusive CPU per event name on the main thread
  const mine = ev
    .filter((e) => e.pid === a.pid && e.tid === a.tid && e.ph === 'X' && e.ts >= a.ts && e.ts + e.dur <= b.ts)
    .sort((x, y) => x.ts - y.ts || y.dur - x.dur);
  const st = [];
  const self = {};
  const pop = () => {
    const f = st.pop();
    self[f.e.name] = (self[f.e.name] ?? 0) + (f.e.tdur ?? 0) - f.child;
  };
  for (const e of mine) {
    while (st.length && st[st.length - 1].end <= e.ts) pop();
    const p = st[st.length - 1];
    if (p) p.child += e.tdur ?? 0;
    st.push({ e, end: e.ts + e.dur, child: 0 });
  }
  while (st.length) pop();
  return { busy: busy / 1000 / N, cpu: cpu / 1000 / N, viz: vcpu / 1000 / N, self };
}
const res = Object.fromEntries(dirs.map((d) => [d, []]));
for (let r = 0; r < Number(rounds); r++)
  for (const dir of dirs) {
    const server = await preview({
      build: { outDir: dir },
      preview: { host: '127.0.0.1', port: 0 },
      logLevel: 'silent',
    });
    const url = server.resolvedUrls.local[0];
    const browser = await launchChromium([...SOFTWARE_COMPOSITING]);
    const ctx = await browser.newContext({ viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 });
    const page = await ctx.newPage();
    page.on('pageerror', (e) => console.error('[page error]', e.message));
    await page.goto(`${url}#${HASH}`);
    await page.waitForFunction(
      () =>
        Number.isFinite(window.hermiteLab?.firstCurveFrameAt) &&
        !window.hermiteLab.warming &&
        document.querySelector('#matrix-tex .katex'),
    );
    await page.waitForTimeout(800);
    await browser.startTracing(page, {
      categories: ['devtools.timeline', 'toplevel', 'blink.user_timing', 'viz', 'cc', 'blink'],
    });
    await page.evaluate(scrubInPage, { n: N, warmup: W, selector: '#t' });
    const m = read(await browser.stopTracing());
    res[dir].push(m);
    console.log(`${dir} r${r + 1}: busy ${m.busy.toFixed(2)} cpu ${m.cpu.toFixed(2)} viz ${m.viz.toFixed(2)}`);
    await browser.close();
    await server.close();
  }
const names = new Set();
for (const d of dirs) for (const m of res[d]) for (const k of Object.keys(m.self)) names.add(k);
const rows = [...names]
  .map((k) => [
    k,
    ...dirs.map((d) => {
      const xs = res[d].map((m) => (m.self[k] ?? 0) / 1000 / N).sort((a, b) => a - b);
      return xs[Math.floor(xs.length / 2)];
    }),
  ])
  .filter((r) => Math.max(...r.slice(1)) > 0.08)
  .sort((x, y) => y[1] - x[1]);
for (const r of rows)
  console.log(
    r[0].padEnd(50),
    r
      .slice(1)
      .map((x) => x.toFixed(3).padStart(8))
      .join(''),
  );
const med = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
};
for (const d of dirs)
  console.log(
    `${d}: median busy ${med(res[d].map((m) => m.busy)).toFixed(2)} cpu ${med(res[d].map((m) => m.cpu)).toFixed(2)} viz ${med(res[d].map((m) => m.viz)).toFixed(2)}`,
  );
