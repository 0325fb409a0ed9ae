// Shared by the bench, the profiles and the screenshot script: serve a build on 127.0.0.1, open
// headless Chromium, and open the app in it the bench's way.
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

/** The bench's screen: 1920×1080 CSS px at one device pixel per CSS px. */
export const BENCH_VIEWPORT = { width: 1920, height: 1080 };

/** A fresh browser context at the bench's screen. */
export const benchContext = (browser) => browser.newContext({ viewport: BENCH_VIEWPORT, deviceScaleFactor: 1 });

/**
 * Wait until the app has drawn its first curve frame and its GL pipelines are warm; with
 * `typeset`, until the matrix panel's KaTeX is in too (KaTeX arrives as a chunk of its own).
 */
export const waitAppReady = (page, { typeset = false } = {}) =>
  page.waitForFunction(
    (tex) =>
      Number.isFinite(window.hermiteLab?.firstCurveFrameAt) &&
      !window.hermiteLab.warming &&
      (!tex || document.querySelector('#matrix-tex .katex') !== null),
    typeset,
  );

/** Open `url` in a new page of `context`, page errors printed, and wait for the app (waitAppReady). */
export async function openAppPage(context, url, options = {}) {
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`[page error] ${e.message}`));
  await page.goto(url);
  await waitAppReady(page, options);
  return page;
}
