/**
 * The production build in real Chromium: links, autosave, undo, the lecture clicker, exercises,
 * PNG export, hostile links, the CSP, requests, the single-file build from file://, the first paint
 * (no WebGL2 and renderer=2d: canvas2d.e2e.test.ts).
 */

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { formatPoint } from '../../src/model/core/format';
import { appState, type E2E, exportItem, handleOnPage, openApp, startE2E, waitReady } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

describe('the first paint', () => {
  interface FirstFrame {
    at: number;
    curvePaths: number;
    standInShown: boolean;
    canvas: string;
    toolbar: string;
    viewbar: string;
  }
  // Recorded from the document's start: the first animation frame, and what the page held then.
  const firstFrameProbe = () => {
    requestAnimationFrame(() => {
      const host = document.getElementById('stand-in');
      const r = document.getElementById('canvas')?.getBoundingClientRect();
      const toolbar = document.querySelector('.toolbar');
      const viewbar = document.querySelector('.viewbar');
      (window as unknown as { firstFrame: FirstFrame }).firstFrame = {
        at: performance.now(),
        curvePaths: host?.querySelectorAll('svg .curves path').length ?? 0,
        standInShown: host?.hidden === false,
        canvas: `${r?.width}×${r?.height}`,
        toolbar: toolbar ? getComputedStyle(toolbar).visibility : 'none',
        viewbar: viewbar ? getComputedStyle(viewbar).visibility : 'none',
      };
    });
  };

  for (const [build, url, file] of [
    ['served build', () => e.url, 'dist/index.html'],
    ['served build, a projector link', () => `${e.url}#step=7&projector=1`, 'dist/index.html'],
    ['single file from file://', () => `file://${resolve('dist-single/index.html')}`, 'dist-single/index.html'],
  ] as const)
    it(`${build}: nothing is rendered before the curve is drawn, so the first paint shows it, at the size it keeps`, async () => {
      // The entry module blocks rendering (a fast machine may run it before the first frame
      // anyway, so the frame check below alone could pass without it).
      expect(readFileSync(resolve(file), 'utf8')).toMatch(/<script type="module" blocking="render"/);
      const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
      await context.addInitScript(firstFrameProbe);
      const page = await context.newPage();
      await page.goto(url());
      await page.waitForFunction(() => window.hermiteLab?.warming === false, null, { timeout: 20_000 });
      await page.waitForFunction(() => performance.getEntriesByName('first-contentful-paint').length > 0, null, {
        timeout: 20_000,
      });
      const r = await page.evaluate(() => {
        const box = document.getElementById('canvas')?.getBoundingClientRect();
        return {
          drawn: performance.getEntriesByName('hermite:first-curve-frame')[0]?.startTime ?? Number.NaN,
          fcp: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? Number.NaN,
          first: (window as unknown as { firstFrame?: FirstFrame }).firstFrame,
          canvas: `${box?.width}×${box?.height}`,
          toolbar: getComputedStyle(document.querySelector('.toolbar') as Element).visibility,
        };
      });
      expect(Number.isFinite(r.drawn), 'the first curve frame was drawn').toBe(true);
      // The first animation frame runs only once rendering is no longer blocked: after the draw.
      expect(r.first?.at, 'first animation frame after the curve was drawn').toBeGreaterThan(r.drawn);
      expect(r.first?.standInShown, 'the stand-in is up in that frame').toBe(true);
      expect(r.first?.curvePaths, 'with the curve in it').toBeGreaterThan(0);
      expect(r.fcp, 'the first contentful paint comes after the draw').toBeGreaterThan(r.drawn);
      // drawn at the size the app keeps (projector mode widens the side column), and no
      // placeholder numbers on show (the toolbar's readouts are written by the app)
      expect(r.first?.canvas, 'the canvas box in the first frame is the one it keeps').toBe(r.canvas);
      expect(r.first?.toolbar, 'the toolbar, with its placeholder numbers, is not shown yet').toBe('hidden');
      expect(r.first?.viewbar, 'nor the view buttons, which do nothing yet').toBe('hidden');
      expect(r.toolbar).toBe('visible');
      await context.close();
    });
});

