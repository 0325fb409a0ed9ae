/**
 * The screen at laptop, desktop and small sizes: the session bar is one row where the side column
 * has room for it (1366×768 up), two tidy rows at 1024×768, never a control outside the column.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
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
