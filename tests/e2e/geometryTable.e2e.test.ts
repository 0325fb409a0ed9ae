/**
 * The Geometry table shows two decimals (as every panel does) so a computed value fits its box at 1024×768;
 * focusing a field shows the digits to edit, and leaving it untouched never edits the curve.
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

describe('the Geometry table', () => {
  it('rounds what it shows, not what it holds: focus and leave without typing keeps the exact value', async () => {
    const page = await openApp(e, '#p0=0.1234567,-0.5&p1=1.5,0.2&dp0=1.5,3&dp1=-0.190476190476,3', {
      width: 1024,
      height: 768,
    });
    const x = 'input[data-key="p0.x"]';
    expect(await page.inputValue(x)).toBe('0.12');
    expect(await page.inputValue('input[data-key="dp1.x"]')).toBe('\u22120.19');
    await page.focus(x);
    expect(await page.inputValue(x)).toBe('0.123457');
    await page.focus('input[data-key="p0.y"]'); // leave p0.x untouched
    expect((await appState(page)).scene.geometry.p0[0]).toBe(0.1234567);
    expect(await page.inputValue(x)).toBe('0.12');
    // a typed value applies exactly
    await page.fill(x, '0.4444444');
    await page.press(x, 'Enter');
    expect((await appState(page)).scene.geometry.p0[0]).toBe(0.4444444);
    // every field fits its box
    const overflow = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLInputElement>('.coord-input')]
        .filter((i) => i !== document.activeElement && i.scrollWidth > i.clientWidth + 1)
        .map((i) => i.dataset.key),
    );
    expect(overflow).toEqual([]);
    await page.context().close();
  });

  it('keeps up while focused, takes fractions, and a long message wraps under it at 1024×768', async () => {
    const page = await openApp(e, '#p0=0,0&p1=1.5,0.2&dp0=1.5,3&dp1=-1,3', { width: 1024, height: 768 });
    const x = 'input[data-key="p0.x"]';
    await page.focus(x);
    expect(await page.inputValue(x)).toBe('0.00');
    // a drag or a load while the field has focus (and nothing typed in it): the field follows
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setEntry', key: 'p0', value: [3.43, 0] }));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await page.inputValue(x)).toBe('3.43');
    // …but what the person is typing stays
    await page.fill(x, '7');
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setEntry', key: 'p0', value: [2, 0] }));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await page.inputValue(x)).toBe('7');
    // fractions, as the Type-M grid takes them
    await page.fill(x, '1/3');
    await page.press(x, 'Enter');
    expect((await appState(page)).scene.geometry.p0[0]).toBe(1 / 3);
    await page.fill(x, '\u22121/2');
    await page.press(x, 'Enter');
    expect((await appState(page)).scene.geometry.p0[0]).toBe(-0.5);
    // a typing error wraps under the table instead of widening it past the canvas column
    const box = () =>
      page.evaluate(() => {
        const panel = document.querySelector('.plot--coords')?.getBoundingClientRect();
        const message = document.getElementById('coords-error')?.getBoundingClientRect();
        const canvas = document.getElementById('canvas')?.getBoundingClientRect();
        return { panel: panel?.width ?? 0, message: message?.right ?? 0, canvas: canvas?.right ?? 0 };
      });
    const before = await box();
    await page.fill(x, '2000000');
    await page.press(x, 'Enter');
    expect(await page.textContent('#coords-error')).toMatch(/outside ±1 000 000\. Type a value like/);
    const after = await box();
    expect(after.panel).toBeCloseTo(before.panel, 0);
    expect(after.message).toBeLessThanOrEqual(after.canvas + 1);
    await page.context().close();
  });

  it('a refused value’s message goes when Undo puts another value in its field', async () => {
    // The field showed Undo's value while the sentence under it still said "“abc” is not a number".
    const page = await openApp(e);
    const field = 'input[data-key="p0.x"]';
    await page.fill(field, '1');
    await page.press(field, 'Enter');
    await page.fill(field, 'abc');
    await page.press(field, 'Enter');
    expect(await page.textContent('#coords-error')).toContain('“abc” is not a number');
    await page.click('#undo');
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots[0]?.p[0] === -1.5);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await page.inputValue(field)).toBe('\u22121.50');
    expect(await page.textContent('#coords-error')).toBe('');
    expect(await page.getAttribute(field, 'aria-invalid')).toBeNull();
    await page.context().close();
  });
});
