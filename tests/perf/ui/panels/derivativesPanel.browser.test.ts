/**
 * The Derivatives workspace does no work while it is not shown (derivativesPanel.ts): hidden, a
 * drag neither runs the panel nor writes in it nor draws its plots; scrolled out of view, its
 * plots are not drawn. Shown again — its tab, or scrolled back — it has the texts and the pixels
 * of an app that showed it all along. Counts, DOM records and pixels; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import { drawCallsOn, mountApp, settleApp as settle } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const PLOTS = ['hodograph-plot', 'speed-plot', 'kappa-plot'] as const;
const TEXTS = [
  'deriv-speed',
  'deriv-s',
  'deriv-length',
  'deriv-kappa',
  'deriv-features',
  'derivatives-tex',
  'deriv-readouts-text',
  'hodograph-text',
  'speed-text',
  'kappa-text',
];

/** Past the spoken twins' throttle (speechThrottle.ts), and the frame their held-back write asks for. */
async function landed(app: App): Promise<void> {
  await new Promise((r) => setTimeout(r, 700));
  await settle(app);
}

/** Draw calls on the three plots' page canvases while `run` runs. */
function plotDraws(run: () => void): number {
  const n = drawCallsOn(PLOTS, run);
  return PLOTS.reduce((sum, id) => sum + n[id], 0);
}

/** How many frames the derivatives panel did work in while `run` runs. */
function worked(app: App, run: () => void): number {
  let n = 0;
  app.panels.observe({
    part() {},
    memo(panel, did) {
      if (panel === 'derivatives' && did) n++;
    },
  });
  run();
  app.panels.observe(null);
  return n;
}

/** A drag of p0, five frames (every number the panel shows changes). */
function drag(app: App): void {
  for (let i = 1; i <= 5; i++) {
    app.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.5 + 0.1 * i, -0.2 - 0.05 * i] });
    app.drawNow();
  }
}

const show = (app: App, workspace: 'derivatives' | 'hermite') => {
  app.store.dispatch({ type: 'setWorkspace', workspace });
  app.drawNow();
};

/** Per plot, how many channel values differ (a count: a failing deep-equal of whole images takes minutes to print). */
const differing = (a: number[][], b: number[][]): number[] =>
  PLOTS.map((_, k) => {
    const x = a[k] ?? [];
    const y = b[k] ?? [];
    let n = Math.abs(x.length - y.length);
    for (let i = 0; i < Math.min(x.length, y.length); i++) if (x[i] !== y[i]) n++;
    return n;
  });

/** The panel's texts and its plots' pixels. */
function seen(): { texts: string[]; pixels: number[][] } {
  return {
    texts: TEXTS.map((id) => document.getElementById(id)?.textContent ?? ''),
    pixels: PLOTS.map((id) => {
      const c = document.getElementById(id);
      if (!(c instanceof HTMLCanvasElement)) throw new Error(id);
      const ctx = c.getContext('2d', { willReadFrequently: true });
      if (!ctx) throw new Error(id);
      return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
    }),
  };
}

