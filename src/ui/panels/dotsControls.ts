/**
 * The dots' controls in the Derivatives workspace — the toggle "Equal-t and equal-distance dots"
 * and N, dots per set — and "at constant speed" beside Play (docs/derivatives.md). They send
 * intents and show the state; the canvas draws the dots (the display list, dotsDisplay.ts). The
 * Play option shows while the Derivatives workspace does, or while it is on (so a link's
 * `play=arc` never changes Play out of sight); in a lesson step it shows the step's pace
 * (stepViews.ts), checked and disabled when the step plays at constant speed, else not at all.
 */
import { readTyped, showNumber } from '../../model/core/number';
import { dotsCountOk, dotsCountProblem } from '../../model/derivatives/dotsOptions';
import { playByShown } from '../../model/lessons/stepViews';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, patchAttr, setHidden } from '../kit/dom';
import type { Notice } from '../kit/notice';

/** The controls' live parts. */
export interface DotsControls {
  update(state: AppState): void;
}

/** The count typed in the field, or what is wrong with it. */
function readCount(text: string): { ok: true; value: number } | { ok: false; problem: string } {
  // any number at all (1e400 reads as Infinity): dotsCountProblem tells the counts' range
  const read = readTyped(text, Number.POSITIVE_INFINITY);
  if (!read.ok) return { ok: false, problem: read.errors.join('; ') };
  const problem = dotsCountProblem(read.value, showNumber(text.trim()));
  return problem === null ? { ok: true, value: read.value } : { ok: false, problem };
}

/**
 * Wire index.html's #dots-toggle, #dots-count and #play-arc to the store; `notice` explains a
 * refused count.
 */
export function createDotsControls(doc: Document, store: Store, notice: Notice): DotsControls {
  const toggle = byId(doc, 'dots-toggle', HTMLInputElement);
  const count = byId(doc, 'dots-count', HTMLInputElement);
  const playArc = byId(doc, 'play-arc', HTMLInputElement);
  const playLabel = playArc.closest('label') ?? playArc;
  const section = byId(doc, 'derivatives-panel', HTMLElement);
  toggle.addEventListener('change', () => store.dispatch({ type: 'setDots', on: toggle.checked }));
  // N is a text field with the spinbutton role, as the Geometry table's fields are text: a
  // number field drops what it does not know before the app sees it (a pasted "−5", U+2212,
  // became 5) and put 100 back to 64 without a word. Every whole number in range takes effect as
  // it is typed; anything else is refused with a message when the field is left, and the field
  // shows the count again. ↑ / ↓ step it by one, as a number field's arrows did.
  count.addEventListener('input', () => {
    const read = readCount(count.value);
    if (read.ok) store.dispatch({ type: 'setDots', count: read.value });
  });
  count.addEventListener('change', () => {
    const read = readCount(count.value);
    if (read.ok) store.dispatch({ type: 'setDots', count: read.value });
    else notice.show(`Dots per set: ${read.problem}. Nothing was changed.`, 'error');
    count.value = String(store.state.dots.count);
  });
  count.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    e.preventDefault();
    const n = store.state.dots.count + (e.key === 'ArrowUp' ? 1 : -1);
    if (!dotsCountOk(n)) return;
    store.dispatch({ type: 'setDots', count: n });
    // the field's value and its spoken value with the key (a screen reader reads them now, not a frame later)
    const now = String(store.state.dots.count);
    count.value = now;
    patchAttr(count, 'aria-valuenow', now);
  });
  playArc.addEventListener('change', () => store.dispatch({ type: 'setPlayBy', by: playArc.checked ? 'arc' : 't' }));
  return {
    update(state) {
      if (toggle.checked !== state.dots.on) toggle.checked = state.dots.on;
      // not while the field is being typed into (the user's text stays until it is left)
      if (doc.activeElement !== count && count.value !== String(state.dots.count))
        count.value = String(state.dots.count);
      patchAttr(count, 'aria-valuenow', String(state.dots.count));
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
