// The update bench rows (npm run bench; alone: `node scripts/bench-update.mjs` on an existing
// dist/): what one update costs the page's main thread, read from a Chrome trace (Playwright's
// CDP tracing), so style recalcs and layouts the app causes are counted, not guessed.
// - t-scrub at 1920×1080: the t slider moved once per animation frame (its `input` event, the
//   path a pointer on the slider takes), main-thread ms per update = the union of the renderer
//   main thread's top-level tasks over the scrub / updates; with counts of style recalcs
//   (UpdateLayoutTree), layouts, and the forced ones among them (run inside script: the app read
//   layout after writing). The baseline row is a bare Canvas 2D page scrubbed the same way in the
//   same run (a slider, one readout, the curve drawn with bezierCurveTo): compare ratios.
// - clicker step change: PageDown pressed through the course, step 1 to the last; on screen = two
//   animation frames after the new step's title is in the page (a MutationObserver sees it), from
//   the key event's own timeStamp. At 1024×768 in projector mode and at 1920×1080. The first key
//   comes once the app's GL warm-up has run (the `hermite:gl-warmed` mark; app/stage.ts): in a
//   lecture the first slide is up for longer than the 1.5 s without a frame it waits for. A
//   diagnostic row presses from 0.5 s after load instead, before it (the pipelines the warm-up
//   builds are then built by the first step that draws each).
// - the same with every capability on (the issue's "both targets hold with every capability of
//   the later issues turned on"): the link EVERYTHING (the Derivatives workspace in Explore, the
//   equal-t and equal-distance dots, the curvature comb, the osculating circle, de Casteljau's
//   construction; docs/links.md), t-scrubbed at 1920×1080 and clicked through from step 1 with it
//   at both sizes (a step picks its own workspace; the link's overlays stay on where it lets them).
// Medians and p95/p90 of one run; times on this shared 2-core machine are noisy, counts are not.

const SCRUB_UPDATES = 120;
const SCRUB_WARMUP = 20;
/** Step 1 to the last step of the course (model/lessons/lecture.ts LAST_STEP = 22). */
const CLICKS = 21;
/** The link keys that turn every capability on (docs/links.md). */
export const EVERYTHING = 'view=derivatives&dots=1&comb=1&osc=1&casteljau=1';

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * (s.length - 1) + 0.5))];
};
const stats = (xs) =>
  xs.length === 0
    ? { median: Number.NaN, p90: Number.NaN, p95: Number.NaN, n: 0 }
    : { median: quantile(xs, 0.5), p90: quantile(xs, 0.9), p95: quantile(xs, 0.95), n: xs.length };

// Trace events inside script: a style recalc or layout nested in one was forced by the page.
const SCRIPT_EVENTS = new Set(['FunctionCall', 'EvaluateScript', 'FireAnimationFrame', 'EventDispatch', 'TimerFire']);
const CATEGORIES = ['devtools.timeline', 'toplevel', 'blink.user_timing'];

/**
 * Read a trace between the user-timing marks `from` and `to`: the page's renderer main thread
 * (the one that saw the marks), its busy time, and per-name counts and totals.
 */