describe('the Derivatives workspace, not shown', () => {
  it('hidden: a drag runs no panel work, writes nothing in it and draws none of its plots', async () => {
    const app = mountApp();
    try {
      show(app, 'derivatives');
      await settle(app);
      show(app, 'hermite');
      const section = document.getElementById('derivatives-panel');
      expect(section?.hidden).toBe(true);
      const mo = new MutationObserver(() => {});
      if (section) mo.observe(section, { subtree: true, childList: true, characterData: true, attributes: true });
      let frames = 0;
      const draws = plotDraws(() => {
        frames = worked(app, () => drag(app));
      });
      const writes = mo.takeRecords().length;
      mo.disconnect();
      expect({ frames, draws, writes }).toEqual({ frames: 0, draws: 0, writes: 0 });
    } finally {
      app.dispose();
    }
  });

  it('shown: one piece of work per change, none for a frame with nothing new; the features list kept', async () => {
    const app = mountApp();
    try {
      show(app, 'derivatives');
      await settle(app);
      const items = () => Array.from(document.getElementById('deriv-features')?.children ?? []);
      const before = items();
      expect(worked(app, () => drag(app))).toBe(5);
      // the features list keeps its elements (their texts patched), as many as the curve has
      expect(before.length).toBeGreaterThan(0);
      if (items().length === before.length) expect(items().every((li, i) => li === before[i])).toBe(true);
      const idle = () => {
        for (let i = 0; i < 3; i++) app.drawNow();
      };
      expect(worked(app, idle)).toBe(0);
    } finally {
      app.dispose();
    }
  });

  it('hidden during a drag, then shown: the texts and pixels of an app that showed it all along', async () => {
    const run = async (hideFirst: boolean) => {
      const app = mountApp();
      try {
        show(app, 'derivatives');
        // the plots on screen in both apps (they are drawn only there), wherever the column ends
        document.getElementById('hodograph-plot')?.scrollIntoView({ block: 'start' });
        await settle(app);
        const before = seen();
        if (hideFirst) show(app, 'hermite');
        drag(app);
        show(app, 'derivatives');
        document.getElementById('hodograph-plot')?.scrollIntoView({ block: 'start' });
        await landed(app);
        return { before, after: seen() };
      } finally {
        app.dispose();
        // the next app's column starts at the page's top again, its plots on screen as in the first
        document.body.replaceChildren();
      }
    };
    const hidden = await run(true);
    const shown = await run(false);
    expect(hidden.after.texts).toEqual(shown.after.texts);
    // both apps drew their plots (two blank canvases would be equal too)
    expect(shown.after.pixels.map((p) => p.some((v) => v !== 0))).toEqual(PLOTS.map(() => true));
    expect(differing(hidden.after.pixels, shown.after.pixels)).toEqual(PLOTS.map(() => 0));
    expect(hidden.after.texts.slice(0, 4)).not.toEqual(hidden.before.texts.slice(0, 4)); // the drag changed them
  });

  it('each plot by its own place: the hodograph in view is drawn, the plots below it out of the column are not, and catch up', async () => {
    const run = async (foot: boolean) => {
      const app = mountApp();
      try {
        show(app, 'derivatives');
        await settle(app);
        // foot: the hodograph's foot at the column's foot, the speed and κ plots below it out of
        // the column's scroll box; else the κ plot's foot there, the three in view
        document.getElementById(foot ? 'hodograph-plot' : 'kappa-plot')?.scrollIntoView({ block: 'end' });
        await settle(app);
        const topOf = (id: string) => document.getElementById(id)?.getBoundingClientRect().top ?? 0;
        const bottom = Math.min(document.getElementById('panels')?.getBoundingClientRect().bottom ?? 0, innerHeight);
        const below = PLOTS.map((id) => topOf(id) >= bottom);
        app.store.dispatch({ type: 'activate', handle: 'k0' });
        const draws = drawCallsOn(PLOTS, () => drag(app));
        document.getElementById('kappa-plot')?.scrollIntoView({ block: 'end' });
        await settle(app); // the observer reports them back and asks for the frame that draws them
        const pixels = seen().pixels;
        app.store.dispatch({ type: 'activate', handle: null });
        return { below, draws: PLOTS.map((id) => draws[id]), pixels };
      } finally {
        app.dispose();
      }
    };
    const foot = await run(true);
    const all = await run(false);
    expect(foot.below).toEqual([false, true, true]);
    expect(all.below).toEqual([false, false, false]);
    expect(foot.draws[0]).toBeGreaterThan(0);
    expect(foot.draws.slice(1)).toEqual([0, 0]);
    expect(all.draws.every((n) => n > 0)).toBe(true);
    // caught up, they are the pixels of an app that drew them all along (and not blank)
    expect(all.pixels.map((p) => p.some((v) => v !== 0))).toEqual(PLOTS.map(() => true));
    expect(differing(foot.pixels, all.pixels)).toEqual(PLOTS.map(() => 0));
  });

  it('plots scrolled out of view are not drawn, and scrolled back they equal an app that drew them all along', async () => {
    const plot = () => document.getElementById('hodograph-plot');
    const top = () => plot()?.getBoundingClientRect().top ?? 0;
    const run = async (scrollAway: boolean) => {
      const app = mountApp();
      try {
        show(app, 'derivatives');
        await settle(app);
        // the column opens at its top, the plots below the page (so no size changes: only the scroll)
        if (!scrollAway) plot()?.scrollIntoView({ block: 'start' });
        await settle(app);
        const away = top() > window.innerHeight + 200;
        // held, as a pointer drag is: the spoken twins wait for the release (which redraws the panel)
        app.store.dispatch({ type: 'activate', handle: 'k0' });
        const draws = plotDraws(() => drag(app));
        plot()?.scrollIntoView({ block: 'start' });
        await settle(app); // the observer reports them back and asks for the frame that draws them
        const pixels = seen().pixels;
        app.store.dispatch({ type: 'activate', handle: null });
        await landed(app);
        // and the typeset maths at the panel's top, scrolled into view in turn
        document.getElementById('derivatives-tex')?.scrollIntoView({ block: 'start' });
        await settle(app);
        return { away, draws, pixels, after: seen() };
      } finally {
        app.dispose();
      }
    };
    const away = await run(true);
    const shown = await run(false);
    expect([away.away, shown.away]).toEqual([true, false]);
    expect(away.draws).toBe(0);
    expect(shown.draws).toBeGreaterThan(0);
    expect(differing(away.pixels, shown.pixels)).toEqual(PLOTS.map(() => 0));
    expect(differing(away.after.pixels, shown.after.pixels)).toEqual(PLOTS.map(() => 0));
    expect(away.after.texts).toEqual(shown.after.texts);
  });
});
