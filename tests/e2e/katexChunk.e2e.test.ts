/**
 * KaTeX's chunk on the production build (docs/performance.md, "Maths typeset at build time"):
 * Explore's Hermite workspace and all 8 steps of the Hermite lesson, clicked through, are typeset
 * from the build's table and never request it; another basis does, and is typeset once it has
 * arrived; the single file, whose table is empty, typesets offline from file:// with KaTeX inlined.
 */
import { resolve } from 'node:path';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type E2E, openApp, openWorkspace, startE2E, waitReady } from './harness';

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
    page.on('pageerror', (err) => {
      throw err;
    });
    await page.goto(e.url);
    await waitReady(page);
    expect(await page.locator('#matrix-tex .katex').count()).toBeGreaterThan(0);
    await page.click('#step-next'); // "Start the lecture"
    for (let n = 1; n <= 8; n++) {
      // generous: entering the lecture lays the column out again, seconds on 2 shared cores
      await page.waitForFunction((k) => window.hermiteLab?.store.state.step === k, n, { timeout: 60_000 });
      await page.waitForFunction(() => document.querySelector('#step-tex > div:not([hidden]) .katex') !== null);
      expect(await stepMaths(page)).toEqual({ shown: 1, typeset: true, source: false, nan: false });
      if (n < 8) await page.click('#step-next');
    }
    expect(katex).toEqual([]);
    await context.close();
  }, 180_000);

  it('is requested for another basis, whose panels are typeset once it has arrived', async () => {
    const page = await openApp(e);
    const katex = katexRequests(page);
    await openWorkspace(page, 'bases');
    await page.selectOption('#basis-select', 'bezier');
    // the matrix form is in the Hermite workspace: a hidden workspace's panels catch up when shown
    await openWorkspace(page, 'hermite');
    await page.waitForFunction(() => document.getElementById('bmfl-0')?.closest('.katex') != null);
    expect(katex.length).toBe(1);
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
