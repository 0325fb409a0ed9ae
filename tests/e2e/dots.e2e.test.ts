/**
 * The equal-t and equal-distance dots and constant-speed Play (docs/derivatives.md) in Chromium:
 * `#view=derivatives&dots=1&dotsN=…&play=arc` opens with the toggle on, N and the Play option as
 * the link says; Save SVG has the 2N dots; the dots are on the canvas where the SVG puts them;
 * turning the toggle off leaves the address without `dots=1`; Play at constant speed moves the
 * point.
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { exportItem, openApp, warmE2E } from './harness';

const e2e = warmE2E();

/**
 * A left turn with no inflection and no interior extremum (x′ and y′ vanish only at the ends), so
 * no feature bead sits over a dot, faster in the middle than at the ends, with the dots on.
 */
const LINK = '#p0=-1.5,-1&p1=1.5,1&dp0=3,0&dp1=0,3&t=0.3&view=derivatives&dots=1&dotsN=12&play=arc';

const saveSvg = async (page: Page): Promise<string> => {
  const [download] = await Promise.all([page.waitForEvent('download'), (await exportItem(page, 'export-svg')).click()]);
  return readFileSync(await download.path(), 'utf8');
};

describe('the dots and constant-speed Play', () => {
  it('open from the link: the toggle on, N, the Play option; Save SVG has 2N dots, drawn on the canvas there', async () => {
    const page = await openApp(e2e(), LINK);
    const toggle = page.getByRole('checkbox', { name: 'Equal-t and equal-distance dots' });
    expect(await toggle.isChecked()).toBe(true);
    const n = page.getByRole('spinbutton', { name: 'dots per set' });
    expect(await n.inputValue()).toBe('12');
    const box = await n.boundingBox();
    expect(box?.height ?? 0).toBeGreaterThanOrEqual(44);
    const play = page.getByRole('checkbox', { name: 'at constant speed' });
    expect(await play.isVisible()).toBe(true);
    expect(await play.isChecked()).toBe(true);

    await page.screenshot({ path: 'tests/artifacts/dots/link.png' });
    const svg = await saveSvg(page);
    const dots = [
      ...svg.matchAll(/<circle class="dot dot--(t|s)" data-u="[^"]+" cx="([^"]+)" cy="([^"]+)"[^>]*fill="([^"]+)"/g),
    ];
    expect(dots.filter((m) => m[1] === 't')).toHaveLength(12);
    expect(dots.filter((m) => m[1] === 's')).toHaveLength(12);
    // The canvas (GL) shows each equal-distance dot's colour where the SVG (the CPU maths) puts it.
    const canvas = await page.locator('#canvas').boundingBox();
    if (!canvas) throw new Error('no canvas');
    const shot = await page.screenshot({ clip: canvas });
    const colours = await page.evaluate(
      async ({ png, at }) => {
        const img = new Image();
        img.src = `data:image/png;base64,${png}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d');
        if (!ctx) throw new Error('no 2D');
        ctx.drawImage(img, 0, 0);
        return at.map(([x, y]) => Array.from(ctx.getImageData(Math.floor(x), Math.floor(y), 1, 1).data.slice(0, 3)));
      },
      {
        png: shot.toString('base64'),
        at: dots.filter((m) => m[1] === 's').map((m) => [Number(m[2]), Number(m[3])] as [number, number]),
      },
    );
    const want = [0x9a, 0x8c, 0x00];
    const hits = colours.filter((c) => c.every((v, i) => Math.abs(v - (want[i] ?? 0)) <= 40)).length;
    // (the handles, p(t) and its p′(t) arrow are drawn over the dots and may cover a few)
    expect(hits, JSON.stringify(colours)).toBeGreaterThanOrEqual(8);
    await page.context().close();
  });

  it('the toggle off leaves the address without dots=1, N follows the field, Play at constant speed moves the point', async () => {
    const page = await openApp(e2e(), LINK);
    await page.getByRole('checkbox', { name: 'Equal-t and equal-distance dots' }).click();
    await page.getByRole('spinbutton', { name: 'dots per set' }).fill('30');
    await page.waitForFunction(() => !location.hash.includes('dots=1') && location.hash.includes('dotsN=30'));
    expect(await saveSvg(page)).not.toContain('class="dot');
    const t = async () => Number(await page.locator('#t').inputValue());
    const before = await t();
    await page.getByRole('button', { name: 'Play' }).click();
    await page.waitForFunction((b) => Number((document.getElementById('t') as HTMLInputElement).value) !== b, before);
    await page.getByRole('button', { name: 'Pause' }).click();
    expect(await t()).not.toBe(before);
    await page.waitForFunction(() => location.hash.includes('play=arc'));
    await page.context().close();
  });

  it('N refuses what is not a count with a message and keeps the count; a count takes effect; ↑ / ↓ step it', async () => {
    const page = await openApp(e2e(), LINK);
    const n = page.getByRole('spinbutton', { name: 'dots per set' });
    const count = () => page.evaluate(() => window.hermiteLab?.store.state.dots.count);
    // typed, then the field left (Tab), as a student would; a pasted "−5" (U+2212) kept its sign
    for (const [typed, says] of [
      ['\u22125', '−5 is outside 2 … 64'],
      ['100', '100 is outside 2 … 64'],
      ['1e400', '1e400 is outside 2 … 64'],
      ['2.5', '2.5 is not a whole number of dots'],
      ['abc', '“abc” is not a number'],
    ] as const) {
      await n.fill(typed);
      await n.press('Tab');
      expect(await page.textContent('#notice'), typed).toContain(`Dots per set: ${says}`);
      expect(await page.textContent('#notice'), typed).toContain('Nothing was changed.');
      expect(await count(), typed).toBe(12);
      expect(await n.inputValue(), typed).toBe('12');
    }
    await n.fill('20');
    await page.waitForFunction(() => location.hash.includes('dotsN=20'));
    await n.press('ArrowUp');
    expect(await count()).toBe(21);
    expect(await n.getAttribute('aria-valuenow')).toBe('21');
    await n.press('ArrowDown');
    await n.press('ArrowDown');
    expect(await n.inputValue()).toBe('19');
    expect(await count()).toBe(19);
    // the spoken value is the key's own, not the next frame's: read in the key's task
    const withTheKey = await page.evaluate(() => {
      const el = document.getElementById('dots-count');
      el?.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', bubbles: true, cancelable: true }));
      return el?.getAttribute('aria-valuenow');
    });
    expect(withTheKey).toBe('20');
    await page.context().close();
  });
});
