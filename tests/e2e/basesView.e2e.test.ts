/**
 * The bases lesson on a 4:3 projector (docs/lessons.md): in each of its seven steps, reached by its
 * link and by the clicker from the splines lesson, the curve is drawn large (its ink spans at least
 * 40 % of the canvas's width or height, 30 % in the last four steps' shared view, whole, clear of
 * the canvas edge) and every handle is inside the canvas, where a pointer reaches it, clear of the
 * view bar. The lecture's S put the B-spline's and Catmull-Rom's rows at y = ±8.4, and a view
 * holding them drew the curve ~60 px wide.
 * Screenshots: tests/artifacts/basesView/.
 */
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { lessonById, STEPS } from '../../src/model/lessons/lecture';
import { curveInkBox, openApp, waitReady, warmE2E } from './harness';

const e = warmE2E();
const PROJECTOR = { width: 1024, height: 768 };
const MIN_SHARE = 0.4;
// The last four steps' shared view also holds the B-spline's and Catmull-Rom's far rows with their
// labels 24 px clear of the edges (basesFarView.e2e.test.ts): there the curve's ink, its ends under
// two discs, spans 32–35 % of the canvas's width (43 % when P2's label touched the top edge).
const FAR_STEPS = new Set(['b-spline', 'catmull-rom', 'custom-matrix', 'vertex-shader']);
const MIN_FAR_SHARE = 0.3;
const HANDLE_CLEAR_PX = 16;
const bases = lessonById('bases');
const IDS = STEPS.slice(bases.first, bases.last + 1).map((s) => s.id);

const settle = (page: Page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/**
 * The curve's ink on the GL canvas (palette.curve, #1F2430, within 24 per channel) as a box in CSS
 * px and its larger share of the canvas; and every handle that is off the canvas, under something
 * or nearer than HANDLE_CLEAR_PX to the canvas edge or the view bar.
 */
async function measure(page: Page) {
  const box = await curveInkBox(page);
  const handles = await page.evaluate((clear) => {
    const gl = document.getElementById('canvas') as HTMLCanvasElement;
    const r = gl.getBoundingClientRect();
    const problems: string[] = [];
    const bar = document.querySelector<HTMLElement>('.viewbar');
    const barBox = bar && !bar.hidden && bar.getClientRects().length > 0 ? bar.getBoundingClientRect() : null;
    for (const el of document.querySelectorAll<HTMLElement>('.handle')) {
      if (el.getClientRects().length === 0) continue;
      const h = el.getBoundingClientRect();
      const x = h.left + h.width / 2;
      const y = h.top + h.height / 2;
      const name = el.dataset.handle ?? el.dataset.entry ?? '?';
      if (x < r.left + clear || x > r.right - clear || y < r.top + clear || y > r.bottom - clear)
        problems.push(`${name} at (${x.toFixed(0)}, ${y.toFixed(0)}) is not ${clear} px inside the canvas`);
      const hit = document.elementFromPoint(x, y);
      if (hit !== gl && hit !== el) problems.push(`${name} is under ${hit?.className || hit?.tagName}`);
      if (barBox) {
        const d = Math.hypot(
          Math.max(barBox.left - x, 0, x - barBox.right),
          Math.max(barBox.top - y, 0, y - barBox.bottom),
        );
        if (d < clear) problems.push(`${name} is ${d.toFixed(0)} px from the view bar`);
      }
    }
    return { width: r.width, height: r.height, problems };
  }, HANDLE_CLEAR_PX);
  const share = Math.max((box.right - box.left) / handles.width, (box.bottom - box.top) / handles.height);
  return { box, share, ...handles };
}

/** The step's curve is large and whole, and its handles reachable; a screenshot to look at. */
async function check(page: Page, id: string, how: string): Promise<void> {
  await settle(page);
  mkdirSync('tests/artifacts/basesView', { recursive: true });
  await page.screenshot({ path: `tests/artifacts/basesView/${how}-${id}.png` });
  const m = await measure(page);
  expect(m.share, `${how} ${id}: the curve's share of the canvas`).toBeGreaterThanOrEqual(
    FAR_STEPS.has(id) ? MIN_FAR_SHARE : MIN_SHARE,
  );
  // whole: the ink stops short of every edge (a curve cut by the edge runs into it)
  expect(m.box.left, `${how} ${id}`).toBeGreaterThan(2);
  expect(m.box.top, `${how} ${id}`).toBeGreaterThan(2);
  expect(m.box.right, `${how} ${id}`).toBeLessThan(m.width - 2);
  expect(m.box.bottom, `${how} ${id}`).toBeLessThan(m.height - 2);
  expect(m.problems, `${how} ${id}`).toEqual([]);
}

describe('the bases lesson on a 1024×768 projector: the curve large, every handle reachable', () => {
  it('each step opened by its link', async () => {
    for (const id of IDS) {
      const page = await openApp(e(), `#step=${id}&projector=1`, PROJECTOR);
      await check(page, id, 'link');
      await page.context().close();
    }
  }, 240_000);

  it('each step reached by the clicker from the splines lesson (the basis converted on the way)', async () => {
    const page = await openApp(e(), `#step=${STEPS[bases.first - 1]?.id}&projector=1`, PROJECTOR);
    for (const id of IDS) {
      await page.keyboard.press('PageDown');
      await page.waitForFunction(
        (n) => window.hermiteLab?.store.state.step === n,
        STEPS.findIndex((s) => s.id === id),
      );
      await page.waitForFunction(() => document.querySelector('.panel__loading') === null);
      await check(page, id, 'clicker');
    }
    await page.context().close();
  }, 240_000);

  it('a link that gives its own curve keeps it (the lesson’s arch replaces only the lecture’s bare curve)', async () => {
    const page = await openApp(e(), '#p0=-1,0&p1=1,0.5&dp0=1,1&dp1=1,-1&step=b-spline&projector=1', PROJECTOR);
    await waitReady(page);
    const p0 = await page.evaluate(() => window.hermiteLab?.store.state.scene.spline.knots[0]?.p);
    expect(p0).toEqual([-1, 0]);
    await page.context().close();
  });
});
