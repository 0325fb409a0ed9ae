/**
 * A clicker step change forces few layouts (docs/performance.md, "The update rows"): the step's
 * maths is fitted with one layout read after the frame's writes (ui/kit/texFit.ts measures once
 * and writes once; what a prediction cannot see is checked after layout), and the plots read their
 * style after a resize or a change of the page's classes, never on a redraw (ui/plots/plotCanvas.ts).
 * Counted on the real app by wrapping the DOM's layout and style reads: a read made while the DOM
 * has changed since the last one (a MutationObserver's pending records) makes the browser lay the
 * page out again, a forced layout. No timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const idle = () => new Promise<void>((r) => requestIdleCallback(() => setTimeout(r, 50), { timeout: 3000 }));

async function settle(app: App): Promise<void> {
  for (let i = 0; i < 4; i++) {
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 30)));
    app.drawNow();
  }
}

// Layout and style reads the app makes: getters and methods that need an up-to-date layout.
const GETTERS: [object, string][] = [
  [Element.prototype, 'clientWidth'],
  [Element.prototype, 'clientHeight'],
  [Element.prototype, 'scrollWidth'],
  [Element.prototype, 'scrollHeight'],
  [HTMLElement.prototype, 'offsetTop'],
  [HTMLElement.prototype, 'offsetHeight'],
  [HTMLElement.prototype, 'offsetWidth'],
  [HTMLElement.prototype, 'offsetParent'],
  [Object.getPrototypeOf(document.fonts), 'ready'],
];
const METHODS: [object, string][] = [
  [Element.prototype, 'getBoundingClientRect'],
  [Element.prototype, 'getClientRects'],
];

/**
 * Run `run` with every layout or style read recorded: `forced` lists the reads that came after
 * a DOM change (each a layout the browser did for the read), by the first app source file on
 * the stack.
 */
async function layoutReads(run: () => void): Promise<{ forced: string[]; styleReadsOf: Element[] }> {
  const forced: string[] = [];
  const styleReadsOf: Element[] = [];
  const changes = new MutationObserver(() => {});
  changes.observe(document, { subtree: true, attributes: true, childList: true, characterData: true });
  const where = () => {
    const lines = (new Error().stack ?? '').split('\n').slice(3);
    const app = lines.find((l) => l.includes('/src/')) ?? '';
    return /\/src\/([\w/]+)\.ts/.exec(app)?.[1] ?? 'elsewhere';
  };
  const read = () => {
    if (changes.takeRecords().length > 0) forced.push(where());
  };
  const restore: (() => void)[] = [];
  for (const [proto, key] of GETTERS) {
    const d = Object.getOwnPropertyDescriptor(proto, key);
    const get = d?.get;
    if (!d || !get) throw new Error(`no getter ${key}`);
    Object.defineProperty(proto, key, {
      ...d,
      get(this: unknown) {
        read();
        return get.call(this);
      },
    });
    restore.push(() => Object.defineProperty(proto, key, d));
  }
  for (const [proto, key] of METHODS) {
    const d = Object.getOwnPropertyDescriptor(proto, key);
    const f: unknown = d?.value;
    if (!d || typeof f !== 'function') throw new Error(`no method ${key}`);
    Object.defineProperty(proto, key, {
      ...d,
      value(this: unknown, ...a: unknown[]) {
        read();
        return Reflect.apply(f, this, a);
      },
    });
    restore.push(() => Object.defineProperty(proto, key, d));
  }
  const getComputedStyle = window.getComputedStyle;
  window.getComputedStyle = (el: Element, pseudo?: string | null) => {
    read();
    styleReadsOf.push(el);
    return getComputedStyle.call(window, el, pseudo);
  };
  restore.push(() => {
    window.getComputedStyle = getComputedStyle;
  });
  try {
    run();
    await Promise.resolve(); // the frame's microtasks (the step's fit) run here
  } finally {
    for (const r of restore) r();
    changes.disconnect();
  }
  return { forced, styleReadsOf };
}

const MATHS_FIT = ['ui/kit/texFit', 'ui/kit/texPanel', 'ui/panels/lecturePanel'];
const PLOTS = /^ui\/plots\//;

describe('a clicker step change', () => {
  it('into the speed step fits its maths with one forced layout, and the plots with none', async () => {
    const app = mountApp();
    try {
      // projector mode, as a lecture runs: the maths is sized to fill the column's free room
      app.store.dispatch({ type: 'setProjector', on: true });
      const speed = stepNumber('slow-knots') ?? 0;
      app.store.dispatch({ type: 'setStep', step: speed - 1 });
      await settle(app);
      await idle(); // the speed step is typeset ahead, as between two key presses
      const { forced } = await layoutReads(() => {
        app.store.dispatch({ type: 'setStep', step: speed });
        app.drawNow();
      });
      const fit = forced.filter((f) => MATHS_FIT.includes(f));
      expect(fit.length, `forced layouts: ${forced.join(', ')}`).toBeLessThanOrEqual(1);
      expect(
        forced.filter((f) => PLOTS.test(f)),
        `forced layouts: ${forced.join(', ')}`,
      ).toEqual([]);
      // and the step is there: its maths fitted, the speed plot built
      const shown = [...document.querySelectorAll<HTMLElement>('#step-tex > div')].filter((d) => !d.hidden);
      expect(shown[0]?.querySelector('.katex')).not.toBeNull();
      await settle(app);
      const display = shown[0]?.querySelector<HTMLElement>('.katex-display');
      expect(display && display.scrollWidth <= display.clientWidth + 1, 'the maths fits its width').toBe(true);
    } finally {
      app.dispose();
    }
  });

  it('a plot redrawn for a new mode does not read its style; a new page class makes it read it again', async () => {
    const app = mountApp();
    try {
      await settle(app);
      const plots = ['basis-plot', 'coord-plot'].map((id) => document.getElementById(id));
      const before = app.panels.plotStyles();
      const { styleReadsOf } = await layoutReads(() => {
        app.store.dispatch({ type: 'setMode', mode: 'linear' });
        app.drawNow();
        app.store.dispatch({ type: 'setMode', mode: 'hermite' });
        app.drawNow();
      });
      expect(styleReadsOf.filter((el) => plots.includes(el as HTMLElement)).length).toBe(0);
      // projector mode (a class on the body): the plots' text grows, so it is read again
      app.store.dispatch({ type: 'setProjector', on: true });
      await settle(app);
      const after = app.panels.plotStyles();
      expect(after[0]?.fontPx).toBeGreaterThan(before[0]?.fontPx ?? Number.POSITIVE_INFINITY);
    } finally {
      app.dispose();
    }
  });
});
