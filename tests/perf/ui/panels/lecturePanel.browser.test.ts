/**
 * The clicker's step change does not typeset (ui/panels/lecturePanel.ts): the next step's maths
 * is typeset while the page is idle after a step shows, so PageDown only puts it in and fits it.
 * Counted through both ways maths is typeset (ui/kit/texPanel.ts): KaTeX's render calls and the
 * build's table put in with innerHTML; no timings.
 */
import katex from 'katex';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  vi.restoreAllMocks();
  document.body.replaceChildren();
});

const idle = () => new Promise<void>((r) => requestIdleCallback(() => setTimeout(r, 50), { timeout: 3000 }));

describe('the next step is typeset ahead', () => {
  it('a step change renders no TeX in its frame; the step after it is typeset once the page is idle', async () => {
    const app = mountApp();
    try {
      for (let i = 0; i < 200 && !document.querySelector('#matrix-tex .katex'); i++)
        await new Promise((r) => setTimeout(r, 25));
      app.store.dispatch({ type: 'setStep', step: 1 });
      app.drawNow();
      await idle();
      const render = vi.spyOn(katex, 'render');
      const table = vi.spyOn(Element.prototype, 'innerHTML', 'set');
      const typesets = () => render.mock.calls.length + table.mock.calls.length;
      app.store.dispatch({ type: 'setStep', step: 2 });
      app.drawNow();
      expect(typesets()).toBe(0);
      // step 2's maths is on the page, with its numbers
      const shown = [...document.querySelectorAll<HTMLElement>('#step-tex > div')].filter((d) => !d.hidden);
      expect(shown.length).toBe(1);
      expect(shown[0]?.querySelector('.katex')).not.toBeNull();
      await idle();
      expect(typesets()).toBe(1); // step 3, ahead of its key press
    } finally {
      app.dispose();
    }
  });
});
