/**
 * Page-wide keys, handled in the capture phase so the lecture's keys reach the lecture before any
 * control can act on them (a focused <select> would change the preset, a button would be pressed).
 *
 * Clicker keys (presentation remotes send these):
 *   PageDown / PageUp   next / previous step, whatever has focus;
 *   → / ←               next / previous, unless focus is in something that moves with arrows
 *                       (a handle, the t slider, a radio group, a text field, a tab bar, a menu);
 *   Space / Shift+Space next / previous, unless focus is in a text field, a checkbox or a radio
 *                       (they keep Space: it is their only keyboard toggle), on a menu button
 *                       (Space opens its menu, as the WAI-ARIA menu button pattern says) or on
 *                       a workspace tab (Space activates a tab in the tabs pattern: it must not
 *                       start the lecture from Explore's tab bar);
 *   . or b              blank the screen (again, Escape or any clicker key brings it back);
 *                       an open menu keeps Space, ".", b and every letter (its type-ahead).
 * Ctrl/Cmd+Z undoes, Ctrl+Shift+Z and Ctrl+Y redo — everywhere but in text fields, which keep
 * their own undo. Delete / Backspace delete the focused handle's knot, or else the selected knot
 * (never while typing); a refused delete (the last two knots) changes nothing and says why.
 */
import { stepAfter } from '../../model/lessons/lecture';
import { sceneEdit } from '../../model/state/sceneEdit';
import type { Store } from '../../model/state/store';
import { pageNotice } from '../kit/dom';
import type { Notice } from '../kit/notice';

/** What the keys drive. */
export interface KeyTargets {
  undo(): void;
  redo(): void;
}

const TEXT_TYPES = new Set(['text', 'number', 'search', 'email', 'url', 'tel', 'password']);

/** A field the user types into: it keeps Space, arrows, "." and its own undo. */
const isTextEntry = (el: EventTarget | null): boolean =>
  el instanceof HTMLElement &&
  (el.isContentEditable ||
    (el instanceof HTMLTextAreaElement && !el.readOnly) ||
    (el instanceof HTMLInputElement && TEXT_TYPES.has(el.type)));

const isToggle = (el: EventTarget | null): boolean =>
  el instanceof HTMLInputElement && (el.type === 'checkbox' || el.type === 'radio');

/** Inside an open menu (kit/menuButton.ts): it keeps its arrows, Space, Enter and type-ahead letters. */
const inMenu = (el: EventTarget | null): boolean => el instanceof Element && el.closest('[role="menu"]') !== null;

/** A menu button (kit/menuButton.ts), open or closed: Enter, Space and ↓ open its menu. */
const isMenuButton = (el: EventTarget | null): boolean =>
  el instanceof HTMLButtonElement && el.getAttribute('aria-haspopup') === 'menu';

/** A tab of a tab bar (workspaceTabs.ts): Space is its activation key. */
const isTab = (el: EventTarget | null): boolean => el instanceof HTMLElement && el.getAttribute('role') === 'tab';

/** Controls that move with the arrow keys (a tab bar's tabs move between tabs, as on a slider). */
const ownsArrows = (el: EventTarget | null): boolean =>
  isTextEntry(el) ||
  inMenu(el) ||
  (el instanceof HTMLInputElement && (el.type === 'range' || el.type === 'radio')) ||
  (el instanceof HTMLElement && (el.getAttribute('role') === 'slider' || el.getAttribute('role') === 'tab'));

/** What a key does in the lecture, given where focus is (pure; exported for tests). */
export function lectureKey(e: Pick<KeyboardEvent, 'key' | 'shiftKey' | 'target'>): 1 | -1 | 'blank' | null {
  switch (e.key) {
    case 'PageDown':
      return 1;
    case 'PageUp':
      return -1;
    case 'ArrowRight':
      return ownsArrows(e.target) ? null : 1;
    case 'ArrowLeft':
      return ownsArrows(e.target) ? null : -1;
    case ' ':
      return isTextEntry(e.target) ||
        isToggle(e.target) ||
        inMenu(e.target) ||
        isMenuButton(e.target) ||
        isTab(e.target)
        ? null
        : e.shiftKey
          ? -1
          : 1;
    case '.':
    case 'b':
    case 'B':
      return isTextEntry(e.target) || inMenu(e.target) ? null : 'blank';
    default:
      return null;
  }
}

/** The knot Delete acts on: the focused handle's (its `data-knot`), else the selected one. */
export function knotToDelete(target: EventTarget | null, selected: number): number {
  const el = target instanceof Element ? target.closest('[data-knot]') : null;
  const k = Number(el?.getAttribute('data-knot') ?? Number.NaN);
  return Number.isInteger(k) && k >= 0 ? k : selected;
}

/**
 * Listen on `doc`; `blank` is the full-screen cover for "." / b; `notice` says why an edit was
 * refused (default: the page's #notice). Returns a function that stops.
 */
export function attachKeyboard(
  doc: Document,
  store: Store,
  targets: KeyTargets,
  blank?: HTMLElement,
  notice?: Notice,
): () => void {
  // Space activates a focused button on keyup; the keyup of a Space the lecture took is swallowed.
  let swallowSpaceUp = false;
  const setBlank = (on: boolean) => {
    if (blank) blank.hidden = !on;
  };
  const isBlank = () => blank !== undefined && !blank.hidden;

  const onKey = (e: KeyboardEvent) => {
    if (e.defaultPrevented || e.isComposing) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && !e.altKey) {
      if (isTextEntry(e.target)) return; // text fields keep their own undo
      const k = e.key.toLowerCase();
      if (k === 'z' && !e.shiftKey) targets.undo();
      else if ((k === 'z' && e.shiftKey) || k === 'y') targets.redo();
      else return;
      e.preventDefault();
      return;
    }
    if (e.altKey) return;
    if ((e.key === 'Delete' || e.key === 'Backspace') && !isTextEntry(e.target) && !isBlank()) {
      e.preventDefault();
      const edit = { type: 'deleteKnot', knot: knotToDelete(e.target, store.state.selectedKnot) } as const;
      // The pure edit first: a refusal (two knots left) keeps the scene and shows its sentence.
      const r = sceneEdit(store.state.scene, edit);
      if (r.ok) store.dispatch({ type: 'spline', edit });
      else (notice ?? pageNotice(doc))?.show(r.errors.join(' '), 'error');
      return;
    }
    if (isBlank() && e.key === 'Escape') {
      e.preventDefault();
      setBlank(false);
      return;
    }
    const action = lectureKey(e);
    if (action === null) return;
    e.preventDefault();
    e.stopPropagation(); // before the focused control sees it
    if (e.key === ' ') swallowSpaceUp = true;
    if (action === 'blank') {
      setBlank(!isBlank());
      return;
    }
    // The first clicker press on a blank screen only brings the slide back.
    if (isBlank()) {
      setBlank(false);
      return;
    }
    store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, action) });
  };
  const onKeyUp = (e: KeyboardEvent) => {
    if (e.key === ' ' && swallowSpaceUp) {
      swallowSpaceUp = false;
      e.preventDefault();
      e.stopPropagation();
    }
  };
  const onBlankClick = () => setBlank(false);
  doc.addEventListener('keydown', onKey, true);
  doc.addEventListener('keyup', onKeyUp, true);
  blank?.addEventListener('click', onBlankClick);
  return () => {
    doc.removeEventListener('keydown', onKey, true);
    doc.removeEventListener('keyup', onKeyUp, true);
    blank?.removeEventListener('click', onBlankClick);
  };
}
