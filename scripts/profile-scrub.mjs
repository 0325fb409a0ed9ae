// Diagnostic (not part of npm run bench): the update bench's t-scrub (scripts/bench-update.mjs:
// its own scrubInPage, 1920×1080, software compositing) under a CPU profile and a Chrome trace
// with the compositor's and GPU client's categories. Prints, per update: the main thread's exclusive time by trace
// event (script, style, layout, paint, the commit and the WebGL canvas's readback in it), and the
// script's time by the app's parts (inclusive time of named functions, from the CPU profile),
// then the top functions by self time. Run on an unminified build so the names survive:
// `npx vite build --minify false --outDir /tmp/hermite-prof` then
// `PROFILE_DIST=/tmp/hermite-prof node scripts/profile-scrub.mjs` (default dist/).
// PROFILE_SIDE_HIDDEN=1 hides the side column first, as the bench's diagnostic row does;
// PROFILE_HASH=… opens that link (e.g. the bench's EVERYTHING: view=derivatives&dots=1&comb=1&osc=1&casteljau=1).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { scrubInPage } from './bench-update.mjs';
import { benchContext, launchChromium, openAppPage, serveBuild } from './harness.mjs';

const UPDATES = Number(process.env.PROFILE_UPDATES ?? 200);
const WARMUP = 20;
const TOP = Number(process.env.PROFILE_TOP ?? 30);
const CATEGORIES = ['devtools.timeline', 'toplevel', 'blink.user_timing', 'cc', 'gpu', 'blink', 'v8'];

