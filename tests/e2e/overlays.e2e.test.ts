/**
 * The curvature overlays (docs/derivatives.md, "Overlays") in Chromium: a link with
 * `view=derivatives&comb=1&combScale=…&osc=1&bbox=1` opens them on, their controls named and at
 * least 44 px tall; a real drag of p′1 moves the comb and the circle on the canvas and the link
 * keeps the keys (reopened, it draws them again); a toggle turns its overlay off; a bad value is
 * refused with the key.
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { OVERLAY_COLOR } from '../../src/model/display/overlays';
import { canvasInk, handleOnPage, openApp, waitSaveState, warmE2E } from './harness';

const e2e = warmE2E();

const LINK = '#p0=-1.5,-0.2&p1=1.5,0.2&dp0=1.5,3&dp1=1.5,3&t=0.3&view=derivatives&comb=1&combScale=0.8&osc=1&bbox=1';

/** The comb's and the osculating circle's ink on the GL canvas (and where the comb's is). */
const overlayInk = async (page: Page) => {
  const [comb, osc] = await canvasInk(page, [OVERLAY_COLOR.comb, OVERLAY_COLOR.osc]);
  return { comb: comb?.count ?? 0, osc: osc?.count ?? 0, where: comb?.where ?? 0 };
};

describe('the curvature overlays', () => {
  it('open from the link, named and reachable, and follow a real drag; the link keeps them', async () => {
    const page = await openApp(e2e(), LINK);
    expect(await page.getAttribute('#tab-derivatives', 'aria-selected')).toBe('true');
    const comb = page.getByRole('checkbox', { name: 'Curvature comb' });
    const osc = page.getByRole('checkbox', { name: 'Osculating circle at t' });
    const bbox = page.getByRole('checkbox', { name: 'Tight bounding box' });
    const scale = page.getByRole('slider', { name: 'comb scale' });
    expect(await comb.isChecked()).toBe(true);
    expect(await osc.isChecked()).toBe(true);
    expect(await bbox.isChecked()).toBe(true);
    expect(await scale.inputValue()).toBe('0.8');
    for (const target of [comb, osc, bbox, scale]) {
      const label = target.locator('xpath=ancestor::label');
      const box = await label.boundingBox();
      expect(box?.height ?? 0).toBeGreaterThanOrEqual(44);
    }
    const before = await overlayInk(page);
    expect(before.comb).toBeGreaterThan(500);
    expect(before.osc).toBeGreaterThan(100);
    await page.screenshot({ path: 'tests/artifacts/overlays/opened.png' });
    await page.locator('#deriv-overlays').screenshot({ path: 'tests/artifacts/overlays/controls.png' });

    const [x, y] = await handleOnPage(page, 'dp1');
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 50, y + 90, { steps: 8 });
    await page.mouse.up();
    const after = await overlayInk(page);
    expect(after.comb).toBeGreaterThan(500);
    expect(Math.abs(after.where - before.where) + Math.abs(after.comb - before.comb)).toBeGreaterThan(100);
    await page.screenshot({ path: 'tests/artifacts/overlays/after-drag.png' });

    await waitSaveState(page, 'idle');
    const hash = await page.evaluate(() => window.location.hash);
    for (const key of ['comb=1', 'combScale=0.8', 'osc=1', 'bbox=1']) expect(hash).toContain(key);
    expect(hash).not.toContain('view=');
    // The same link in a new page draws the same overlays.
    const again = await openApp(e2e(), hash);
    expect(await again.getByRole('checkbox', { name: 'Curvature comb' }).isChecked()).toBe(true);
    expect(await again.evaluate(() => window.hermiteLab?.store.state.overlays)).toEqual({
      comb: true,
      combScale: 0.8,
      osc: true,
      bbox: true,
    });
    // (its view may be fitted otherwise: the drag left p′1 near the canvas's edge)
    expect((await overlayInk(again)).comb).toBeGreaterThan(500);
    await again.context().close();

    // Off: the comb leaves the canvas and the link.
    await comb.uncheck();
    expect((await overlayInk(page)).comb).toBeLessThan(20);
    await waitSaveState(page, 'idle');
    expect(await page.evaluate(() => window.location.hash)).not.toContain('comb=1');
    // The slider sets the scale (and shows the comb).
    await scale.focus();
    await page.keyboard.press('ArrowRight');
    // the toggle follows the state in the next frame (the panel's update), not within the key event
    await page.waitForFunction(
      () => (document.getElementById('deriv-comb') as HTMLInputElement | null)?.checked === true,
    );
    expect(await comb.isChecked()).toBe(true);
    await page.waitForFunction(() => document.getElementById('deriv-comb-scale-value')?.textContent === '0.85');
    await page.context().close();
  });

  it('a bad value is refused with the key and the limit, the scene kept', async () => {
    const page = await openApp(e2e(), '#p0=0.5,0.5&comb=1&combScale=9');
    expect(await page.textContent('#notice')).toBe(
      'The link could not be read, so it was not applied: combScale: 9 is outside 0.05 … 4.',
    );
    expect(await page.getByRole('checkbox', { name: 'Curvature comb', includeHidden: true }).isChecked()).toBe(false);
    await page.context().close();
  });

  it('a screen reader finds what each overlay shows beside its toggles (the accessibility tree), current after a scrub of t', async () => {
    const page = await openApp(e2e(), `${LINK}&dots=1&dotsN=12`);
    const group = page.getByRole('group', { name: 'Draw on the canvas' });
    await page.waitForFunction(() => document.getElementById('deriv-overlays-text')?.textContent !== '');
    const snap = await group.ariaSnapshot();
    expect(snap).toMatch(/Curvature comb on: the curve bends (left|right)/);
    expect(snap).toContain('Osculating circle at t = 0.300: radius');
    expect(snap).toContain('Bounding box: x from');
    const dots = await page.locator('.deriv-dots').ariaSnapshot();
    expect(dots).toContain('12 equal-t dots and 12 equal-distance dots');
    // Scrub t with the keyboard: the circle's sentence follows, the last value landing.
    await page.focus('#t');
    for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
    const t = await page.evaluate(() => window.hermiteLab?.store.state.scene.u ?? Number.NaN);
    expect(t).toBeGreaterThan(0.3);
    const want = `Osculating circle at t = ${t.toFixed(3)}:`;
    await page.waitForFunction((w) => document.getElementById('deriv-overlays-text')?.textContent?.includes(w), want);
    expect(await group.ariaSnapshot()).toContain(want);
    // Off: nothing is said for it.
    await page.getByRole('checkbox', { name: 'Osculating circle at t' }).uncheck();
    await page.waitForFunction(
      () => !document.getElementById('deriv-overlays-text')?.textContent?.includes('Osculating'),
    );
    await page.context().close();
  });
});
