/**
 * Projector mode at any aspect ratio (docs/teaching.md, "Projector mode"): walking every lesson
 * step at a 4:3 1024×768 projector and at 1920×1080, every visible text — step sentence,
 * readouts, axis numbers, plot and canvas labels (the plots' canvas-drawn text by the size they
 * draw it at), table headers, buttons, notices — is at least 2.2 % of the screen's height, and
 * 24 px at 1080 (a typeset formula's sub- and superscripts are judged by the formula's size);
 * the canvas keeps half the window's width; the shader step's code box shows main()'s basis lines.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LAST_STEP, STEPS } from '../../src/model/lessons/lecture';
import { type E2E, holdChunk, holdLessons, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/** Every visible text smaller than `min` px, as "size: text (where)". */
const smallTexts = (page: Page, min: number) =>
  page.evaluate((min) => {
    const out: string[] = [];
    const app = document.getElementById('app');
    if (!app) return ['no #app'];
    const walker = document.createTreeWalker(app, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const parent = n.parentElement;
      if (!parent || (n.textContent ?? '').replace(/[\s\u200b]/g, '') === '') continue;
      if (parent.closest('.sr-only, .katex-mathml, [hidden]') || parent.getClientRects().length === 0) continue;
      const cs = getComputedStyle(parent);
      if (cs.visibility !== 'visible' || Number.parseFloat(cs.opacity) === 0) continue;
      // a range's rects: text clipped away by a scrolling box is not seen
      const range = document.createRange();
      range.selectNodeContents(n);
      const r = range.getBoundingClientRect();
      if (r.width === 0 || r.bottom < 0 || r.top > innerHeight || r.right < 0 || r.left > innerWidth) continue;
      const katex = parent.closest('.katex');
      const px = Number.parseFloat(getComputedStyle(katex ?? parent).fontSize);
      if (px < min) {
        const where = (katex ?? parent).closest('[id], [class]');
        out.push(`${px.toFixed(1)} px: “${n.textContent?.trim().slice(0, 24)}” (${where?.id || where?.className})`);
      }
    }
    for (const p of window.hermiteLab?.panels.plotStyles() ?? [])
      if (p.shown && p.fontPx < min) out.push(`${p.fontPx.toFixed(1)} px: the ${p.name} plot's labels`);
    return [...new Set(out)];
  }, min);

const settle = async (page: Page) => {
  await page.evaluate(() => document.fonts.ready);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
};

/** The step's frame, then its maths typeset (a step in another basis shows its TeX as text until KaTeX's chunk has arrived). */
const settleMaths = async (page: Page) => {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForFunction(() => document.querySelector('.tex-source') === null, null, { timeout: 60_000 });
  await settle(page);
};
const SIZES = [
  { width: 1024, height: 768, min: 0.022 * 768 },
  { width: 1920, height: 1080, min: 24 },
] as const;

