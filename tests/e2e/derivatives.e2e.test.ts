/**
 * The Derivatives workspace (docs/derivatives.md) in Chromium: `view=derivatives` opens it, the
 * readouts are outputs named as that page names them, the Cusp preset lists its cusp, and a real
 * drag of p′1 changes the speed, the length, κ and the features together, to the dragged curve's
 * own values (computed in the test from the basis functions' derivatives, Simpson for lengths).
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { appState, handleOnPage, openApp, warmE2E } from './harness';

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
    // and they are the dragged curve's own numbers, computed here from the lecture's basis functions
    const { geometry: g, t } = (await appState(page)).scene;
    const along = (k: 'x' | 'y', w: readonly [number, number, number, number]) => {
      const i = k === 'x' ? 0 : 1;
      return w[0] * g.p0[i] + w[1] * g.p1[i] + w[2] * g.dp0[i] + w[3] * g.dp1[i];
    };
    const d1 = (u: number) =>
      [6 * u * u - 6 * u, -6 * u * u + 6 * u, 3 * u * u - 4 * u + 1, 3 * u * u - 2 * u] as const;
    const d2 = (u: number) => [12 * u - 6, -12 * u + 6, 6 * u - 4, 6 * u - 2] as const;
    const speed = (u: number) => Math.hypot(along('x', d1(u)), along('y', d1(u)));
    // composite Simpson, 4 000 panels: far finer than the readouts' three decimals
    const simpson = (a: number, b: number) => {
      const n = 4000;
      const h = (b - a) / n;
      let sum = speed(a) + speed(b);
      for (let k = 1; k < n; k++) sum += (k % 2 ? 4 : 2) * speed(a + k * h);
      return (sum * h) / 3;
    };
    const cross = along('x', d1(t)) * along('y', d2(t)) - along('y', d1(t)) * along('x', d2(t));
    const read = async (name: string) => Number((await output(page, name))?.replace('−', '-'));
    expect(Math.abs((await read('|p′(t)|')) - speed(t))).toBeLessThan(6e-4);
    expect(Math.abs((await read('s(t)')) - simpson(0, t))).toBeLessThan(6e-4);
    expect(Math.abs((await read('length')) - simpson(0, 1))).toBeLessThan(6e-4);
    expect(Math.abs((await read('κ(t)')) - cross / speed(t) ** 3)).toBeLessThan(6e-4);
    await page.screenshot({ path: 'tests/artifacts/derivatives/after-drag.png' });
    await page.context().close();
  });
});
