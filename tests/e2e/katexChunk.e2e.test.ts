/**
 * KaTeX's chunk and the lessons' table on the production build (docs/performance.md, "Maths
 * typeset at build time"): Explore's Hermite workspace and all 8 steps of the Hermite lesson,
 * clicked through, are typeset from the build's two tables and never request KaTeX; the opening
 * page never asks for the lessons' table, a step asks for it and a step link opens with it, its
 * maths never shown as TeX; a step shown before that table arrives shows its TeX as text until it
 * has; another basis requests KaTeX (not the lessons' table) and is typeset once it has arrived;
 * the single file, whose tables are empty, typesets offline from file:// with KaTeX inlined.
 */
import { resolve } from 'node:path';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  type E2E,
  exportItem,
  holdLessons,
  LESSONS_CHUNK,
  openApp,
  openWorkspace,
  startE2E,
  waitReady,
} from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/** The URLs of KaTeX's chunk the page requests from now on. */
function katexRequests(page: Page): string[] {
  const seen: string[] = [];
  page.on('request', (r) => {
    if (/\/katex-[\w-]+\.js(?:\?|$)/.test(r.url())) seen.push(r.url());
  });
  return seen;
}

/** The URLs of the lessons' table's chunk the page requests from now on. */
function lessonRequests(page: Page): string[] {
  const seen: string[] = [];
  page.on('request', (r) => {
    if (LESSONS_CHUNK.test(r.url())) seen.push(r.url());
  });
  return seen;
}

/**
 * From the page's start, note every time a step's maths is in the page as TeX text (`.tex-source`
 * inside #step-tex): a step shown before its typesetting was there. Read with `flashes`.
 */
const watchSteps = (page: Page) =>
  page.addInitScript(() => {
    const w = window as unknown as { texFlashes: string[] };
    w.texFlashes = [];
    const look = () => {
      for (const el of document.querySelectorAll('#step-tex .tex-source'))
        w.texFlashes.push(el.textContent?.slice(0, 40) ?? '');
    };
    new MutationObserver(look).observe(document, { subtree: true, childList: true, characterData: true });
  });
const flashes = (page: Page) => page.evaluate(() => (window as unknown as { texFlashes: string[] }).texFlashes);

/** Until the lecture panel shows step `n` of the Hermite lesson (in the frame after the store has it). */
const stepOnScreen = (page: Page, n: number, timeout = 60_000) =>
  page.waitForFunction((k) => document.getElementById('step-indicator')?.textContent === `${k} / 8`, n, { timeout });

/** The shown step's maths: typeset (KaTeX's classes), no TeX source left, no NaN. */
const stepMaths = (page: Page) =>
  page.evaluate(() => {
    const shown = [...document.querySelectorAll('#step-tex > div:not([hidden])')];
    return {
      shown: shown.length,
      typeset: shown[0]?.querySelector('.katex-display .katex-html') !== null,
      source: document.querySelector('.tex-source') !== null,
      nan: /NaN|undefined/.test(shown[0]?.textContent ?? ''),
    };
  });

