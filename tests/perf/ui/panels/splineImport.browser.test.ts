/**
 * A 1 000-knot scene file imported through the Import button: the frame that first shows it
 * builds no join rows (beyond MAX_LISTED_JOINS the list is hidden) and measures none of its 998
 * joins for the badge count (splinePanel.ts JOINS_IN_FRAME: the count is measured in idle slices
 * after the frame, "measuring…" meanwhile); once measured, the count is the eager one. And the
 * Spline workspace it opens is opened a frame before the scene arrives (toolsPanel.ts), so the side
 * column's new layout and the canvas's first drawing of 999 segments are not one task. Work is
 * counted in what the panel shows after one frame and in frames between two changes; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import { sceneToJson } from '../../../../src/model/io/sceneFile';
import { joinSummary } from '../../../../src/model/spline/splineText';
import { lectureScene } from '../../../../src/model/state/scene';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

/** Resolves once `ok()` holds, drawing a frame after each wait (at most `tries` waits). */
async function until(app: App, ok: () => boolean, tries = 200): Promise<void> {
  for (let i = 0; i < tries && !ok(); i++) {
    await new Promise((r) => setTimeout(r, 20));
    app.drawNow();
  }
}

/** Hand the Import button's input a file, as a person choosing it does. */
function importFile(text: string): void {
  const input = document.getElementById('import-file');
  if (!(input instanceof HTMLInputElement)) throw new Error('no #import-file');
  const files = new DataTransfer();
  files.items.add(new File([text], 'long.json', { type: 'application/json' }));
  input.files = files.files;
  input.dispatchEvent(new Event('change'));
}

describe('a 1 000-knot import, the Spline workspace', () => {
  it('the first frame builds no join rows and measures no join; the count then equals the eager one', async () => {
    const app = mountApp();
    try {
      const d = lectureScene({ p0: [0, 0], p1: [1, 0], dp0: [1, 0], dp1: [1, 0] }, 0.5, 'hermite');
      const knots = Array.from({ length: 1000 }, (_, i) => ({
        p: [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)] as const,
        in: [1, 0] as const,
        out: i % 2 === 0 ? ([1, 0] as const) : ([2, 0] as const),
        join: i % 2 === 0 ? ('C1' as const) : ('G1' as const),
      }));
      // animation frames seen, and the frame in which the workspace and the scene changed
      let frames = 0;
      let counting = true;
      const tick = () => {
        frames++;
        if (counting) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      const changed: { workspace?: number; scene?: number } = {};
      const stop = app.store.subscribe((st, prev) => {
        if (st.workspace !== prev.workspace) changed.workspace = frames;
        if (st.scene !== prev.scene) changed.scene = frames;
      });
      importFile(sceneToJson({ ...d, u: 0.5, spline: { ...d.spline, rule: { kind: 'manual' }, knots } }));
      // file.text() resolves in a later task; the import's frame is the first one after it
      await until(app, () => app.store.state.scene.spline.knots.length === 1000);
      expect(app.store.state.scene.spline.knots.length).toBe(1000);
      stop();
      counting = false;
      expect(changed.workspace, 'the workspace opened before the scene, in an earlier frame').toBeLessThan(
        changed.scene ?? 0,
      );
      app.drawNow();
      const summary = () => document.getElementById('spline-joins-summary')?.textContent ?? '';
      const list = document.getElementById('spline-joins');
      expect(app.store.state.workspace).toBe('spline');
      expect(list?.children.length, 'join rows built').toBe(0);
      expect(list?.hidden).toBe(true);
      expect(summary(), 'the badge count is not measured in the frame').toBe('998 joins: measuring…');
      await until(app, () => !summary().endsWith('measuring…'));
      const s = app.store.state.scene.spline;
      expect(summary()).toBe(joinSummary({ ...s, knots: s.knots.map((k) => ({ ...k })) }));
      expect(summary()).toMatch(/^998 joins: \d/);
      expect(list?.children.length).toBe(0);
    } finally {
      app.dispose();
    }
  });
});
