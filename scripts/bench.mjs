// npm run bench: drive the production build in headless Chromium (SwiftShader) at 1920×1080,
// DPR 1, and measure a synthetic drag. Prints a table and writes bench/results.json.
//
// The browser runs as Chrome does on a machine without a GPU: WebGL on SwiftShader, the page
// composited and rasterised in software (--disable-gpu-compositing). Chromium's docs/gpu/
// swiftshader.md calls this "SwiftShader as the WebGL fallback": Chrome "runs in all software
// mode and only uses SwiftShader to render WebGL content". The tests' flags alone make SwiftShader
// the GL driver for everything (the GPU-less bots' mode), where compositing each frame of this
// page costs ~45 ms more than in software (measured: a one-text-node change per frame runs at
// 64 ms a frame there, 17 ms here); the last rows repeat the 100-segment drag in that mode as a
// diagnostic. BENCH_GPU_COMPOSITING=1 runs the whole bench in the bots' mode.
// Numbers are medians and p95 over the frames of ONE run; compare ratios, not absolute ms
// (2 shared cores, software GL).
import { mkdirSync, writeFileSync } from 'node:fs';
import { benchModel } from './bench-model.mjs';
import { benchCombRows, benchSplineDragRows, benchSplines } from './bench-spline.mjs';
import { benchUpdates } from './bench-update.mjs';
import { buildSizeRows } from './buildSize.mjs';
import {
  benchContext,
  launchChromium,
  quantile,
  SOFTWARE_COMPOSITING,
  serveBuild,
  startMarks,
  waitAppReady,
} from './harness.mjs';

const FRAMES = 300;
const WARMUP = 30;

// Installed before any page script: when the first animation frame runs, and whether the SVG
// stand-in had the curve up then (rendering is blocked until the first curve frame is drawn).
function firstFrameProbe() {
  requestAnimationFrame(() => {
    const host = document.getElementById('stand-in');
    window.__firstFrame = { at: performance.now(), curvePaths: host?.querySelectorAll('svg .curves path').length ?? 0 };
  });
}

// Installed before any page script: counts bytes handed to GL buffers/textures, uniform bytes and
// draw calls, so "geometry stays on the GPU" is measured, not claimed.
function instrumentGL() {
  const counters = { bufferBytes: 0, textureBytes: 0, uniformBytes: 0, drawCalls: 0 };
  window.__glCounters = counters;
  const proto = WebGL2RenderingContext.prototype;
  const sizeOf = (data) =>
    typeof data === 'number' ? data : data && typeof data.byteLength === 'number' ? data.byteLength : 0;
  const wrap = (name, count) => {
    const original = proto[name];
    if (typeof original !== 'function') return;
    proto[name] = function (...args) {
      count(args);
      return original.apply(this, args);
    };
  };
  wrap('bufferData', (a) => {
    counters.bufferBytes += sizeOf(a[1]);
  });
  // WebGL2's (…, srcData, srcOffset, length) overloads send a sub-range: count what is sent.
  const sent = (data, offset, length) => {
    if (!data || typeof data !== 'object' || !('byteLength' in data)) return sizeOf(data);
    const per = data.BYTES_PER_ELEMENT ?? 1;
    if (typeof length === 'number' && length > 0) return length * per;
    return data.byteLength - (typeof offset === 'number' ? offset * per : 0);
  };
  wrap('bufferSubData', (a) => {
    counters.bufferBytes += sent(a[2], a[3], a[4]);
  });
  for (const n of ['texImage2D', 'texSubImage2D', 'texImage3D', 'texSubImage3D']) {
    wrap(n, (a) => {
      for (const x of a) counters.textureBytes += x && typeof x === 'object' && 'byteLength' in x ? x.byteLength : 0;
    });
  }
  for (const n of Object.getOwnPropertyNames(proto)) {
    const m = /^uniform(Matrix)?([234])(x[234])?([fiu])v?$/.exec(n);
    if (!m) continue;
    const floats = m[1] ? Number(m[2]) * Number(m[3] ? m[3].slice(1) : m[2]) : Number(m[2]);
    const single = /^uniform[1234][fiu]$/.test(n) ? Number(m[2]) : 0;
    wrap(n, (a) => {
      const i = a.findIndex((x) => x && typeof x === 'object' && 'length' in x);
      counters.uniformBytes += i >= 0 ? sent(a[i], a[i + 1], a[i + 2]) : 4 * (single || floats);
    });
  }
  for (const n of ['uniform1f', 'uniform1i', 'uniform1ui', 'uniform1fv', 'uniform1iv']) {
    wrap(n, (a) => {
      const data = a[1];
      counters.uniformBytes += data && typeof data === 'object' ? sent(data, a[2], a[3]) : 4;
    });
  }
  for (const n of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    wrap(n, () => {
      counters.drawCalls++;
    });
  }
}

