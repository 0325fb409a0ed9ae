/**
 * A lesson step shows the Derivatives panel's views its record names, and only those
 * (model/lessons/stepViews.ts): the cusp step, reached by the clicker from the speed step and by
 * its link, shows the hodograph and the features list ("cusp, t = 0.500") and not the speed
 * or κ plots, the matrix form, the readouts or the controls — read from the accessibility
 * tree and from what is laid out; the speed step shows the speed plot alone. Screenshots of both
 * at a 1024×768 projector and at 1920×1080 go to /tmp/hermite-step-*.png, to be looked at.
 */
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { stepNumber } from '../../src/model/lessons/lecture';
import { appState, openApp, warmE2E } from './harness';

const e2e = warmE2E();
const PROJECTOR = { width: 1024, height: 768 };
const WIDE = { width: 1920, height: 1080 };

const stepShown = (page: Page, label: string) =>
  page.waitForFunction((l) => document.getElementById('step-indicator')?.textContent === l, label);

/** Which of the panel's parts are laid out (a hidden one has no box), after two frames. */
const laidOut = (page: Page) =>
  page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const on = (sel: string) => (document.querySelector(sel)?.getClientRects().length ?? 0) > 0;
    return {
      hodograph: on('#hodograph-plot'),
      speed: on('#speed-plot'),
      kappa: on('#kappa-plot'),
      matrix: on('#derivatives-tex'),
      readouts: on('.deriv-readouts'),
      features: on('#deriv-features'),
      controls: on('#dots-toggle') || on('#deriv-comb'),
    };
  });

/** Pixels of plot `id` that are not the background (the plot drew its picture). */
const inked = (page: Page, id: string) =>
  page.evaluate((i) => {
    const c = document.getElementById(i);
    if (!(c instanceof HTMLCanvasElement) || c.width === 0 || c.height === 0) return 0;
    const ctx = c.getContext('2d');
    if (!ctx) return 0;
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let k = 0; k < px.length; k += 4) if ((px[k + 3] ?? 0) > 0 && (px[k] ?? 0) < 200) n++;
    return n;
  }, id);

describe('a step shows only the derivative views its record names', () => {
  it('the cusp step by the clicker (1024×768 projector) and by its link (1920×1080): hodograph and features', async () => {
    const clicked = await openApp(e2e(), '#step=slow-knots&projector=1', PROJECTOR);
    await stepShown(clicked, 'Splines 5 / 7');
    expect(await laidOut(clicked)).toEqual({
      hodograph: false,
      speed: true,
      kappa: false,
      matrix: false,
      readouts: false,
      features: false,
      controls: false,
    });
    await clicked.screenshot({ path: '/tmp/hermite-step-slow-knots-1024.png' });
    await clicked.keyboard.press('PageDown');
    await stepShown(clicked, 'Splines 6 / 7');
    expect((await appState(clicked)).step).toBe(stepNumber('zero-tangent'));
    await clicked.waitForFunction(() => document.getElementById('deriv-features')?.textContent?.includes('cusp'));
    const tree = await clicked.locator('#derivatives-panel').ariaSnapshot();
    expect(tree).toContain('heading "Hodograph p′"');
    expect(tree).not.toContain('heading "Speed"');
    expect(tree).toMatch(/list "features"[\s\S]*cusp, t = 0\.500/);
    expect(tree).not.toContain('Curvature κ');
    expect(tree).not.toContain('κ(t)');
    expect(tree).not.toContain('Equal-t and equal-distance dots');
    expect(tree).not.toContain('Curvature comb');
    expect(await laidOut(clicked)).toEqual({
      hodograph: true,
      speed: false,
      kappa: false,
      matrix: false,
      readouts: false,
      features: true,
      controls: false,
    });
    expect(await inked(clicked, 'hodograph-plot')).toBeGreaterThan(100);
    await clicked.screenshot({ path: '/tmp/hermite-step-zero-tangent-1024.png' });
    // on one projector screen: the hodograph's bottom and the step's maths without scrolling
    const fit = await clicked.evaluate(() => {
      const plot = document.getElementById('hodograph-plot')?.getBoundingClientRect();
      const tex = document.getElementById('step-tex');
      return {
        bottom: plot?.bottom ?? Number.POSITIVE_INFINITY,
        overflow: tex ? tex.scrollWidth - tex.clientWidth : 1,
      };
    });
    expect(fit.bottom).toBeLessThanOrEqual(PROJECTOR.height);
    expect(fit.overflow).toBeLessThanOrEqual(1);
    // the address is written once changes pause (at most every 2 s: ui/session/session.ts)
    await clicked.waitForFunction(() => location.hash.includes('step=zero-tangent'), null, { timeout: 10_000 });
    expect(await clicked.evaluate(() => location.hash)).toContain('step=zero-tangent');
    await clicked.context().close();

    const page = await openApp(e2e(), '#step=zero-tangent', WIDE);
    await stepShown(page, 'Splines 6 / 7');
    const s = await appState(page);
    expect([s.step, s.scene.t]).toEqual([stepNumber('zero-tangent'), 0.5]);
    expect((await laidOut(page)).kappa).toBe(false);
    expect((await laidOut(page)).hodograph).toBe(true);
    await page.screenshot({ path: '/tmp/hermite-step-zero-tangent-1920.png' });
    await page.context().close();

    const speed = await openApp(e2e(), '#step=slow-knots', WIDE);
    await stepShown(speed, 'Splines 5 / 7');
    await speed.screenshot({ path: '/tmp/hermite-step-slow-knots-1920.png' });
    await speed.context().close();
  });

  it('Explore’s Derivatives workspace still shows every view and its controls', async () => {
    const page = await openApp(e2e(), '#view=derivatives', { width: 1366, height: 768 });
    expect(await laidOut(page)).toEqual({
      hodograph: true,
      speed: true,
      kappa: true,
      matrix: true,
      readouts: true,
      features: true,
      controls: true,
    });
    await page.context().close();
  });
});
