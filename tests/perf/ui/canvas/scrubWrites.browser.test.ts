/**
 * What a t-scrub writes to the page (docs/performance.md, "Where a t-scrub update goes"): on a
 * t-only change only p(t)'s canvas label moves; no attribute is written with the value it already
 * had (each such write still dirties the element's style); and a live number that changes keeps
 * its text node (its data changes, the node and its layout object are not replaced). Counted with
 * a MutationObserver on the real app; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

async function typeset(): Promise<void> {
  for (let i = 0; i < 200 && !document.querySelector('#matrix-tex .katex'); i++)
    await new Promise((r) => setTimeout(r, 25));
  expect(document.querySelector('#matrix-tex .katex')).not.toBeNull();
}

interface Writes {
  /** data-label (or tag) of each canvas label whose style was written, with how often. */
  labelStyles: Map<string, number>;
  /** Attribute writes that wrote the old value again, described. */
  sameValue: string[];
  /** Elements under `#matrix-tex` and the toolbar's readouts whose children were replaced. */
  replacedText: string[];
  /** Text node data changes there. */
  dataChanges: number;
}

const describeNode = (n: Node): string => {
  const el = n instanceof Element ? n : n.parentElement;
  return el ? `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}.${el.className}` : '?';
};

/** Scrub t over `frames` frames (one update each) and record what was written. */
function scrub(app: App, frames: number): Writes {
  const w: Writes = { labelStyles: new Map(), sameValue: [], replacedText: [], dataChanges: 0 };
  const live = (n: Node) => {
    const el = n instanceof Element ? n : n.parentElement;
    return (el?.closest('#matrix-tex, #pt, #dpt, #t-value') ?? null) !== null;
  };
  const note = (records: MutationRecord[]) => {
    for (const r of records) {
      if (r.type === 'attributes') {
        const target = r.target as Element;
        if (target.getAttribute(r.attributeName ?? '') === r.oldValue)
          w.sameValue.push(`${r.attributeName} on ${describeNode(target)}`);
        if (r.attributeName === 'style' && target.closest('#canvas-labels')) {
          const key = target.getAttribute('data-label') ?? target.className;
          w.labelStyles.set(key, (w.labelStyles.get(key) ?? 0) + 1);
        }
      } else if (r.type === 'childList' && live(r.target)) w.replacedText.push(describeNode(r.target));
      else if (r.type === 'characterData' && live(r.target)) w.dataChanges++;
    }
  };
  const mo = new MutationObserver(note);
  mo.observe(document.body, {
    subtree: true,
    attributes: true,
    attributeOldValue: true,
    childList: true,
    characterData: true,
  });
  for (let i = 0; i < frames; i++) {
    app.store.dispatch({ type: 'setU', u: 0.1 + (0.8 * i) / frames });
    app.drawNow();
  }
  note(mo.takeRecords());
  mo.disconnect();
  return w;
}

describe('a t-scrub writes only what changed', () => {
  it('moves only the p(t) label, writes no attribute its old value, and keeps the live numbers’ text nodes', async () => {
    const app = mountApp();
    try {
      await typeset();
      app.drawNow();
      const w = scrub(app, 20);
      expect(Object.fromEntries(w.labelStyles), 'only p(t)’s label moved').toEqual({ pt: 20 });
      expect(w.sameValue, 'no attribute written with its old value').toEqual([]);
      expect(w.replacedText, 'no live number’s text node replaced').toEqual([]);
      // t, p(t), p′(t) and the matrix's t³, t², t at least
      expect(w.dataChanges).toBeGreaterThanOrEqual(20 * 6);
    } finally {
      app.dispose();
    }
  });

  it('with de Casteljau’s construction on, its five names move with t and the handles’ labels stay', async () => {
    const app = mountApp();
    try {
      await typeset();
      app.store.dispatch({ type: 'casteljau', on: true });
      app.drawNow();
      const w = scrub(app, 20);
      expect(w.sameValue, 'no attribute written with its old value').toEqual([]);
      const moved = [...w.labelStyles.keys()].filter((k) => k.startsWith('casteljau-'));
      expect(moved.length, 'the construction’s five names move with t').toBe(5);
      expect(w.labelStyles.get('p0') ?? 0, 'the handles’ labels stay').toBe(0);
    } finally {
      app.dispose();
    }
  });
});
