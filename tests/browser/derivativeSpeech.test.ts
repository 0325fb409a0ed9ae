/**
 * The Derivatives workspace's spoken twins are throttled like the other spoken panels
 * (ui/kit/speechThrottle.ts): while t is scrubbed they are rewritten at most once per
 * SPEECH_THROTTLE_MS, the last value lands in a frame of its own, and mid-drag nothing is
 * written until the release. The clock is the test's (performance.now mocked), so nothing here
 * depends on how fast the machine is.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { handleId } from '../../src/model/canvas/handles';
import { SPEECH_THROTTLE_MS } from '../../src/ui/kit/speechPanel';
import { mountApp } from './appHarness';

afterEach(() => {
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

const said = () => document.getElementById('deriv-readouts-text')?.textContent ?? '';
const speedSaid = () => document.getElementById('speed-text')?.textContent ?? '';

describe('derivative spoken twins, throttled', () => {
  it('a scrub of t rewrites them at most once per throttle period, and the last value lands', async () => {
    let now = 10_000;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      app.store.dispatch({ type: 'setU', u: 0.2 });
      app.drawNow();
      expect(said()).toMatch(/^At t = 0\.200:/);
      expect(speedSaid()).toContain('Now, at t = 0.200, the speed is');
      const writes: string[] = [];
      const mo = new MutationObserver(() => writes.push(said()));
      const host = document.getElementById('deriv-readouts-text');
      if (host) mo.observe(host, { childList: true, characterData: true, subtree: true });
      // 20 frames of scrubbing within one throttle period: nothing is rewritten
      for (let i = 1; i <= 20; i++) {
        now += SPEECH_THROTTLE_MS / 25;
        app.store.dispatch({ type: 'setU', u: 0.2 + i / 100 });
        app.drawNow();
      }
      await Promise.resolve();
      expect(writes).toEqual([]);
      // the period over, the held-back write's timer asks for a frame: it writes that frame's state
      now += SPEECH_THROTTLE_MS;
      await new Promise((r) => setTimeout(r, SPEECH_THROTTLE_MS + 100));
      app.drawNow();
      await Promise.resolve();
      expect(said()).toMatch(/^At t = 0\.400:/);
      expect(speedSaid()).toContain('Now, at t = 0.400');
      // mid-drag nothing is written; the release writes
      now += SPEECH_THROTTLE_MS;
      app.store.dispatch({ type: 'activate', handle: handleId(1, 'in') });
      app.store.dispatch({ type: 'setEntry', key: 'dp1', value: [2, -1] });
      app.drawNow();
      await Promise.resolve();
      expect(app.store.state.active).not.toBeNull();
      expect(said()).toMatch(/^At t = 0\.400:/);
      expect(writes).toHaveLength(1);
      const before = speedSaid();
      app.store.dispatch({ type: 'activate', handle: null });
      app.drawNow();
      await Promise.resolve();
      expect(writes).toHaveLength(2);
      expect(speedSaid()).not.toBe(before); // the new p′1's speeds, on release
      mo.disconnect();
    } finally {
      app.dispose();
    }
  });

  it('the overlays’ twin: written at once when a toggle changes, at most once per period while t is scrubbed, the last value landing', async () => {
    let now = 10_000;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    const app = mountApp();
    const overlaysSaid = () => document.getElementById('deriv-overlays-text')?.textContent ?? '';
    try {
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      app.store.dispatch({ type: 'setU', u: 0.2 });
      app.drawNow();
      expect(overlaysSaid()).toBe('');
      // The group of toggles is described by it (a screen reader finds it beside them).
      expect(document.getElementById('deriv-overlays')?.getAttribute('aria-describedby')).toBe('deriv-overlays-text');
      app.store.dispatch({ type: 'overlays', change: { osc: true } });
      app.drawNow();
      expect(overlaysSaid()).toMatch(/^Osculating circle at t = 0\.200: radius/);
      const writes: string[] = [];
      const mo = new MutationObserver(() => writes.push(overlaysSaid()));
      const host = document.getElementById('deriv-overlays-text');
      if (host) mo.observe(host, { childList: true, characterData: true, subtree: true });
      for (let i = 1; i <= 20; i++) {
        now += SPEECH_THROTTLE_MS / 25;
        app.store.dispatch({ type: 'setU', u: 0.2 + i / 100 });
        app.drawNow();
      }
      await Promise.resolve();
      expect(writes).toEqual([]);
      now += SPEECH_THROTTLE_MS;
      await new Promise((r) => setTimeout(r, SPEECH_THROTTLE_MS + 100));
      app.drawNow();
      await Promise.resolve();
      expect(overlaysSaid()).toMatch(/^Osculating circle at t = 0\.400:/);
      expect(writes).toHaveLength(1);
      // a toggle is spoken in its own frame, throttle or not
      app.store.dispatch({ type: 'overlays', change: { bbox: true } });
      app.drawNow();
      await Promise.resolve();
      expect(writes).toHaveLength(2);
      expect(overlaysSaid()).toContain('Bounding box: x from');
      app.store.dispatch({ type: 'setDots', on: true, count: 12 });
      app.drawNow();
      expect(document.getElementById('dots-text')?.textContent).toMatch(/^12 equal-t dots and 12 equal-distance dots/);
      mo.disconnect();
    } finally {
      app.dispose();
    }
  });
});