// Runs in the page: a synthetic drag of p0 around a circle, FRAMES frames, each
// state update + draw + GL sync (a 1-pixel readPixels waits for the GPU).
function measureDrag({ frames, warmup, segments }) {
  const app = window.hermiteLab;
  const gl = app.gl;
  app.setCurveSegments(segments);
  const c = window.__glCounters;
  const px = new Uint8Array(4);
  const frameMs = [];
  const jsMs = [];
  let buffer0 = 0;
  let uniform0 = 0;
  let draws0 = 0;
  for (let i = 0; i < frames + warmup; i++) {
    if (i === warmup) {
      buffer0 = c.bufferBytes + c.textureBytes;
      uniform0 = c.uniformBytes;
      draws0 = c.drawCalls;
    }
    const a = (i / 60) * Math.PI * 2;
    const t0 = performance.now();
    app.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.5 + 0.3 * Math.cos(a), -0.2 + 0.3 * Math.sin(a)] });
    app.drawNow();
    const t1 = performance.now();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const t2 = performance.now();
    if (i >= warmup) {
      jsMs.push(t1 - t0);
      frameMs.push(t2 - t0);
    }
  }
  return {
    frameMs,
    jsMs,
    bufferBytesPerFrame: (c.bufferBytes + c.textureBytes - buffer0) / frames,
    uniformBytesPerFrame: (c.uniformBytes - uniform0) / frames,
    drawCallsPerFrame: (c.drawCalls - draws0) / frames,
  };
}

// Runs in the page: the same curve, same width, drawn with Canvas 2D at the GL canvas's size.
function measureCanvas2D({ frames, warmup, widthCss }) {
  const app = window.hermiteLab;
  const glCanvas = app.gl.canvas;
  const canvas = document.createElement('canvas');
  canvas.width = glCanvas.width;
  canvas.height = glCanvas.height;
  const ctx = canvas.getContext('2d');
  const v = app.view;
  const frameMs = [];
  const k = app.store.state.scene.spline.knots; // the lecture's segment: knot 0 → knot 1
  const g = { p0: k[0].p, p1: k[1].p, dp0: k[0].out, dp1: k[1].in };
  for (let i = 0; i < frames + warmup; i++) {
    const a = (i / 60) * Math.PI * 2;
    const p0 = [-1.5 + 0.3 * Math.cos(a), -0.2 + 0.3 * Math.sin(a)];
    const t0 = performance.now();
    // The cubic as a Bézier (p0, p0 + p′0/3, p1 − p′1/3, p1), the 2D API's native curve.
    const pts = [
      p0,
      [p0[0] + g.dp0[0] / 3, p0[1] + g.dp0[1] / 3],
      [g.p1[0] - g.dp1[0] / 3, g.p1[1] - g.dp1[1] / 3],
      g.p1,
    ];
    const css = pts.map(([x, y]) => [
      (v.cssWidth / 2 + (x - v.centerX) * v.cssPerUnit) * v.dpr,
      (v.cssHeight / 2 - (y - v.centerY) * v.cssPerUnit) * v.dpr,
    ]);
    ctx.fillStyle = '#FBFBF8';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.lineWidth = widthCss * v.dpr;
    ctx.lineCap = 'round';
    ctx.strokeStyle = '#1F2430';
    ctx.beginPath();
    ctx.moveTo(css[0][0], css[0][1]);
    ctx.bezierCurveTo(css[1][0], css[1][1], css[2][0], css[2][1], css[3][0], css[3][1]);
    ctx.stroke();
    ctx.getImageData(0, 0, 1, 1); // sync, as readPixels does for GL
    if (i >= warmup) frameMs.push(performance.now() - t0);
  }
  return { frameMs };
}

