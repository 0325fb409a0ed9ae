/**
 * The maths uses the side column (docs/teaching.md, "Projector mode"): in projector mode, in the lecture's steps 1–4 (short
 * equations that used to sit in the top third of the column), the share of the side column left
 * empty stays small at 1920×1080 and at a 4:3 1024×768 projector, on the production build.
 *
 * "Empty" is measured two ways, both over the column's content box (inside its padding):
 *   • below: the part under the column's last line (maths, text or button) — room nothing uses;
 *   • area: the part covered by no ink box — KaTeX's line boxes, the text's line boxes (Range
 *     rects), buttons — so a narrow formula floating in a wide column counts as empty beside it.
 * Measured (below / area, %) before the maths chose between a wide and a narrow layout and grew
 * past 1.9×: 1920×1080 steps 1–4: 20/35, 45/58, 48/64, 38/52; 1024×768: 33/48, 49/64, 54/68, 44/60.
 * After: 1920×1080: 20/35, 4/39, 4/47, 4/22; 1024×768: 5/26, 5/27, 5/32, 18/36. The bounds: at most
 * 25 % below (step 1 at 1920×1080, width-bound by its longest line, is the worst at 20 %) and 50 %
 * of the area (step 3 at 1920×1080, eight short conditions in one column at the height limit, is
 * the worst at 47 %: the column's right part beside them stays empty).
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/** The side column's empty shares (0–1), as described above. */
function sideColumnEmpty(page: Page): Promise<{ below: number; area: number }> {
  return page.evaluate(() => {
    const column = document.getElementById('panels') as HTMLElement;
    const cs = getComputedStyle(column);
    const c = column.getBoundingClientRect();
    const top = c.top + Number.parseFloat(cs.paddingTop);
    const bottom = c.top + column.clientHeight - Number.parseFloat(cs.paddingBottom);
    const left = c.left + Number.parseFloat(cs.paddingLeft);
    const right = c.left + column.clientWidth - Number.parseFloat(cs.paddingRight);
    const shown = (el: Element) =>
      el.getClientRects().length > 0 && getComputedStyle(el).visibility === 'visible' && !el.closest('.sr-only');
    const boxes: DOMRect[] = [];
    // the maths: each display's line boxes (the children of KaTeX's .katex-html)
    for (const b of column.querySelectorAll('.katex-display .katex-html > *'))
      if (shown(b)) boxes.push(b.getBoundingClientRect());
    // buttons as they are drawn
    for (const b of column.querySelectorAll('button')) if (shown(b)) boxes.push(b.getBoundingClientRect());
    // other text: its line boxes
    const walker = document.createTreeWalker(column, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const parent = n.parentElement;
      if (!parent || !shown(parent) || parent.closest('.katex, button')) continue;
      if ((n.textContent ?? '').trim() === '') continue;
      const range = document.createRange();
      range.selectNodeContents(n);
      boxes.push(...range.getClientRects());
    }
    // clip to the content box; area by a coarse raster (1 CSS px cells) so overlaps count once
    const W = Math.max(1, Math.round(right - left));
    const H = Math.max(1, Math.round(bottom - top));
    const covered = new Uint8Array(W * H);
    let last = top;
    for (const r of boxes) {
      const x0 = Math.max(0, Math.floor(r.left - left));
      const x1 = Math.min(W, Math.ceil(r.right - left));
      const y0 = Math.max(0, Math.floor(r.top - top));
      const y1 = Math.min(H, Math.ceil(r.bottom - top));
      if (x1 <= x0 || y1 <= y0) continue;
      last = Math.max(last, Math.min(bottom, r.bottom));
      for (let y = y0; y < y1; y++) covered.fill(1, y * W + x0, y * W + x1);
    }
    let ink = 0;
    for (const v of covered) ink += v;
    return { below: (bottom - last) / (bottom - top), area: 1 - ink / (W * H) };
  });
}

const SIZES = [
  [1920, 1080],
  [1400, 862],
  [1024, 768],
] as const;

describe('projector mode: the maths fills the side column (steps 1–4)', () => {
  for (const [w, h] of SIZES) {
    it(`${w}×${h}: steps 1–4 leave at most a quarter of the column's height below the maths, half its area`, async () => {
      const page = await openApp(e, '#projector=1', { width: w, height: h });
      const report: string[] = [];
      const worst = { below: 0, area: 0 };
      for (let step = 1; step <= 4; step++) {
        await page.evaluate((n) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: n }), step);
        await page.evaluate(() => document.fonts.ready);
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        const { below, area } = await sideColumnEmpty(page);
        report.push(`step ${step}: ${(below * 100).toFixed(0)} % below, ${(area * 100).toFixed(0)} % of the area`);
        worst.below = Math.max(worst.below, below);
        worst.area = Math.max(worst.area, area);
      }
      console.log(`side column empty, ${w}×${h} projector: ${report.join('; ')}`);
      expect(worst.below, report.join('; ')).toBeLessThanOrEqual(0.25);
      expect(worst.area, report.join('; ')).toBeLessThanOrEqual(0.5);
      await page.context().close();
    });
  }
});
