/**
 * The Bases workspace's de Casteljau panel: the construction's toggle, the two halves' toggle
 * (with the sentence naming their points), Split at t (button and key S), and the list "de
 * Casteljau construction" (one item per level, casteljauText.ts). Its canvas labels are
 * canvasLabels.ts's (casteljauLabels.ts).
 *
 * The list is text for reading, not a live region: like the spoken panels (speechPanel.ts) it is
 * rewritten when a drag ends, when it is first shown, and otherwise at most every
 * SPEECH_THROTTLE_MS while t is scrubbed or played, with a trailing write so the last value lands.
 */
import { CASTELJAU_HALVES_TEXT, casteljauItems } from '../../model/bases/casteljauText';
import { casteljauHalvesShown, casteljauShown } from '../../model/display/casteljauMarks';
import { stepAt, stepNumber } from '../../model/lessons/lecture';
import { splitAtT } from '../../model/state/casteljauSplit';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import type { Notice } from '../kit/notice';
import { SPEECH_THROTTLE_MS } from '../kit/speechPanel';

/** The panel. */
export interface CasteljauPanel {
  /** Bring the panel up to `state`; true when that took any work (false: nothing it shows changed). */
  update(state: AppState): boolean;
}

/** Build the panel on index.html's #casteljau-panel and the canvas label layer. */
export function createCasteljauPanel(
  doc: Document,
  store: Store,
  invalidate: () => void,
  notice: Notice,
): CasteljauPanel {
  const on = byId(doc, 'casteljau-on', HTMLInputElement);
  const halves = byId(doc, 'casteljau-halves', HTMLInputElement);
  const halvesField = byId(doc, 'casteljau-halves-field', HTMLElement);
  const halvesNote = byId(doc, 'casteljau-halves-note', HTMLElement);
  const list = byId(doc, 'casteljau-list', HTMLOListElement);
  patchText(halvesNote, CASTELJAU_HALVES_TEXT);
  on.addEventListener('change', () => store.dispatch({ type: 'casteljau', on: on.checked }));
  halves.addEventListener('change', () => store.dispatch({ type: 'casteljauHalves', on: halves.checked }));
  // Split at t: the pure check first, so a refusal changes nothing and says why (casteljauSplit.ts).
  const split = () => {
    const before = store.state;
    const r = splitAtT(before);
    if (!r.ok) {
      notice.show(r.errors.join(' '), 'error');
      return;
    }
    store.dispatch({ type: 'spline', edit: r.value });
    // The split was asked for here: Explore stays in this workspace (a third knot would open Spline).
    if (before.step === 0 && before.workspace === 'bases') store.dispatch({ type: 'setWorkspace', workspace: 'bases' });
    notice.show(
      'Split at t: the two halves are two segments now, meeting at p(t) and drawing the same curve. Undo joins them again.',
    );
  };
  const splitButton = byId(doc, 'casteljau-split', HTMLButtonElement);
  const section = byId(doc, 'casteljau-panel', HTMLElement);
  splitButton.addEventListener('click', split);
  doc.addEventListener('keydown', (e) => {
    // Only where its button is: Explore, the construction drawn, its panel shown. S then means
    // the split on screen; in a lecture step (a spline lesson's manual curve) it would edit the
    // lesson's curve with no control in sight.
    const s = store.state;
    if (s.step === 0 && casteljauShown(s) && !section.hidden && !splitButton.disabled && splitKey(e)) {
      e.preventDefault();
      split();
    }
  });
  // Level 1 is the lecture's step 1 three times: one click goes there (the clicker comes back).
  const step1 = byId(doc, 'casteljau-step1', HTMLElement);
  byId(doc, 'casteljau-step1-go', HTMLButtonElement).addEventListener('click', () =>
    store.dispatch({ type: 'setStep', step: stepNumber('linear') ?? 1 }),
  );
  const items = [0, 1, 2, 3].map(() => list.appendChild(doc.createElement('li')));

  const toggles = createMemo<[boolean, boolean, boolean, boolean]>();
  const written = createMemo<[AppState['scene']]>();
  let lastWrite = Number.NEGATIVE_INFINITY;
  let due = false;
  // What the panel last looked at; `stale` when a throttled write fell due (same state, new frame).
  const inputs = createMemo<[number, boolean, boolean, AppState['scene'], AppState['active']]>();
  let stale = false;
  const wake = () => {
    due = false;
    stale = true;
    invalidate();
  };
  const write = (state: AppState) => {
    written.remember(state.scene);
    lastWrite = performance.now();
    casteljauItems(state.scene).forEach((text, i) => {
      const li = items[i];
      if (li) patchText(li, text);
    });
  };

  return {
    update(state) {
      const changed = inputs.changed(state.step, state.casteljau, state.casteljauHalves, state.scene, state.active);
      if (!changed && !stale) return false;
      stale = false;
      const shown = casteljauShown(state);
      const halvesOn = casteljauHalvesShown(state);
      // A step that draws the construction owns it: its toggles show what the step shows.
      const fixed = stepAt(state.step).casteljau !== undefined;
      if (toggles.changed(shown, halvesOn, fixed, state.casteljau)) {
        on.checked = shown;
        on.disabled = fixed;
        halves.checked = halvesOn;
        halves.disabled = fixed || !shown;
        setHidden(halvesField, false);
        setHidden(halvesNote, !halvesOn);
        setHidden(list, !shown);
        setHidden(step1, !shown);
        if (!shown) written.forget();
      }
      if (!shown || !written.differs(state.scene)) return true;
      if (state.active !== null) return true; // mid-drag: the release writes
      const wait = lastWrite + SPEECH_THROTTLE_MS - performance.now();
      if (wait <= 0 || written.last(0) === undefined) write(state);
      else if (!due) {
        due = true; // the last value of a scrub still lands
        setTimeout(wake, wait);
      }
      return true;
    },
  };
}

const TEXT_TYPES = new Set(['text', 'number', 'search', 'email', 'url', 'tel', 'password']);

/** Is `e` the Split at t key: S, with no modifier, outside text fields and menus (their type-ahead)? */
export function splitKey(
  e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey' | 'target' | 'defaultPrevented'>,
): boolean {
  if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || (e.key !== 's' && e.key !== 'S')) return false;
  const el = e.target;
  if (!(el instanceof HTMLElement)) return true;
  const typing =
    el.isContentEditable ||
    el instanceof HTMLTextAreaElement ||
    el instanceof HTMLSelectElement ||
    (el instanceof HTMLInputElement && TEXT_TYPES.has(el.type));
  return !typing && el.closest('[role="menu"]') === null;
}