// Runs in the page opened with #renderer=2d: the same synthetic drag drawn by the app's Canvas 2D
// renderer (grid, curve, arrows, handles, p(t): the whole default scene), synced per frame.
function measureDrag2d({ frames, warmup }) {
  const app = window.hermiteLab;
  const ctx = app.canvas.getContext('2d');
  const frameMs = [];
  for (let i = 0; i < frames + warmup; i++) {
    const a = (i / 60) * Math.PI * 2;
    const t0 = performance.now();
    app.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.5 + 0.3 * Math.cos(a), -0.2 + 0.3 * Math.sin(a)] });
    app.drawNow();
    ctx.getImageData(0, 0, 1, 1); // wait for the raster, as readPixels does for GL
    if (i >= warmup) frameMs.push(performance.now() - t0);
  }
  return { renderer: app.renderer, frameMs };
}

const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
// performance.now() is coarsened to 0.1 ms here, so per-frame JS times are also reported as means.
const stats = (xs) => ({ median: quantile(xs, 0.5), p95: quantile(xs, 0.95), mean: mean(xs), n: xs.length });

const BOT_MODE = process.env.BENCH_GPU_COMPOSITING === '1';
const WARM_PAGES = 7;
// The model rows first, in Node, before the browser takes the cores.
const modelRows = await benchModel();
const server = await serveBuild();
const browser = await launchChromium(BOT_MODE ? [] : SOFTWARE_COMPOSITING);
let results;
try {
  const context = await benchContext(browser);
  await context.addInitScript(instrumentGL);
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await context.addInitScript(firstFrameProbe);
  // Which JavaScript the opening page fetches (the build-size rows weigh it).
  const requested = [];
  page.on('request', (r) => requested.push(r.url()));
  await page.goto(server.url);
  await page.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt));
  // Every page's start marks (harness.mjs startMarks: "on screen" is the first contentful paint,
  // which has the curve in it; `inFirstPaint` checks that on every page).
  const ready = (p) => waitAppReady(p, { painted: true });
  await ready(page);
  const cold = await page.evaluate(startMarks);
  // The opening page has loaded what it shows once its matrix is typeset and the network is quiet
  // (so a chunk asked for just after the first frames, KaTeX's say, is counted).
  await page.waitForSelector('#matrix-tex .katex', { state: 'attached' });
  await page.waitForLoadState('networkidle');
  const buildSize = buildSizeRows(requested.filter((u) => u.endsWith('.js')));
  // Warm: further navigations in the same browser (the GPU process is up, the build cached), one
  // at a time, each page left until its GL view shows; medians over WARM_PAGES. Two kinds: the
  // tab that shows the app opens its link again (a reload, a link followed in place: the row with
  // the target), and a new tab each time, where Chrome also sets up the tab itself.
  const warm = [];
  const tab = await context.newPage();
  for (let i = 0; i < WARM_PAGES; i++) {
    await tab.goto(server.url);
    await ready(tab);
    warm.push(await tab.evaluate(startMarks));
    await new Promise((r) => setTimeout(r, 300));
  }
  await tab.close();
  const warmNewTab = [];
  for (let i = 0; i < WARM_PAGES; i++) {
    const p2 = await context.newPage();
    await p2.goto(server.url);
    await ready(p2);
    warmNewTab.push(await p2.evaluate(startMarks));
    await p2.close();
    await new Promise((r) => setTimeout(r, 300));
  }
  const warmStat = (k, pages = warm) => stats(pages.map((w) => w[k]));
  const warmDrawn = warmStat('drawn');
  const warmOnScreen = warmStat('onScreen');
  const warmPanels = warmStat('panels');
  const warmGlShown = warmStat('glShown');
  const warmGetContext = warmStat('getContextMs');
  const newTabOnScreen = warmStat('onScreen', warmNewTab);
  const newTabDrawn = warmStat('drawn', warmNewTab);
  const startPages = [cold, ...warm, ...warmNewTab];
  const inFirstPaint = startPages.filter((w) => w.inFirstPaint).length;
  const renderer = await page.evaluate(() => {
    const gl = window.hermiteLab.gl;
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return String(ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  });
  const canvasSize = await page.evaluate(() => [
    window.hermiteLab.gl.drawingBufferWidth,
    window.hermiteLab.gl.drawingBufferHeight,
  ]);

  const n64 = await page.evaluate(measureDrag, { frames: FRAMES, warmup: WARMUP, segments: 64 });
  const n4096 = await page.evaluate(measureDrag, { frames: FRAMES, warmup: WARMUP, segments: 4096 });
  const dflt = await page.evaluate(measureDrag, { frames: FRAMES, warmup: WARMUP, segments: 256 });
  const c2d = await page.evaluate(measureCanvas2D, { frames: FRAMES, warmup: WARMUP, widthCss: 5 });
  const page2d = await context.newPage();
  await page2d.goto(`${server.url}#renderer=2d`);
  await page2d.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt));
  const drag2d = await page2d.evaluate(measureDrag2d, { frames: FRAMES, warmup: WARMUP });
  if (drag2d.renderer !== '2d') throw new Error(`#renderer=2d page drew with ${drag2d.renderer}`);
  await page2d.close();

  // A real drag of p0 through the pointer path (Playwright mouse → pointer events → intents →
  // one rAF per frame → panels + canvas), all panels visible, GPU-synced per frame.
  await page.evaluate(() => window.hermiteLab.setCurveSegments(256));
  await page.waitForSelector('#matrix-tex .katex', { state: 'attached' });
  const pointerDrag = async () => {
    const start = await page.evaluate(() => {
      const app = window.hermiteLab;
      const r = app.gl.canvas.getBoundingClientRect();
      const g = { p0: app.store.state.scene.spline.knots[0].p };
      const v = app.view;
      return [
        r.left + v.cssWidth / 2 + (g.p0[0] - v.centerX) * v.cssPerUnit,
        r.top + v.cssHeight / 2 - (g.p0[1] - v.centerY) * v.cssPerUnit,
      ];
    });
    await page.mouse.move(start[0], start[1]);
    await page.mouse.down();
    await page.evaluate(() => window.hermiteLabRecorder.start(true));
    const c0 = await page.evaluate(() => ({ ...window.__glCounters, frames: window.hermiteLab.loop.frames }));
    for (let i = 1; i <= FRAMES; i++) {
      const a = (i / 60) * Math.PI * 2;
      await page.mouse.move(start[0] + 60 * Math.sin(a), start[1] - 40 + 40 * Math.cos(a));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
    }
    const c1 = await page.evaluate(() => ({ ...window.__glCounters, frames: window.hermiteLab.loop.frames }));
    const rec = await page.evaluate(() => window.hermiteLabRecorder.stop());
    await page.mouse.up();
    const n = c1.frames - c0.frames;
    const names = ['toolbar', 'basis plot', 'coord plot', 'table', 'handles', 'TeX + lecture + tools'];
    return {
      frames: n,
      panelPartsMeanMs: Object.fromEntries(names.map((k, i) => [k, (rec.partsMs[i] ?? 0) / rec.frameMs.length])),
      frameMs: stats(rec.frameMs),
      panelsMs: stats(rec.panelsMs),
      drawMs: stats(rec.drawMs),
      bufferBytesPerFrame: (c1.bufferBytes + c1.textureBytes - c0.bufferBytes - c0.textureBytes) / n,
      uniformBytesPerFrame: (c1.uniformBytes - c0.uniformBytes) / n,
      drawCallsPerFrame: (c1.drawCalls - c0.drawCalls) / n,
    };
  };
  const pointer = await pointerDrag();
  // Diagnostic, same run: the typeset maths hidden, to show what repainting it costs.
  await page.addStyleTag({ content: '.tex { display: none !important; }' });
  const pointerNoTex = await pointerDrag();

  // Splines of 10 … 1 000 segments (bench-spline.mjs).
  const splines = await benchSplines(context, server.url);
  // The same drag and Play with the curvature comb on (~40 s; bench-comb.mjs runs them alone, for A/B).
  const combRows = await benchCombRows(context, server.url);
  // The t-scrub and the clicker step change, read from Chrome traces (bench-update.mjs), with no
  // other page open: the rows above leave theirs (the pointer drag's 256-segment curve), and
  // `node scripts/bench-update.mjs` measures alone too.
  await context.close();
  const updates = await benchUpdates(browser, server.url);
  // Diagnostic: the 100-segment drag again, SwiftShader compositing the page too (the tests' mode).
  let botRows = [];
  if (!BOT_MODE) {
    const bot = await launchChromium();
    try {
      const botContext = await benchContext(bot);
      await botContext.addInitScript(instrumentGL);
      botRows = await benchSplineDragRows(botContext, server.url, 'diagnostic, SwiftShader compositing the page: ');
    } finally {
      await bot.close();
    }
  }

  const frame = stats(dflt.frameMs);
  const js64 = stats(n64.jsMs);
  const js4096 = stats(n4096.jsMs);
  const base = stats(c2d.frameMs);
  results = {
    date: new Date().toISOString(),
    renderer,
    canvas: canvasSize,
    frames: FRAMES,
    dragFrameMs: frame,
    jsMsN64: js64,
    jsMsN4096: js4096,
    jsRatioN4096overN64: js4096.mean / js64.mean,
    frameMsN64: stats(n64.frameMs),
    frameMsN4096: stats(n4096.frameMs),
    bufferBytesPerFrame: dflt.bufferBytesPerFrame,
    uniformBytesPerFrame: dflt.uniformBytesPerFrame,
    drawCallsPerFrame: dflt.drawCallsPerFrame,
    coldStart: cold,
    warmStart: {
      pages: warm,
      drawn: warmDrawn,
      onScreen: warmOnScreen,
      panels: warmPanels,
      glShown: warmGlShown,
      getContext: warmGetContext,
    },
    warmNewTabStart: { pages: warmNewTab, drawn: newTabDrawn, onScreen: newTabOnScreen },
    curveInFirstPaint: { pages: startPages.length, yes: inFirstPaint },
    canvas2dFrameMs: base,
    canvas2dRendererDragFrameMs: stats(drag2d.frameMs),
    pointerDrag: pointer,
    pointerDragWithoutTypesetMaths: pointerNoTex,
    glOverCanvas2dMedian: frame.median / base.median,
    splines: splines.results,
    updates: updates.results,
    buildSize: buildSize.results,
  };
  const f = (x) => x.toFixed(3);
  const rows = [
    ['metric', 'value', 'target', 'met?'],
    ['renderer', renderer.slice(0, 60), ''],
    [
      'page compositing',
      BOT_MODE ? 'SwiftShader (GPU-less bots’ mode)' : 'software (Chrome without a GPU; WebGL on SwiftShader)',
      '',
    ],
    ['canvas (device px)', `${canvasSize[0]}×${canvasSize[1]}`, ''],
    ['drag frame ms, median / p95 (N=256)', `${f(frame.median)} / ${f(frame.p95)}`, 'p95 ≤ 8', frame.p95 <= 8],
    ['JS ms per frame N=64, mean / median / p95', `${f(js64.mean)} / ${f(js64.median)} / ${f(js64.p95)}`, ''],
    ['JS ms per frame N=4096, mean / median / p95', `${f(js4096.mean)} / ${f(js4096.median)} / ${f(js4096.p95)}`, ''],
    ['JS ratio N=4096 / N=64 (means)', f(results.jsRatioN4096overN64), '≤ 1.2', results.jsRatioN4096overN64 <= 1.2],
    ['frame ms N=64 / N=4096 (medians)', `${f(results.frameMsN64.median)} / ${f(results.frameMsN4096.median)}`, ''],
    [
      'buffer+texture bytes uploaded per frame',
      String(dflt.bufferBytesPerFrame),
      '≤ 64',
      dflt.bufferBytesPerFrame <= 64,
    ],
    ['uniform bytes per frame', String(dflt.uniformBytesPerFrame), ''],
    ['draw calls per frame', String(dflt.drawCallsPerFrame), ''],
    [
      `navigation → first curve frame on screen ms (warm, same tab, ${WARM_PAGES} pages), median / p95`,
      `${f(warmOnScreen.median)} / ${f(warmOnScreen.p95)}`,
      'median ≤ 250',
      warmOnScreen.median <= 250,
    ],
    ['  drawn (SVG stand-in), median / p95', `${f(warmDrawn.median)} / ${f(warmDrawn.p95)}`, ''],
    ['  panels built, median', f(warmPanels.median), ''],
    [
      '  GL view on screen (stand-in gone), median / p95; getContext median',
      `${f(warmGlShown.median)} / ${f(warmGlShown.p95)}; ${f(warmGetContext.median)}`,
      '',
    ],
    [
      `  the same in a new tab each time (${WARM_PAGES} pages), on screen / drawn, medians`,
      `${f(newTabOnScreen.median)} / ${f(newTabDrawn.median)}`,
      '',
    ],
    ['  cold browser (first page), on screen / drawn', `${f(cold.onScreen)} / ${f(cold.drawn)}`, ''],
    [
      '  the curve is in the first paint (pages)',
      `${inFirstPaint} of ${startPages.length}`,
      'all',
      inFirstPaint === startPages.length,
    ],
    ['Canvas 2D baseline ms, median / p95', `${f(base.median)} / ${f(base.p95)}`, ''],
    [
      'Canvas 2D renderer (renderer=2d), drag frame ms, median / p95',
      `${f(results.canvas2dRendererDragFrameMs.median)} / ${f(results.canvas2dRendererDragFrameMs.p95)}`,
      'p95 ≤ 8',
      results.canvas2dRendererDragFrameMs.p95 <= 8,
    ],
    ['POINTER DRAG of p0, all panels (frames)', String(pointer.frames), '≥ 300', pointer.frames >= 300],
    [
      '  frame ms (panels + draw + GPU sync), median / p95',
      `${f(pointer.frameMs.median)} / ${f(pointer.frameMs.p95)}`,
      'median ≤ 8, p95 ≤ 16',
      pointer.frameMs.median <= 8 && pointer.frameMs.p95 <= 16,
    ],
    [
      '  panel update ms, median / p95 / mean',
      `${f(pointer.panelsMs.median)} / ${f(pointer.panelsMs.p95)} / ${f(pointer.panelsMs.mean)}`,
      'median ≤ 0.5',
      pointer.panelsMs.median <= 0.5,
    ],
    ['  canvas draw + GPU sync ms, median / p95', `${f(pointer.drawMs.median)} / ${f(pointer.drawMs.p95)}`, ''],
    [
      '  buffer bytes / uniform bytes / draws per frame',
      `${pointer.bufferBytesPerFrame} / ${pointer.uniformBytesPerFrame.toFixed(0)} / ${pointer.drawCallsPerFrame.toFixed(2)}`,
      '≤ 64 B',
      pointer.bufferBytesPerFrame <= 64,
    ],
    [
      '  panel parts, mean ms',
      Object.entries(pointer.panelPartsMeanMs)
        .map(([k, v]) => `${k} ${v.toFixed(2)}`)
        .join(', '),
      '',
    ],
    [
      '  diagnostic: same drag, typeset maths hidden: frame median / p95',
      `${f(pointerNoTex.frameMs.median)} / ${f(pointerNoTex.frameMs.p95)}`,
      '',
    ],
    ['WebGL / Canvas 2D (medians)', f(results.glOverCanvas2dMedian), ''],
    ...splines.rows,
    ['CURVATURE COMB (issue 22)', '', ''],
    ...combRows,
    ...updates.rows,
    ...modelRows,
    ...botRows,
    ...buildSize.rows,
  ];
  // Every row with a target says whether this run met it; results.json keeps the verdicts too.
  const table = rows.map((r, i) => [r[0], r[1], r[2], i === 0 ? r[3] : r[2] === '' ? '' : r[3] ? 'met' : 'MISSED']);
  results.targets = Object.fromEntries(
    table
      .slice(1)
      .filter((r) => r[2] !== '')
      .map((r) => [r[0].trim(), { value: r[1], target: r[2], verdict: r[3] }]),
  );
  const widths = [0, 1, 2, 3].map((i) => Math.max(...table.map((r) => r[i].length)));
  for (const [i, r] of table.entries()) {
    console.log(`| ${r.map((c, j) => c.padEnd(widths[j])).join(' | ')} |`);
    if (i === 0) console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
  }
} finally {
  await browser.close();
  await server.close();
}
mkdirSync('bench', { recursive: true });
writeFileSync('bench/results.json', `${JSON.stringify(results, null, 2)}\n`);
console.log('wrote bench/results.json');
