/**
 * The overlays' boxes (ui/canvas/overlays.ts `cachedCanvasOverlays`): a scene change that is not
 * a pointer drag (the bench's synthetic drag, a typed value) checks the handles against the view
 * bar and the notes, and reading those boxes forces a layout; they are read once and again only
 * after something that can move them (here: the note hidden). Counted on the real app; no timings.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { mountApp } from '../../../browser/appHarness';

afterEach(() => {
  document.body.replaceChildren();
});

const OVERLAYS = '.viewbar, .stage__note, .stage__renderer-note';

describe('the overlays’ boxes', () => {
  it('are not read again on each frame of a synthetic drag', async () => {
    const app = mountApp();
    const reads = { n: 0 };
    const original = Element.prototype.getBoundingClientRect;
    Element.prototype.getBoundingClientRect = function (this: Element) {
      if (this.matches(OVERLAYS)) reads.n++;
      return original.call(this);
    };
    try {
      await new Promise((r) => requestAnimationFrame(r));
      const drag = (frames: number) => {
        for (let i = 0; i < frames; i++) {
          const a = (i / 60) * Math.PI * 2;
          app.store.dispatch({
            type: 'setEntry',
            key: 'p0',
            value: [-1.5 + 0.3 * Math.cos(a), -0.2 + 0.3 * Math.sin(a)],
          });
          app.drawNow();
        }
      };
      drag(2);
      const before = reads.n;
      drag(20);
      expect(reads.n - before, 'overlay box reads in 20 frames').toBe(0);
      // Something that can move them: read again, once.
      const note = document.getElementById('scale-note');
      if (!note) throw new Error('no note');
      note.hidden = !note.hidden;
      drag(5);
      expect(reads.n - before).toBeGreaterThan(0);
      expect(reads.n - before).toBeLessThanOrEqual(3);
    } finally {
      Element.prototype.getBoundingClientRect = original;
      app.dispose();
    }
  });
});