/** The app's parts a scrub update runs, by the function names that enter them (inclusive time). */
const PARTS = [
  ['frame (compose.ts frame callback: everything below)', /^frame$/, /app\/compose/],
  ['canvas labels (canvasLabels update)', /^update$/, /ui\/canvas\/canvasLabels/],
  ['  label placement (placeLabels)', /^placeLabels$/],
  ['panels update (panels.ts)', /^update$/, /ui\/panels\/panels\.ts/],
  ['  typeset panels: slot patches (texPanel fill)', /^fill$/, /ui\/kit\/texPanel/],
  ['  speech twins', /^update$/, /ui\/kit\/speech/],
  ['  plots', /^update$/, /ui\/plots\//],
  ['  toolbar readouts', /^update$/, /ui\/panels\/toolbar/],
  ['  derivatives and de Casteljau panels', /^update$/, /ui\/panels\/(derivativesPanel|casteljauPanel)/],
  ['display list', /^fillDisplayList$/],
  ['renderer draw (GL submit)', /^draw$/, /render\/gl\/renderer/],
  ['address / autosave (session flush, write)', /^(flush|write)$/, /ui\/session\/session/],
];

/** Exclusive (self) time per event name on one thread's X events, in µs. */
function selfByName(events) {
  const sorted = [...events].sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  // a frame is finished (its children counted) when it is popped
  const all = [];
  const st = [];
  for (const e of sorted) {
    while (st.length && st[st.length - 1].end <= e.ts) all.push(st.pop());
    const p = st[st.length - 1];
    const f = { e, end: e.ts + e.dur, child: 0 };
    if (p) p.child += Math.min(e.dur, p.end - e.ts);
    st.push(f);
  }
  all.push(...st);
  const self = new Map();
  for (const f of all) self.set(f.e.name, (self.get(f.e.name) ?? 0) + f.e.dur - f.child);
  return self;
}

function readTrace(buffer) {
  const events = JSON.parse(buffer.toString()).traceEvents ?? [];
  const a = events.find((e) => e.name === 'scrub:start');
  const b = events.find((e) => e.name === 'scrub:end');
  if (!a || !b) throw new Error('no marks');
  const threads = new Map(
    events.filter((e) => e.name === 'thread_name').map((e) => [`${e.pid}/${e.tid}`, e.args?.name ?? '?']),
  );
  const inWindow = events.filter((e) => e.ph === 'X' && e.ts >= a.ts && e.ts + (e.dur ?? 0) <= b.ts);
  const main = inWindow.filter((e) => e.pid === a.pid && e.tid === a.tid);
  const mainSelf = selfByName(main);
  // busy time of the other threads' top-level tasks
  const busy = new Map();
  for (const e of inWindow) {
    if (e.pid === a.pid && e.tid === a.tid) continue;
    if (!e.cat.includes('toplevel')) continue;
    const k = threads.get(`${e.pid}/${e.tid}`) ?? `${e.pid}/${e.tid}`;
    busy.set(k, (busy.get(k) ?? 0) + e.dur);
  }
  // named events' inclusive time on the main thread (readback and commit pieces)
  const incl = new Map();
  for (const e of main) incl.set(e.name, (incl.get(e.name) ?? 0) + e.dur);
  return { mainSelf, busy, incl, windowUs: b.ts - a.ts };
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
/** Per generated line (0-based) of a bundle, the source file its first mapping names (from its .map). */
function lineSources(mapPath) {
  if (!existsSync(mapPath)) return null;
  const map = JSON.parse(readFileSync(mapPath, 'utf8'));
  const lines = [];
  let src = 0;
  for (const line of map.mappings.split(';')) {
    let first = null;
    for (const seg of line.split(',')) {
      if (!seg) continue;
      const vals = [];
      let v = 0;
      let shift = 0;
      for (const ch of seg) {
        const d = B64.indexOf(ch);
        v += (d & 31) << shift;
        if (d & 32) shift += 5;
        else {
          vals.push(v & 1 ? -(v >> 1) : v >> 1);
          v = 0;
          shift = 0;
        }
      }
      if (vals.length >= 4) {
        src += vals[1];
        if (first === null) first = src;
      }
    }
    lines.push(first === null ? null : (map.sources[first] ?? null));
  }
  return lines;
}
const sourceMaps = new Map();
/** The source file (src/…) of a profile call frame, or its bundle's name. */
function sourceOf(cf) {
  if (!cf.url) return '(native)';
  const file = cf.url.split('/').pop();
  if (!sourceMaps.has(file)) sourceMaps.set(file, lineSources(join(outDir, 'assets', `${file}.map`)));
  const lines = sourceMaps.get(file);
  const s = lines?.[cf.lineNumber];
  return s ? s.replace(/^(\.\.\/)+/, '') : file;
}

function profileParts(profile) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const self = new Map();
  const parts = new Map(PARTS.map(([name]) => [name, 0]));
  const totalByFn = new Map();
  const byModule = new Map();
  const selfByModule = new Map();
  const dt = profile.timeDeltas;
  for (let i = 0; i < profile.samples.length; i++) {
    const ms = (dt[i] ?? 0) / 1000;
    const leaf = byId.get(profile.samples[i]);
    const f = leaf.callFrame;
    const key = `${f.functionName || '(anonymous)'} ${sourceOf(f)}`;
    self.set(key, (self.get(key) ?? 0) + ms);
    // walk up once, counting each part and each function at most once per sample
    const seenParts = new Set();
    const seenFns = new Set();
    const seenMods = new Set();
    const leafMod = sourceOf(f);
    selfByModule.set(leafMod, (selfByModule.get(leafMod) ?? 0) + ms);
    for (let id = leaf.id; id !== undefined; id = parent.get(id)) {
      const cf = byId.get(id).callFrame;
      const fk = `${cf.functionName || '(anonymous)'} ${sourceOf(cf)}`;
      const mod = sourceOf(cf);
      if (!seenMods.has(mod)) {
        seenMods.add(mod);
        byModule.set(mod, (byModule.get(mod) ?? 0) + ms);
      }
      if (!seenFns.has(fk)) {
        seenFns.add(fk);
        totalByFn.set(fk, (totalByFn.get(fk) ?? 0) + ms);
      }
      for (const [name, fn, url] of PARTS) {
        if (seenParts.has(name)) continue;
        if (fn.test(cf.functionName) && (!url || url.test(sourceOf(cf)))) {
          seenParts.add(name);
          parts.set(name, parts.get(name) + ms);
        }
      }
    }
  }
  return { self, parts, totalByFn, byModule, selfByModule };
}

const outDir = process.env.PROFILE_DIST ?? 'dist';
const server = await serveBuild({ outDir });
const browser = await launchChromium(['--disable-gpu-compositing']);
try {
  const context = await benchContext(browser);
  const hash = process.env.PROFILE_HASH;
  const page = await openAppPage(context, hash ? `${server.url}#${hash}` : server.url, { typeset: true });
  if (process.env.PROFILE_SIDE_HIDDEN) await page.addStyleTag({ content: '#panels { display: none !important; }' });
  await page.waitForTimeout(500);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  await browser.startTracing(page, { categories: CATEGORIES });
  await cdp.send('Profiler.start');
  await page.evaluate(scrubInPage, { n: UPDATES, warmup: WARMUP, selector: '#t' });
  const { profile } = await cdp.send('Profiler.stop');
  const buffer = await browser.stopTracing();
  writeFileSync(join(tmpdir(), 'hermite-scrub.cpuprofile'), JSON.stringify(profile));
  writeFileSync(join(tmpdir(), 'hermite-scrub.trace.json'), buffer);
  const t = readTrace(buffer);
  const per = (us) => (us / 1000 / UPDATES).toFixed(3);
  console.log(`window ${per(t.windowUs)} ms per update (${UPDATES} updates)`);
  console.log('\nmain thread, exclusive ms per update by trace event:');
  for (const [k, v] of [...t.mainSelf.entries()].sort((x, y) => y[1] - x[1]).slice(0, TOP))
    console.log(`  ${per(v).padStart(8)}  ${k}`);
  console.log('\nmain thread, inclusive ms per update (selected):');
  for (const k of [
    'ThreadControllerImpl::RunTask',
    'RunTask',
    'FireAnimationFrame',
    'EventDispatch',
    'FunctionCall',
    'UpdateLayoutTree',
    'Layout',
    'PrePaint',
    'Paint',
    'Layerize',
    'Commit',
    'ProxyMain::BeginMainFrame::commit',
    'LayerTreeHost::DoUpdateLayers',
    'LayerTreeHost::UpdateLayers',
    'DrawingBuffer::PrepareTransferableResource',
    'DrawingBuffer::PrepareTransferableResourceInternal',
    'GLES2::ReadPixels',
    'GLES2Implementation::ReadPixels',
    'GLES2Implementation::Finish',
    'WebGLRenderingContextBase::PrepareTransferableResource',
  ])
    if (t.incl.has(k)) console.log(`  ${per(t.incl.get(k)).padStart(8)}  ${k}`);
  console.log('\nother threads, top-level busy ms per update:');
  for (const [k, v] of [...t.busy.entries()].sort((x, y) => y[1] - x[1]).slice(0, 8))
    console.log(`  ${per(v).padStart(8)}  ${k}`);
  const p = profileParts(profile);
  const pm = (ms) => (ms / UPDATES).toFixed(3).padStart(8);
  console.log('\nscript by part (CPU profile, inclusive ms per update):');
  for (const [k, v] of p.parts) console.log(`  ${pm(v)}  ${k}`);
  console.log('\nscript by source module, inclusive / self ms per update:');
  for (const [k, v] of [...p.byModule.entries()].sort((x, y) => y[1] - x[1]).slice(0, TOP * 2))
    console.log(`  ${pm(v)} ${pm(p.selfByModule.get(k) ?? 0)}  ${k}`);
  console.log('\ntop functions by inclusive time (ms per update):');
  for (const [k, v] of [...p.totalByFn.entries()].sort((x, y) => y[1] - x[1]).slice(0, TOP * 2))
    console.log(`  ${pm(v)}  ${k}`);
  console.log('\ntop functions by self time (ms per update):');
  for (const [k, v] of [...p.self.entries()].sort((x, y) => y[1] - x[1]).slice(0, TOP)) console.log(`  ${pm(v)}  ${k}`);
} finally {
  await browser.close();
  await server.close();
}
