/**
 * The features on the canvas, their exercise and the Derivatives workspace's spoken twins, in
 * Chromium: "Close the loop into a cusp" solved by real drags of p′1 (and the canvas names the
 * cusp), the one-click demo preset opens the workspace with the cusp named, and a screen reader
 * gets the readouts' and plots' words (Playwright's ariaSnapshot), rewritten after a scrub of t
 * but not at every step of it.
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { appState, handleOnPage, openApp, openWorkspace, pickExercise, pickPreset, warmE2E } from './harness';

const e2e = warmE2E();

/** Drag handle `id` by (dx, dy) CSS px with real pointer events. */
async function drag(page: Page, id: 'dp1', dx: number, dy: number): Promise<void> {
  const [x, y] = await handleOnPage(page, id);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
}

const featureLabels = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('#canvas-labels .canvas-label--feature')]
      .filter((el) => !el.hidden)
      .map((el) => el.textContent),
  );

describe('features on the canvas and their exercise', () => {
  it('Close the loop into a cusp: a real drag of p′1 closes it, Check passes, the canvas names the cusp', async () => {
    const page = await openApp(e2e());
    await pickExercise(page, 'close-loop');
    await page.click('#exercise-check');
    expect(await page.getAttribute('#exercise-feedback', 'data-pass')).toBe('false');
    expect(await page.textContent('#exercise-feedback')).toContain('Still a loop');
    // A first drag measures how far p′1 moves per CSS px; the second brings p′1 to (6, −4.5).
    const x0 = (await appState(page)).scene.geometry.dp1[0];
    await drag(page, 'dp1', 30, 0);
    const x1 = (await appState(page)).scene.geometry.dp1[0];
    const perPx = (x1 - x0) / 30;
    expect(Math.abs(perPx)).toBeGreaterThan(0);
    await drag(page, 'dp1', (6 - x1) / perPx, 0);
    const g = (await appState(page)).scene.geometry;
    expect(Math.abs(g.dp1[0] - 6)).toBeLessThan(0.2);
    // released: the verdict re-checks itself once Check was pressed
    await page.waitForFunction(() => document.getElementById('exercise-feedback')?.dataset.pass === 'true');
    expect(await page.textContent('#exercise-feedback')).toContain('A cusp at t =');
    await openWorkspace(page, 'derivatives');
    await page.waitForFunction(() => document.querySelector('#deriv-features li')?.textContent !== undefined);
    expect(await featureLabels(page)).toContain('cusp');
    await page.screenshot({ path: 'tests/artifacts/features/close-loop.png' });
    await page.context().close();
  });

  it('the demo preset opens the Derivatives workspace in one click, the cusp named on the canvas', async () => {
    const page = await openApp(e2e());
    await pickPreset(page, 'zero-velocity');
    await page.waitForFunction(() => document.getElementById('workspace')?.dataset.workspace === 'derivatives');
    expect(await page.getAttribute('#tab-derivatives', 'aria-selected')).toBe('true');
    await page.waitForFunction(() =>
      [...document.querySelectorAll<HTMLElement>('#canvas-labels .canvas-label--feature')].some(
        (el) => !el.hidden && el.textContent === 'cusp',
      ),
    );
    await page.screenshot({ path: 'tests/artifacts/features/zero-velocity.png' });
    await page.context().close();
  });

  it('“Equal t is not equal distance” shows it in one click: the workspace and both sets of dots', async () => {
    const page = await openApp(e2e());
    expect(await page.isChecked('#dots-toggle')).toBe(false);
    await pickPreset(page, 'uneven-speed');
    await page.waitForFunction(() => document.getElementById('workspace')?.dataset.workspace === 'derivatives');
    await page.waitForFunction(
      () => (document.getElementById('dots-toggle') as HTMLInputElement | null)?.checked === true,
    );
    expect((await page.evaluate(() => window.hermiteLab?.store.state.dots))?.on).toBe(true);
    await page.screenshot({ path: 'tests/artifacts/features/uneven-speed.png' });
    await page.context().close();
  });
});

describe('the Derivatives workspace’s spoken twins', () => {
  it('a screen reader gets the readouts’ and the plots’ words, current after a scrub of t', async () => {
    const page = await openApp(e2e(), '#p0=-1,-0.5&p1=1,-0.5&dp0=6,4.5&dp1=6,-4.5&t=0.5&view=derivatives');
    const panel = page.locator('#derivatives-panel');
    await page.waitForFunction(() => document.getElementById('deriv-readouts-text')?.textContent !== '');
    const snap = await panel.ariaSnapshot();
    expect(snap).toContain('At t = 0.500: speed |p′| 0.000');
    expect(snap).toContain('curvature κ undefined, because p′ is 0 there');
    expect(snap).toContain('Now, at t = 0.500, the arrow p′ is (0.000, 0.000).');
    expect(snap).toContain('Now, at t = 0.500, the speed is 0.000.');
    expect(snap).toContain('cusp, t = 0.500');
    // Scrub t with the keyboard: 30 steps; the twin follows and the last value lands (how often
    // it is rewritten meanwhile is tests/browser/derivativeSpeech.test.ts's, on a controlled clock).
    await page.evaluate(() => {
      const el = document.getElementById('deriv-readouts-text');
      const w = window as unknown as { twinWrites: number };
      w.twinWrites = 0;
      if (el)
        new MutationObserver((r) => (w.twinWrites += r.length)).observe(el, {
          childList: true,
          characterData: true,
          subtree: true,
        });
    });
    await page.focus('#t');
    for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
    const t = (await appState(page)).scene.t;
    expect(t).toBeGreaterThan(0.5);
    const want = `At t = ${t.toFixed(3)}:`;
    await page.waitForFunction((w) => document.getElementById('deriv-readouts-text')?.textContent?.startsWith(w), want);
    expect(await panel.ariaSnapshot()).toContain(want);
    const writes = await page.evaluate(() => (window as unknown as { twinWrites: number }).twinWrites);
    expect(writes).toBeGreaterThan(0);
    await page.context().close();
  });
});
