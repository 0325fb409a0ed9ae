/** The bench's frame recorder, attached from outside through the app's and the panels' observer hooks. */
import { afterEach, describe, expect, it } from 'vitest';
import { attachFrameRecorder } from '../../src/app/frameRecorder';
import { PANEL_PARTS } from '../../src/ui/panels/panels';
import { mountApp, settleApp } from './appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

describe('frame recorder', () => {
  it('records one entry per drawn frame, every panel part, and nothing once stopped', () => {
    const app = mountApp();
    try {
      const recorder = attachFrameRecorder(app);
      recorder.start(true);
      for (let i = 0; i < 3; i++) app.drawNow();
      const r = recorder.stop();
      expect([r.frameMs.length, r.panelsMs.length, r.drawMs.length]).toEqual([3, 3, 3]);
      expect(r.partsMs.length).toBe(PANEL_PARTS.length);
      for (const [i, ms] of r.frameMs.entries()) {
        expect(ms).toBeGreaterThanOrEqual(r.panelsMs[i] ?? Number.NaN);
        expect(ms).toBeCloseTo((r.panelsMs[i] ?? 0) + (r.drawMs[i] ?? 0), 6);
      }
      for (const ms of r.partsMs) expect(ms).toBeGreaterThanOrEqual(0);
      // Stopped: the hooks are off, and the next recording holds only its own frames.
      app.drawNow();
      recorder.start(false);
      app.drawNow();
      expect(recorder.stop().frameMs.length).toBe(1);
    } finally {
      app.dispose();
    }
  });

  it('a frame sends the canvas to the GPU (issued and flushed) before it updates the panels', async () => {
    // Software GL rasterises on other threads while the main thread updates the panels; drawn
    // after them (or queued unflushed until the frame's end, as ANGLE does) it started later.
    const app = mountApp();
    try {
      await settleApp(app);
      const gl = app.gl;
      expect(gl, 'WebGL2').not.toBeNull();
      expect(app.warming).toBe(false);
      if (!gl) return;
      const order: string[] = [];
      const flush = gl.flush.bind(gl);
      gl.flush = () => {
        order.push('flush');
        flush();
      };
      const update = app.panels.update.bind(app.panels);
      app.panels.update = (...args: Parameters<typeof update>) => {
        order.push('panels');
        update(...args);
      };
      app.store.dispatch({ type: 'setU', u: 0.25 });
      app.drawNow();
      expect(order.slice(0, 2)).toEqual(['flush', 'panels']);
    } finally {
      app.dispose();
    }
  });
});
