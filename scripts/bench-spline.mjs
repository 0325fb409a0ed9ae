// The splines' bench rows (npm run bench): splines of many Hermite segments, 1920×1080, SwiftShader.
// - a real pointer drag of one knot of a 100-segment spline, GL and Canvas 2D in the same run;
// - bytes uploaded per drag frame per changed segment (Catmull-Rom is local: moving knot j changes
//   segments j − 2 … j + 1);
// - JS per synthetic drag frame for 1 000 segments against 10 segments;
// - 1 000 segments animating u (Play);
// - the longest task of a 1 000-knot file import, and of an arrow-key nudge after it (target 100 ms).
// Medians and p95 over the frames of one run; compare ratios, not absolute ms.
//
// Diagnostic rows (no target): the GL rows' frame time ends in a readPixels sync, which also waits
// for whatever the browser's GPU process is still doing — in headless SwiftShader mostly the
// display compositor's own frame (SkiaOutputSurfaceImplOnGpu::SwapBuffers reads the whole
// 1920×1080 page back, 50–1400 ms a frame under load in a Chrome trace). The Canvas 2D rows have no
// such sync. The "after a GPU sync" rows put one readPixels at the start of each animation frame
// (timed apart as the wait) so the frame time counts only this frame's work.

const FRAMES = 200;
const WARMUP = 20;

/** A wave of n + 1 knots across the default view (Catmull-Rom α = ½), as the scene a link would give. */
export function splineScene(segments) {
  const knots = [];
  for (let i = 0; i <= segments; i++) {
    const x = -2 + (4 * i) / segments;
    const y = 0.8 * Math.sin(i * 0.9) * (segments > 200 ? 0.5 : 1);
    knots.push({ p: [x, y], in: [0, 0], out: [0, 0], join: 'C1' });
  }
  return { spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 }, knots }, u: 0.5, mode: 'hermite' };
}

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * (s.length - 1) + 0.5))];
};
const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
const stats = (xs) =>
  xs.length === 0
    ? { median: Number.NaN, p95: Number.NaN, mean: Number.NaN, n: 0 }
    : { median: quantile(xs, 0.5), p95: quantile(xs, 0.95), mean: mean(xs), n: xs.length };

/**
 * Open the app (`renderer2d`: with #renderer=2d) and put a spline of `segments` segments on it
 * through the store (1 000 knots are more than a 2 000-character link holds).
 */
export async function open(context, url, segments, renderer2d = false, overlays = null) {
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(`${url}${renderer2d ? '#renderer=2d' : ''}`);
  await page.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt) && !window.hermiteLab.warming);
  await page.evaluate(
    ({ overlays, ...scene }) => {
      const app = window.hermiteLab;
      app.store.dispatch({ type: 'setFrame', frame: { xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 } });
      app.store.dispatch({ type: 'setScene', scene: { ...scene, basis: app.store.state.scene.basis } });
      if (overlays) app.store.dispatch({ type: 'overlays', change: overlays });
      app.drawNow();
    },
    { ...splineScene(segments), overlays },
  );
  await page.waitForTimeout(200);
  return page;
}

/**
 * Diagnostic: every animation frame first waits (readPixels) for the GPU process to finish what
 * it already had, timed into window.__gpuWaitMs; the app's own frame is then measured alone.
 */
async function syncBeforeFrames(page) {
  await page.evaluate(() => {
    const gl = window.hermiteLab.gl;
    const px = new Uint8Array(4);
    window.__gpuWaitMs = [];
    const raf = window.requestAnimationFrame.bind(window);
    let last = Number.NaN;
    window.requestAnimationFrame = (cb) =>
      raf((ts) => {
        if (ts !== last) {
          // the first callback of each frame (the app's loop, or the bench's own wait)
          last = ts;
          const t = performance.now();
          gl?.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          window.__gpuWaitMs.push(performance.now() - t);
        }
        cb(ts);
      });
  });
}
const gpuWait = async (page) => stats(await page.evaluate(() => window.__gpuWaitMs ?? []));

/**
 * A real pointer drag of knot `k` (mouse → pointer events → intents → rAF), recorded per frame.
 * With `sync` (the default) each frame ends in a 1-pixel readback of the canvas on screen (GL
 * readPixels, Canvas 2D getImageData), so both renderers' frame times include their raster.
 */