describe('the rest of the app does not load', () => {
  it('the first frame stays and the page says it could not start, instead of hanging silently', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    await page.route('**/assets/compose-*.js', (route) => route.abort());
    await page.goto(e.url);
    const note = page.locator('#gl-error');
    await note.waitFor({ state: 'visible', timeout: 20_000 });
    expect(await note.textContent()).toMatch(/could not start .*Reload the page/);
    expect(await page.locator('#stand-in svg .curves path').count(), 'the first frame is still up').toBeGreaterThan(0);
    expect(await page.evaluate(() => window.hermiteLab), 'no app').toBeUndefined();
    expect(errors.length, 'the failure is logged').toBeGreaterThan(0);
    await context.close();
  });
});

describe('links', () => {
  it('a hand-written link reproduces the scene (readouts match)', async () => {
    const page = await openApp(e, '#p0=-1,0.5&p1=1,-0.5&dp0=2,0&dp1=0,2&t=0.25&mode=hermite&step=3&unknown=ignored');
    const s = await appState(page);
    expect(s.scene.geometry).toEqual({ p0: [-1, 0.5], p1: [1, -0.5], dp0: [2, 0], dp1: [0, 2] });
    expect(s.scene.t).toBe(0.25);
    expect(s.step).toBe(3);
    expect(await page.textContent('#pt')).toBe(formatPoint(curvePoint(s.scene.geometry, 0.25, HERMITE_MATRIX)));
    expect(await page.textContent('#step-indicator')).toBe('3 / 8');
    await page.context().close();
  });

  it('the hash follows the work (replaceState) and a hashchange applies a new scene', async () => {
    const page = await openApp(e);
    const historyLength = await page.evaluate(() => history.length);
    await page.fill('input[data-key="p0.x"]', '-1.25');
    await page.press('input[data-key="p0.x"]', 'Enter');
    await page.waitForFunction(() => location.hash.includes('p0=-1.25,'));
    expect(await page.evaluate(() => history.length)).toBe(historyLength); // no history spam
    await page.evaluate(() => {
      location.hash = '#p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.5';
    });
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots[1]?.p[0] === 1);
    expect((await appState(page)).scene.geometry.dp1).toEqual([0, 1]);
    await page.context().close();
  });

  it('a script payload in a link is shown as text, never run or parsed as HTML; the state is kept', async () => {
    const context = await e.browser.newContext();
    const page = await context.newPage();
    let dialogs = 0;
    page.on('dialog', async (d) => {
      dialogs++;
      await d.dismiss();
    });
    const payload = encodeURIComponent('<img src=x onerror=alert(1)><script>alert(2)</script>');
    await page.goto(`${e.url}#p0=${payload}&mode=${payload}`);
    await waitReady(page);
    const s = await appState(page);
    expect(s.scene.geometry.p0).toEqual([-1.5, -0.2]); // the default: nothing from the bad link
    const notice = await page.textContent('#notice');
    expect(notice).toContain('could not be read');
    expect(notice).toContain('<img');
    expect(await page.locator('img[src="x"]').count()).toBe(0);
    expect(await page.locator('body script:not([src])').count()).toBe(0);
    expect(dialogs).toBe(0);
    await context.close();
  });
  it('a link with a value out of range is refused with the key and the limit; the scene is kept', async () => {
    const page = await openApp(e, '#p0=0.5,0.5&dp0=2000000,0&utm_source=100%');
    expect((await appState(page)).scene.geometry.p0).toEqual([-1.5, -0.2]); // nothing from the bad link
    expect(await page.textContent('#notice')).toBe(
      'The link could not be read, so it was not applied: dp0 x: 2000000 is outside ±1 000 000.',
    );
    await page.context().close();
  });
});

