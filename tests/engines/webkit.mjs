// WebKitGTK (Safari's engine; Debian's webkit2gtk-driver) driven by selenium-webdriver through
// WebKitWebDriver, which starts MiniBrowser in automation mode. MiniBrowser has no headless
// switch: it needs an X display. WebKitWebDriver has no log channel, so errors come only from the
// in-page recorder (recorder.js). See /work/shared/ENGINES.md.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { Builder, Key } from 'selenium-webdriver';

export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER_PATH ?? '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = process.env.MINIBROWSER_PATH ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** A port nobody listens on now (other engineers' runs share this machine: no fixed 4444). */
const freePort = () =>
  new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      s.close(() => (a && typeof a === 'object' ? resolve(a.port) : reject(new Error('no port'))));
    });
  });

/** Start WebKitWebDriver on `display` and wait until it answers /status. */
async function startDriver(display) {
  const port = await freePort();
  const proc = spawn(WEBKIT_DRIVER, [`--port=${port}`], {
    env: { ...process.env, DISPLAY: display },
    stdio: ['ignore', 'ignore', 'pipe'],
  });
  let err = '';
  proc.stderr.on('data', (d) => {
    err += d;
  });
  const failed = new Promise((_, reject) => {
    proc.once('error', (e) =>
      reject(new Error(`cannot run ${WEBKIT_DRIVER} (apt-get install webkit2gtk-driver): ${e.message}`)),
    );
    proc.once('exit', (code) => reject(new Error(`WebKitWebDriver exited (${code}): ${err.trim()}`)));
  });
  failed.catch(() => {});
  const url = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + 20_000;
  for (;;) {
    const up = await Promise.race([
      fetch(`${url}/status`).then(
        (r) => r.ok,
        () => false,
      ),
      failed,
    ]);
    if (up) break;
    if (Date.now() > deadline) {
      proc.kill();
      throw new Error(`WebKitWebDriver did not answer on ${url} in 20 s: ${err.trim()}`);
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  return {
    url,
    close: () =>
      new Promise((done) => {
        if (proc.exitCode !== null) return done(undefined);
        proc.once('exit', () => done(undefined));
        proc.kill();
      }),
  };
}

const KEYS = { ArrowRight: Key.ARROW_RIGHT, PageDown: Key.PAGE_DOWN };

/** An adapter for the shared scenario; `display` is required. */
export async function launchWebKit({ display, viewport }) {
  const server = await startDriver(display);
  let driver;
  try {
    driver = await new Builder()
      .usingServer(server.url)
      .withCapabilities({
        browserName: 'MiniBrowser',
        'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
      })
      .build();
    await driver.manage().window().setRect({ x: 0, y: 0, width: viewport.width, height: viewport.height });
  } catch (e) {
    await server.close();
    throw e;
  }
  const caps = await driver.getCapabilities();
  const round = (v) => Math.round(v);
  return {
    version: `${caps.get('browserName')} ${caps.get('browserVersion')}`,
    goto: (url) => driver.get(url),
    // selenium sends the function's source and its arguments; the result is JSON-cloned back.
    evaluate: (fn, ...args) => driver.executeScript(fn, ...args),
    key: (key) => {
      const k = KEYS[key];
      if (!k) throw new Error(`no WebDriver key for ${key}`);
      return driver.actions().sendKeys(k).perform();
    },
    click: ([x, y]) =>
      driver
        .actions()
        .move({ origin: 'viewport', x: round(x), y: round(y) })
        .click()
        .perform(),
    drag: async ([x0, y0], [x1, y1]) => {
      let a = driver
        .actions()
        .move({ origin: 'viewport', x: round(x0), y: round(y0) })
        .press();
      for (let i = 1; i <= 8; i++)
        a = a.move({ origin: 'viewport', x: round(x0 + ((x1 - x0) * i) / 8), y: round(y0 + ((y1 - y0) * i) / 8) });
      await a.release().perform();
    },
    driverErrors: () => [],
    close: async () => {
      try {
        await driver.quit();
      } finally {
        await server.close();
      }
    },
  };
}