export async function pointerDragKnot(page, k, sync = true) {
  const start = await page.evaluate((knot) => {
    const app = window.hermiteLab;
    const r = app.canvas.getBoundingClientRect();
    const p = app.store.state.scene.spline.knots[knot].p;
    const v = app.view;
    return [
      r.left + v.cssWidth / 2 + (p[0] - v.centerX) * v.cssPerUnit,
      r.top + v.cssHeight / 2 - (p[1] - v.centerY) * v.cssPerUnit,
    ];
  }, k);
  await page.mouse.move(start[0], start[1]);
  await page.mouse.down();
  await page.evaluate((s) => window.hermiteLabRecorder.start(s), sync);
  const c0 = await page.evaluate(() => ({ ...(window.__glCounters ?? {}), frames: window.hermiteLab.loop.frames }));
  for (let i = 1; i <= FRAMES; i++) {
    const a = (i / 60) * Math.PI * 2;
    await page.mouse.move(start[0] + 30 * Math.sin(a), start[1] - 20 + 20 * Math.cos(a));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  }
  const c1 = await page.evaluate(() => ({ ...(window.__glCounters ?? {}), frames: window.hermiteLab.loop.frames }));
  const rec = await page.evaluate(() => window.hermiteLabRecorder.stop());
  await page.mouse.up();
  const moved = await page.evaluate((knot) => window.hermiteLab.store.state.scene.spline.knots[knot].p.join(','), k);
  const n = c1.frames - c0.frames;
  return {
    frames: n,
    moved,
    frameMs: stats(rec.frameMs.slice(WARMUP)),
    bufferBytesPerFrame:
      ((c1.bufferBytes ?? 0) + (c1.textureBytes ?? 0) - (c0.bufferBytes ?? 0) - (c0.textureBytes ?? 0)) / n,
  };
}

/** Synthetic drag of the middle knot: JS per frame (state + display list + draw calls), GPU not synced. */
function syntheticKnotDrag({ frames, warmup }) {
  const app = window.hermiteLab;
  const knots = app.store.state.scene.spline.knots;
  const k = Math.floor(knots.length / 2);
  const p = knots[k].p;
  const js = [];
  for (let i = 0; i < frames + warmup; i++) {
    const a = (i / 60) * Math.PI * 2;
    const t0 = performance.now();
    app.store.dispatch({
      type: 'spline',
      edit: { type: 'setKnot', knot: k, role: 'p', value: [p[0] + 0.05 * Math.cos(a), p[1] + 0.05 * Math.sin(a)] },
    });
    app.drawNow();
    if (i >= warmup) js.push(performance.now() - t0);
  }
  return js;
}

/** Play over 1 000 segments: frame times of the real rAF loop, GPU-synced. */
export async function playFrames(page) {
  await page.evaluate(() => window.hermiteLabRecorder.start(true));
  await page.evaluate(() => window.hermiteLab.store.dispatch({ type: 'play', on: true }));
  await page.waitForTimeout(4000);
  await page.evaluate(() => window.hermiteLab.store.dispatch({ type: 'play', on: false }));
  const rec = await page.evaluate(() => window.hermiteLabRecorder.stop());
  // Slow frames are few: drop the first two (start-up), not a fixed warm-up count.
  return stats(rec.frameMs.length > 2 * WARMUP ? rec.frameMs.slice(WARMUP) : rec.frameMs.slice(2));
}

/**
 * Diagnostic rows (no targets): the 100-segment pointer drag, GL and Canvas 2D, in `context`'s
 * browser (the bench runs it in the GPU-less bots' mode as well), each row's name after `prefix`.
 */
export async function benchSplineDragRows(context, url, prefix) {
  const f = (x) => (Number.isFinite(x) ? x.toFixed(3) : '—');
  const gl = await open(context, url, 100);
  const glDrag = await pointerDragKnot(gl, 50);
  await gl.close();
  const c2d = await open(context, url, 100, true);
  const c2dDrag = await pointerDragKnot(c2d, 50);
  await c2d.close();
  return [
    [
      `  ${prefix}100-segment drag, GL / Canvas 2D frame ms median / p95`,
      `${f(glDrag.frameMs.median)} / ${f(glDrag.frameMs.p95)}; ${f(c2dDrag.frameMs.median)} / ${f(c2dDrag.frameMs.p95)}`,
      '',
    ],
  ];
}

