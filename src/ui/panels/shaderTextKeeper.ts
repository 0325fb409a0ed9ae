/**
 * The shader exercise's text, kept (docs/shader.md, docs/links.md "Two tabs"): loaded from its own
 * storage key into the field, saved on a debounce after each edit and when the page closes, and
 * never lost to another tab — a text saved over, or one another tab saves over this tab's, goes on
 * the earlier texts, which "Restore earlier text" walks through.
 */

import { groupDigits } from '../../model/core/format';
import { EARLIER_LIMIT, earlierTexts, keepText, SHADER_EARLIER_KEY } from '../../model/io/savedWork';
import { byId, patchText } from '../kit/dom';
import { updateShared } from '../session/sharedUpdate';
import type { SafeStorage } from '../session/storage';

/** Where the student's text is kept (its own key, apart from the scene's autosave). */
export const SHADER_EXERCISE_KEY = 'hermite-lab/v1/shader-exercise';

/** Milliseconds after the last keystroke before the text is saved. */
const SAVE_DELAY_MS = 300;

/** The field's text, kept. */
export interface ShaderTextKeeper {
  /** The field changed: save it after the delay. */
  edited(): void;
  dispose(): void;
}

/**
 * Fill `field` with the saved text (else `starter`) and keep it from then on. `restored` runs after
 * "Restore earlier text" put an earlier text in the field (the panel treats it as an edit).
 */
export function keepShaderText(
  doc: Document,
  field: HTMLTextAreaElement,
  starter: string,
  storage: SafeStorage | null,
  restored: () => void,
): ShaderTextKeeper {
  const restoreButton = byId(doc, 'shader-ex-restore', HTMLButtonElement);
  const saved = byId(doc, 'shader-ex-saved', HTMLElement);
  let saveTimer = 0;

  const stored = storage?.read(SHADER_EXERCISE_KEY);
  // Longer than the field takes (its maxlength) is not text the panel wrote: loading it would
  // tie the page up highlighting it (300 000 lines: 16 s), so it is left where it is, unread.
  const oversize = typeof stored === 'string' && stored.length > field.maxLength && field.maxLength > 0;
  field.value = typeof stored === 'string' && !oversize ? stored : starter;
  // The text this tab last wrote (or found): any other text there is another tab's save, and
  // neither tab's text may become unreachable.
  let mine = stored ?? null;
  const earlier = () => earlierTexts(storage?.read(SHADER_EARLIER_KEY) ?? null);
  const showRestore = () => {
    restoreButton.hidden = earlier().length === 0;
  };
  /** Put `text` on the earlier texts; true when it is work (not the template, not blank). */
  const keep = (text: string): boolean => {
    if (!storage) return false;
    const kept = earlier();
    if (keepText(kept, text, starter) === kept) return kept.at(-1) === text; // on top already
    updateShared(storage, SHADER_EARLIER_KEY, (now) => {
      const kept = earlierTexts(now);
      const next = keepText(kept, text, starter);
      return next === kept ? now : JSON.stringify(next);
    });
    return true;
  };
  const say = (text: string) => {
    patchText(saved, text);
    saved.hidden = text === '';
  };
  showRestore();
  if (oversize) {
    say(
      `The shader text saved in this browser is ${groupDigits(stored.length)} characters, more than the ${groupDigits(field.maxLength)} this field holds, so it was not loaded; the starter is shown, and your first edit replaces it.`,
    );
  }

  const save = () => {
    clearTimeout(saveTimer);
    // Saved: the pagehide flush has nothing left to write (it used to write the field again on
    // every close, over whatever another tab had saved since).
    saveTimer = 0;
    if (!storage) return;
    const now = storage.read(SHADER_EXERCISE_KEY);
    const over = now !== null && now !== mine && now !== field.value && keep(now);
    mine = field.value;
    // Its own message below the field says when this text is not kept; the scene's autosave
    // (and the session bar's warning about it) is another matter.
    const refused = storage.writeOwn(SHADER_EXERCISE_KEY, field.value);
    if (over) showRestore();
    say(
      refused !== null
        ? `Not saved: ${refused}. Your text stays in the field; copy it before you close the page.`
        : over
          ? 'Saved over a text another tab had saved. That text is kept: “Restore earlier text” brings it back.'
          : '',
    );
  };

  // Another tab saved its text: this tab's stays in the field, and is kept in case this tab
  // never saves again (closed, or the other tab's text is what a reload shows).
  const onStorage = (e: StorageEvent) => {
    if (!storage) return;
    if (e.key === SHADER_EARLIER_KEY || e.key === null) showRestore();
    if (e.key !== SHADER_EXERCISE_KEY && e.key !== null) return;
    const now = storage.read(SHADER_EXERCISE_KEY);
    if (now === mine || now === field.value || !keep(field.value)) return;
    showRestore();
    say(
      'Another tab saved its text over this one. Yours stays here and is kept: “Restore earlier text” brings it back.',
    );
  };
  window.addEventListener('storage', onStorage);
  // The most recent earlier text comes back; the one in the field goes to the bottom, so pressing
  // again walks through them all and drops none.
  restoreButton.addEventListener('click', () => {
    if (!storage) return;
    const top = earlier().at(-1);
    if (top === undefined) return;
    const current = field.value;
    const work = current !== starter && current.trim() !== '';
    updateShared(storage, SHADER_EARLIER_KEY, (now) => {
      const rest = earlierTexts(now).filter((t) => t !== top && t !== current);
      const next = work ? [current, ...rest].slice(0, EARLIER_LIMIT) : rest;
      return next.length > 0 ? JSON.stringify(next) : null;
    });
    field.value = top;
    showRestore();
    say('');
    restored();
  });

  // A page closed within the save delay still keeps the last keystrokes.
  const flush = () => {
    if (saveTimer) save();
  };
  window.addEventListener('pagehide', flush);

  return {
    edited() {
      clearTimeout(saveTimer);
      saveTimer = window.setTimeout(save, SAVE_DELAY_MS);
    },
    dispose() {
      flush();
      window.removeEventListener('pagehide', flush);
      window.removeEventListener('storage', onStorage);
    },
  };
}
