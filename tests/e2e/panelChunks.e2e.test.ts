/**
 * The panels loaded when first shown (docs/performance.md, "Loaded when opened"; ui/panels/panelChunks.ts),
 * on the production build: the opening page and the lecture's steps never request the Derivatives
 * workspace's chunk (unless a step shows that workspace, or the next one does); its tab does, says "Loading…" while the
 * chunk is on its way, and its panels then work; a `view=derivatives&dots=1` link works from a
 * cold load; a link's overlays are drawn and kept while the chunk is not loaded; the single file
 * (chunks inlined) shows the workspace offline from file://.
 */
import { resolve } from 'node:path';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LAST_STEP, lessonOf, stepAt } from '../../src/model/lessons/lecture';
import { stepWorkspace } from '../../src/model/lessons/workspaces';
import { type E2E, holdChunk, openApp, openWorkspace, startE2E, waitReady } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const CHUNK = /\/derivativesPanel-[\w-]+\.js(?:\?|$)/;

/** The URLs of the Derivatives chunk the page requests from now on. */
function chunkRequests(page: Page): string[] {
  const seen: string[] = [];
  page.on('request', (r) => {
    if (CHUNK.test(r.url())) seen.push(r.url());
  });
  return seen;
}

/** The Derivatives panel, built: its maths typeset, its spoken twin and plots' words written, no "Loading…". */
const panelBuilt = (page: Page) =>
  page.waitForFunction(
    () =>
      document.querySelector('#derivatives-tex .katex') !== null &&
      (document.getElementById('deriv-readouts-text')?.textContent ?? '') !== '' &&
      (document.getElementById('speed-text')?.textContent ?? '') !== '' &&
      document.querySelector('#derivatives-panel .panel__loading') === null,
    null,
    { timeout: 30_000 },
  );

