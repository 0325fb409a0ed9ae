/**
 * Only what is on screen is updated (ui/panels/panels.ts): the sections of a workspace that is not
 * shown do no work while t is scrubbed or a handle dragged — the panels' own observer hook says
 * which ran, a MutationObserver says nothing in them was written — and they are current as soon
 * as their workspace shows. Counts and DOM records only; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../../../src/app/compose';
import type { WorkspaceId } from '../../../../src/model/lessons/workspaces';
import { GATED_PANELS, type GatedPanel } from '../../../../src/ui/panels/panels';
import { showEmbedView } from '../../../../src/ui/session/embedView';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

/** Until the typeset maths is in (KaTeX is its own chunk). */
async function typeset(): Promise<void> {
  for (let i = 0; i < 200 && !document.querySelector('#matrix-tex .katex'); i++)
    await new Promise((r) => setTimeout(r, 25));
  expect(document.querySelector('#matrix-tex .katex')).not.toBeNull();
}

const show = (app: App, workspace: WorkspaceId) => {
  app.store.dispatch({ type: 'setWorkspace', workspace });
  app.drawNow();
};

/** A t-scrub and a drag of p0 (which changes every number of G, A–D and the forms), frame by frame. */
function scrubAndDrag(app: App): void {
  for (let i = 0; i <= 20; i++) {
    app.store.dispatch({ type: 'setU', u: i / 20 });
    app.drawNow();
  }
  for (let i = 1; i <= 5; i++) {
    app.store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.5 + 0.1 * i, -0.2 - 0.05 * i] });
    app.drawNow();
  }
  app.store.dispatch({ type: 'setU', u: 0.625 });
  app.drawNow();
}

/** The typeset maths of the matrix, coefficient and forms panels (their patched numbers). */
const maths = () => ['matrix-tex', 'coef-tex', 'forms-tex'].map((id) => document.getElementById(id)?.textContent ?? '');

describe('a hidden workspace does no work', () => {
  it('while the Shader workspace shows, the Hermite, Bases and Forms sections are neither updated nor written', async () => {
    const app = mountApp();
    try {
      await typeset();
      show(app, 'shader');
      const ran = new Map<GatedPanel, number>(GATED_PANELS.map((p) => [p, 0]));
      app.panels.observe({
        part() {},
        gated(panel, on) {
          if (on) ran.set(panel, (ran.get(panel) ?? 0) + 1);
        },
      });
      const hidden = ['matrix-panel', 'coef-panel', 'forms-panel', 'tools-panel', 'basis-panel', 'custom-panel'];
      const writes: string[] = [];
      const mo = new MutationObserver((records) => {
        for (const r of records) writes.push(`${r.type} in ${(r.target as Element).closest?.('section')?.id ?? '?'}`);
      });
      for (const id of hidden) {
        const el = document.getElementById(id);
        expect(el?.hidden, id).toBe(true);
        if (el) mo.observe(el, { subtree: true, childList: true, characterData: true, attributes: true });
      }
      scrubAndDrag(app);
      const seen = mo.takeRecords().length + writes.length;
      mo.disconnect();
      app.panels.observe(null);
      expect(Object.fromEntries(ran)).toEqual({
        // the plots are on screen under the canvas and do their work
        'basis plot': 27,
        'coord plot': 27,
        matrix: 0,
        coef: 0,
        forms: 0,
        tools: 0,
        bases: 0,
        custom: 0,
      });
      expect(seen).toBe(0);
    } finally {
      app.dispose();
    }
  });

  it('in an embed, the panels its link does not name do no work (their sections are hidden too)', async () => {
    const app = mountApp();
    try {
      await typeset();
      showEmbedView(document, ['matrix', 'basis']);
      app.drawNow();
      const ran = new Map<GatedPanel, number>(GATED_PANELS.map((p) => [p, 0]));
      app.panels.observe({
        part() {},
        gated(panel, on) {
          if (on) ran.set(panel, (ran.get(panel) ?? 0) + 1);
        },
      });
      scrubAndDrag(app);
      app.panels.observe(null);
      for (const id of ['coef-panel', 'forms-panel', 'basis-panel', 'custom-panel', 'derivatives-panel'])
        expect(document.getElementById(id)?.hidden, id).toBe(true);
      expect(document.getElementById('matrix-panel')?.hidden).toBe(false);
      const counts = Object.fromEntries(ran);
      expect(counts.matrix).toBe(27);
      expect([counts.coef, counts.forms, counts.bases, counts.custom]).toEqual([0, 0, 0, 0]);
    } finally {
      app.dispose();
      document.body.classList.remove('embed');
    }
  });

  it('the skipped panels are current once their workspace shows, as in an app that showed them all along', async () => {
    const run = async (hideFirst: boolean) => {
      const app = mountApp();
      try {
        await typeset();
        const before = maths();
        if (hideFirst) show(app, 'shader');
        scrubAndDrag(app);
        show(app, 'forms'); // the forms panel
        const forms = maths()[2];
        show(app, 'hermite'); // the matrix and coefficient panels
        const [matrix, coef] = maths();
        return { before, after: [matrix, coef, forms] };
      } finally {
        app.dispose();
      }
    };
    const hidden = await run(true);
    const shown = await run(false);
    expect(hidden.after).toEqual(shown.after);
    // and the scrub and drag did change what those panels show
    for (let i = 0; i < 3; i++) expect(hidden.after[i]).not.toBe(hidden.before[i]);
  });
});