describe('projector text is sized by the screen’s height', () => {
  for (const { width, height, min } of SIZES) {
    it(`${width}×${height}: every text of every lesson step ≥ ${min.toFixed(1)} px, the canvas ≥ half the width`, async () => {
      const page = await openApp(e, '#projector=1', { width, height });
      const problems: string[] = [];
      for (let step = 1; step <= LAST_STEP; step++) {
        await page.evaluate((n) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: n }), step);
        await settleMaths(page);
        for (const p of await smallTexts(page, min)) problems.push(`step ${step} (${STEPS[step]?.id}): ${p}`);
        const canvasW = await page.evaluate(
          () => document.getElementById('canvas')?.getBoundingClientRect().width ?? 0,
        );
        if (canvasW < width / 2) problems.push(`step ${step}: the canvas is ${canvasW} px wide`);
      }
      expect(problems).toEqual([]);
      await page.context().close();
    }, 240_000);

    it(`${width}×${height}: the notices (“Opened the scene from the link”) too`, async () => {
      const page = await openApp(e, '#projector=1', { width, height });
      // The lessons' typeset maths held back (a slow network): the step shows its TeX as text
      // meanwhile (texPanel.ts), which must keep the floor too.
      const release = await holdLessons(page);
      // a link to a lesson step opened in the running app: the session says so in its notice
      await page.evaluate(() => {
        location.hash = '#step=basis-functions&p0=-1,0&p1=1,0&dp0=1,2&dp1=1,-2&projector=1';
      });
      await page.waitForFunction(() => /Opened the scene/.test(document.getElementById('notice')?.textContent ?? ''));
      await settle(page);
      expect(await page.locator('#step-tex .tex-source').count(), 'the step’s TeX shown as text').toBeGreaterThan(0);
      expect(await smallTexts(page, min)).toEqual([]);
      release();
      await page.context().close();
    });
  }

  // A link to a step that shows the Derivatives panel: its maths was fitted while the panel's
  // chunk loaded (its static markup, every view, 787 px tall) and stayed at the floor (20 px at
  // 1920×1080) once the panel came in at 181 px, with 300 px free under it; a resize fitted it at 45.
  for (const id of ['slow-knots', 'zero-tangent'])
    it(`1920×1080: ${id} by its link, its maths fitted to the room the Derivatives panel leaves once built`, async () => {
      const context = await e.browser.newContext({ viewport: { width: 1920, height: 1080 } });
      const page = await context.newPage();
      const release = await holdChunk(page, /\/derivativesPanel-[\w-]+\.js(?:\?|$)/);
      await page.goto(`${e.url}#step=${id}&projector=1`);
      await page.waitForFunction(
        () => document.querySelector('#derivatives-panel .panel__loading')?.textContent === 'Loading…',
      );
      await settleMaths(page);
      release();
      await page.waitForFunction(() => document.querySelector('.panel__loading') === null);
      await settleMaths(page);
      const mathsPx = () =>
        page.evaluate(() => {
          const shown = [...(document.getElementById('step-tex')?.children ?? [])].find(
            (d) => d instanceof HTMLElement && !d.hidden,
          );
          return shown instanceof HTMLElement ? Number.parseFloat(shown.style.fontSize) : 0;
        });
      const fitted = await mathsPx();
      // a fit from scratch in the same room: the window a pixel shorter and back
      await page.setViewportSize({ width: 1920, height: 1079 });
      await settleMaths(page);
      await page.setViewportSize({ width: 1920, height: 1080 });
      await settleMaths(page);
      const refitted = await mathsPx();
      expect(refitted, 'the refit maths is above the floor').toBeGreaterThan(21);
      expect(fitted).toBeCloseTo(refitted, 0);
      await context.close();
    }, 120_000);

  // The code box showed 2 lines here (a 47 px window), then 8; 12 is the aim (docs/teaching.md,
  // "Projector mode"): the box may scroll and long lines wrap, its text stays at the floor.
  it('1024×768: the shader step shows ≥ 12 lines of curve.vert, opened where main() builds T and uses u_basis', async () => {
    const page = await openApp(e, '#projector=1', { width: 1024, height: 768 });
    const step = STEPS.findIndex((s) => s.id === 'vertex-shader');
    await page.evaluate((n) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: n }), step);
    // the shader panel's code is a chunk loaded when it first shows (ui/panels/panelChunks.ts)
    await page.waitForFunction(() => document.querySelector('#shader-code .glsl__line') !== null);
    await settle(page);
    await page.evaluate(() => new Promise((r) => setTimeout(r, 300)));
    await settle(page);
    const seen = await page.evaluate(() => {
      const box = document.getElementById('shader-code');
      if (!box) return { cut: 1, lines: [], fontPx: 0, columnScrolls: true };
      const b = box.getBoundingClientRect();
      // a line counts when every row of it is inside the box (a wrapped line whole)
      const lines = [...box.querySelectorAll<HTMLElement>('.glsl__line')]
        .filter((l) => {
          const r = l.getBoundingClientRect();
          return r.top >= b.top - 1 && r.bottom <= b.bottom + 1;
        })
        .map((l) => l.querySelector('.glsl__text')?.textContent ?? '');
      const column = document.getElementById('panels');
      // the box opens on a whole line: no line's top is above the box's inner top edge while its
      // bottom is below it (a half line cut off at the top)
      const clip = b.top + Number.parseFloat(getComputedStyle(box).borderTopWidth);
      const cut = [...box.querySelectorAll<HTMLElement>('.glsl__line')].filter((l) => {
        const r = l.getBoundingClientRect();
        return r.top < clip - 0.5 && r.bottom > clip + 0.5;
      }).length;
      return {
        cut,
        lines,
        fontPx: Number.parseFloat(getComputedStyle(box).fontSize),
        columnScrolls: column ? column.scrollHeight > column.clientHeight + 1 : true,
      };
    });
    expect(seen.lines.length, seen.lines.join('\n')).toBeGreaterThanOrEqual(12);
    expect(seen.cut, 'lines cut at the top of the code box').toBe(0);
    for (const want of [/vec4 T = vec4\(t \* t \* t/, /geometry \* \(T \* u_basis\)/, /geometry \* \(dT \* u_basis\)/])
      expect(
        seen.lines.some((l) => want.test(l)),
        `${want} is in view`,
      ).toBe(true);
    expect(seen.fontPx).toBeGreaterThanOrEqual(0.022 * 768 - 0.01);
    expect(seen.columnScrolls, 'the side column does not scroll').toBe(false);
    await page.context().close();
  });
});
