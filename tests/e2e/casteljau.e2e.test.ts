/**
 * De Casteljau's construction on the production build: `casteljau=1` opens it in the Bases
 * workspace; after a real move of the t slider the list "de Casteljau construction" reads the
 * construction at the new t (the model's own text); Split at t makes two segments, Undo joins
 * them; at 1024×768 in projector mode, with the construction on, nothing scrolls and no canvas
 * label overlaps another.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { casteljauItems } from '../../src/model/bases/casteljauText';
import type { Scene } from '../../src/model/state/scene';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const scene = (page: Page) =>
  page.evaluate(() => {
    const s = window.hermiteLab?.store.state;
    if (!s) throw new Error('no app');
    return s.scene;
  }) as Promise<Scene>;
const listItems = (page: Page) =>
  page.locator('ol[aria-label="de Casteljau construction"] > li').evaluateAll((els) => els.map((el) => el.textContent));

describe('de Casteljau’s construction', () => {
  it('Split at t makes two segments meeting at p(t); Undo joins them; elsewhere it says why', async () => {
    const page = await openApp(e, '#casteljau=1');
    await page.click('#casteljau-split');
    expect((await scene(page)).spline.knots).toHaveLength(3);
    expect(await page.getAttribute('#tab-bases', 'aria-selected')).toBe('true');
    await page.keyboard.press('Control+z');
    expect((await scene(page)).spline.knots).toHaveLength(2);
    await page.selectOption('#basis-select', 'bezier');
    await page.locator('#casteljau-on').focus();
    await page.keyboard.press('s');
    expect((await scene(page)).spline.knots).toHaveLength(2);
    expect(await page.textContent('#notice')).toContain('Switch the basis to Hermite');
    await page.context().close();
  });

  it('opens from its link, and its list follows a real slider move', async () => {
    const page = await openApp(e, '#casteljau=1');
    expect(await page.getAttribute('#tab-bases', 'aria-selected')).toBe('true');
    expect(await page.isChecked('#casteljau-on')).toBe(true);
    const list = page.getByRole('list', { name: 'de Casteljau construction' });
    expect(await list.isVisible()).toBe(true);
    expect(await listItems(page)).toEqual(casteljauItems(await scene(page)));
    // drag the slider's thumb to about 0.7 with the real pointer
    const box = await page.locator('#t').boundingBox();
    if (!box) throw new Error('no slider');
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width * 0.3, y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.5, y, { steps: 4 });
    await page.mouse.move(box.x + box.width * 0.7, y, { steps: 4 });
    await page.mouse.up();
    const moved = await scene(page);
    expect(moved.u).toBeGreaterThan(0.6);
    // the list is rewritten at most twice a second; the last value lands
    await page.waitForTimeout(700);
    const items = await listItems(page);
    expect(items).toEqual(casteljauItems(await scene(page)));
    expect(items[3]).toMatch(/^Level 3, the lerp at t = 0\.[67]\d of level 2, on the curve: p\(t\) = \(−?\d/);
    await page.context().close();
  });

  it('1024×768 projector with the construction on: no scrolling, no labels overlapping', async () => {
    for (const hash of ['#casteljau=1&projector=1', '#step=repeated-lerp&projector=1']) {
      const page = await openApp(e, hash, { width: 1024, height: 768 });
      await page.evaluate(() => document.fonts.ready);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      await page.screenshot({
        path: `tests/artifacts/casteljau-1024-${hash.includes('step') ? 'step' : 'explore'}.png`,
      });
      const problems = await page.evaluate(() => {
        const out: string[] = [];
        const root = document.scrollingElement ?? document.documentElement;
        if (root.scrollWidth > innerWidth + 1) out.push('page scrolls horizontally');
        if (root.scrollHeight > innerHeight + 1) out.push('page scrolls vertically');
        const labels = [...document.querySelectorAll<HTMLElement>('.canvas-label')].filter(
          (el) => !el.hidden && el.getClientRects().length > 0,
        );
        const casteljau = labels.filter((el) => el.classList.contains('canvas-label--casteljau'));
        if (casteljau.length !== 5) out.push(`${casteljau.length} construction labels, not 5`);
        const canvas = (document.getElementById('canvas') as HTMLElement).getBoundingClientRect();
        const boxes = labels.map((el) => ({ t: el.textContent, r: el.getBoundingClientRect() }));
        for (const { t, r } of boxes)
          if (
            r.left < canvas.left - 1 ||
            r.right > canvas.right + 1 ||
            r.top < canvas.top - 1 ||
            r.bottom > canvas.bottom + 1
          )
            out.push(`label ${t} is outside the canvas`);
        for (let i = 0; i < boxes.length; i++)
          for (let j = i + 1; j < boxes.length; j++) {
            const a = boxes[i];
            const b = boxes[j];
            if (!a || !b) continue;
            const w = Math.min(a.r.right, b.r.right) - Math.max(a.r.left, b.r.left);
            const h = Math.min(a.r.bottom, b.r.bottom) - Math.max(a.r.top, b.r.top);
            if (w > 1 && h > 1) out.push(`label ${a.t} overlaps ${b.t}`);
          }
        return out;
      });
      expect(problems, hash).toEqual([]);
      await page.context().close();
    }
  });
});