describe("KaTeX's chunk", () => {
  it('is never requested in Explore or in any of the 8 steps of the Hermite lesson', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const katex = katexRequests(page);
    const lessons = lessonRequests(page);
    await watchSteps(page);
    page.on('pageerror', (err) => {
      throw err;
    });
    await page.goto(e.url);
    await waitReady(page);
    expect(await page.locator('#matrix-tex .katex').count()).toBeGreaterThan(0);
    // The opening page never asks for the lessons' table: not for its first frame, nor once the
    // network is quiet (where the bench's build-size rows stop counting, scripts/bench.mjs), nor
    // at idle (an idle callback asked for now runs after those the first frames asked for).
    await page.waitForLoadState('networkidle');
    await page.evaluate(() => new Promise((r) => requestIdleCallback(r, { timeout: 5000 })));
    await page.evaluate(() => fetch(location.href).then((r) => r.text())); // a request after any it started then
    expect(lessons).toEqual([]);
    const arrived = page.waitForEvent('requestfinished', { predicate: (r) => LESSONS_CHUNK.test(r.url()) });
    await page.click('#step-next'); // "Start the lecture"
    for (let n = 1; n <= 8; n++) {
      // generous: entering the lecture lays the column out again, seconds on 2 shared cores
      await stepOnScreen(page, n, 60_000);
      await page.waitForFunction(() => document.querySelector('#step-tex > div:not([hidden]) .katex') !== null);
      expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
      if (n === 1) {
        // Step 1's maths is Explore's; the steps after it need the lessons' table, which step 1
        // asked for: here while the lecturer talks over step 1 (run, then two frames).
        expect(lessons.length).toBe(1);
        await arrived;
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      }
      if (n < 8) await page.click('#step-next');
    }
    expect(katex).toEqual([]);
    expect(lessons.length).toBe(1);
    // no step was ever shown with its maths as TeX text
    expect(await flashes(page)).toEqual([]);
    await context.close();
  }, 180_000);

  it("is not requested by a step link, which opens with the lessons' table and never shows TeX text", async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const katex = katexRequests(page);
    const lessons = lessonRequests(page);
    await watchSteps(page);
    page.on('pageerror', (err) => {
      throw err;
    });
    await page.goto(`${e.url}#step=4`);
    await waitReady(page);
    await page.waitForFunction(() => document.querySelector('#step-tex > div:not([hidden]) .katex') !== null);
    expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
    expect(await page.textContent('#step-indicator')).toBe('4 / 8');
    expect(lessons.length).toBe(1);
    expect(await flashes(page)).toEqual([]);
    await page.click('#step-next');
    await stepOnScreen(page, 5);
    expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
    expect(await flashes(page)).toEqual([]);
    expect(katex).toEqual([]);
    await context.close();
  }, 120_000);

  it("is not requested by a step shown before the lessons' table arrived: its TeX shows as text until it has", async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const katex = katexRequests(page);
    page.on('pageerror', (err) => {
      throw err;
    });
    // the lessons' table held back until released
    const release = await holdLessons(page);
    await page.goto(e.url);
    await waitReady(page);
    await page.click('#step-next');
    await stepOnScreen(page, 1, 60_000);
    // step 1 is typeset from Explore's table: nothing to wait for
    expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
    await page.click('#step-next');
    await stepOnScreen(page, 2);
    // never blank: the step's TeX as text, KaTeX not asked for
    const held = await page.evaluate(() => {
      const shown = document.querySelector('#step-tex > div:not([hidden])');
      return { source: shown?.querySelector('.tex-source')?.textContent ?? '', katex: shown?.querySelector('.katex') };
    });
    expect(held.source.length).toBeGreaterThan(20);
    expect(held.katex).toBeNull();
    release();
    await page.waitForFunction(() => document.querySelector('#step-tex > div:not([hidden]) .katex') !== null);
    await page.waitForFunction(() =>
      [...document.querySelectorAll('#step-tex > div:not([hidden]) [id^="st"]')].every((s) =>
        /^[−+]?\d|^[+−]$/.test(s.textContent ?? ''),
      ),
    );
    expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
    expect(katex).toEqual([]);
    await context.close();
  }, 120_000);

  it("is not requested by Print all steps from Explore, which waits for the lessons' table", async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const katex = katexRequests(page);
    page.on('pageerror', (err) => {
      throw err;
    });
    const release = await holdLessons(page);
    await page.goto(e.url);
    await waitReady(page);
    await page.evaluate(() => {
      const w = window as unknown as { printCalls: number };
      w.printCalls = 0;
      window.print = () => {
        w.printCalls++;
      };
    });
    await (await exportItem(page, 'print-all')).click();
    const sheet = () =>
      page.evaluate(() => ({
        calls: (window as unknown as { printCalls: number }).printCalls,
        pages: document.querySelectorAll('#print-sheet .print-page').length,
        typeset: document.querySelectorAll('#print-sheet .print-page__tex .katex').length,
        source: document.querySelectorAll('#print-sheet .tex-source').length,
      }));
    // the steps' maths is on its way: nothing is printed as TeX text meanwhile
    expect(await sheet()).toEqual({ calls: 0, pages: 0, typeset: 0, source: 0 });
    release();
    await page.waitForFunction(() => (window as unknown as { printCalls: number }).printCalls === 1);
    expect(await sheet()).toEqual({ calls: 1, pages: 8, typeset: 8, source: 0 });
    expect(katex).toEqual([]);
    await context.close();
  }, 120_000);

  it('is requested for another basis, whose panels are typeset once it has arrived', async () => {
    const page = await openApp(e);
    const katex = katexRequests(page);
    const lessons = lessonRequests(page);
    await openWorkspace(page, 'bases');
    await page.selectOption('#basis-select', 'bezier');
    // the matrix form is in the Hermite workspace: a hidden workspace's panels catch up when shown
    await openWorkspace(page, 'hermite');
    await page.waitForFunction(() => document.getElementById('bmfl-0')?.closest('.katex') != null);
    expect(katex.length).toBe(1);
    // maths in neither table asks for KaTeX at once, not for the lessons' table first
    expect(lessons).toEqual([]);
    expect(await page.locator('#matrix-tex .tex-source').count()).toBe(0);
    await page.waitForFunction(() => /^−?\d+\.\d+$/.test(document.getElementById('bmfl-0')?.textContent ?? ''));
    await page.context().close();
  }, 120_000);

  it('is inlined in the single file, which typesets the lesson offline from file://', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const fetched: string[] = [];
    page.on('request', (r) => {
      if (!r.url().startsWith('data:')) fetched.push(r.url());
    });
    await page.goto(`file://${resolve('dist-single/index.html')}#step=3`);
    await waitReady(page);
    await page.waitForFunction(() => document.querySelector('#step-tex > div:not([hidden]) .katex') !== null);
    expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
    expect(fetched.length).toBe(1);
    expect(fetched[0]).toContain('dist-single/index.html');
    await context.close();
  });
});
