/**
 * What a t-scrub lays out (docs/performance.md, "Where a t-scrub update goes"): every number a
 * new t changes — the matrix's t³ t² t, p(t) and Hᵢ(t), the toolbar's t, p(t) and p′(t) — and
 * the slider's thumb sit in boxes that are relayout boundaries, so an update lays out those boxes
 * from their own roots instead of the document from its top (~108 objects an update before).
 * Counted from a Chrome trace of the real app (tests/perf/traceCommands.ts); no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { commands } from 'vitest/browser';
import type { App } from '../../../../src/app/compose';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const frame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));

// The boxes that stop a relayout (style.css): a typeset number's, a toolbar readout's, t's digits.
// The Derivatives workspace's readouts have their own (derivativesPanel.ts).
const BOUNDARY = '.hl-box, .readout--boxed, .readout__value, .deriv-readout--boxed';

/**
 * Scrub t over `updates` frames after 5 that box the numbers; the texts changed outside a
 * boundary box, how many changed, and the layouts of the counted frames.
 */
async function scrub(app: App, updates: number) {
  const set = async (i: number) => {
    app.store.dispatch({ type: 'setU', u: 0.2 + (0.5 * i) / updates });
    await frame();
  };
  for (let i = 0; i < 5; i++) await set(i);
  const unboxed = new Set<string>();
  let changed = 0;
  const mo = new MutationObserver((records) => {
    for (const r of records) {
      if (r.type !== 'characterData') continue;
      const el = r.target.parentElement;
      // the spoken twins and the de Casteljau list (text for reading) are rewritten twice a
      // second at most, not per update
      if (!el || el.closest('.sr-only, #casteljau-list')) continue;
      changed++;
      if (!el.closest(BOUNDARY)) unboxed.add(`${el.tagName.toLowerCase()}#${el.id}.${el.className}`);
    }
  });
  mo.observe(document.body, { subtree: true, characterData: true });
  await commands.traceLayoutStart();
  performance.mark('layout:start');
  for (let i = 5; i < 5 + updates; i++) await set(i);
  await frame();
  performance.mark('layout:end');
  const layouts = await commands.traceLayoutStop();
  mo.disconnect();
  return { unboxed: [...unboxed], changed, layouts };
}

async function typeset(): Promise<void> {
  for (let i = 0; i < 200 && !document.querySelector('#matrix-tex .katex'); i++)
    await new Promise((r) => setTimeout(r, 25));
  expect(document.querySelector('#matrix-tex .katex')).not.toBeNull();
  await document.fonts.ready;
}

describe('a t-scrub lays out only the boxes of the numbers it changes', () => {
  it('every number a new t changes is in a boundary box, and those updates lay out a few dozen objects', async () => {
    const app = mountApp();
    try {
      await typeset();
      const updates = 20;
      const { unboxed, changed, layouts } = await scrub(app, updates);
      expect(changed, 't, p(t), p′(t) and the matrix’s t³, t², t at least').toBeGreaterThanOrEqual(6 * updates);
      expect(unboxed, 'numbers changed outside a boundary box').toEqual([]);
      // The slider's thumb, the boxes and nothing else: laid out from their own roots. Under a
      // slow test a frame also takes the mark layer's settling or a spoken twin's rewrite, which
      // lays the document out; the smallest layouts are the updates' own (~37 objects; ~108 when
      // a number's relayout runs up to the document).
      const partial = layouts.filter((l) => l.partial);
      expect(partial.length, 'layouts from subtree roots').toBeGreaterThanOrEqual(1);
      expect(Math.max(...partial.map((l) => l.dirtyObjects)), 'objects in a subtree layout').toBeLessThanOrEqual(45);
    } finally {
      app.dispose();
    }
  });

  it('with every capability on, the Derivatives workspace’s readouts are boxed too', async () => {
    const app = mountApp();
    try {
      await typeset();
      const { store } = app;
      store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      store.dispatch({ type: 'setDots', on: true, count: 12 });
      store.dispatch({ type: 'overlays', change: { comb: true, osc: true } });
      store.dispatch({ type: 'casteljau', on: true });
      for (let i = 0; i < 10; i++) await frame();
      const updates = 20;
      const { unboxed, changed, layouts } = await scrub(app, updates);
      // |p′(t)|, s(t) and κ(t) change with t, besides the toolbar's and the matrix's numbers
      const outputs = ['deriv-speed', 'deriv-s', 'deriv-kappa'].map((id) => document.getElementById(id));
      expect(outputs.every((o) => o?.classList.contains('deriv-readout--boxed'))).toBe(true);
      expect(changed, 'the toolbar’s three, the derivative matrix’s and the readouts’').toBeGreaterThanOrEqual(
        9 * updates,
      );
      expect(unboxed, 'numbers changed outside a boundary box').toEqual([]);
      expect(layouts.filter((l) => l.partial).length, 'layouts from subtree roots').toBeGreaterThanOrEqual(1);
    } finally {
      app.dispose();
    }
  });

  it('a readout of nine characters fits its box, and a longer one is not boxed', async () => {
    const app = mountApp();
    try {
      await typeset();
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      for (let i = 0; i < 5; i++) await frame();
      const el = document.getElementById('deriv-speed');
      if (!(el instanceof HTMLOutputElement)) throw new Error('no #deriv-speed');
      expect(el.classList.contains('deriv-readout--boxed')).toBe(true);
      const range = document.createRange();
      // the widest nine characters a readout prints: a minus and eight digits and a point
      for (const text of ['\u22128888.888', '88888.888', '\u22120.000']) {
        el.textContent = text;
        range.selectNodeContents(el);
        expect(range.getBoundingClientRect().width, text).toBeLessThanOrEqual(el.getBoundingClientRect().width);
      }
      // where p′ = 0 the curvature is a sentence, which sizes its box itself
      app.store.dispatch({ type: 'setEntry', key: 'dp0', value: [0, 0] });
      app.store.dispatch({ type: 'setU', u: 0 });
      for (let i = 0; i < 3; i++) await frame();
      const kappa = document.getElementById('deriv-kappa');
      expect(kappa?.textContent).toBe('undefined (p′ = 0)');
      expect(kappa?.classList.contains('deriv-readout--boxed')).toBe(false);
    } finally {
      app.dispose();
    }
  });
});