export function readTrace(buffer, from, to) {
  const events = JSON.parse(buffer.toString()).traceEvents ?? [];
  const mark = (name) =>
    events.find((e) => e.name === name && (e.ph === 'R' || e.ph === 'I' || e.ph === 'n' || e.ph === 'b'));
  const a = mark(from);
  const b = mark(to);
  if (!a || !b) throw new Error(`trace has no marks ${from} / ${to}`);
  const { pid, tid } = a;
  const within = events.filter(
    (e) => e.pid === pid && e.tid === tid && e.ph === 'X' && e.ts >= a.ts && e.ts + (e.dur ?? 0) <= b.ts,
  );
  // Busy time: the union of the top-level tasks (they do not nest, but be safe).
  const tasks = within.filter((e) => e.cat.includes('toplevel')).sort((x, y) => x.ts - y.ts);
  let busy = 0;
  let end = -Infinity;
  let longest = 0;
  for (const t of tasks) {
    const s = Math.max(t.ts, end);
    const e2 = t.ts + t.dur;
    if (e2 > s) busy += e2 - s;
    end = Math.max(end, e2);
    longest = Math.max(longest, t.dur);
  }
  // CPU time (thread time) of the same tasks, and of the display compositor's (viz) tasks in the
  // same window: on 2 cores the compositor's software draw competes with the main thread.
  const cpuMs = tasks.reduce((sum, t) => sum + (t.tdur ?? 0), 0) / 1000;
  const viz = new Set(
    events
      .filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'VizCompositorThread')
      .map((e) => `${e.pid}:${e.tid}`),
  );
  const vizCpuMs =
    events
      .filter(
        (e) =>
          e.ph === 'X' &&
          viz.has(`${e.pid}:${e.tid}`) &&
          e.cat.includes('toplevel') &&
          e.ts >= a.ts &&
          e.ts + (e.dur ?? 0) <= b.ts,
      )
      .reduce((sum, e) => sum + (e.tdur ?? 0), 0) / 1000;
  const scripts = within.filter((e) => SCRIPT_EVENTS.has(e.name));
  const inScript = (e) => scripts.some((s) => s !== e && s.ts <= e.ts && s.ts + s.dur >= e.ts + e.dur);
  // Script time: the union of the script events (an input dispatched in a rAF callback nests).
  let scriptUs = 0;
  let scriptEnd = -Infinity;
  for (const e of [...scripts].sort((x, y) => x.ts - y.ts)) {
    const s = Math.max(e.ts, scriptEnd);
    if (e.ts + e.dur > s) scriptUs += e.ts + e.dur - s;
    scriptEnd = Math.max(scriptEnd, e.ts + e.dur);
  }
  const by = {};
  for (const e of within) {
    const k = e.name;
    by[k] ??= { n: 0, ms: 0, forced: 0 };
    by[k].n++;
    by[k].ms += e.dur / 1000;
    if ((k === 'Layout' || k === 'UpdateLayoutTree') && inScript(e)) by[k].forced++;
    // how much each layout had to lay out
    if (k === 'Layout') by[k].objects = (by[k].objects ?? 0) + (e.args?.beginData?.dirtyObjects ?? 0);
  }
  return {
    busyMs: busy / 1000,
    cpuMs,
    vizCpuMs,
    scriptMs: scriptUs / 1000,
    windowMs: (b.ts - a.ts) / 1000,
    longestTaskMs: longest / 1000,
    by,
  };
}

/** Per-update summary of a trace window of `updates` updates. */
function perUpdate(trace, updates) {
  const k = (name) => trace.by[name] ?? { n: 0, ms: 0, forced: 0 };
  const per = (x) => x / updates;
  return {
    mainMs: per(trace.busyMs),
    mainCpuMs: per(trace.cpuMs),
    vizCpuMs: per(trace.vizCpuMs),
    styleRecalcs: per(k('UpdateLayoutTree').n),
    forcedStyleRecalcs: per(k('UpdateLayoutTree').forced),
    layouts: per(k('Layout').n),
    layoutObjects: per(k('Layout').objects ?? 0),
    forcedLayouts: per(k('Layout').forced),
    ms: {
      script: per(trace.scriptMs),
      style: per(k('UpdateLayoutTree').ms),
      layout: per(k('Layout').ms),
      prePaint: per(k('PrePaint').ms),
      paint: per(k('Paint').ms),
      layerize: per(k('Layerize').ms),
      commit: per(k('Commit').ms),
    },
  };
}