describe("the Derivatives workspace's chunk", () => {
  it('is not requested by the opening page nor by any lecture step that does not show the workspace', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    page.on('pageerror', (err) => {
      throw err;
    });
    const seen = chunkRequests(page);
    await page.goto(e.url);
    await waitReady(page);
    expect(await page.evaluate(() => window.hermiteLab?.store.state.workspace)).toBe('hermite');
    expect(seen).toEqual([]);
    await page.click('#step-next'); // "Start the lecture"
    // whether a step so far showed the Derivatives workspace (none does today)
    let shown = false;
    for (let n = 1; n <= LAST_STEP; n++) {
      // generous: entering the lecture lays the column out again, seconds on 2 shared cores
      await page.waitForFunction((k) => window.hermiteLab?.store.state.step === k, n, { timeout: 60_000 });
      shown ||= stepWorkspace(lessonOf(n).id, stepAt(n).focus) === 'derivatives';
      // the step before one that shows it may ask for it too, once the page is idle (the clicker's
      // next step is prepared ahead, ui/panels/lecturePanel.ts)
      const ahead = n < LAST_STEP && stepWorkspace(lessonOf(n + 1).id, stepAt(n + 1).focus) === 'derivatives';
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      if (!ahead) expect({ step: n, requested: seen.length > 0 }).toEqual({ step: n, requested: shown });
      if (n < LAST_STEP) await page.click('#step-next');
    }
    await context.close();
  }, 300_000);

  it('is requested by the tab, says "Loading…" until it lands, then its panels work', async () => {
    const page = await openApp(e);
    const seen = chunkRequests(page);
    expect(seen).toEqual([]);
    // hold the chunk back until the page has shown that it is loading
    const release = await holdChunk(page, CHUNK);
    // the tab itself: openWorkspace would wait for the chunk held back here
    await page.click('#tab-derivatives');
    await page.waitForFunction(
      () => document.querySelector('#derivatives-panel .panel__loading')?.textContent === 'Loading…',
    );
    expect(await page.locator('#derivatives-panel .panel__loading').isVisible()).toBe(true);
    release();
    await panelBuilt(page);
    expect(seen).toHaveLength(1);
    // the readouts follow t, the features list and the overlay toggles work
    const speed = await page.locator('#deriv-speed').textContent();
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setU', u: 0.9 }));
    await page.waitForFunction((before) => document.getElementById('deriv-speed')?.textContent !== before, speed);
    expect(await page.locator('#deriv-speed').textContent()).toMatch(/^\d+\.\d{3}$/);
    expect(await page.locator('#deriv-features li').count()).toBeGreaterThan(0);
    await page.getByRole('checkbox', { name: 'Curvature comb' }).check();
    expect(await page.evaluate(() => window.hermiteLab?.store.state.overlays.comb)).toBe(true);
    await page.waitForFunction(() => window.location.hash.includes('comb=1'), null, { timeout: 10_000 });
    // the plots drew something
    const inked = await page.evaluate(() => {
      const c = document.getElementById('speed-plot');
      return c instanceof HTMLCanvasElement && c.width > 0 && c.height > 0;
    });
    expect(inked).toBe(true);
    // another workspace and back: nothing is requested again
    await openWorkspace(page, 'hermite');
    await openWorkspace(page, 'derivatives');
    expect(seen).toHaveLength(1);
    await page.context().close();
  }, 120_000);

  it('left while its chunk is on its way: another workspace opens, and back its panel is built', async () => {
    const page = await openApp(e);
    const release = await holdChunk(page, CHUNK);
    await page.click('#tab-derivatives');
    await page.waitForFunction(
      () => document.querySelector('#derivatives-panel .panel__loading')?.textContent === 'Loading…',
    );
    // the Hermite workspace while the chunk is held, then the chunk lands with its workspace hidden
    await openWorkspace(page, 'hermite');
    release();
    await page.waitForFunction(() => window.hermiteLab?.store.state.workspace === 'hermite');
    await page.waitForTimeout(500);
    // its "Loading…" waits, hidden, for the workspace to show again (ui/kit/lazy.ts): not on screen
    expect(
      await page.locator('.panel__loading').evaluateAll((ns) => ns.filter((n) => n.getClientRects().length > 0).length),
    ).toBe(0);
    await openWorkspace(page, 'derivatives');
    await panelBuilt(page);
    await page.context().close();
  }, 120_000);

  it('a view=derivatives&dots=1 link works from a cold load', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    page.on('pageerror', (err) => {
      throw err;
    });
    const seen = chunkRequests(page);
    await page.goto(`${e.url}#view=derivatives&dots=1&comb=1`);
    await waitReady(page);
    await panelBuilt(page);
    expect(seen).toHaveLength(1);
    expect(await page.getByRole('checkbox', { name: 'Equal-t and equal-distance dots' }).isChecked()).toBe(true);
    expect(await page.getByRole('checkbox', { name: 'Curvature comb' }).isChecked()).toBe(true);
    const s = await page.evaluate(() => {
      const st = window.hermiteLab?.store.state;
      return { dots: st?.dots.on, comb: st?.overlays.comb, workspace: st?.workspace };
    });
    expect(s).toEqual({ dots: true, comb: true, workspace: 'derivatives' });
    await context.close();
  }, 120_000);

  it('a link with the dots and the comb opened in another workspace draws them and keeps them, chunk not loaded', async () => {
    const page = await openApp(e, '#view=hermite&dots=1&comb=1');
    const seen = chunkRequests(page);
    const s = await page.evaluate(() => {
      const st = window.hermiteLab?.store.state;
      return { dots: st?.dots.on, comb: st?.overlays.comb, workspace: st?.workspace };
    });
    // the link's view wins over the workspace its keys would open
    expect(s).toEqual({ dots: true, comb: true, workspace: 'hermite' });
    // the comb and the dots are on the canvas (the display list holds them: model, not the chunk):
    // the same view without them differs
    expect(await page.evaluate(() => window.hermiteLab?.renderer)).toBe('gl');
    const plain = await openApp(e, '#view=hermite');
    const shot = async (p: Page) => {
      const box = await p.locator('#canvas').boundingBox();
      if (!box) throw new Error('no canvas');
      return (await p.screenshot({ clip: box })).toString('base64');
    };
    expect(await shot(page)).not.toBe(await shot(plain));
    await plain.context().close();
    // a change elsewhere, then the autosave and the address still carry both keys
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setU', u: 0.4 }));
    await page.waitForFunction(() => /t=0\.4/.test(window.location.hash), null, { timeout: 10_000 });
    const hash = await page.evaluate(() => window.location.hash);
    expect(hash).toContain('dots=1');
    expect(hash).toContain('comb=1');
    await page.reload();
    await waitReady(page);
    expect(await page.evaluate(() => window.hermiteLab?.store.state.overlays.comb)).toBe(true);
    expect(seen).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('is inlined in the single file, which shows the workspace offline from file://', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const fetched: string[] = [];
    page.on('request', (r) => {
      if (!r.url().startsWith('data:')) fetched.push(r.url());
    });
    await page.goto(`file://${resolve('dist-single/index.html')}#view=derivatives&dots=1`);
    await waitReady(page);
    await panelBuilt(page);
    expect(await page.getByRole('checkbox', { name: 'Equal-t and equal-distance dots' }).isChecked()).toBe(true);
    expect(fetched.length).toBe(1);
    expect(fetched[0]).toContain('dist-single/index.html');
    await context.close();
  }, 120_000);
});
