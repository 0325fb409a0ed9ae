/**
 * The Derivatives workspace's spoken twins are throttled like the other spoken panels
 * (ui/kit/speechThrottle.ts): while t is scrubbed they are rewritten at most once per
 * SPEECH_THROTTLE_MS, the last value lands in a frame of its own, and mid-drag nothing is
 * written until the release. The clock is the test's (performance.now mocked), so nothing here
 * depends on how fast the machine is.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { App } from '../../src/app/compose';
import { handleId } from '../../src/model/canvas/handles';
import { SPEECH_THROTTLE_MS } from '../../src/ui/kit/speechPanel';
import { mountApp } from './appHarness';

afterEach(() => {
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

const said = () => document.getElementById('deriv-readouts-text')?.textContent ?? '';
const speedSaid = () => document.getElementById('speed-text')?.textContent ?? '';

/** The test's clock: performance.now reads `clock.now`. */
function mockClock(): { now: number } {
  const clock = { now: 10_000 };
  vi.spyOn(performance, 'now').mockImplementation(() => clock.now);
  return clock;
}

/** Every text the element `id` is rewritten to (read by `read`), until `stop()`. */
function watchWrites(id: string, read: () => string) {
  const writes: string[] = [];
  const mo = new MutationObserver(() => writes.push(read()));
  const host = document.getElementById(id);
  if (host) mo.observe(host, { childList: true, characterData: true, subtree: true });
  return { writes, stop: () => mo.disconnect() };
}

/** 20 frames of scrubbing t from 0.2 up to 0.4, all within one throttle period. */
async function scrubWithinPeriod(app: App, clock: { now: number }): Promise<void> {
  for (let i = 1; i <= 20; i++) {
    clock.now += SPEECH_THROTTLE_MS / 25;
    app.store.dispatch({ type: 'setU', u: 0.2 + i / 100 });
    app.drawNow();
  }
  await Promise.resolve();
}

/** The period over: the held-back write's timer has asked for a frame; draw it. */
async function afterPeriod(app: App, clock: { now: number }): Promise<void> {
  clock.now += SPEECH_THROTTLE_MS;
  await new Promise((r) => setTimeout(r, SPEECH_THROTTLE_MS + 100));
  app.drawNow();
  await Promise.resolve();
}

describe('derivative spoken twins, throttled', () => {
  it('a scrub of t rewrites them at most once per throttle period, and the last value lands', async () => {
    const clock = mockClock();
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      app.store.dispatch({ type: 'setU', u: 0.2 });
      app.drawNow();
      expect(said()).toMatch(/^At t = 0\.200:/);
      expect(speedSaid()).toContain('Now, at t = 0.200, the speed is');
      const { writes, stop } = watchWrites('deriv-readouts-text', said);
      // 20 frames of scrubbing within one throttle period: nothing is rewritten
      await scrubWithinPeriod(app, clock);
      expect(writes).toEqual([]);
      // the period over, the held-back write's timer asks for a frame: it writes that frame's state
      await afterPeriod(app, clock);
      expect(said()).toMatch(/^At t = 0\.400:/);
      expect(speedSaid()).toContain('Now, at t = 0.400');
      // mid-drag nothing is written; the release writes
      clock.now += SPEECH_THROTTLE_MS;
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
      stop();
    } finally {
      app.dispose();
    }
  });

  it('the overlays’ twin: written at once when a toggle changes, at most once per period while t is scrubbed, the last value landing', async () => {
    const clock = mockClock();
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
      const { writes, stop } = watchWrites('deriv-overlays-text', overlaysSaid);
      await scrubWithinPeriod(app, clock);
      expect(writes).toEqual([]);
      await afterPeriod(app, clock);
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
      stop();
    } finally {
      app.dispose();
    }
  });
});
