/**
 * A lesson step's Derivatives panel draws only the views its record names (stepViews.ts,
 * derivativesViews.ts): in the speed step (the speed plot alone) scrubbing u draws on the speed
 * plot and never on the hodograph or κ plot; back in Explore's Derivatives workspace the hidden
 * two catch up at once. Draw calls counted per canvas; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import { drawCallsOn, mountApp, settleApp as settle } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const PLOTS = ['hodograph-plot', 'speed-plot', 'kappa-plot'] as const;

const drawsPerPlot = (run: () => void) => drawCallsOn(PLOTS, run);

const scrub = (app: App) => {
  for (let i = 1; i <= 5; i++) {
    app.store.dispatch({ type: 'setU', u: 0.3 + 0.4 * i });
    app.drawNow();
  }
};

describe('a step’s hidden derivative views cost nothing', () => {
  it('the speed step draws the speed plot alone; Explore’s workspace then draws all three', async () => {
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setStep', step: stepNumber('slow-knots') ?? -1 });
      document.getElementById('speed-plot')?.scrollIntoView({ block: 'start' });
      await settle(app);
      const inStep = drawsPerPlot(() => scrub(app));
      expect(inStep['speed-plot']).toBeGreaterThan(0);
      expect([inStep['hodograph-plot'], inStep['kappa-plot']]).toEqual([0, 0]);
      app.store.dispatch({ type: 'setStep', step: 0 });
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      document.getElementById('hodograph-plot')?.scrollIntoView({ block: 'start' });
      const shown = drawsPerPlot(() => {
        app.drawNow();
      });
      await settle(app);
      const after = drawsPerPlot(() => scrub(app));
      expect(shown['hodograph-plot'] + after['hodograph-plot']).toBeGreaterThan(0);
      expect(shown['kappa-plot'] + after['kappa-plot']).toBeGreaterThan(0);
    } finally {
      app.dispose();
    }
  });
});