describe('never lose work', () => {
  it('reload restores autosaved work; a link over different work keeps it one click away', async () => {
    const page = await openApp(e);
    await page.fill('input[data-key="dp1.y"]', '-2.5');
    await page.press('input[data-key="dp1.y"]', 'Enter');
    await page.evaluate(() => window.hermiteLab?.session.flush());
    await page.goto(e.url); // no hash: the autosave is used
    await waitReady(page);
    expect((await appState(page)).scene.geometry.dp1).toEqual([1.5, -2.5]);
    expect(await page.textContent('#notice')).toContain('Restored');
    // a lecturer's link replaces the scene, but the earlier work is offered back
    await page.goto('about:blank');
    await page.goto(`${e.url}#p0=0,0&p1=1,0&dp0=0,1&dp1=0,1`);
    await waitReady(page);
    expect((await appState(page)).scene.geometry.p1).toEqual([1, 0]);
    expect(await page.isVisible('#restore')).toBe(true);
    await page.click('#restore-yes');
    expect((await appState(page)).scene.geometry.dp1).toEqual([1.5, -2.5]);
    await page.context().close();
  });

  it('undo after a drag restores the exact numbers; redo re-applies it (one step per drag)', async () => {
    const page = await openApp(e);
    const before = (await appState(page)).scene.geometry.p0;
    const [x, y] = await handleOnPage(page, 'p0');
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(x + 8 * i, y - 5 * i);
    await page.mouse.up();
    const dragged = (await appState(page)).scene.geometry.p0;
    expect(dragged).not.toEqual(before);
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry.p0).toEqual(before);
    await page.keyboard.press('Control+Shift+z');
    expect((await appState(page)).scene.geometry.p0).toEqual(dragged);
    await page.click('#undo');
    expect((await appState(page)).scene.geometry.p0).toEqual(before);
    await page.waitForFunction(() => (document.getElementById('undo') as HTMLButtonElement).disabled); // ten moves were one step
    await page.context().close();
  });
});

describe('lecture', () => {
  it('clicker keys step through the lecture, and the step is in the link', async () => {
    const page = await openApp(e);
    for (let i = 0; i < 3; i++) await page.keyboard.press('PageDown');
    expect((await appState(page)).step).toBe(3);
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '3 / 8');
    expect(await page.textContent('#step-title')).toBe('Coordinate functions');
    await page.keyboard.press('PageUp');
    expect((await appState(page)).step).toBe(2);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Space');
    expect((await appState(page)).step).toBe(4);
    await page.keyboard.press('ArrowLeft');
    expect((await appState(page)).step).toBe(3);
    await page.waitForFunction(() => location.hash.includes('step=coordinates'));
    // the clicker keeps working after the lecturer touched the t slider (PageDown would move t)
    const t = (await appState(page)).scene.t;
    await page.focus('#t');
    await page.keyboard.press('PageDown');
    expect((await appState(page)).step).toBe(4);
    expect((await appState(page)).scene.t).toBe(t);
    await page.keyboard.press('PageUp');
    // step 1 is linear interpolation
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    expect((await appState(page)).scene.mode).toBe('linear');
    await page.context().close();
  });

  it('projector mode from the link: large maths and a thick curve, usable at 1024×768', async () => {
    const page = await openApp(e, '#step=7&projector=1', { width: 1024, height: 768 });
    expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
    const fontPx = await page.evaluate(() =>
      Number.parseFloat(getComputedStyle(document.querySelector('#matrix-tex .katex') as Element).fontSize),
    );
    expect(fontPx).toBeGreaterThanOrEqual(17);
    expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(768);
    await page.setViewportSize({ width: 1920, height: 1080 });
    await page.waitForTimeout(200);
    const big = await page.evaluate(() =>
      Number.parseFloat(getComputedStyle(document.querySelector('#matrix-tex .katex') as Element).fontSize),
    );
    expect(big).toBeGreaterThanOrEqual(24);
    await page.screenshot({ path: resolve('tests/artifacts/projector-1920x1080.png') });
    await page.context().close();
  });
});

