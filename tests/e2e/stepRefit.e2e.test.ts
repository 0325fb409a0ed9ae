/**
 * A clicker step fits its maths once, in the key's frame (ui/panels/lecturePanel.ts): the
 * frames after it refit nothing. The column's resize observer was told, after that frame, of the
 * new step's panels' heights — the very room the step's fit had just measured — and refitted in
 * the next frame all the same, two more layouts of the page (~30 ms of a 1920×1080 step on this
 * machine) on about one step in three. A refit is counted by its first act, clearing the maths'
 * font size (ui/kit/texFit.ts `fitSize` and `layoutFit`) on a step's maths host. Walked through the whole course.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LAST_STEP, stepNumber } from '../../src/model/lessons/lecture';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const SHADER_STEP = stepNumber('vertex-shader') ?? -1;

describe('a clicker step', () => {
  for (const [name, hash, viewport] of [
    ['1920×1080', '#step=1', { width: 1920, height: 1080 }],
    ['1024×768 projector', '#step=1&projector=1', { width: 1024, height: 768 }],
  ] as const) {
    it(`${name}: is fitted in the key's frame, and not again in the three frames after it`, async () => {
      const page = await openApp(e, hash, viewport);
      // every font the course uses loaded first: a web font's arrival refits the shown maths, rightly
      await page.evaluate(async () => {
        await document.fonts.ready;
        const fit = { n: 0 };
        (window as unknown as { __fit: typeof fit }).__fit = fit;
        const remove = CSSStyleDeclaration.prototype.removeProperty;
        CSSStyleDeclaration.prototype.removeProperty = function (this: CSSStyleDeclaration, p: string) {
          // a step's maths (the other panels' fits are theirs: a chunk's first typesetting)
          if (p === 'font-size')
            for (const el of document.querySelectorAll<HTMLElement>('#step-tex > div')) if (el.style === this) fit.n++;
          return remove.call(this, p);
        };
      });
      // A first walk through the course loads what arrives late (KaTeX's chunk and web fonts, the
      // Derivatives and shader chunks: each rightly refits what it changes, at its own time);
      // the second walk, from step 1 again, is counted.
      for (let n = 2; n <= LAST_STEP; n++) {
        await page.keyboard.press('PageDown');
        await page.waitForFunction((n) => window.hermiteLab?.store.state.step === n, n);
      }
      await page.evaluate(() => document.fonts.ready);
      await page.waitForTimeout(1000);
      await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setStep', step: 1 }));
      await page.waitForTimeout(500);
      const late: string[] = [];
      for (let n = 2; n <= LAST_STEP; n++) {
        // between two presses the next step is typeset ahead (an idle callback)
        await page.evaluate(() => new Promise((r) => requestIdleCallback(() => r(null), { timeout: 2000 })));
        await page.keyboard.press('PageDown');
        await page.waitForFunction((n) => window.hermiteLab?.store.state.step === n, n);
        const after = await page.evaluate(async () => {
          const frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));
          const fit = (window as unknown as { __fit: { n: number } }).__fit;
          await frame(); // the key's frame has been drawn (its fit included)
          const before = fit.n;
          for (let i = 0; i < 3; i++) await frame();
          return fit.n - before;
        });
        // The shader step's code box is sized after its frame (ui/panels/shaderFit.ts, once the
        // shader panel has its width), which changes the room the maths has: one refit, rightly.
        if (after > (n === SHADER_STEP ? 1 : 0)) late.push(`step ${n}: ${after}`);
      }
      expect(late).toEqual([]);
      await page.context().close();
    });
  }
});
