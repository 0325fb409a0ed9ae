/**
 * The screen at laptop, desktop and small sizes: the session bar is one row where the side column
 * has room for it (1366×768 up), two tidy rows at 1024×768, never a control outside the column.
 */
import { resolve } from 'node:path';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, type E2E, handleOnPage, openApp, startE2E, waitReady } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
  // The first page of a cold browser compiles the app's chunks and SwiftShader's shaders: on a
  // loaded two-core machine that alone can outlast waitReady's limit, so it is done here once.
  const page = await e.browser.newPage();
  await page.goto(e.url);
  await page.waitForFunction(() => window.hermiteLab?.warming === false, null, { timeout: 90_000 });
  await page.close();
}, 120_000);
afterAll(async () => {
  await e.close();
});

/** The session bar's box, one row's height (its tallest control) and the rows its controls sit on. */
const sessionBar = (page: Page) =>
  page.evaluate(() => {
    const bar = document.querySelector('.sessionbar') as HTMLElement;
    const box = bar.getBoundingClientRect();
    const kids = Array.from(bar.children)
      .filter((k) => k instanceof HTMLElement && k.offsetParent !== null && getComputedStyle(k).position !== 'absolute')
      .map((k) => k.getBoundingClientRect());
    return {
      height: box.height,
      row: Math.max(...kids.map((k) => k.height)),
      rows: new Set(kids.map((k) => Math.round(k.top))).size,
      inside: kids.every((k) => k.left >= box.left - 0.5 && k.right <= box.right + 0.5),
    };
  });

describe('the session bar', () => {
  for (const [w, h] of [
    [1366, 768],
    [1920, 1080],
  ] as const) {
    it(`is one line at ${w}×${h}: its height is one row's`, async () => {
      const page = await openApp(e, '', { width: w, height: h });
      const bar = await sessionBar(page);
      expect(bar.rows).toBe(1);
      expect(bar.height).toBeCloseTo(bar.row, 0);
      expect(bar.inside).toBe(true);
      // and every workspace tab on one row, each a 44 px target
      const tabs = await page.evaluate(() =>
        Array.from(document.querySelectorAll('[role="tab"]'), (t) => t.getBoundingClientRect()).map((r) => ({
          top: Math.round(r.top),
          height: r.height,
        })),
      );
      expect(tabs.length).toBeGreaterThanOrEqual(6);
      expect(new Set(tabs.map((t) => t.top)).size).toBe(1);
      for (const t of tabs) expect(t.height).toBeGreaterThanOrEqual(44);
      await page.context().close();
    });
  }

  it('is at most two rows at 1024×768, every control inside the column', async () => {
    const page = await openApp(e, '', { width: 1024, height: 768 });
    const bar = await sessionBar(page);
    expect(bar.rows).toBeLessThanOrEqual(2);
    expect(bar.inside).toBe(true);
    // Undo and Redo are arrows on screen, and keep their names for assistive tech
    expect(await page.getByRole('button', { name: 'Undo', exact: true }).count()).toBe(1);
    expect(await page.getByRole('button', { name: 'Redo', exact: true }).count()).toBe(1);
    await page.context().close();
  });
});