describe('exercises', () => {
  it('"make x(t) linear" fails until x′0 = x′1 = x1 − x0, then passes', async () => {
    const page = await openApp(e, '#ex=linear-x');
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toMatch(/^✗/);
    for (const key of ['dp0.x', 'dp1.x']) {
      await page.fill(`input[data-key="${key}"]`, '3'); // x1 − x0 = 1.5 − (−1.5)
      await page.press(`input[data-key="${key}"]`, 'Enter');
    }
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toMatch(/^✓ Passed/);
    await page.context().close();
  });

  it('"match the dashed curve" passes on the target and fails elsewhere', async () => {
    const page = await openApp(e, '#ex=match');
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toMatch(/^✗ Not yet/);
    await page.evaluate(() => {
      const app = window.hermiteLab;
      if (!app) return;
      // the target as the 2-knot spline (knot 0: p0 and p′0; knot 1: p1 and p′1)
      const k = (p: [number, number], d: [number, number]) => ({ p, in: d, out: d, join: 'C1' as const });
      const spline = {
        ...app.store.state.scene.spline,
        knots: [k([-1.2, -0.7], [0.6, 4.2]), k([1.3, 0.5], [3, -1.5])],
      };
      app.store.dispatch({ type: 'setScene', scene: { ...app.store.state.scene, spline } });
    });
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toMatch(/^✓ Passed/);
    await page.context().close();
  });
});

