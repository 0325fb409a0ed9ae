/**
 * Handles never hide (docs/architecture.md, "The screen"): after Fit, at each exercise's start view
 * and for a typed far-out value, a pointer reaches every handle — document.elementFromPoint at the
 * handle's centre is the canvas the handle is drawn on (or the handle's own focus target), never
 * the view bar, a note or a label — and the "arrows drawn at ⅓ p′" note covers no handle or label.
 * At 1366×768, 1920×1080, a 1024×768 projector and an 844×390 phone held sideways (touch), on the
 * production build.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { TOUCH_HIT_RADIUS_CSS } from '../../src/model/canvas/handles';
import { EXERCISES } from '../../src/model/exercises/exercises';
import { type E2E, openApp, startE2E, waitReady } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/**
 * Every shown handle a pointer cannot reach, and what covers it; the note's overlaps. With `reach`
 * (a finger's hit radius, CSS px), also every handle whose centre is nearer than that to the view
 * bar or a note: a finger on it would land on them.
 */
const hidden = (page: Page, reach = 0) =>
  page.evaluate((reach) => {
    const out: string[] = [];
    const bars = [...document.querySelectorAll<HTMLElement>('.viewbar, .stage__note, .stage__renderer-note')]
      .filter((b) => !b.hidden && b.getClientRects().length > 0)
      .map((b) => [b.className, b.getBoundingClientRect()] as const);
    const canvases = ['canvas', 'canvas-2d'].map((id) => document.getElementById(id));
    const note = document.querySelector<HTMLElement>('.stage__note');
    const noteBox = note && note.getClientRects().length > 0 ? note.getBoundingClientRect() : null;
    for (const el of document.querySelectorAll<HTMLElement>('.handle')) {
      if (el.getClientRects().length === 0) continue;
      const r = el.getBoundingClientRect();
      const x = r.left + r.width / 2;
      const y = r.top + r.height / 2;
      const hit = document.elementFromPoint(x, y);
      if (!hit || !(canvases.includes(hit as HTMLElement) || hit === el))
        out.push(
          `${el.dataset.handle} at (${x.toFixed(0)}, ${y.toFixed(0)}) is under ${hit?.className || hit?.tagName}`,
        );
      for (const [name, b] of bars) {
        const d = Math.hypot(Math.max(b.left - x, 0, x - b.right), Math.max(b.top - y, 0, y - b.bottom));
        if (d < reach)
          out.push(`${el.dataset.handle} at (${x.toFixed(0)}, ${y.toFixed(0)}) is ${d.toFixed(0)} px from ${name}`);
      }
      if (noteBox && x > noteBox.left - 9 && x < noteBox.right + 9 && y > noteBox.top - 9 && y < noteBox.bottom + 9)
        out.push(`the note covers ${el.dataset.handle}`);
    }
    if (noteBox)
      for (const l of document.querySelectorAll<HTMLElement>('.canvas-label')) {
        if (l.hidden || l.getClientRects().length === 0) continue;
        const b = l.getBoundingClientRect();
        const w = Math.min(b.right, noteBox.right) - Math.max(b.left, noteBox.left);
        const h = Math.min(b.bottom, noteBox.bottom) - Math.max(b.top, noteBox.top);
        if (w > 1 && h > 1) out.push(`the note covers the label ${l.dataset.label}`);
      }
    return out;
  }, reach);

const settle = (page: Page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const SIZES = [
  { width: 1366, height: 768, projector: false, touch: false },
  { width: 1920, height: 1080, projector: false, touch: false },
  { width: 1024, height: 768, projector: true, touch: false },
  // a phone held sideways: the view bar takes a larger share of a 390 px high screen
  { width: 844, height: 390, projector: false, touch: true },
] as const;

/** The app at `hash` on a `width` × `height` screen, a touch phone's when `touch`. */
async function open(hash: string, width: number, height: number, touch: boolean): Promise<Page> {
  if (!touch) return openApp(e, hash, { width, height });
  const context = await e.browser.newContext({ viewport: { width, height }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  page.on('pageerror', (err) => {
    throw err;
  });
  await page.goto(`${e.url}${hash}`);
  await waitReady(page);
  return page;
}

describe('every handle stays where a pointer reaches it', () => {
  for (const { width, height, projector, touch } of SIZES) {
    const name = `${width}×${height}${projector ? ' projector' : ''}${touch ? ' touch' : ''}`;
    const extra = projector ? '&projector=1' : '';
    // a finger is wider than a mouse pointer: it must not land on the view bar beside a handle
    const reach = touch ? TOUCH_HIT_RADIUS_CSS : 0;

    it(`${name}: the first view (no link)`, async () => {
      const page = await open(projector ? '#projector=1' : '', width, height, touch);
      await settle(page);
      expect(await hidden(page, reach)).toEqual([]);
      await page.context().close();
    });

    it(`${name}: a typed far-out value (#dp1=6,-3, p′1 was under “Snap to grid”)`, async () => {
      const page = await open(`#dp1=6,-3${extra}`, width, height, touch);
      await settle(page);
      expect(await hidden(page, reach)).toEqual([]);
      await page.context().close();
    });

    it(`${name}: Fit, after far-out values typed into the Geometry table's link`, async () => {
      const page = await open(`#p0=-6,5&dp0=9,-4&p1=7,-5&dp1=-8,9${extra}`, width, height, touch);
      // Fit is the view bar's button, and the F key (the bar is hidden in projector mode)
      await page.locator('#canvas').focus();
      await page.keyboard.press('f');
      await settle(page);
      expect(await hidden(page, reach)).toEqual([]);
      await page.context().close();
    });

    it(`${name}: every exercise's start view`, async () => {
      const page = await open(projector ? '#projector=1' : '', width, height, touch);
      const problems: string[] = [];
      for (const ex of EXERCISES) {
        // as the Exercise menu starts one: the exercise's scene replaces the curve
        await page.evaluate((id) => window.hermiteLab?.store.dispatch({ type: 'setExercise', id }), ex.id);
        await settle(page);
        for (const p of await hidden(page, reach)) problems.push(`${ex.id}: ${p}`);
      }
      expect(problems).toEqual([]);
      await page.context().close();
    }, 180_000);
  }
});
