/**
 * What a t-scrub lays out (docs/performance.md, "Where a t-scrub update goes"): every number a
 * new t changes — the matrix's t³ t² t, p(t) and Hᵢ(t), the toolbar's t, p(t) and p′(t) — and
 * the slider's thumb sit in boxes that are relayout boundaries, so an update lays out those boxes
 * from their own roots instead of the document from its top (~108 objects an update before).
 * Counted from a Chrome trace of the real app (tests/perf/traceCommands.ts); no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { commands } from 'vitest/browser';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const frame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));

// The boxes that stop a relayout (style.css): a typeset number's, a toolbar readout's, t's digits.
const BOUNDARY = '.hl-box, .readout--boxed, .readout__value';

describe('a t-scrub lays out only the boxes of the numbers it changes', () => {
  it('every number a new t changes is in a boundary box, and those updates lay out a few dozen objects', async () => {
    const app = mountApp();
    try {
      for (let i = 0; i < 200 && !document.querySelector('#matrix-tex .katex'); i++)
        await new Promise((r) => setTimeout(r, 25));
      expect(document.querySelector('#matrix-tex .katex')).not.toBeNull();
      await document.fonts.ready;
      const updates = 20;
      const set = async (i: number) => {
        app.store.dispatch({ type: 'setU', u: 0.2 + (0.5 * i) / updates });
        await frame();
      };
      // the first frames box the numbers (and draw the canvas whole); then the count starts
      for (let i = 0; i < 5; i++) await set(i);
      const unboxed = new Set<string>();
      let changed = 0;
      const mo = new MutationObserver((records) => {
        for (const r of records) {
          if (r.type !== 'characterData') continue;
          const el = r.target.parentElement;
          // the spoken twins are rewritten twice a second at most, not per update
          if (!el || el.closest('.sr-only')) continue;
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
      expect(changed, 't, p(t), p′(t) and the matrix’s t³, t², t at least').toBeGreaterThanOrEqual(6 * updates);
      expect([...unboxed], 'numbers changed outside a boundary box').toEqual([]);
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
});
