/**
 * The Derivatives and de Casteljau panels are memoised on their inputs (derivativesPanel.ts,
 * casteljauPanel.ts): a frame with nothing new for them does no work, a frame that moves t does
 * it once, and what they show then is current. Counted through the panels' observer hook
 * (panels.ts, `memo`); no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import type { MemoPanel } from '../../../../src/ui/panels/panels';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

/** Frames until the layout settled (the plots' first sizes, KaTeX's arrival ask for one more). */
async function settle(app: App): Promise<void> {
  for (let i = 0; i < 6; i++) {
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 30)));
    app.drawNow();
  }
}

/** How many of `frames` redrawn frames each panel worked in. */
function count(app: App, frames: () => void): Record<MemoPanel, number> {
  const worked: Record<MemoPanel, number> = { casteljau: 0, derivatives: 0 };
  app.panels.observe({
    part() {},
    memo(panel, did) {
      if (did) worked[panel]++;
    },
  });
  frames();
  app.panels.observe(null);
  return worked;
}

const speed = () => document.getElementById('deriv-speed')?.textContent;

describe('memoised panels', () => {
  it('the Derivatives panel: no work in a frame with nothing changed, once per t, and current', async () => {
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      app.drawNow();
      await settle(app);
      const idle = count(app, () => {
        for (let i = 0; i < 10; i++) app.drawNow();
      });
      expect(idle).toEqual({ casteljau: 0, derivatives: 0 });
      const before = speed();
      const moved = count(app, () => {
        app.store.dispatch({ type: 'setU', u: 0.1 });
        for (let i = 0; i < 5; i++) app.drawNow();
      });
      expect(moved).toEqual({ casteljau: 1, derivatives: 1 });
      expect(speed()).not.toBe(before);
    } finally {
      app.dispose();
    }
  });

  it('de Casteljau panel with its construction on: no work in a frame with nothing changed', async () => {
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setWorkspace', workspace: 'bases' });
      app.store.dispatch({ type: 'casteljau', on: true });
      app.drawNow();
      await settle(app);
      const idle = count(app, () => {
        for (let i = 0; i < 10; i++) app.drawNow();
      });
      expect(idle.casteljau).toBe(0);
      const moved = count(app, () => {
        app.store.dispatch({ type: 'casteljauHalves', on: true });
        for (let i = 0; i < 5; i++) app.drawNow();
      });
      expect(moved.casteljau).toBe(1);
      expect(document.getElementById('casteljau-halves-note')?.hidden).toBe(false);
    } finally {
      app.dispose();
    }
  });
});
