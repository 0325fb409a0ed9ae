/**
 * Page-wide keys. Presentation clickers send → ← PageDown PageUp (and some Space): they step the
 * lecture. Ctrl/Cmd+Z undoes, Ctrl+Shift+Z and Ctrl+Y redo. Keys typed into a field, a slider or
 * a handle belong to that control and are left alone.
 */
import { stepAfter } from '../model/lecture';
import type { Store } from '../model/store';

/** What the keys drive. */
export interface KeyTargets {
  undo(): void;
  redo(): void;
}

const ownsKeys = (el: EventTarget | null): boolean =>
  el instanceof HTMLElement &&
  (el.isContentEditable ||
    el instanceof HTMLInputElement ||
    el instanceof HTMLTextAreaElement ||
    el instanceof HTMLSelectElement ||
    el.getAttribute('role') === 'slider');

/** Listen on `doc`; returns a function that stops listening. */
export function attachKeyboard(doc: Document, store: Store, targets: KeyTargets): () => void {
  const onKey = (e: KeyboardEvent) => {
    if (e.defaultPrevented) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && !e.altKey) {
      const k = e.key.toLowerCase();
      if (ownsKeys(e.target)) return; // text fields keep their own undo
      if (k === 'z' && !e.shiftKey) {
        e.preventDefault();
        targets.undo();
      } else if ((k === 'z' && e.shiftKey) || k === 'y') {
        e.preventDefault();
        targets.redo();
      }
      return;
    }
    if (e.altKey) return;
    // Clickers send PageDown/PageUp: they step the lecture wherever focus is (a lecturer who just
    // touched the t slider or a handle must not lose the clicker), except inside lists and text areas.
    const page = e.key === 'PageDown' || e.key === 'PageUp';
    const inList = e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement;
    if (page && !inList) {
      e.preventDefault();
      store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, e.key === 'PageDown' ? 1 : -1) });
      return;
    }
    if (ownsKeys(e.target)) return;
    const onButton = e.target instanceof HTMLButtonElement || e.target instanceof HTMLAnchorElement;
    let direction: 1 | -1 | 0 = 0;
    if (e.key === 'ArrowRight') direction = 1;
    else if (e.key === 'ArrowLeft') direction = -1;
    else if (e.key === ' ' && !onButton) direction = e.shiftKey ? -1 : 1;
    if (direction === 0) return;
    e.preventDefault();
    store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, direction) });
  };
  doc.addEventListener('keydown', onKey);
  return () => doc.removeEventListener('keydown', onKey);
}
