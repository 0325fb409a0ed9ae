/**
 * What a step shows, in Chromium at a 1024×768 projector: the splines lesson's speed step draws
 * its dots and comb from its record (by the clicker from the tension step and by its link: read
 * from the GL canvas's pixels), and its panel fits; the basis functions step (8) opens at its own
 * t = 0.6 by the clicker and by both forms of its link, where the four weighted arrows' tips are
 * at least 30 CSS px apart (from the maths and the app's camera). Screenshots go to
 * /tmp/hermite-step-*.png, to be looked at.
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { basisAt, HERMITE_MATRIX } from '../../src/math/hermite';
import type { View } from '../../src/math/space';
import { OVERLAY_COLOR } from '../../src/model/display/overlays';
import { CANVAS_COLOR } from '../../src/model/display/palette';
import { stepNumber } from '../../src/model/lessons/lecture';
import { appState, canvasInk, openApp, warmE2E } from './harness';

const e2e = warmE2E();
const PROJECTOR = { width: 1024, height: 768 };

/** Canvas pixels within 20 per channel of `hexes` (one count each), after the next frame. */
const ink = async (page: Page, hexes: readonly string[]) => (await canvasInk(page, hexes)).map((i) => i.count);

const stepShown = (page: Page, label: string) =>
  page.waitForFunction((l) => document.getElementById('step-indicator')?.textContent === l, label);

describe('a step’s record draws the dots and the comb', () => {
  it('the speed step, by the clicker and by its link, at a 1024×768 projector; its panel fits', async () => {
    const clicked = await openApp(e2e(), '#step=tension&projector=1', PROJECTOR);
    const [combBefore] = await ink(clicked, [OVERLAY_COLOR.comb]);
    expect(combBefore).toBe(0); // the tension step draws none
    await clicked.keyboard.press('PageDown');
    await stepShown(clicked, 'Splines 5 / 7');
    expect((await appState(clicked)).step).toBe(stepNumber('slow-knots'));
    const [comb, dotT] = await ink(clicked, [OVERLAY_COLOR.comb, CANVAS_COLOR.dotEqualT]);
    expect(comb).toBeGreaterThan(500);
    expect(dotT).toBeGreaterThan(200);
    await clicked.context().close();

    const page = await openApp(e2e(), '#step=slow-knots&projector=1', PROJECTOR);
    await stepShown(page, 'Splines 5 / 7');
    const [linkComb, linkDots] = await ink(page, [OVERLAY_COLOR.comb, CANVAS_COLOR.dotEqualT]);
    expect(linkComb).toBeGreaterThan(500);
    expect(linkDots).toBeGreaterThan(200);
    // the Explore toggles were never touched: the step's record drew these
    const toggles = await page.evaluate(() => {
      const s = window.hermiteLab?.store.state;
      return [s?.dots.on, s?.overlays.comb];
    });
    expect(toggles).toEqual([false, false]);
    const fit = await page.evaluate(() => {
      const panel = document.getElementById('step-panel')?.getBoundingClientRect();
      const tex = document.getElementById('step-tex');
      return {
        bottom: panel?.bottom ?? Number.POSITIVE_INFINITY,
        overflow: tex ? tex.scrollWidth - tex.clientWidth : 1,
      };
    });
    expect(fit.bottom).toBeLessThanOrEqual(PROJECTOR.height);
    expect(fit.overflow).toBeLessThanOrEqual(1);
    await page.screenshot({ path: '/tmp/hermite-step-slow-knots.png' });
    await page.context().close();
  });
});

describe('step 8 opens at its own t, where the weighted arrows separate', () => {
  /** The four tips of H0·p0, +H2·p′0, +H1·p1, +H3·p′1 (the canvas's order), in CSS px apart: the closest pair. */
  const closestTips = async (page: Page) => {
    const { scene } = await appState(page);
    const view = (await page.evaluate(() => window.hermiteLab?.view)) as View;
    const g = scene.geometry;
    const h = basisAt(scene.t, HERMITE_MATRIX);
    const rows = [
      [h[0], g.p0],
      [h[2], g.dp0],
      [h[1], g.p1],
      [h[3], g.dp1],
    ] as const;
    const tips: [number, number][] = [];
    let x = 0;
    let y = 0;
    for (const [w, v] of rows) {
      x += w * v[0];
      y += w * v[1];
      tips.push([x, y]);
    }
    let min = Number.POSITIVE_INFINITY;
    for (const [i, a] of tips.entries())
      for (const b of tips.slice(i + 1)) min = Math.min(min, Math.hypot(a[0] - b[0], a[1] - b[1]) * view.cssPerUnit);
    return min;
  };

  it('by the clicker from step 7 and by #step=8 and #step=basis-functions: t = 0.6, tips ≥ 30 px apart', async () => {
    const clicked = await openApp(e2e(), '#step=7&t=0.25&projector=1', PROJECTOR);
    await clicked.keyboard.press('PageDown');
    await stepShown(clicked, '8 / 8');
    const s = await appState(clicked);
    expect([s.step, s.scene.t]).toEqual([8, 0.6]);
    expect(await closestTips(clicked)).toBeGreaterThanOrEqual(30);
    // back to step 7: its t as it was left
    await clicked.keyboard.press('PageUp');
    await stepShown(clicked, '7 / 8');
    expect((await appState(clicked)).scene.t).toBe(0.25);
    await clicked.context().close();
    for (const hash of ['#step=8&projector=1', '#step=basis-functions&projector=1']) {
      const page = await openApp(e2e(), hash, PROJECTOR);
      await stepShown(page, '8 / 8');
      expect((await appState(page)).scene.t, hash).toBe(0.6);
      expect(await closestTips(page), hash).toBeGreaterThanOrEqual(30);
      expect(await page.textContent('#t-value')).toContain('0.600');
      if (hash.startsWith('#step=8')) await page.screenshot({ path: '/tmp/hermite-step-8.png' });
      await page.context().close();
    }
  });
});
