/**
 * The bases lesson's last four steps (B-spline, Catmull-Rom, type your own matrix, the vertex
 * shader) share one view (docs/lessons.md), and on a projector that view holds everything a
 * lecturer at the back of the hall must see, clear of the canvas edges: every handle's disc and
 * hit box, every canvas label (P0…P3, G0…G3, p0, p1, p′0, p′1, p(t)), the curve and the tip of
 * the p′(t) arrow, each at least MARGIN CSS px inside the canvas. The old view (y from −3.7 to
 * 0.7) put the rows' labels at the top edge (P2's at 2 px), and a link to Catmull-Rom opened it
 * panned a twelfth of the canvas up (its P3 under the arrows note the page shows while booting),
 * pressing the curve against the top. At 1024×768 and 1920×1080, each step by its link.
 * Screenshots: tests/artifacts/basesFarView/.
 */
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright';
import { describe, expect, it } from 'vitest';
import { curveInkBox, openApp, warmE2E } from './harness';

const e = warmE2E();
const IDS = ['b-spline', 'catmull-rom', 'custom-matrix', 'vertex-shader'] as const;
const SIZES = [
  { width: 1024, height: 768, margin: 24 },
  { width: 1920, height: 1080, margin: 32 },
] as const;

const settle = (page: Page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/**
 * Everything that is nearer than `margin` to the canvas edge: handles (their hit boxes), labels,
 * and the p′(t) arrow's tip (p(t) + p′(t)/3, from the stored Hermite segment, in the last frame's
 * view); and the frame the step shows.
 */
const crowded = (page: Page, margin: number) =>
  page.evaluate((m) => {
    const lab = window.hermiteLab;
    if (!lab) throw new Error('no app');
    const c = lab.canvas.getBoundingClientRect();
    const out: string[] = [];
    const inside = (what: string, l: number, t: number, r: number, b: number) => {
      const gaps = [l - c.left, t - c.top, c.right - r, c.bottom - b];
      const least = Math.min(...gaps);
      if (least < m)
        out.push(
          `${what} is ${least.toFixed(0)} px from the canvas edge (left, top, right, bottom: ${gaps.map((g) => g.toFixed(0)).join(', ')})`,
        );
    };
    for (const el of document.querySelectorAll<HTMLElement>('.handle')) {
      if (el.getClientRects().length === 0) continue;
      const r = el.getBoundingClientRect();
      inside(`handle ${el.dataset.handle ?? '?'}`, r.left, r.top, r.right, r.bottom);
    }
    for (const el of document.querySelectorAll<HTMLElement>('.canvas-label')) {
      if (el.hidden || el.getClientRects().length === 0) continue;
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) continue;
      inside(`label ${el.textContent}`, r.left, r.top, r.right, r.bottom);
    }
    // the arrow's tip: the Hermite segment of the first two knots at the scene's t
    const { scene } = lab.store.state;
    const [k0, k1] = scene.spline.knots;
    if (!k0 || !k1) throw new Error('no segment');
    const t = scene.u; // one segment: u is t
    const h = [2 * t ** 3 - 3 * t ** 2 + 1, t ** 3 - 2 * t ** 2 + t, -2 * t ** 3 + 3 * t ** 2, t ** 3 - t ** 2];
    const d = [6 * t ** 2 - 6 * t, 3 * t ** 2 - 4 * t + 1, -6 * t ** 2 + 6 * t, 3 * t ** 2 - 2 * t];
    const g = [k0.p, k0.out, k1.p, k1.in];
    const at = (w: number[], i: 0 | 1) => w.reduce((s, wj, j) => s + wj * (g[j]?.[i] ?? 0), 0);
    const tip = [at(h, 0) + at(d, 0) / 3, at(h, 1) + at(d, 1) / 3];
    const v = lab.view;
    const x = c.left + v.cssWidth / 2 + ((tip[0] ?? 0) - v.centerX) * v.cssPerUnit;
    const y = c.top + v.cssHeight / 2 - ((tip[1] ?? 0) - v.centerY) * v.cssPerUnit;
    inside('the p′(t) arrow’s tip', x, y, x, y);
    return { out, frame: lab.store.state.frame, height: c.height };
  }, margin);

describe('the bases lesson’s shared far view on a projector: the whole curve, its rows, arrows and labels clear of the edges', () => {
  for (const size of SIZES)
    it(`${size.width}×${size.height}: each of the four steps by its link, ${size.margin} px inside the canvas, one view`, async () => {
      mkdirSync('tests/artifacts/basesFarView', { recursive: true });
      const frames: unknown[] = [];
      const problems: string[] = [];
      for (const id of IDS) {
        const page = await openApp(e(), `#step=${id}&projector=1`, { width: size.width, height: size.height });
        await settle(page);
        await page.screenshot({ path: `tests/artifacts/basesFarView/${size.width}x${size.height}-${id}.png` });
        const m = await crowded(page, size.margin);
        const curve = await curveInkBox(page, { nextFrame: true });
        expect(curve.count, `${id}: the curve is drawn`).toBeGreaterThan(100);
        if (curve.top < size.margin) problems.push(`${id}: the curve's ink is ${curve.top.toFixed(0)} px from the top`);
        if (m.height - curve.bottom < size.margin)
          problems.push(`${id}: the curve's ink is ${(m.height - curve.bottom).toFixed(0)} px from the bottom`);
        for (const p of m.out) problems.push(`${id}: ${p}`);
        frames.push(m.frame);
        await page.context().close();
      }
      expect(problems).toEqual([]);
      // one view for the four: switching basis moves the rows, not the camera
      for (const f of frames) expect(f).toEqual(frames[0]);
    }, 240_000);
});
