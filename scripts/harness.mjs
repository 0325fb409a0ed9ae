// Shared by the bench, the profiles and the screenshot script: serve a build on 127.0.0.1, open
// headless Chromium, open the app in it the bench's way, read its start marks, and the statistics
// the rows are made of.
import { chromium } from 'playwright';
import { preview } from 'vite';
import { CHROMIUM_ARGS, findChromium } from './chromium.mjs';

/** Serve the production build (`outDir`, default Vite's dist/); returns { url, close }. */
export async function serveBuild({ outDir } = {}) {
  const server = await preview({
    ...(outDir ? { build: { outDir } } : {}),
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'silent',
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  return { url, close: () => server.close() };
}

/** Launch headless Chromium with WebGL2 through SwiftShader. */
export async function launchChromium(extraArgs = []) {
  const executablePath = findChromium();
  if (!executablePath) throw new Error('No Chromium found (set CHROMIUM_PATH, or apt-get install chromium)');
  return chromium.launch({ executablePath, args: [...CHROMIUM_ARGS, ...extraArgs], headless: true });
}

/**
 * The bench's compositing: SwiftShader draws the WebGL, the page is composited and rasterised in
 * software, as on a machine without a GPU (bench.mjs's header says why).
 */
export const SOFTWARE_COMPOSITING = Object.freeze(['--disable-gpu-compositing']);

/** The bench's screen: 1920×1080 CSS px at one device pixel per CSS px. */
export const BENCH_VIEWPORT = { width: 1920, height: 1080 };

/** A fresh browser context at the bench's screen. */
export const benchContext = (browser) => browser.newContext({ viewport: BENCH_VIEWPORT, deviceScaleFactor: 1 });

/**
 * Wait until the app has drawn its first curve frame and its GL pipelines are warm; with
 * `typeset`, until the matrix panel's KaTeX is in too (KaTeX arrives as a chunk of its own); with
 * `painted`, until Chrome has stamped the first contentful paint (the bench's "on screen").
 * `timeout` in ms (default Playwright's).
 */
export const waitAppReady = (page, { typeset = false, painted = false, timeout } = {}) =>
  page.waitForFunction(
    ([tex, paint]) =>
      Number.isFinite(window.hermiteLab?.firstCurveFrameAt) &&
      !window.hermiteLab.warming &&
      (!tex || document.querySelector('#matrix-tex .katex') !== null) &&
      (!paint || performance.getEntriesByName('first-contentful-paint').length > 0),
    [typeset, painted],
    timeout === undefined ? {} : { timeout },
  );

/**
 * In the page (pass it to `page.evaluate`): when the app's start happened, ms from navigation
 * start. "On screen" is the first contentful paint: Chrome stamps it when the frame was presented,
 * and the built page renders nothing before its first curve frame (its module script is
 * render-blocking), so that paint has the curve in it; `inFirstPaint` checks it (bench.mjs's
 * first-frame probe saw an animation frame after the draw with the stand-in's curve up). With
 * `phases`, the navigation's own phases too (Navigation Timing: fetchStart, responseEnd,
 * unloadEventEnd, domInteractive), to see where a slower page lost time.
 */
export function startMarks(phases = false) {
  const at = (name) => performance.getEntriesByName(name)[0]?.startTime ?? Number.NaN;
  const drawn = window.hermiteLab.firstCurveFrameAt;
  const first = window.__firstFrame;
  const onScreen = at('first-contentful-paint');
  const marks = {
    drawn,
    onScreen,
    inFirstPaint: Boolean(first && first.at > drawn && first.curvePaths > 0 && onScreen > drawn),
    panels: at('hermite:panels-built'),
    glShown: at('hermite:gl-view-shown'),
    getContextMs: performance.getEntriesByName('hermite:getContext')[0]?.duration ?? Number.NaN,
  };
  if (!phases) return marks;
  const nav = performance.getEntriesByType('navigation')[0];
  const times = nav ? [nav.fetchStart, nav.responseEnd, nav.unloadEventEnd, nav.domInteractive] : [];
  return { ...marks, phases: times.map((x) => Math.round(x)) };
}

/** The q-quantile of `xs` (0 ≤ q ≤ 1), the nearest sample, not interpolated; NaN when empty. */
export const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * (s.length - 1) + 0.5))] ?? Number.NaN;
};

/** The median of `xs` (the upper middle sample when their count is even); NaN when empty. */
export const median = (xs) => quantile(xs, 0.5);

/** Open `url` in a new page of `context`, page errors printed, and wait for the app (waitAppReady). */
export async function openAppPage(context, url, options = {}) {
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(url);
  await waitAppReady(page, options);
  return page;
}
