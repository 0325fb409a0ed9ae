/**
 * The dots' controls in the Derivatives workspace — the toggle "Equal-t and equal-distance dots"
 * and N, dots per set — and "at constant speed" beside Play (docs/derivatives.md). They send
 * intents and show the state; the canvas draws the dots (the display list, dotsDisplay.ts). The
 * Play option shows while the Derivatives workspace does, or while it is on (so a link's
 * `play=arc` never changes Play out of sight); in a lesson step it shows the step's pace
 * (stepViews.ts), checked and disabled when the step plays at constant speed, else not at all.
 */
import { DOTS_MAX, DOTS_MIN, dotsCountOk } from '../../model/derivatives/dotsOptions';
import { playByShown } from '../../model/lessons/stepViews';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, setHidden } from '../kit/dom';

/** The controls' live parts. */
export interface DotsControls {
  update(state: AppState): void;
}

/** Wire index.html's #dots-toggle, #dots-count and #play-arc to the store. */
export function createDotsControls(doc: Document, store: Store): DotsControls {
  const toggle = byId(doc, 'dots-toggle', HTMLInputElement);
  const count = byId(doc, 'dots-count', HTMLInputElement);
  const playArc = byId(doc, 'play-arc', HTMLInputElement);
  const playLabel = playArc.closest('label') ?? playArc;
  const section = byId(doc, 'derivatives-panel', HTMLElement);
  toggle.addEventListener('change', () => store.dispatch({ type: 'setDots', on: toggle.checked }));
  // Every whole number in range takes effect as it is typed or stepped; anything else waits for
  // the field to be left, then comes back into range (or to the count shown).
  count.addEventListener('input', () => {
    const n = count.valueAsNumber;
    if (dotsCountOk(n)) store.dispatch({ type: 'setDots', count: n });
  });
  count.addEventListener('change', () => {
    const n = count.valueAsNumber;
    const fixed = Number.isFinite(n) ? Math.min(DOTS_MAX, Math.max(DOTS_MIN, Math.round(n))) : store.state.dots.count;
    store.dispatch({ type: 'setDots', count: fixed });
    count.value = String(store.state.dots.count);
  });
  playArc.addEventListener('change', () => store.dispatch({ type: 'setPlayBy', by: playArc.checked ? 'arc' : 't' }));
  return {
    update(state) {
      if (toggle.checked !== state.dots.on) toggle.checked = state.dots.on;
      // not while the field is being typed into (the user's text stays until it is left)
      if (doc.activeElement !== count && count.valueAsNumber !== state.dots.count)
        count.value = String(state.dots.count);
      // a lesson step's pace is its record's (stepViews.ts): shown, not changed, there
      const arc = playByShown(state) === 'arc';
      if (playArc.checked !== arc) playArc.checked = arc;
      const inStep = state.step > 0;
      if (playArc.disabled !== inStep) playArc.disabled = inStep;
      // in a step only when it plays at constant speed (the step's own option, not the user's)
      setHidden(playLabel, (inStep || section.hidden) && !arc);
    },
  };
}