// Runs in the page: move the t slider once per animation frame, `n` times, with marks around the
// timed part; resolves with the per-update times the page itself saw (rAF to rAF).
export function scrubInPage({ n, warmup, selector }) {
  const slider = document.querySelector(selector);
  if (!(slider instanceof HTMLInputElement)) throw new Error(`no slider ${selector}`);
  // DOM writes per update, and those that wrote an attribute its old value (style included).
  let records = 0;
  let same = 0;
  const count = (list) => {
    for (const r of list) {
      records++;
      if (r.type === 'attributes' && r.target.getAttribute(r.attributeName) === r.oldValue) same++;
    }
  };
  const mo = new MutationObserver(count);
  return new Promise((resolve) => {
    let i = 0;
    const step = () => {
      if (i === warmup) {
        performance.mark('scrub:start');
        mo.observe(document.body, {
          subtree: true,
          attributes: true,
          attributeOldValue: true,
          childList: true,
          characterData: true,
        });
      }
      if (i === warmup + n) {
        performance.mark('scrub:end');
        count(mo.takeRecords());
        mo.disconnect();
        resolve({ mutations: records / n, sameValueWrites: same / n });
        return;
      }
      // a triangle wave over [0.05, 0.95]: every update a new t
      const f = (i % 100) / 100;
      slider.value = String(0.05 + 0.9 * (f < 0.5 ? 2 * f : 2 - 2 * f));
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      i++;
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  });
}

// The baseline: a bare Canvas 2D page with a slider, a readout and the curve (a Hermite segment
// drawn as its Bézier), redrawn on each input in the next animation frame.
const BASELINE_PAGE = `<!doctype html><meta charset="utf-8"><style>body{margin:0;font:16px sans-serif}
canvas{display:block;width:100vw;height:80vh}</style>
<canvas id="c"></canvas><input id="t" type="range" min="0" max="1" step="0.001"><output id="v">0</output>
<script>
const c = document.getElementById('c'), v = document.getElementById('v'), s = document.getElementById('t');
const ctx = c.getContext('2d'); let pending = 0;
const draw = () => { pending = 0;
  const w = c.width = c.clientWidth, h = c.height = c.clientHeight, t = s.valueAsNumber;
  ctx.fillStyle = '#FBFBF8'; ctx.fillRect(0, 0, w, h); ctx.lineWidth = 5; ctx.strokeStyle = '#1F2430';
  ctx.beginPath(); ctx.moveTo(w * 0.2, h * 0.7); ctx.bezierCurveTo(w * 0.3, h * 0.1, w * 0.7, h * 0.1, w * 0.8, h * 0.6); ctx.stroke();
  const u = 1 - t, x = u*u*u*0.2 + 3*u*u*t*0.3 + 3*u*t*t*0.7 + t*t*t*0.8, y = u*u*u*0.7 + 3*u*u*t*0.1 + 3*u*t*t*0.1 + t*t*t*0.6;
  ctx.fillStyle = '#D55E00'; ctx.beginPath(); ctx.arc(x * w, y * h, 8, 0, 7); ctx.fill();
  v.textContent = t.toFixed(3); };
s.addEventListener('input', () => { if (!pending) pending = requestAnimationFrame(draw); });
</script>`;

export async function tracedScrub(browser, page, selector) {
  await browser.startTracing(page, { categories: CATEGORIES });
  const dom = await page.evaluate(scrubInPage, { n: SCRUB_UPDATES, warmup: SCRUB_WARMUP, selector });
  const buffer = await browser.stopTracing();
  return { ...perUpdate(readTrace(buffer, 'scrub:start', 'scrub:end'), SCRUB_UPDATES), ...dom };
}

const ready = (page) =>
  page.waitForFunction(
    () =>
      Number.isFinite(window.hermiteLab?.firstCurveFrameAt) &&
      !window.hermiteLab.warming &&
      document.querySelector('#matrix-tex .katex') !== null,
  );

// Runs in the page: from now on, each step change is timed from its key event to two animation
// frames after the new step title is in the page.
export function installStepProbe() {
  const title = document.getElementById('step-title');
  window.__steps = [];
  let keyAt = Number.NaN;
  window.addEventListener(
    'keydown',
    (e) => {
      if (e.key === 'PageDown' || e.key === 'PageUp') keyAt = e.timeStamp;
    },
    { capture: true },
  );
  new MutationObserver(() => {
    if (Number.isNaN(keyAt)) return;
    const from = keyAt;
    keyAt = Number.NaN;
    const inPage = performance.now();
    requestAnimationFrame(() =>
      requestAnimationFrame(() => {
        window.__steps.push({ inPageMs: inPage - from, onScreenMs: performance.now() - from, text: title.textContent });
      }),
    );
  }).observe(title, { childList: true, characterData: true, subtree: true });
}

/** The app's GL warm-up has run (app/stage.ts), or 15 s have gone. */
const warmed = (page) =>
  page
    .waitForFunction(() => performance.getEntriesByName('hermite:gl-warmed').length > 0, null, { timeout: 15_000 })
    .then(
      () => true,
      () => false,
    );

/**
 * Press PageDown CLICKS times from step 1 of the lecture, traced; latencies and per-step trace
 * counts. `early`: from 0.5 s after load, not waiting for the GL warm-up.
 */
async function clickerRun(browser, context, url, projector, extra = '', early = false) {
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(`${url}#step=1${projector ? '&projector=1' : ''}${extra ? `&${extra}` : ''}`);
  await ready(page);
  if (!early && !(await warmed(page))) console.error('[bench] no hermite:gl-warmed mark within 15 s');
  await page.evaluate(installStepProbe);
  await page.waitForTimeout(500);
  await browser.startTracing(page, { categories: CATEGORIES });
  await page.evaluate(() => performance.mark('steps:start'));
  for (let i = 0; i < CLICKS; i++) {
    await page.keyboard.press('PageDown');
    await page.waitForFunction((n) => window.__steps.length >= n, i + 1);
    await page.waitForTimeout(250);
  }
  await page.evaluate(() => performance.mark('steps:end'));
  const buffer = await browser.stopTracing();
  const steps = await page.evaluate(() => window.__steps);
  if (steps.length !== CLICKS || steps.at(-1)?.text === steps.at(-2)?.text)
    throw new Error(`the clicker did not step through the course: ${steps.map((x) => x.text).join(' | ')}`);
  await page.close();
  const trace = perUpdate(readTrace(buffer, 'steps:start', 'steps:end'), CLICKS);
  return { onScreen: stats(steps.map((s) => s.onScreenMs)), inPage: stats(steps.map((s) => s.inPageMs)), trace };
}

/** The rows (and results) of the update bench, on a browser already launched the bench's way. */
export async function benchUpdates(browser, url) {
  const big = await browser.newContext({ viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 });
  const base = await big.newPage();
  await base.setContent(BASELINE_PAGE);
  await base.waitForTimeout(300);
  const baseline = await tracedScrub(browser, base, '#t');
  await base.close();
  const page = await big.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(url);
  await ready(page);
  await page.waitForTimeout(500);
  const scrub = await tracedScrub(browser, page, '#t');
  // Diagnostic: the side column display:none, to split the stage's cost from the panels'.
  await page.addStyleTag({ content: '#panels { display: none !important; }' });
  await page.waitForTimeout(300);
  const scrubNoSide = await tracedScrub(browser, page, '#t');
  await page.close();
  // every capability on: the same scrub with the link's views and overlays shown
  const all = await big.newPage();
  all.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await all.goto(`${url}#${EVERYTHING}`);
  await ready(all);
  await all.waitForTimeout(500);
  const scrubAll = await tracedScrub(browser, all, '#t');
  await all.close();
  const clicker1080 = await clickerRun(browser, big, url, false);
  const clickerEarly1080 = await clickerRun(browser, big, url, false, '', true);
  const clickerAll1080 = await clickerRun(browser, big, url, false, EVERYTHING);
  await big.close();
  const small = await browser.newContext({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });
  const clicker768 = await clickerRun(browser, small, url, true);
  const clickerAll768 = await clickerRun(browser, small, url, true, EVERYTHING);
  await small.close();

  const f = (x) => x.toFixed(2);
  const counts = (u) =>
    `style ${f(u.styleRecalcs)} (forced ${f(u.forcedStyleRecalcs)}), layout ${f(u.layouts)} (forced ${f(u.forcedLayouts)}; ${f(u.layoutObjects)} objects)` +
    (u.mutations === undefined ? '' : `, DOM mutations ${f(u.mutations)} (same value ${f(u.sameValueWrites)})`);
  const split = (u) =>
    Object.entries(u.ms)
      .map(([k, v]) => `${k} ${f(v)}`)
      .join(', ');
  const clickRow = (name, c) => [
    [
      `CLICKER step change on screen ${name}, median / p90 ms (${c.onScreen.n} steps)`,
      `${f(c.onScreen.median)} / ${f(c.onScreen.p90)}`,
      'p90 ≤ 100',
      c.onScreen.p90 <= 100,
    ],
    ['  new title in the page, median / p90 ms', `${f(c.inPage.median)} / ${f(c.inPage.p90)}`, ''],
    [`  main thread per step ms; per step: ${counts(c.trace)}`, f(c.trace.mainMs), ''],
    [`  per step ms: ${split(c.trace)}`, '', ''],
  ];
  const cpuRow = '  per update, CPU ms: main thread / display compositor (viz thread; software draw of the damage)';
  const rows = [
    [
      `T-SCRUB main thread per update, 1920×1080 (${SCRUB_UPDATES} updates), ms`,
      f(scrub.mainMs),
      '≤ 8',
      scrub.mainMs <= 8,
    ],
    [`  per update: ${counts(scrub)}`, '', ''],
    [`  per update ms: ${split(scrub)}`, '', ''],
    [cpuRow, `${f(scrub.mainCpuMs)} / ${f(scrub.vizCpuMs)}`, ''],
    [
      '  baseline, a bare Canvas 2D page scrubbed the same way: main ms; ratio app / baseline',
      `${f(baseline.mainMs)}; ${f(scrub.mainMs / baseline.mainMs)}`,
      '',
    ],
    [`  baseline per update: ${counts(baseline)}`, '', ''],
    [`  diagnostic: side column display:none: main ms per update; ${counts(scrubNoSide)}`, f(scrubNoSide.mainMs), ''],
    ...clickRow('1024×768 projector', clicker768),
    ...clickRow('1920×1080', clicker1080),
    [
      '  diagnostic: 1920×1080 pressed from 0.5 s after load, before the GL warm-up, median / p90 ms',
      `${f(clickerEarly1080.onScreen.median)} / ${f(clickerEarly1080.onScreen.p90)}`,
      '',
    ],
    [
      `T-SCRUB with every capability on (${EVERYTHING}), main thread per update, 1920×1080, ms`,
      f(scrubAll.mainMs),
      '≤ 8',
      scrubAll.mainMs <= 8,
    ],
    [`  per update: ${counts(scrubAll)}`, '', ''],
    [cpuRow, `${f(scrubAll.mainCpuMs)} / ${f(scrubAll.vizCpuMs)}`, ''],
    ...clickRow('1024×768 projector, every capability on', clickerAll768),
    ...clickRow('1920×1080, every capability on', clickerAll1080),
  ];
  return {
    rows,
    results: {
      scrub,
      baseline,
      scrubNoSide,
      clicker768,
      clicker1080,
      clickerEarly1080,
      scrubAll,
      clickerAll768,
      clickerAll1080,
    },
  };
}

// Alone: serve the existing dist/ and print the rows.
if (import.meta.url === `file://${process.argv[1]}`) {
  const { launchChromium, serveBuild } = await import('./harness.mjs');
  const server = await serveBuild();
  const browser = await launchChromium(['--disable-gpu-compositing']);
  try {
    const { rows, results } = await benchUpdates(browser, server.url);
    for (const r of rows)
      console.log(`| ${r[0]} | ${r[1]} | ${r[2]} | ${r[2] === '' ? '' : r[3] ? 'met' : 'MISSED'} |`);
    if (process.env.BENCH_UPDATE_JSON) console.log(JSON.stringify(results, null, 2));
  } finally {
    await browser.close();
    await server.close();
  }
}
