/**
 * Nothing contradicts the step, on the production build with real clicks: presets, the
 * Linear/Hermite switch and exercises keep the canvas, plots and equations teaching one thing;
 * an exercise's verdict always describes the curve on screen; the exercise menu is above the fold.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, type E2E, handleOnPage, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

describe('the step decides', () => {
  it('in step 1 (linear) a preset changes the points but the curve stays a lerp, as the equations say', async () => {
    const page = await openApp(e, '#step=1');
    await page.selectOption('#preset', 'loop');
    const s = await appState(page);
    expect([s.step, s.scene.mode]).toEqual([1, 'linear']);
    expect(s.scene.geometry.p0).toEqual([-0.6, -0.6]);
    await page.waitForFunction(
      () => document.querySelector<HTMLInputElement>('input[name="mode"][value="linear"]')?.checked,
    );
    // the step's own equations (linear interpolation) are what is shown
    expect(await page.locator('#step-tex > div:not([hidden]) .katex').count()).toBe(1);
    expect(await page.textContent('#step-title')).toBe('Linear interpolation');
    await page.context().close();
  });

  it('in step 5, Linear moves to step 1; Hermite from step 1 moves to step 2', async () => {
    const page = await openApp(e, '#step=5');
    await page.click('label.mode__option:has(input[value="linear"])');
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '1 / 8');
    expect((await appState(page)).scene.mode).toBe('linear');
    await page.click('label.mode__option:has(input[value="hermite"])');
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '2 / 8');
    expect((await appState(page)).scene.mode).toBe('hermite');
    await page.context().close();
  });

  it('step 8 draws the weights and the checkbox says so; unticking hides them', async () => {
    const page = await openApp(e, '#step=8');
    expect(await page.isChecked('#weights')).toBe(true);
    await page.click('#weights');
    expect((await appState(page)).step).toBe(8);
    expect(await page.evaluate(() => window.hermiteLab?.store.state.showWeights)).toBe(false);
    await page.context().close();
  });
});

describe('exercises', () => {
  it('“✓ Passed” never outlives the curve it was for', async () => {
    const page = await openApp(e);
    await page.selectOption('#exercise', 'match');
    // put the curve on the target exactly, through the table
    const target = { p0: [-1.2, -0.7], p1: [1.3, 0.5], dp0: [0.6, 4.2], dp1: [3, -1.5] } as const;
    for (const [key, v] of Object.entries(target)) {
      for (const [axis, n] of [
        ['x', v[0]],
        ['y', v[1]],
      ] as const) {
        await page.fill(`input[data-key="${key}.${axis}"]`, String(n));
        await page.press(`input[data-key="${key}.${axis}"]`, 'Enter');
      }
    }
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toContain('✓ Passed');
    // drag p1 away: the verdict is re-checked when the drag ends
    const [x, y] = await handleOnPage(page, 'p1');
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 80, y + 60, { steps: 6 });
    await page.mouse.up();
    await page.waitForFunction(() => document.getElementById('exercise-feedback')?.textContent?.startsWith('✗'));
    expect(await page.textContent('#exercise-feedback')).not.toContain('Passed');
    await page.context().close();
  });

  it('“change only the tangents” refuses a curve whose points moved, and says which', async () => {
    const page = await openApp(e);
    await page.selectOption('#exercise', 'loop');
    await page.fill('input[data-key="p0.x"]', '-1');
    await page.press('input[data-key="p0.x"]', 'Enter');
    await page.click('#exercise-check');
    expect(await page.textContent('#exercise-feedback')).toContain('p0 moved');
    await page.context().close();
  });

  it('the exercise menu is above the fold at 1920×1080', async () => {
    const page = await openApp(e, '', { width: 1920, height: 1080 });
    const box = await page.locator('#exercise').boundingBox();
    expect(box && box.y + box.height).toBeLessThanOrEqual(1080);
    await page.context().close();
  });
});
