/**
 * The Derivatives workspace (docs/derivatives.md) in Chromium: `view=derivatives` opens it, the
 * readouts are outputs named as the issue names them, the Cusp preset lists its cusp, and a real
 * drag of p′1 changes the speed, the length, κ and the features together.
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { handleOnPage, openApp, warmE2E } from './harness';

const e2e = warmE2E();

const CUSP = '#p0=-1,-0.5&p1=1,-0.5&dp0=6,4.5&dp1=6,-4.5&t=0.5&view=derivatives';

const output = (page: Page, name: string) => page.getByRole('status', { name, exact: true }).textContent();
const features = (page: Page) =>
  page.evaluate(() =>
    [...(document.querySelector('[aria-label="features"]')?.querySelectorAll('li') ?? [])].map((li) => li.textContent),
  );

describe('the Derivatives workspace', () => {
  it('opens from the link with its outputs and the cusp in the features list', async () => {
    const page = await openApp(e2e(), CUSP);
    expect(await page.isVisible('#derivatives-panel')).toBe(true);
    expect(await page.getAttribute('#tab-derivatives', 'aria-selected')).toBe('true');
    expect(await output(page, '|p′(t)|')).toBe('0.000');
    expect(await output(page, 'κ(t)')).toBe('undefined (p′ = 0)');
    expect(Number(await output(page, 'length'))).toBeGreaterThan(2);
    expect(await features(page)).toContain('cusp, t = 0.500');
    await page.context().close();
  });

  it('a real drag of p′1 changes speed, length, κ and the features together', async () => {
    const page = await openApp(e2e(), CUSP);
    const before = {
      speed: await output(page, '|p′(t)|'),
      length: await output(page, 'length'),
      list: await features(page),
    };
    const [x, y] = await handleOnPage(page, 'dp1');
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 60, y - 40, { steps: 6 });
    await page.mouse.up();
    await page.waitForFunction(() => document.querySelector('output[aria-label="|p′(t)|"]')?.textContent !== '0.000');
    expect(await output(page, '|p′(t)|')).not.toBe(before.speed);
    expect(await output(page, 'length')).not.toBe(before.length);
    expect(await output(page, 'κ(t)')).toMatch(/^−?\d+\.\d{3}$/);
    expect(await features(page)).not.toEqual(before.list);
    await page.screenshot({ path: 'tests/artifacts/derivatives/after-drag.png' });
    await page.context().close();
  });
});
