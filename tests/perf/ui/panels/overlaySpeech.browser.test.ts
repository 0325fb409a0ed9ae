/**
 * The overlays' spoken twins (ui/panels/overlaySpeech.ts) build their sentences only when
 * something they say changed: a scrub of t with only the comb on (whose sentence does not depend
 * on t) builds nothing, past the throttle as well; the circle's parameter, a toggle or a new
 * curve builds them once. Counts of calls, no timings (the waits only get past the throttle).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { withDots } from '../../../../src/model/derivatives/dotsOptions';
import { NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { SPEECH_THROTTLE_MS } from '../../../../src/ui/kit/speechPanel';
import { createOverlaySpeech } from '../../../../src/ui/panels/overlaySpeech';

afterEach(() => {
  document.body.replaceChildren();
});

/** The panel's two hosts of the twins (index.html's ids). */
function panelDom(): void {
  const fieldset = document.createElement('fieldset');
  fieldset.id = 'deriv-overlays';
  const div = document.createElement('div');
  const toggle = document.createElement('input');
  toggle.type = 'checkbox';
  toggle.id = 'dots-toggle';
  div.append(toggle);
  document.body.append(fieldset, div);
}

const pastThrottle = () => new Promise((r) => setTimeout(r, SPEECH_THROTTLE_MS + 100));

describe('the overlays’ spoken twins', () => {
  it('are not built again when nothing they say changed, and are when it did', async () => {
    panelDom();
    let built = 0;
    const speech = createOverlaySpeech(document, () => {}, {
      overlays: () => `overlays ${++built}`,
      dots: () => 'dots',
    });
    const base = initialState(defaultScene());
    let state: AppState = { ...base, overlays: withOverlays(NO_OVERLAYS, { comb: true }) };
    speech.update(state);
    expect(built).toBe(1);
    // t moves (a scrub, then past the throttle): the comb's sentence is the same.
    for (const u of [0.3, 0.6, 0.9]) {
      state = { ...state, scene: { ...state.scene, u } };
      speech.update(state);
      await pastThrottle();
      speech.update(state);
    }
    expect(built).toBe(1);
    expect(document.getElementById('deriv-overlays-text')?.textContent).toBe('overlays 1');
    // The circle's sentence says t: each new t (past the throttle) builds them once.
    state = { ...state, overlays: withOverlays(state.overlays, { osc: true }) };
    speech.update(state);
    expect(built).toBe(2);
    state = { ...state, scene: { ...state.scene, u: 0.4 } };
    await pastThrottle();
    speech.update(state);
    expect(built).toBe(3);
    speech.update(state);
    expect(built).toBe(3);
    // The dots' count is said: a new N builds them once.
    state = { ...state, dots: withDots(state.dots, true, 12) };
    speech.update(state);
    expect(built).toBe(4);
  });
});