/** Open the app on a touch screen (a phone's or a tablet's emulation: touch events, a mobile viewport). */
async function openTouch(width: number, height: number, hash = ''): Promise<Page> {
  const context = await e.browser.newContext({ viewport: { width, height }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  page.on('pageerror', (err) => {
    throw err;
  });
  await page.goto(`${e.url}${hash}`);
  await waitReady(page);
  return page;
}

/** Page-space boxes (scroll included) of the zones a phone stacks. */
const zones = (page: Page) =>
  page.evaluate(() => {
    const box = (id: string) => {
      const r = (document.getElementById(id) as HTMLElement).getBoundingClientRect();
      return { top: r.top + scrollY, bottom: r.bottom + scrollY, height: r.height, left: r.left, right: r.right };
    };
    return {
      canvas: box('canvas'),
      t: box('t'),
      readout: box('pt'),
      basis: box('basis-plot'),
      coord: box('coord-plot'),
      geometry: box('coords'),
      tabs: box('workspace-tabs'),
      pageWidth: document.documentElement.scrollWidth,
    };
  });

const frameNow = (page: Page) => page.evaluate(() => window.hermiteLab?.store.state.frame);

describe('phones and tablets, portrait and landscape', () => {
  for (const [w, h] of [
    [390, 844],
    [844, 390],
    [768, 1024],
    [1024, 768],
  ] as const) {
    it(`${w}×${h} touch: the canvas, then t and the readouts, then both plots (≥ 120 px, apart), then the tabs`, async () => {
      const page = await openTouch(w, h);
      const z = await zones(page);
      expect(z.basis.height).toBeGreaterThanOrEqual(120);
      expect(z.coord.height).toBeGreaterThanOrEqual(120);
      expect(z.pageWidth).toBeLessThanOrEqual(w); // nothing sideways
      // reading order: top to bottom (or, side by side, the plots under the t row)
      expect(z.canvas.top).toBeLessThan(z.t.top);
      expect(z.t.bottom).toBeLessThanOrEqual(z.basis.top);
      expect(z.readout.bottom).toBeLessThanOrEqual(z.basis.top);
      // the plots and the Geometry table never print over one another
      const apart = (a: typeof z.basis, b: typeof z.basis) =>
        a.bottom <= b.top + 0.5 || b.bottom <= a.top + 0.5 || a.right <= b.left + 0.5 || b.right <= a.left + 0.5;
      expect(apart(z.basis, z.coord) && apart(z.coord, z.geometry) && apart(z.basis, z.geometry)).toBe(true);
      // one column on a touch screen of these sizes: the workspace tabs come after the plots
      expect(z.tabs.top).toBeGreaterThanOrEqual(Math.max(z.basis.bottom, z.coord.bottom));
      await page.screenshot({ path: resolve(`tests/artifacts/touch-${w}x${h}.png`), fullPage: true });
      await page.context().close();
    });
  }

  it('390×844 touch: step 8 keeps its basis plot readable, clear of the Geometry table', async () => {
    const page = await openTouch(390, 844, '#step=8');
    const z = await zones(page);
    expect(z.basis.height).toBeGreaterThanOrEqual(120);
    expect(z.basis.bottom).toBeLessThanOrEqual(z.geometry.top);
    await page.context().close();
  });

  it('390×844 touch: one finger drags a handle, on empty canvas moves no view; two fingers pinch the view', async () => {
    const page = await openTouch(390, 844);
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: [number, number][]) =>
      cdp.send('Input.dispatchTouchEvent', {
        type,
        touchPoints: points.map(([x, y], id) => ({ x, y, id })),
      });
    const box = await page.locator('#canvas').boundingBox();
    if (!box) throw new Error('no canvas');
    // one finger on a handle drags it (before the zoom below puts p0 off the canvas)
    const p0 = (await appState(page)).scene.geometry.p0;
    const [hx, hy] = await handleOnPage(page, 'p0');
    await touch('touchStart', [[hx, hy]]);
    for (let i = 1; i <= 5; i++) await touch('touchMove', [[hx + 8 * i, hy - 3 * i]]);
    await touch('touchEnd', []);
    const moved = (await appState(page)).scene.geometry.p0;
    expect(moved[0]).toBeGreaterThan(p0[0]);
    expect(moved[1]).toBeGreaterThan(p0[1]);
    // empty canvas, low down (the lecture's curve is in the middle)
    const cx = box.x + box.width * 0.5;
    const cy = box.y + box.height * 0.88;
    const before = await frameNow(page);
    // one finger: the page's (the view stays)
    await touch('touchStart', [[cx, cy]]);
    for (let i = 1; i <= 5; i++) await touch('touchMove', [[cx + 6 * i, cy - 4 * i]]);
    await touch('touchEnd', []);
    expect(await frameNow(page)).toEqual(before);
    // two fingers spreading apart: the view zooms in about them
    await touch('touchStart', [
      [cx - 30, cy],
      [cx + 30, cy],
    ]);
    for (let i = 1; i <= 6; i++)
      await touch('touchMove', [
        [cx - 30 - 10 * i, cy],
        [cx + 30 + 10 * i, cy],
      ]);
    await touch('touchEnd', []);
    const after = await frameNow(page);
    if (!before || !after) throw new Error('no frame');
    const span = (f: typeof before) => f.xMax - f.xMin;
    expect(span(after)).toBeLessThan(span(before) * 0.6); // 60 → 180 px apart: about ×3 closer
    await page.context().close();
  });
});
