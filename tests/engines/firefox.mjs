// Firefox ESR (Debian's firefox-esr) driven by puppeteer-core over WebDriver BiDi; puppeteer-core
// downloads no browser. Headless Firefox gives no WebGL2 here (the app falls back to Canvas 2D);
// under an X display it gives WebGL2 on Mesa llvmpipe. See /work/shared/ENGINES.md.
import puppeteer from 'puppeteer-core';

export const FIREFOX = process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr';

/** An adapter for the shared scenario: `{ display }` null means headless. */
export async function launchFirefox({ display, viewport }) {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: display === null,
    env: display === null ? process.env : { ...process.env, DISPLAY: display },
    defaultViewport: viewport,
    // Nothing may reach the network: no updates, no telemetry, no studies.
    extraPrefsFirefox: { 'app.update.enabled': false, 'datareporting.policy.dataSubmissionEnabled': false },
  });
  const page = await browser.newPage();
  // What the page says goes to the driver too (BiDi log.entryAdded), besides the in-page recorder:
  // this also catches what the engine itself logs to the page's console.
  const logged = [];
  page.on('console', (m) => {
    if (m.type() === 'error') logged.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => logged.push(`page error: ${e instanceof Error ? e.message : String(e)}`));
  return {
    version: await browser.version(),
    goto: async (url) => {
      await page.goto(url, { waitUntil: 'load' });
    },
    evaluate: (fn, ...args) => page.evaluate(fn, ...args),
    key: (key) => page.keyboard.press(key),
    click: async ([x, y]) => {
      await page.mouse.click(x, y);
    },
    drag: async ([x0, y0], [x1, y1]) => {
      await page.mouse.move(x0, y0);
      await page.mouse.down();
      await page.mouse.move(x1, y1, { steps: 8 });
      await page.mouse.up();
    },
    driverErrors: () => logged.splice(0),
    close: () => browser.close(),
  };
}