/**
 * The curvature comb's rows (docs/derivatives.md, "Overlays"; npm run bench prints them too): the
 * 100-segment pointer drag and the 1 000-segment Play of benchSplines with the comb on, GL and
 * (drag) Canvas 2D, against the same targets. scripts/bench-comb.mjs runs them alone (A/B).
 */
export async function benchCombRows(context, url) {
  const f = (x) => (Number.isFinite(x) ? x.toFixed(3) : '—');
  const comb = { comb: true };
  const gl100 = await open(context, url, 100, false, comb);
  const glDrag = await pointerDragKnot(gl100, 50);
  await gl100.close();
  const c2d100 = await open(context, url, 100, true, comb);
  const c2dDrag = await pointerDragKnot(c2d100, 50);
  await c2d100.close();
  const gl1000 = await open(context, url, 1000, false, comb);
  const play = await playFrames(gl1000);
  await gl1000.close();
  return [
    [
      '  comb on, 100 segments, pointer drag of knot 50: GL frame ms median / p95',
      `${f(glDrag.frameMs.median)} / ${f(glDrag.frameMs.p95)} (${glDrag.frames} frames)`,
      'p95 ≤ 16',
      glDrag.frameMs.p95 <= 16,
    ],
    ['  same drag, Canvas 2D: frame ms median / p95', `${f(c2dDrag.frameMs.median)} / ${f(c2dDrag.frameMs.p95)}`, ''],
    [
      '  comb on, 1 000 segments, Play (u animates): frame ms median / p95',
      `${f(play.median)} / ${f(play.p95)} (${play.n} frames in 4 s)`,
      'p95 ≤ 33',
      play.p95 <= 33,
    ],
  ];
}

/** A scene file of `n` manual knots (as Save scene writes one), as a setInputFiles payload. */
export function manualSceneFile(n) {
  const knots = Array.from({ length: n }, (_, i) => [-2 + (4 * i) / (n - 1), 0.5 * Math.sin(i * 0.9)]);
  const json = JSON.stringify({
    format: 'hermite-lab-scene',
    version: 2,
    spline: { knots, rule: 'manual', in: knots.map(() => [1, 0]), out: knots.map(() => [1, 0]) },
    u: 0.5,
    mode: 'hermite',
  });
  return { name: 'spline.json', mimeType: 'application/json', buffer: Buffer.from(json) };
}

/**
 * The longest main-thread task (longtask entries, ms; 0 when none reached 50 ms) of importing a
 * 1 000-knot file through the Import button, and of one arrow-key nudge of p0's handle after it.
 */
export async function benchImport1000(context, url) {
  return benchImportSteps(context, url, (_name, _page, run) => run());
}

/**
 * benchImport1000 with each of its two steps ('import', 'nudge') run inside `around(name, page,
 * run)`, so a diagnostic can profile them (scripts/profile-import.mjs), for a file of `knots` knots.
 */
export async function benchImportSteps(context, url, around, knots = 1000) {
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt) && !window.hermiteLab.warming);
  // A student opens a file on a page that has been idle a moment: by then the GL renderer has
  // warmed up (app/stage.ts; a build without the mark is given the same 5 s).
  await page
    .waitForFunction(
      () => performance.getEntriesByName('hermite:gl-warmed').length > 0 || window.hermiteLab.renderer !== 'gl',
      null,
      { timeout: 5000 },
    )
    .catch(() => {});
  await page.evaluate(() => {
    window.__benchTasks = [];
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) window.__benchTasks.push(e.duration);
    }).observe({ type: 'longtask' });
  });
  const longest = () => page.evaluate(() => Math.max(0, ...window.__benchTasks.splice(0)));
  await around('import', page, async () => {
    await page.setInputFiles('#import-file', manualSceneFile(knots));
    await page.waitForFunction((n) => window.hermiteLab.store.state.scene.spline.knots.length === n, knots);
    await page.waitForTimeout(1500);
  });
  const importMs = await longest();
  await around('nudge', page, async () => {
    await page.focus('[data-entry="p0"][tabindex]');
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(1000);
  });
  const nudgeMs = await longest();
  await page.close();
  return { importMs, nudgeMs };
}

