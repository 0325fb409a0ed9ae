/**
 * The speed |p′| and κ plots carry axis numbers, as the basis plot does (docs/derivatives.md): the
 * value axis's ends at the left, the parameter's 0 … 1 (or u's knots) under the plot, in text ink,
 * at the projector's reading size there; their spoken twins name the same axes. In the Derivatives
 * workspace (1366×768) and the slow-knots step on a 1024×768 projector. Screenshots:
 * tests/artifacts/derivativeAxes/.
 */
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { openApp, openWorkspace, warmE2E } from './harness';

const e = warmE2E();

/**
 * Text ink (#333, within 40 per channel) in the plot's left band (where its value axis's numbers
 * are) and its bottom row (its parameter's), device px counted; its font size.
 */
const ink = (page: Page, id: string) =>
  page.evaluate(async (id) => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const canvas = document.getElementById(id) as HTMLCanvasElement;
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('no 2D context');
    const { width: w, height: h } = canvas;
    const px = ctx.getImageData(0, 0, w, h).data;
    const dark = (x: number, y: number) => {
      const i = 4 * (y * w + x);
      return [0, 1, 2].every((j) => Math.abs((px[i + j] ?? 255) - 0x33) < 40);
    };
    const fontPx = Number.parseFloat(getComputedStyle(canvas).fontSize);
    const k = w / canvas.getBoundingClientRect().width;
    // two characters wide at the left (the curves and axes are in other colours), a row at the bottom
    const side = Math.round(2 * fontPx * k);
    const row = Math.round(fontPx * k);
    let left = 0;
    let bottom = 0;
    for (let y = 0; y < h - row; y++) for (let x = 0; x < side; x++) if (dark(x, y)) left++;
    for (let y = h - row; y < h; y++) for (let x = side; x < w; x++) if (dark(x, y)) bottom++;
    return { left, bottom, fontPx };
  }, id);

const spoken = (page: Page, id: string) => page.evaluate((id) => document.getElementById(id)?.textContent ?? '', id);

describe('the speed and κ plots have axis numbers and say them', () => {
  it('1366×768, the Derivatives workspace: numbers at both axes; the twins name t from 0 to 1 and the value axis', async () => {
    const page = await openApp(e(), '', { width: 1366, height: 768 });
    await openWorkspace(page, 'derivatives');
    await page.waitForFunction(() => (document.getElementById('kappa-text')?.textContent ?? '') !== '');
    mkdirSync('tests/artifacts/derivativeAxes', { recursive: true });
    await page.locator('#derivatives-panel').screenshot({ path: 'tests/artifacts/derivativeAxes/workspace.png' });
    for (const id of ['speed-plot', 'kappa-plot']) {
      // a plot is drawn while it is in view (docs/performance.md, "Only what is on screen"): as a
      // student reads it, scrolled to; the observer's report, then the frame that draws it
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const m = await ink(page, id);
      expect(m.left, `${id}: numbers left of the value axis`).toBeGreaterThan(20);
      expect(m.bottom, `${id}: numbers under the parameter axis`).toBeGreaterThan(20);
    }
    // the lecture's curve: |p′| peaks at 3.66… → an axis to 5; κ within ±20 → nice ends
    expect(await spoken(page, 'speed-text')).toMatch(/^Speed \|p′\(t\)\| over t from 0 to 1, on an axis from 0 to 5:/);
    expect(await spoken(page, 'kappa-text')).toMatch(
      /^Curvature κ\(t\) over t from 0 to 1, on an axis from −\d+(\.\d+)? to \d/,
    );
    await page.context().close();
  });

  it('1024×768 projector, the slow-knots step: the speed plot over u from 0 to 4, its numbers at the reading size', async () => {
    const page = await openApp(e(), '#step=slow-knots&projector=1', { width: 1024, height: 768 });
    await page.waitForFunction(() => (document.getElementById('speed-text')?.textContent ?? '') !== '');
    await page.screenshot({ path: 'tests/artifacts/derivativeAxes/slow-knots-projector.png' });
    const m = await ink(page, 'speed-plot');
    expect(m.fontPx).toBeGreaterThanOrEqual(0.022 * 768 - 0.01);
    expect(m.left).toBeGreaterThan(20);
    expect(m.bottom).toBeGreaterThan(20);
    expect(await spoken(page, 'speed-text')).toMatch(/^Speed \|p′\(u\)\| over u from 0 to 4, on an axis from 0 to /);
    await page.context().close();
  });
});
