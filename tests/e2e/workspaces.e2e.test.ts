/**
 * The side column's workspaces and the Export menu (docs/links.md: view=): the first view shows the
 * matrix form without scrolling and no spline control; the tab bar and the menu keep their
 * keyboard patterns, and a clicker's PageDown/PageUp still steps the lecture from either.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/** Two animation frames: the panels follow the store once per frame. */
const frames = (page: Page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const selectedTab = (page: Page) =>
  page.evaluate(() => document.querySelector('[role="tab"][aria-selected="true"]')?.id ?? null);
const focusedId = (page: Page) => page.evaluate(() => document.activeElement?.id ?? null);
const hash = (page: Page) => page.evaluate(() => location.hash);

describe('the first view', () => {
  for (const [w, h] of [
    [1366, 768],
    [1920, 1080],
  ] as const) {
    it(`${w}×${h}, no link: the whole matrix form is on the first screen, no spline control shows`, async () => {
      const page = await openApp(e, '', { width: w, height: h });
      const m = await page.evaluate(() => {
        const box = (id: string) => document.getElementById(id)?.getBoundingClientRect();
        return {
          matrix: box('matrix-panel')?.top ?? Number.POSITIVE_INFINITY,
          // its last row is the live p(t) = [t³ t² t 1]·M·G: the panel's bottom, not only its top
          matrixEnd: box('matrix-panel')?.bottom ?? Number.POSITIVE_INFINITY,
          plot: box('basis-plot')?.bottom ?? Number.POSITIVE_INFINITY,
          t: box('t')?.bottom ?? Number.POSITIVE_INFINITY,
          column: document.getElementById('panels')?.scrollHeight ?? Number.POSITIVE_INFINITY,
        };
      });
      expect(m.matrix).toBeLessThan(h - 100); // its title and the first rows of M, not just an edge
      expect(m.matrixEnd).toBeLessThanOrEqual(h);
      expect(m.plot).toBeLessThanOrEqual(h);
      expect(m.t).toBeLessThanOrEqual(h);
      if (w === 1366) expect(m.column).toBeLessThanOrEqual(2 * h);
      expect(await page.isVisible('#matrix-panel')).toBe(true);
      for (const id of ['#spline-panel', '#spline-rule', '#spline-join', '#spline-badge'])
        expect(await page.isVisible(id)).toBe(false);
      expect(await selectedTab(page)).toBe('tab-hermite');
      await page.context().close();
    });
  }

  it('every workspace’s side column is at most two screens tall at 1366×768', async () => {
    const page = await openApp(e);
    for (const id of ['hermite', 'spline', 'bases', 'forms', 'shader', 'derivatives']) {
      await page.click(`#tab-${id}`);
      await frames(page);
      // A workspace's maths is fitted in a frame or two after it shows (texFit.ts); wait for it.
      await page
        .waitForFunction(() => (document.getElementById('panels')?.scrollHeight ?? 0) <= 2 * 768, null, {
          timeout: 5000,
        })
        .catch(() => {}); // the assertion below says how tall it stayed
      const tall = await page.evaluate(() => document.getElementById('panels')?.scrollHeight ?? 0);
      expect(tall, id).toBeLessThanOrEqual(2 * 768);
    }
    await page.context().close();
  });
});

describe('the tab bar', () => {
  // a 390 px phone wrapped Derivatives onto a second row of its own
  it('390×844 touch: the six tabs are one row inside the screen, each named in full', async () => {
    const context = await e.browser.newContext({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const page = await context.newPage();
    await page.goto(e.url);
    await page.waitForFunction(() => window.hermiteLab?.warming === false, null, { timeout: 40_000 });
    const tabs = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('[role="tab"]')].map((t) => {
        const r = t.getBoundingClientRect();
        return { name: t.textContent, top: Math.round(r.top), left: r.left, right: r.right, height: r.height };
      }),
    );
    expect(tabs.map((t) => t.name)).toEqual(['Hermite', 'Spline', 'Bases', 'Forms', 'Shader', 'Derivatives']);
    expect(new Set(tabs.map((t) => t.top)).size, JSON.stringify(tabs)).toBe(1);
    for (const t of tabs) {
      expect(t.left).toBeGreaterThanOrEqual(0);
      expect(t.right).toBeLessThanOrEqual(390);
      expect(t.height).toBeGreaterThanOrEqual(44);
    }
    await context.close();
  });

  it('arrows, Home and End move between tabs (aria-selected follows); PageDown steps the lecture', async () => {
    const page = await openApp(e);
    expect(await page.getByRole('tablist', { name: 'Workspaces' }).count()).toBe(1);
    await page.focus('#tab-hermite');
    await page.keyboard.press('ArrowRight');
    await frames(page);
    expect(await selectedTab(page)).toBe('tab-spline');
    expect(await focusedId(page)).toBe('tab-spline');
    expect(await page.isVisible('#spline-panel')).toBe(true);
    // one tabpanel per workspace, named by its tab, which controls it; the others are hidden
    const spline = page.getByRole('tabpanel', { name: 'Spline' });
    expect(await spline.count()).toBe(1);
    expect(await page.getByRole('tabpanel').count()).toBe(1);
    expect(await page.getAttribute('#tab-spline', 'aria-controls')).toBe(await spline.getAttribute('id'));
    expect(await spline.locator('#spline-panel').isVisible()).toBe(true);
    expect(await spline.locator('#matrix-panel').isVisible()).toBe(true); // shared with Hermite
    expect(await spline.getAttribute('tabindex')).toBe('0'); // its first content is a heading
    expect(await page.locator('#tools-panel').evaluate((el) => el.closest('[role="tabpanel"]')?.id)).toBe(
      'workspace-spline',
    );
    expect((await appState(page)).step).toBe(0); // the arrow moved the tab, not the lecture
    await page.keyboard.press('End');
    await frames(page);
    expect(await selectedTab(page)).toBe('tab-derivatives');
    expect(await page.isVisible('#derivatives-panel')).toBe(true);
    expect(await page.isVisible('#spline-panel')).toBe(false);
    expect(await page.getByRole('complementary', { name: 'Lecture panels' }).ariaSnapshot()).toMatch(
      /- tab "Derivatives" \[selected\][\s\S]*- tabpanel "Derivatives":[\s\S]*heading "Derivatives from the same matrix M"/,
    );
    await page.keyboard.press('ArrowRight'); // wraps round
    await frames(page);
    expect(await selectedTab(page)).toBe('tab-hermite');
    await page.keyboard.press('ArrowLeft');
    await frames(page);
    expect(await selectedTab(page)).toBe('tab-derivatives');
    await page.keyboard.press('Home');
    await frames(page);
    expect(await selectedTab(page)).toBe('tab-hermite');
    expect(await page.getAttribute('#tab-spline', 'aria-selected')).toBe('false');
    expect(await page.getAttribute('#tab-spline', 'tabindex')).toBe('-1');
    // Space activates a tab in the tabs pattern (this one is active already): no lecture step
    await page.keyboard.press('Space');
    await frames(page);
    expect([(await appState(page)).step, await selectedTab(page), await focusedId(page)]).toEqual([
      0,
      'tab-hermite',
      'tab-hermite',
    ]);
    await page.keyboard.press('PageDown');
    expect((await appState(page)).step).toBe(1);
    await page.context().close();
  });
});

describe('view= in the link', () => {
  it('round-trips: a chosen workspace is written, the default one is not, and a link opens it', async () => {
    const page = await openApp(e);
    await page.click('#tab-bases');
    await page.evaluate(() => window.hermiteLab?.session.flush());
    expect(await hash(page)).toContain('view=bases');
    await page.click('#tab-hermite');
    await page.evaluate(() => window.hermiteLab?.session.flush());
    expect(await hash(page)).not.toContain('view=');
    await page.context().close();
    const opened = await openApp(e, '#view=spline');
    expect(await selectedTab(opened)).toBe('tab-spline');
    expect(await opened.isVisible('#spline-panel')).toBe(true);
    await opened.context().close();
  });

  it('an unknown workspace refuses the link with a sentence naming the key', async () => {
    const page = await openApp(e, '#p1=1,0&view=hodograph');
    expect(await page.textContent('#notice')).toContain(
      'view must be one of hermite, spline, bases, forms, shader, derivatives',
    );
    expect((await appState(page)).scene.geometry.p1).not.toEqual([1, 0]);
    expect(await selectedTab(page)).toBe('tab-hermite');
    await page.context().close();
  });
});

describe('the Export menu', () => {
  it('opens with Enter or ArrowDown, moves with the arrows and letters, closes with Escape, chooses with Enter', async () => {
    const page = await openApp(e);
    const button = page.getByRole('button', { name: 'Export' });
    expect(await button.getAttribute('aria-haspopup')).toBe('menu');
    await button.focus();
    await page.keyboard.press('Enter');
    expect(await button.getAttribute('aria-expanded')).toBe('true');
    expect(await page.isVisible('#export-menu')).toBe(true);
    expect(await focusedId(page)).toBe('export-png');
    await page.keyboard.press('ArrowDown');
    expect(await focusedId(page)).toBe('export-view');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp'); // wraps to the last
    expect(await focusedId(page)).toBe('print-all');
    await page.keyboard.press('Home');
    expect(await focusedId(page)).toBe('export-png');
    // type-ahead: "b" and "." do not blank the screen in a menu
    await page.keyboard.press('b');
    await page.keyboard.press('.');
    expect(await page.isVisible('#blank')).toBe(false);
    await page.keyboard.press('c'); // Copy link
    expect(await focusedId(page)).toBe('copy-link');
    await page.keyboard.press('Escape');
    expect(await page.isVisible('#export-menu')).toBe(false);
    expect(await button.getAttribute('aria-expanded')).toBe('false');
    expect(await focusedId(page)).toBe('export-button');
    await page.keyboard.press('ArrowDown');
    expect(await focusedId(page)).toBe('export-png');
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowUp');
    expect(await focusedId(page)).toBe('print-step');
    await page.keyboard.press('Escape');
    // choose with Enter: Save scene (JSON) downloads the scene
    await page.keyboard.press('Enter');
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowDown');
    expect(await focusedId(page)).toBe('export-json');
    const [download] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Enter')]);
    expect(download.suggestedFilename()).toBe('hermite-lab-scene.json');
    expect(await page.isVisible('#export-menu')).toBe(false);
    await page.context().close();
  });

  it('Space on a focused, closed menu button opens its menu and does not step the lecture', async () => {
    // The page's clicker takes Space as "next" everywhere else; the menu button pattern opens on it.
    for (const [hash, id, first] of [
      ['#step=3', 'export-button', 'export-png'],
      ['', 'preset', 'preset-s-curve'],
      ['', 'exercise', 'exercise-none'],
    ] as const) {
      const page = await openApp(e, hash, { width: 1024, height: 768 });
      const before = (await appState(page)).step;
      await page.focus(`#${id}`);
      await page.keyboard.press('Space');
      await frames(page);
      expect([id, await page.getAttribute(`#${id}`, 'aria-expanded'), await focusedId(page)]).toEqual([
        id,
        'true',
        first,
      ]);
      expect((await appState(page)).step).toBe(before);
      await page.keyboard.press('Escape');
      expect([await page.getAttribute(`#${id}`, 'aria-expanded'), await focusedId(page)]).toEqual(['false', id]);
      await page.context().close();
    }
  });

  it('PageDown with the menu open closes it without choosing and steps the lecture', async () => {
    const page = await openApp(e, '#step=6', { width: 1024, height: 768 });
    const before = (await appState(page)).scene;
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.click('#export-button');
    expect(await page.isVisible('#export-menu')).toBe(true);
    await page.keyboard.press('PageDown');
    expect(await page.isVisible('#export-menu')).toBe(false);
    expect((await appState(page)).step).toBe(7);
    await page.keyboard.press('PageUp');
    expect((await appState(page)).step).toBe(6);
    // the next click lands where it is aimed: nothing was chosen, the curve is the same
    await page.mouse.click(300, 300);
    await frames(page);
    expect((await appState(page)).scene.spline).toEqual(before.spline);
    expect(downloads).toBe(0);
    expect(await page.isVisible('#notice')).toBe(false);
    await page.context().close();
  });
});
