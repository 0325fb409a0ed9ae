/**
 * The Canvas 2D fallback in the production build: a Chromium without WebGL2, and renderer=2d in
 * the link. The panels, drags and steps must work, and the 2D canvas must show the CPU's curve.
 */

import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium } from '../../scripts/harness.mjs';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { worldToCss } from '../../src/math/space';
import { formatPoint } from '../../src/model/core/format';
import { sceneSegment } from '../../src/model/state/scene';
import { appState, type E2E, handleOnPage, openApp, startE2E, waitReady } from './harness';

/** Is the Canvas 2D fallback's pixel under the CPU p(t) the curve's colour? */
async function canvas2dInkAt(page: Page, t: number): Promise<boolean> {
  // let a pending frame draw first
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const { scene, view } = await page.evaluate(() => {
    const app = window.hermiteLab;
    if (!app) throw new Error('no app');
    return { scene: app.store.state.scene, view: app.view };
  });
  const [x, y] = worldToCss(view, curvePoint(sceneSegment(scene), t, HERMITE_MATRIX));
  const px = await page.evaluate(
    ([dx, dy]) => {
      const c = document.getElementById('canvas-2d') as HTMLCanvasElement;
      return Array.from(c.getContext('2d')?.getImageData(dx, dy, 1, 1).data ?? []);
    },
    [Math.floor(x * view.dpr), Math.floor(y * view.dpr)] as const,
  );
  // the curve colour #1F2430
  return Math.abs((px[0] ?? 0) - 0x1f) + Math.abs((px[1] ?? 0) - 0x24) + Math.abs((px[2] ?? 0) - 0x30) < 12;
}

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

describe('Canvas 2D fallback', () => {
  it('without WebGL2 Canvas 2D draws the scene, a note says why, and t, drags and steps work', async () => {
    const noGl = await launchChromium(['--disable-webgl', '--disable-3d-apis']);
    try {
      const page = await noGl.newPage({ viewport: { width: 1366, height: 768 } });
      await page.goto(e.url);
      await waitReady(page);
      expect(await page.evaluate(() => window.hermiteLab?.renderer)).toBe('2d');
      expect(await page.textContent('#renderer-note')).toContain('GPU view off: this browser did not provide WebGL2');
      expect(await page.isVisible('#canvas-2d')).toBe(true);
      expect(await page.isHidden('#gl-error')).toBe(true);
      // move t: the readout is the CPU value
      await page.locator('#t').fill('0.25');
      await page.waitForFunction(() => window.hermiteLab?.store.state.scene.u === 0.25);
      const s = await appState(page);
      await page.waitForFunction(
        (text) => document.getElementById('pt')?.textContent === text,
        formatPoint(curvePoint(s.scene.geometry, 0.25, HERMITE_MATRIX)),
      );
      // the 2D canvas shows the curve where the CPU says it is
      expect(await canvas2dInkAt(page, 0.6)).toBe(true);
      // a real drag of p0 moves it, and the 2D canvas follows
      const [x, y] = await handleOnPage(page, 'p0');
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 8; i++) await page.mouse.move(x + 6 * i, y - 6 * i);
      await page.mouse.up();
      const dragged = (await appState(page)).scene.geometry.p0;
      expect(dragged).not.toEqual(s.scene.geometry.p0);
      expect(await canvas2dInkAt(page, 0.6)).toBe(true);
      // a lecture step still steps
      await page.keyboard.press('PageDown');
      expect((await appState(page)).step).toBe(1);
    } finally {
      await noGl.close();
    }
  });

  it('renderer=2d in the link draws with Canvas 2D and stays in the link as the work changes', async () => {
    const page = await openApp(e, '#step=3&t=0.1&renderer=2d');
    expect(await page.evaluate(() => [window.hermiteLab?.renderer, window.hermiteLab?.gl ?? null])).toEqual([
      '2d',
      null,
    ]);
    expect(await page.textContent('#renderer-note')).toContain('renderer=2d');
    expect(await canvas2dInkAt(page, 0.6)).toBe(true);
    await page.fill('input[data-key="p1.y"]', '0.5');
    await page.press('input[data-key="p1.y"]', 'Enter');
    await page.evaluate(() => window.hermiteLab?.session.flush());
    expect(await page.evaluate(() => location.hash)).toMatch(/p1=1\.5,0\.5.*renderer=2d/);
    // the autosave keeps the work, not the renderer choice (a bare URL opens WebGL2 again)
    expect(await page.evaluate(() => localStorage.getItem('hermite-lab/v1/work'))).toMatch(/^p0=.*p1=1\.5,0\.5/);
    expect(await page.evaluate(() => localStorage.getItem('hermite-lab/v1/work'))).not.toContain('renderer');
    expect(await canvas2dInkAt(page, 0.6)).toBe(true);
    await page.context().close();
  });

  it('the "GPU view off" note keeps clear of the view buttons, down to 1024×768', async () => {
    for (const viewport of [
      { width: 1024, height: 768 },
      { width: 1920, height: 1080 },
    ]) {
      const page = await openApp(e, '#renderer=2d', viewport);
      const boxes = await page.evaluate(() =>
        ['renderer-note', 'zoom-in', 'snap'].map((id) => {
          const el = document.getElementById(id);
          const b = (id === 'snap' ? el?.closest('label') : el)?.getBoundingClientRect();
          return b ? ([b.left, b.top, b.right, b.bottom] as const) : null;
        }),
      );
      const [note, ...buttons] = boxes;
      if (!note) throw new Error('no note');
      for (const b of buttons) {
        if (!b) throw new Error('no view button');
        const [l, t, r, bottom] = note;
        const apart = l >= b[2] || r <= b[0] || t >= b[3] || bottom <= b[1];
        expect(apart, `note ${note} and button ${b} at ${viewport.width}×${viewport.height}`).toBe(true);
      }
      await page.context().close();
    }
  });
});
