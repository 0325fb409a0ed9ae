/**
 * Nothing contradicts the step, on the production build with real clicks: presets, the
 * Linear/Hermite switch and exercises keep the canvas, plots and equations teaching one thing;
 * an exercise's verdict always describes the curve on screen; the exercise menu is above the fold.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { GEOMETRY_KEYS } from '../../src/math/hermite';
import { ENTRY_COLOR, rgb } from '../../src/model/display/palette';
import { appState, type E2E, handleOnPage, openApp, pickExercise, pickPreset, startE2E } from './harness';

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
    await pickPreset(page, 'loop');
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

describe('what the class reads', () => {
  it('a title card credits the lecture (CS 418 “Hermite Curves”, John C. Hart) before step 1', async () => {
    const page = await openApp(e, '#projector=1', { width: 1024, height: 768 });
    expect(await page.isVisible('#title-card')).toBe(true);
    const card = ((await page.textContent('#title-card')) ?? '').replace(/\s+/g, ' ');
    expect(card).toContain('Hermite Curves');
    expect(card).toContain('CS 418');
    expect(card).toContain('John C. Hart');
    // a step's column is the step's own: the card is the cover, not repeated on every slide
    await page.keyboard.press('PageDown');
    // the step lands on the next frame (checking before it raced the frame)
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '1 / 8');
    expect(await page.isVisible('#title-card')).toBe(false);
    await page.context().close();
  });

  it('the canvas names p0, p1, p′0, p′1 in their colours beside their handles, p(t), the axis numbers and the ⅓ note, in projector mode', async () => {
    const page = await openApp(e, '#projector=1&step=3', { width: 1024, height: 768 });
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '3 / 8');
    const label = (id: string) =>
      page.evaluate((key) => {
        const el = document.querySelector<HTMLElement>(`.canvas-label[data-label="${key}"]`);
        if (!el || el.hidden || el.getClientRects().length === 0) return null;
        const r = el.getBoundingClientRect();
        return {
          text: el.textContent.replace(/\s+/g, ''),
          color: getComputedStyle(el).color,
          x: r.left + r.width / 2,
          y: r.top + r.height / 2,
        };
      }, id);
    const css = (hex: string) =>
      `rgb(${rgb(hex)
        .map((c) => Math.round(c * 255))
        .join(', ')})`;
    const names = { p0: 'p0', p1: 'p1', dp0: 'p′0', dp1: 'p′1' } as const;
    for (const key of GEOMETRY_KEYS) {
      const l = await label(key);
      expect(l, key).not.toBeNull();
      expect(l?.text, key).toBe(names[key]);
      expect(l?.color, key).toBe(css(ENTRY_COLOR[key]));
      const [hx, hy] = await handleOnPage(page, key);
      expect(Math.hypot((l?.x ?? 0) - hx, (l?.y ?? 0) - hy), `${key} beside its handle`).toBeLessThan(60);
    }
    expect((await label('pt'))?.text).toBe('p(t)');
    const ticks = await page.$$eval('.axis-label', (els) =>
      els.filter((el) => el.getClientRects().length > 0).map((el) => el.textContent ?? ''),
    );
    expect(ticks.length).toBeGreaterThanOrEqual(4);
    for (const t of ticks) expect(t).toMatch(/^\u2212?\d+(\.\d+)?$/);
    expect(await page.isVisible('#scale-note')).toBe(true);
    expect(await page.textContent('#scale-note')).toContain('⅓ p′');
    // step 2 has no moving point: no p(t) label either
    await page.keyboard.press('PageUp');
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '2 / 8');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await label('pt')).toBeNull();
    await page.context().close();
  });

  it('a lecture step shows no panel but its own: no matrix, coefficients (M) or basis panels before their step', async () => {
    const page = await openApp(e, '#step=1');
    const others = ['matrix-panel', 'coef-panel', 'forms-panel', 'basis-panel', 'custom-panel', 'shader-panel'];
    for (let n = 1; n <= 8; n++) {
      await page.evaluate((k) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: k }), n);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      for (const id of others) expect(await page.isVisible(`#${id}`), `step ${n}: #${id}`).toBe(false);
      // the plots' labels use no symbol the step has not introduced (H₀ … H₃ arrive in step 8)
      const labels = await page.evaluate(() => window.hermiteLab?.panels.labelBoxes().map((b) => b.text) ?? []);
      if (n < 8) for (const text of labels) expect(text, `step ${n}`).not.toMatch(/[HMG]/);
    }
    await page.context().close();
  });

  it('no text on screen names Hᵢ or Gᵢ before step 8 (the weights switch waits for its step)', async () => {
    const page = await openApp(e, '#step=1');
    // Hᵢ(t), H₀ … H₃, Gᵢ, "G =": the symbols step 8 introduces ("Hermite" is a word, not a symbol)
    const symbol = /[HG][ᵢ₀₁₂₃]|\bG\s*=|\bH\(t\)/u;
    const seen = async () =>
      page.evaluate(() => {
        const app = document.getElementById('app') as HTMLElement;
        // only what is rendered (hidden controls and display: none are left out)
        // biome-ignore lint/performance/useDomNodeTextContent: the rendered text is what is asserted
        return app.innerText;
      });
    for (let n = 0; n <= 9; n++) {
      await page.evaluate((k) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: k }), n);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const weights = await page.isVisible('#weights');
      if (n >= 1 && n < 8) {
        expect((await seen()).match(symbol)?.[0], `step ${n}`).toBeUndefined();
        expect(weights, `step ${n}: the weights switch`).toBe(false);
      } else expect(weights, `step ${n}: the weights switch`).toBe(true);
    }
    // the lecture's linear step 1 reached by the Linear switch too
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setStep', step: 5 }));
    await page.click('label.mode__option:has(input[value="linear"])');
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '1 / 8');
    expect(await page.isVisible('#weights')).toBe(false);
    await page.context().close();
  });
});

describe('exercises', () => {
  it('“✓ Passed” never outlives the curve it was for', async () => {
    const page = await openApp(e);
    await pickExercise(page, 'match');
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
    await pickExercise(page, 'loop');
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