/** All rows: [metric, value, target, met]. */
export async function benchSplines(context, url) {
  const f = (x) => (Number.isFinite(x) ? x.toFixed(3) : '—');
  const gl100 = await open(context, url, 100);
  const renderer = await gl100.evaluate(() => window.hermiteLab.renderer);
  const glDrag = await pointerDragKnot(gl100, 50);
  await syncBeforeFrames(gl100);
  const glDragSynced = await pointerDragKnot(gl100, 50);
  const glDragWait = await gpuWait(gl100);
  await gl100.close();
  const c2d100 = await open(context, url, 100, true);
  const c2dDrag = await pointerDragKnot(c2d100, 50);
  const c2dDragUnsynced = await pointerDragKnot(c2d100, 50, false);
  await c2d100.close();

  const js = {};
  for (const n of [10, 1000]) {
    const page = await open(context, url, n);
    js[n] = stats(await page.evaluate(syntheticKnotDrag, { frames: FRAMES, warmup: WARMUP }));
    if (n === 1000) {
      js.play = await playFrames(page);
      await syncBeforeFrames(page);
      js.playSynced = await playFrames(page);
      js.playWait = await gpuWait(page);
    }
    await page.close();
  }
  const imported = await benchImport1000(context, url);
  const ratio = glDrag.frameMs.p95 / c2dDrag.frameMs.p95;
  const perSegment = glDrag.bufferBytesPerFrame / 4;
  const jsRatio = js[1000].mean / js[10].mean;
  return {
    results: {
      renderer,
      glDrag,
      c2dDrag,
      c2dDragUnsynced,
      glDragSynced,
      glDragWait,
      js10: js[10],
      js1000: js[1000],
      play1000: js.play,
      play1000Synced: js.playSynced,
      play1000Wait: js.playWait,
      ratio,
      jsRatio,
      imported,
    },
    rows: [
      ['SPLINES (issue 10), renderer', renderer, ''],
      [
        '  100 segments, pointer drag of knot 50: frame ms median / p95',
        `${f(glDrag.frameMs.median)} / ${f(glDrag.frameMs.p95)} (${glDrag.frames} frames)`,
        'p95 ≤ 16',
        glDrag.frameMs.p95 <= 16,
      ],
      [
        '  same drag, Canvas 2D renderer (both end each frame in a 1-px readback): frame ms median / p95',
        `${f(c2dDrag.frameMs.median)} / ${f(c2dDrag.frameMs.p95)}`,
        '',
      ],
      [
        '  diagnostic: Canvas 2D without the readback (its raster left to the GPU process): median / p95',
        `${f(c2dDragUnsynced.frameMs.median)} / ${f(c2dDragUnsynced.frameMs.p95)}`,
        '',
      ],
      ['  GL p95 / Canvas 2D p95', f(ratio), '≤ 1.5', ratio <= 1.5],
      [
        '  diagnostic: same GL drag after a GPU sync: frame ms median / p95',
        `${f(glDragSynced.frameMs.median)} / ${f(glDragSynced.frameMs.p95)} (p95 / Canvas 2D p95 ${f(glDragSynced.frameMs.p95 / c2dDrag.frameMs.p95)})`,
        '',
      ],
      [
        '  diagnostic: that sync (waiting for the GPU process) ms median / p95',
        `${f(glDragWait.median)} / ${f(glDragWait.p95)}`,
        '',
      ],
      ['  bytes uploaded per drag frame per changed segment (4 change)', f(perSegment), '≤ 64', perSegment <= 64],
      [
        '  JS ms per synthetic knot drag frame, 10 / 1 000 segments (means)',
        `${f(js[10].mean)} / ${f(js[1000].mean)}`,
        '',
      ],
      ['  JS ratio 1 000 / 10 segments', f(jsRatio), '≤ 1.5', jsRatio <= 1.5],
      [
        '  1 000 segments, Play (u animates): frame ms median / p95',
        `${f(js.play.median)} / ${f(js.play.p95)} (${js.play.n} frames in 4 s)`,
        'p95 ≤ 33',
        js.play.p95 <= 33,
      ],
      [
        '  diagnostic: same Play after a GPU sync: frame ms median / p95; the sync median / p95',
        `${f(js.playSynced.median)} / ${f(js.playSynced.p95)} (${js.playSynced.n} frames); ${f(js.playWait.median)} / ${f(js.playWait.p95)}`,
        '',
      ],
      ['  1 000-knot file import: longest task ms', f(imported.importMs), '≤ 100', imported.importMs <= 100],
      ['  an arrow-key nudge after it: longest task ms', f(imported.nudgeMs), '≤ 100', imported.nudgeMs <= 100],
    ],
  };
}
