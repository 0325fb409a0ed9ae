// Diagnostic (not part of npm run bench): the bench's 1 000-knot import and nudge (PROFILE_KNOTS
// knots), each under a CPU profile (written to $TMPDIR/hermite-import.cpuprofile and
// hermite-nudge.cpuprofile: open them in Chrome DevTools) and a Chrome trace. Prints every
// main-thread task of 50 ms or more with what it spent its time on (script, style, layout, paint,
// the compositor commit, which waits for the GPU process in software compositing) and what the
// other threads did meanwhile, then the self time per function and the total time per function in
// each long task (PROFILE_TOP rows). Run on a built dist/ (`npx vite build --minify false` keeps
// the names).
import { writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { benchImportSteps } from './bench-spline.mjs';
import { benchContext, launchChromium, serveBuild } from './harness.mjs';

/** The top `n` functions by self time (ms) in a CDP profile. */
function selfTimes(profile, n = 25) {
  const byId = new Map(profile.nodes.map((node) => [node.id, node]));
  const self = new Map();
  const dt = profile.timeDeltas;
  for (let i = 0; i < profile.samples.length; i++) {
    const node = byId.get(profile.samples[i]);
    const f = node.callFrame;
    const key = `${f.functionName || '(anonymous)'} ${f.url.split('/').pop()}:${f.lineNumber + 1}`;
    self.set(key, (self.get(key) ?? 0) + (dt[i] ?? 0) / 1000);
  }
  return [...self.entries()].sort((a, b) => b[1] - a[1]).slice(0, n);
}

const SHOWN = new Set([
  'FunctionCall',
  'EvaluateScript',
  'TimerFire',
  'FireAnimationFrame',
  'EventDispatch',
  'UpdateLayoutTree',
  'Layout',
  'PrePaint',
  'Paint',
  'Layerize',
  'Commit',
  'MinorGC',
  'MajorGC',
  'ParseHTML',
  'HitTest',
  'IntersectionObserverController::computeIntersections',
  'ScrollIntoView',
  'RasterTask',
]);

/** Per long task (≥ 50 ms) on the page's main thread: its length and its children's time by event name. */
function longTasks(traceBuffer) {
  const events = JSON.parse(traceBuffer.toString()).traceEvents;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const mine = events.filter((e) => e.pid === main?.pid && e.tid === main?.tid && e.ph === 'X');
  const tasks = mine.filter((e) => e.name === 'RunTask' && e.dur >= 50_000);
  const threads = new Map(
    events.filter((e) => e.name === 'thread_name').map((e) => [`${e.pid}/${e.tid}`, e.args?.name ?? '?']),
  );
  return tasks.map((t) => {
    // What the other threads (compositor, GPU, raster) were busy with meanwhile: top-level events only.
    const busy = new Map();
    for (const e of events) {
      if (e.ph !== 'X' || (e.pid === main?.pid && e.tid === main?.tid)) continue;
      if (e.name !== 'ThreadControllerImpl::RunTask' && e.name !== 'RunTask') continue;
      const a = Math.max(e.ts, t.ts);
      const b = Math.min(e.ts + e.dur, t.ts + t.dur);
      if (b <= a) continue;
      const k = threads.get(`${e.pid}/${e.tid}`) ?? `${e.pid}/${e.tid}`;
      busy.set(k, (busy.get(k) ?? 0) + (b - a) / 1000);
    }
    const others = [...busy.entries()].sort((x, y) => y[1] - x[1]).slice(0, 6);
    const line = `${taskLine(t, mine)}\n      other threads busy: ${others.map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ')}`;
    return { from: t.ts, to: t.ts + t.dur, line };
  });
}

/** A task's length and the time of the events inside it, by name (the SHOWN ones). */
function taskLine(t, mine) {
  const inside = mine.filter((e) => e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur);
  const by = new Map();
  for (const e of inside) by.set(e.name, (by.get(e.name) ?? 0) + e.dur / 1000);
  const top = [...by.entries()].filter(([k]) => SHOWN.has(k)).sort((a, b) => b[1] - a[1]);
  return `${(t.dur / 1000).toFixed(0)} ms: ${top.map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ')}`;
}

/** The top `n` functions by total (inclusive) time, ms, counting each function once per stack. */
function totalTimes(profile, n = 40, from = -Infinity, to = Infinity) {
  const byId = new Map(profile.nodes.map((node) => [node.id, node]));
  const parent = new Map();
  for (const node of profile.nodes) for (const c of node.children ?? []) parent.set(c, node.id);
  const key = (f) => `${f.functionName || '(anonymous)'} ${f.url.split('/').pop()}:${f.lineNumber + 1}`;
  const total = new Map();
  let at = profile.startTime;
  for (let i = 0; i < profile.samples.length; i++) {
    at += profile.timeDeltas[i] ?? 0;
    if (at < from || at > to) continue;
    const seen = new Set();
    for (let id = profile.samples[i]; id !== undefined; id = parent.get(id)) {
      const k = key(byId.get(id).callFrame);
      if (seen.has(k)) continue;
      seen.add(k);
      total.set(k, (total.get(k) ?? 0) + (profile.timeDeltas[i] ?? 0) / 1000);
    }
  }
  return [...total.entries()]
    .filter(([k]) => !k.startsWith('('))
    .sort((a, b) => b[1] - a[1])
    .slice(0, n);
}

const server = await serveBuild();
const browser = await launchChromium(['--disable-gpu-compositing']);
try {
  const context = await benchContext(browser);
  const result = await benchImportSteps(
    context,
    server.url,
    async (name, page, run) => {
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Profiler.enable');
      await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
      await cdp.send('Profiler.start');
      await browser.startTracing(page, {
        categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'toplevel', 'blink'],
      });
      await run();
      const trace = await browser.stopTracing();
      const { profile } = await cdp.send('Profiler.stop');
      console.log(`\n${name}: long tasks`);
      const tasks = longTasks(trace);
      for (const t of tasks) console.log(`  ${t.line}`);
      writeFileSync(join(tmpdir(), `hermite-${name}.cpuprofile`), JSON.stringify(profile));
      console.log(`\n${name}: self ms`);
      for (const [k, v] of selfTimes(profile)) console.log(`  ${v.toFixed(1).padStart(8)}  ${k}`);
      const top = Number(process.env.PROFILE_TOP ?? 30);
      for (const t of tasks) {
        console.log(`${name}: total ms in the task of ${t.line.split(':')[0]}`);
        for (const [k, v] of totalTimes(profile, top, t.from, t.to)) console.log(`  ${v.toFixed(1).padStart(8)}  ${k}`);
      }
      await cdp.detach();
    },
    Number(process.env.PROFILE_KNOTS ?? 1000),
  );
  console.log(result);
} finally {
  await browser.close();
  await server.close();
}