describe('export', () => {
  it('the PNG export decodes and holds curve pixels', async () => {
    const page = await openApp(e);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      (await exportItem(page, 'export-png')).click(),
    ]);
    const path = await download.path();
    const bytes = readFileSync(path);
    expect(bytes.subarray(1, 4).toString()).toBe('PNG');
    const dark = await page.evaluate(async (bytes) => {
      const blob = new Blob([new Uint8Array(bytes)], { type: 'image/png' });
      const img = await createImageBitmap(blob);
      const c = new OffscreenCanvas(img.width, img.height);
      const ctx = c.getContext('2d');
      if (!ctx) return -1;
      ctx.drawImage(img, 0, 0);
      const d = ctx.getImageData(0, 0, img.width, img.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if ((d[i] ?? 255) < 60 && (d[i + 1] ?? 255) < 60 && (d[i + 2] ?? 255) < 70) n++;
      return n;
    }, Array.from(bytes));
    expect(dark).toBeGreaterThan(1000); // the 5 px curve is thousands of dark pixels
    // the whole view: canvas + plots + the numbers, wider and taller than the canvas alone
    const [view] = await Promise.all([page.waitForEvent('download'), (await exportItem(page, 'export-view')).click()]);
    const viewBytes = readFileSync(await view.path());
    const size = await page.evaluate(async (b) => {
      const img = await createImageBitmap(new Blob([new Uint8Array(b)], { type: 'image/png' }));
      const c = document.getElementById('canvas') as HTMLCanvasElement;
      return [img.width - c.width, img.height - c.height];
    }, Array.from(viewBytes));
    expect(size[0]).toBeGreaterThan(100);
    expect(size[1]).toBeGreaterThan(50);
    const [json] = await Promise.all([page.waitForEvent('download'), (await exportItem(page, 'export-json')).click()]);
    const text = readFileSync(await json.path(), 'utf8');
    expect(JSON.parse(text).spline.knots[0]).toEqual([-1.5, -0.2]); // version 2: the spline
    await page.context().close();
  });

  it('PNG with panels holds the plots of the state it saves, though they were scrolled out of view (390×844, the workspace read)', async () => {
    const page = await openApp(e, '', { width: 390, height: 844 });
    // down at the workspace under the plots, more than the observer's margin past them: the
    // plots are not drawn per frame while the curve changes
    const away = await page.evaluate(() => {
      window.scrollTo(0, document.documentElement.scrollHeight);
      return -(document.getElementById('coord-plot')?.getBoundingClientRect().bottom ?? 0);
    });
    expect(away).toBeGreaterThan(200);
    await page.evaluate(async () => {
      window.hermiteLab?.store.dispatch({ type: 'setU', u: 0.85 });
      window.hermiteLab?.store.dispatch({ type: 'setEntry', key: 'p1', value: [1.2, 0.9] });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    });
    const [view] = await Promise.all([
      page.waitForEvent('download'),
      page.evaluate(() => document.getElementById('export-view')?.click()),
    ]);
    const bytes = Array.from(readFileSync(await view.path()));
    // the same plots drawn on screen for the same state: scrolled to, the frame that draws them
    const differing = await page.evaluate(async (b) => {
      document.getElementById('basis-plot')?.scrollIntoView();
      for (let i = 0; i < 3; i++) await new Promise((r) => requestAnimationFrame(r));
      const img = await createImageBitmap(new Blob([new Uint8Array(b)], { type: 'image/png' }));
      const out = new OffscreenCanvas(img.width, img.height).getContext('2d');
      if (!out) throw new Error('no 2D context');
      out.drawImage(img, 0, 0);
      const stage = document.getElementById('canvas') as HTMLCanvasElement;
      let x = 0;
      const counts: number[] = [];
      for (const id of ['basis-plot', 'coord-plot']) {
        const plot = document.getElementById(id) as HTMLCanvasElement;
        const shown = plot.getContext('2d')?.getImageData(0, 0, plot.width, plot.height).data;
        const saved = out.getImageData(x, stage.height, plot.width, plot.height).data;
        let n = 0;
        for (let i = 0; i < saved.length; i++) if (saved[i] !== shown?.[i]) n++;
        counts.push(n);
        x += plot.width;
      }
      return counts;
    }, bytes);
    expect(differing).toEqual([0, 0]);
    await page.context().close();
  });

  it('Save PNG holds the labels and axis numbers the canvas shows (a DOM layer over it on screen)', async () => {
    const page = await openApp(e);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      (await exportItem(page, 'export-png')).click(),
    ]);
    const bytes = readFileSync(await download.path());
    // Pixels that differ from the bare canvas (the old export differs nowhere): the texts, some
    // in p₀'s label colour (its handle is on the bare canvas too, so it is no such difference).
    const changed = await page.evaluate(async (b) => {
      const img = await createImageBitmap(new Blob([new Uint8Array(b)], { type: 'image/png' }));
      const canvas = document.getElementById('canvas') as HTMLCanvasElement;
      const read = (src: CanvasImageSource) => {
        const c = new OffscreenCanvas(canvas.width, canvas.height);
        const ctx = c.getContext('2d');
        if (!ctx) throw new Error('no 2d');
        ctx.drawImage(src, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const png = read(img);
      const bare = read(canvas);
      const label = document.querySelector('.canvas-label[data-label="p0"]');
      const ink = (label ? getComputedStyle(label).color : '').match(/\d+/g)?.map(Number) ?? [];
      let any = 0;
      let p0 = 0;
      for (let i = 0; i < png.length; i += 4) {
        const d = [0, 1, 2].reduce((sum, k) => sum + Math.abs((png[i + k] ?? 0) - (bare[i + k] ?? 0)), 0);
        if (d < 60) continue;
        any++;
        if ([0, 1, 2].reduce((sum, k) => sum + Math.abs((png[i + k] ?? 0) - (ink[k] ?? -999)), 0) < 60) p0++;
      }
      return { any, p0 };
    }, Array.from(bytes));
    expect(changed.any).toBeGreaterThan(300);
    expect(changed.p0).toBeGreaterThan(10);
    await page.context().close();
  });

  it('importing a broken JSON file says why and keeps the scene', async () => {
    const page = await openApp(e);
    const before = await appState(page);
    await page.setInputFiles('#import-file', {
      name: 'bad.json',
      mimeType: 'application/json',
      buffer: Buffer.from('{"format":"hermite-lab-scene","version":1,"p0":[1e999,0]}'),
    });
    await page.waitForFunction(() => document.getElementById('notice')?.textContent?.includes('could not be imported'));
    expect(await page.textContent('#notice')).toContain('p0 x: Infinity is outside ±1 000 000.');
    expect((await appState(page)).scene).toEqual(before.scene);
    // one byte over the limit is told in exact bytes, never "1 MB; files are under 1 MB"
    await page.setInputFiles('#import-file', {
      name: 'big.json',
      mimeType: 'application/json',
      buffer: Buffer.alloc(1_000_001, 0x20),
    });
    await page.waitForFunction(() => document.getElementById('notice')?.textContent?.includes('1 000 001 bytes'));
    expect(await page.textContent('#notice')).toBe(
      'That file could not be imported, so nothing changed: The file is 1 000 001 bytes; scene files can be at most 1 000 000 bytes.',
    );
    expect((await appState(page)).scene).toEqual(before.scene);
    await page.context().close();
  });
});

