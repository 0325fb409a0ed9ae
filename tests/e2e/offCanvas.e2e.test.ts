/**
 * Focus never moves the stage (docs/teaching.md, "The canvas names things"), with the links that
 * first showed it moving and real Tab presses on the production build: a handle far outside the
 * view is shown inside the canvas and stays operable.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/**
 * Every element that focus has scrolled, and the window's offset: the stage, the handle and label
 * layers inside it (a clipped layer scrolled by focus shows its handle in view while the picture
 * under it stays put), the page.
 */
const scrolls = (page: Awaited<ReturnType<typeof openApp>>) =>
  page.evaluate(() => {
    const moved = [...document.querySelectorAll<HTMLElement>('body, body *')]
      .filter((el) => el.scrollLeft !== 0 || el.scrollTop !== 0)
      .map((el) => `${el.tagName.toLowerCase()}.${el.className} ${el.scrollLeft},${el.scrollTop}`);
    if (scrollX !== 0 || scrollY !== 0) moved.push(`window ${scrollX},${scrollY}`);
    return moved;
  });

describe('tabbing to a handle outside the canvas', () => {
  for (const hash of ['#dp0=30,0', '#dp0=1e6,1e6', '#p0=-40,25&step=2']) {
    it(`${hash}: Tab until the handle has focus; nothing scrolls, the handle is in the canvas and arrows move it`, async () => {
      const page = await openApp(e, hash);
      const key = hash.startsWith('#dp0') ? 'dp0' : 'p0';
      // The app opens fitted; the lecture's own frame ("0", Reset view) puts the handle far off it,
      // where a user once lost it. Its label says so with an arrow at the edge.
      await page.keyboard.press('0');
      await page.waitForFunction(
        (k) => /[←→↑↓↖↗↘↙]/.test(document.querySelector(`.canvas-label[data-label="${k}"]`)?.textContent ?? ''),
        key,
      );
      let found = false;
      for (let i = 0; i < 60 && !found; i++) {
        await page.keyboard.press('Tab');
        expect(await scrolls(page), `after Tab ${i + 1}`).toEqual([]);
        found = await page.evaluate((k) => document.activeElement?.getAttribute('data-entry') === k, key);
      }
      expect(found, `Tab reaches the ${key} handle`).toBe(true);
      const inside = await page.evaluate(() => {
        const el = document.activeElement as HTMLElement;
        const r = el.getBoundingClientRect();
        const c = (document.getElementById('canvas') as HTMLElement).getBoundingClientRect();
        const x = r.left + r.width / 2;
        const y = r.top + r.height / 2;
        return x >= c.left && x <= c.right && y >= c.top && y <= c.bottom;
      });
      expect(inside).toBe(true);
      const before = (await appState(page)).scene.geometry[key];
      await page.keyboard.press('ArrowDown'); // down: 1e6 is already the upper limit
      const after = (await appState(page)).scene.geometry[key];
      expect(after[0]).toBe(before[0]);
      expect(after[1]).toBeLessThan(before[1]);
      expect(await scrolls(page)).toEqual([]);
      await page.context().close();
    });
  }
});
