/**
 * The spoken equations in real Chromium: current when read, never rewritten frame by frame —
 * scrubbing t is throttled, a keyboard nudge burst is written once when it ends — and cheap:
 * a frame in which the text is not due costs nothing measurable.
 */

import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { userEvent } from 'vitest/browser';
import type { App } from '../../src/app/compose';
import { coefficients, HERMITE_MATRIX } from '../../src/math/hermite';
import { spokenNumber } from '../../src/model/lessons/speechWords';
import { sceneSegment } from '../../src/model/state/scene';
import { SPEECH_THROTTLE_MS } from '../../src/ui/kit/speechPanel';
import { katexReady } from '../../src/ui/kit/texPanel';
import { mountApp } from './appHarness';
import { frames } from './glHelpers';

let app: App;
beforeEach(async () => {
  app = mountApp();
  await katexReady();
  await frames(2);
});
afterEach(() => app.dispose());

const textOf = (id: string) => document.getElementById(id)?.textContent ?? '';
const sleep = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** Count the writes (one observer callback per synchronous burst of changes) under `ids`. */
function countWrites(...ids: string[]): { readonly writes: number; readonly times: number[]; stop(): void } {
  let writes = 0;
  const times: number[] = [];
  const observer = new MutationObserver(() => {
    writes++;
    times.push(performance.now());
  });
  for (const id of ids) {
    const el = document.getElementById(id);
    if (!el) throw new Error(`no #${id}`);
    observer.observe(el, { subtree: true, childList: true, characterData: true });
  }
  return {
    get writes() {
      return writes;
    },
    times,
    stop: () => observer.disconnect(),
  };
}

describe('spoken equations', () => {
  it('are there before anything moves: the matrix row by row, A–D with the numbers', () => {
    expect(textOf('matrix-text')).toContain('Hermite matrix M, 4 by 4: row 1: 2, minus 2, 1, 1; row 2: minus 3, 3');
    const c = coefficients(sceneSegment(app.store.state.scene), HERMITE_MATRIX);
    expect(textOf('coef-text')).toContain(`row A: ${spokenNumber(c.x[0] ?? 0, 2)}, ${spokenNumber(c.y[0] ?? 0, 2)}`);
  });

  it('scrubbing t rewrites them at most every 500 ms and lands on the last value', async () => {
    const count = countWrites('matrix-text', 'coef-text');
    const start = performance.now();
    let t = 0.3;
    for (let i = 0; i < 40; i++) {
      t = 0.3 + i * 0.01;
      app.store.dispatch({ type: 'setU', u: t });
      await frames(1);
    }
    const elapsed = performance.now() - start;
    // the coefficients do not depend on t: only the matrix form is due; one write each burst
    expect(count.writes).toBeLessThanOrEqual(Math.floor(elapsed / SPEECH_THROTTLE_MS) + 1);
    // and never two writes closer than the throttle (timers may fire a little early)
    const gaps = count.times.slice(1).map((x, i) => x - (count.times[i] ?? 0));
    for (const gap of gaps) expect(gap).toBeGreaterThan(SPEECH_THROTTLE_MS * 0.9);
    await sleep(SPEECH_THROTTLE_MS + 100);
    await frames(1);
    count.stop();
    const row = [t * t * t, t * t, t].map((v) => spokenNumber(v, 3)).join(', ');
    expect(textOf('matrix-text')).toContain(`p of t equals the row ${row}, 1, times M times G`);
  });

  it('a keyboard nudge burst is written once, when it ends', async () => {
    const handle = document.querySelector<HTMLElement>('[data-entry="p0"]');
    handle?.focus();
    expect(document.activeElement).toBe(handle);
    // let a write still due from mounting (a restored session) land first
    await sleep(SPEECH_THROTTLE_MS + 100);
    await frames(2);
    const count = countWrites('matrix-text', 'coef-text');
    // A loaded machine can take longer than the burst's 700 ms between two presses; the burst then
    // ends there (and writes) by design: each such gap may account for one write, no more.
    let gaps = 0;
    let last = performance.now();
    for (let i = 0; i < 5; i++) {
      await userEvent.keyboard('{ArrowRight}');
      const now = performance.now();
      if (i > 0 && now - last > 600) gaps++;
      last = now;
      await frames(2);
    }
    if (performance.now() - last < 600) expect(app.store.state.active).toBe('k0');
    expect(count.writes, 'during the burst').toBeLessThanOrEqual(2 * gaps);
    const x = sceneSegment(app.store.state.scene).p0[0];
    expect(textOf('matrix-text')).not.toContain(`row 1, p zero: ${spokenNumber(x, 2)},`);
    // the burst ends 700 ms after the last press (handleControls.ts)
    await sleep(800);
    await frames(2);
    expect(app.store.state.active).toBe(null);
    expect(textOf('matrix-text')).toContain(`row 1, p zero: ${spokenNumber(x, 2)},`);
    expect(textOf('coef-text')).toContain(`D x equals x zero, equals ${spokenNumber(x, 2)}.`);
    expect(count.writes).toBeLessThanOrEqual(2 + 2 * gaps); // the two panels, once each (or together), per burst
    count.stop();
  });
});