describe('offline and safe', () => {
  it('has a CSP without unsafe-eval or inline scripts, and requests nothing off its origin', async () => {
    const context = await e.browser.newContext();
    const page = await context.newPage();
    const offOrigin: string[] = [];
    const origin = new URL(e.url).origin;
    page.on('request', (r) => {
      const u = r.url();
      if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) offOrigin.push(u);
    });
    await page.goto(`${e.url}#step=8`);
    await waitReady(page);
    await page.keyboard.press('PageUp');
    await page.waitForTimeout(300);
    const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    expect(csp).toContain("script-src 'self'");
    expect(csp).not.toContain('unsafe-eval');
    expect(/script-src[^;]*unsafe-inline/.test(csp ?? '')).toBe(false);
    expect(offOrigin).toEqual([]);
    await context.close();
  });

  it('the single-file build loads from file:// with no network and draws the curve', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const requests: string[] = [];
    page.on('request', (r) => requests.push(r.url()));
    await page.goto(`file://${resolve('dist-single/index.html')}#step=2`);
    await waitReady(page);
    const fetched = requests.filter((u) => !u.startsWith('data:'));
    expect(fetched.length).toBe(1);
    expect(fetched[0]).toContain('dist-single/index.html');
    expect(await page.locator('#boot-note').count()).toBe(0); // the single file starts: no "could not start" note
    const drawn = await page.evaluate(() => {
      const app = window.hermiteLab;
      const gl = app?.gl;
      if (!app || !gl) return false;
      const k = app.store.state.scene.spline.knots;
      const g = { p0: k[0]?.p ?? [0, 0], p1: k[1]?.p ?? [0, 0], dp0: k[0]?.out ?? [0, 0], dp1: k[1]?.in ?? [0, 0] };
      const v = app.view;
      // the CPU p(0.25) → device pixel (bottom-up), then the GPU pixel there is curve-dark
      const t = 0.25;
      const h = [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];
      const x = h[0]! * g.p0[0] + h[1]! * g.p1[0] + h[2]! * g.dp0[0] + h[3]! * g.dp1[0];
      const y = h[0]! * g.p0[1] + h[1]! * g.p1[1] + h[2]! * g.dp0[1] + h[3]! * g.dp1[1];
      const px = new Uint8Array(4);
      const dx = (v.cssWidth / 2 + (x - v.centerX) * v.cssPerUnit) * v.dpr;
      const dy = (v.cssHeight / 2 + (y - v.centerY) * v.cssPerUnit) * v.dpr;
      gl.readPixels(Math.floor(dx), Math.floor(dy), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return px[0]! < 80 && px[1]! < 80;
    });
    expect(drawn).toBe(true);
    await context.close();
  });

  it('the multi-file build opened from file:// says how to open it instead of a blank page; served, it says nothing', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    await page.goto(`file://${resolve('dist/index.html')}`);
    await page.waitForTimeout(500); // the module script fails to load; nothing removes the note
    const note = page.locator('#boot-note');
    expect(await note.isVisible()).toBe(true);
    const text = await note.textContent();
    expect(text).toContain('dist-single/index.html');
    expect(text).toContain('npm start');
    // it covers the page (so the unstyled markup is not what the student sees) and is readable
    const box = await note.boundingBox();
    expect(box?.width).toBe(1366);
    expect(box?.height).toBe(768);
    expect(await note.evaluate((el) => getComputedStyle(el).backgroundColor)).toBe('rgb(255, 255, 255)');
    await context.close();
    // served, the app starts and the note is gone
    const served = await openApp(e);
    expect(await served.locator('#boot-note').count()).toBe(0);
    await served.context().close();
  });
});
