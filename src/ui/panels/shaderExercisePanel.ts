/**
 * The shader exercise (docs/shader.md), DOM side: the student's body of basis(t, M) in a textarea with
 * line numbers, checked on a debounce after typing and by the Check button; the compiler's messages
 * on the student's lines beside the code; the verdict against the CPU; the student's curve dashed
 * over the reference on an overlay canvas; the text saved under its own storage key. Anything the
 * student types is bounded and validated first (src/model/shader/shaderExercise.ts) and every GPU step is
 * caught (src/render/gl/shaderExercise.ts): a hostile text never breaks the main view or hangs the page.
 */

import type { View } from '../../math/space';
import { groupDigits } from '../../model/core/format';
import { EARLIER_LIMIT, earlierTexts, keepText, SHADER_EARLIER_KEY } from '../../model/io/savedWork';
import { checkCapture, exerciseTs } from '../../model/shader/shaderCheck';
import { assembleShader, mapCompileLog, parseTemplate, validateBody } from '../../model/shader/shaderExercise';
import { shaderUniforms } from '../../model/shader/shaderUniforms';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { createShaderExercise, EXERCISE_TEMPLATE_SOURCE, type ShaderExerciseGl } from '../../render/gl/shaderExercise';
import { createExerciseOverlay } from '../canvas/exerciseOverlay';
import { byId, patchText } from '../kit/dom';
import { updateShared } from '../session/sharedUpdate';
import type { SafeStorage } from '../session/storage';
import { createShaderEditor } from './shaderEditor';

/** Where the student's text is kept (its own key, apart from the scene's autosave). */
export const SHADER_EXERCISE_KEY = 'hermite-lab/v1/shader-exercise';

/** Milliseconds after the last keystroke before the text is checked / saved. */
const CHECK_DELAY_MS = 800;
const SAVE_DELAY_MS = 300;
/** Earlier texts kept at most (as for the scenes). */
const EARLIER_TEXTS = EARLIER_LIMIT;

/** The exercise panel. */
export interface ShaderExercisePanel {
  update(state: AppState, view: View, shown: boolean): void;
  /** Check now (the Check button; tests). */
  check(): void;
  /** The verdict on screen ('' before the first check). */
  readonly verdict: string;
  dispose(): void;
}

/** What the panel needs from the app. */
export interface ShaderExerciseHooks {
  /** The app's WebGL2 context while the GPU view draws, else null (Canvas 2D, no WebGL2). */
  gl(): WebGL2RenderingContext | null;
  /** Where to save the text; null: not saved (embeds, tests). */
  readonly storage: SafeStorage | null;
  /** Ask for a frame (a check finished or the overlay's switch changed: the canvas overlay redraws in the frame). */
  invalidate(): void;
}

const TEMPLATE = parseTemplate(EXERCISE_TEMPLATE_SOURCE);
/** The exercise's starting body (the template's own, wrong on purpose). */
export const SHADER_EXERCISE_STARTER = TEMPLATE.starter;

/** Bind the exercise markup (index.html, #shader-exercise). */
export function createShaderExercisePanel(
  doc: Document,
  store: Store,
  hooks: ShaderExerciseHooks,
): ShaderExercisePanel {
  const field = byId(doc, 'shader-ex-body', HTMLTextAreaElement);
  const gutter = byId(doc, 'shader-ex-gutter', HTMLElement);
  const checkButton = byId(doc, 'shader-ex-check', HTMLButtonElement);
  const resetButton = byId(doc, 'shader-ex-reset', HTMLButtonElement);
  const undoReset = byId(doc, 'shader-ex-undo-reset', HTMLButtonElement);
  const restoreButton = byId(doc, 'shader-ex-restore', HTMLButtonElement);
  const drawBox = byId(doc, 'shader-ex-draw', HTMLInputElement);
  const verdictEl = byId(doc, 'shader-ex-verdict', HTMLElement);
  const errors = byId(doc, 'shader-ex-errors', HTMLElement);
  const saved = byId(doc, 'shader-ex-saved', HTMLElement);
  const needs = byId(doc, 'shader-ex-needs', HTMLElement);
  // The exercise lives in a disclosure: closed, it neither checks nor draws (Explore's canvas
  // shows no dashed curve until a student opens it).
  const disclosure = byId(doc, 'shader-exercise', HTMLDetailsElement);
  const overlay = createExerciseOverlay(byId(doc, 'shader-overlay', HTMLCanvasElement));
  const ts = exerciseTs();

  let runner: ShaderExerciseGl | null = null;
  let runnerGl: WebGL2RenderingContext | null = null;
  let checkTimer = 0;
  let saveTimer = 0;
  let weights: Float32Array | null = null;
  let checkedBasis: readonly number[] | null = null;
  let checkedGeometry: unknown = null;
  let verdict = '';
  let beforeReset: string | null = null;

  const stored = hooks.storage?.read(SHADER_EXERCISE_KEY);
  // Longer than the field takes (its maxlength) is not text the panel wrote: loading it would
  // tie the page up highlighting it (300 000 lines: 16 s), so it is left where it is, unread.
  const oversize = typeof stored === 'string' && stored.length > field.maxLength && field.maxLength > 0;
  field.value = typeof stored === 'string' && !oversize ? stored : SHADER_EXERCISE_STARTER;
  // The text this tab last wrote (or found): any other text there is another tab's save, and
  // neither tab's text may become unreachable (docs/links.md, "Two tabs").
  let mine = stored ?? null;
  const storage = hooks.storage;
  const earlier = () => earlierTexts(storage?.read(SHADER_EARLIER_KEY) ?? null);
  const showRestore = () => {
    restoreButton.hidden = earlier().length === 0;
  };
  /** Put `text` on the earlier texts; true when it is work (not the template, not blank). */
  const keep = (text: string): boolean => {
    if (!storage) return false;
    const kept = earlier();
    if (keepText(kept, text, SHADER_EXERCISE_STARTER) === kept) return kept.at(-1) === text; // on top already
    updateShared(storage, SHADER_EARLIER_KEY, (now) => {
      const kept = earlierTexts(now);
      const next = keepText(kept, text, SHADER_EXERCISE_STARTER);
      return next === kept ? now : JSON.stringify(next);
    });
    return true;
  };
  const say = (text: string) => {
    patchText(saved, text);
    saved.hidden = text === '';
  };
  showRestore();

  const { syncGutter, showProblems } = createShaderEditor(field, gutter, errors);
  if (oversize) {
    patchText(
      saved,
      `The shader text saved in this browser is ${groupDigits(stored.length)} characters, more than the ${groupDigits(field.maxLength)} this field holds, so it was not loaded; the starter is shown, and your first edit replaces it.`,
    );
    saved.hidden = false;
  }

  const setVerdict = (text: string, pass: boolean | null) => {
    verdict = text;
    patchText(verdictEl, text);
    if (pass === null) delete verdictEl.dataset.pass;
    else verdictEl.dataset.pass = String(pass);
  };

  const gpu = (): ShaderExerciseGl | null => {
    const gl = hooks.gl();
    if (gl !== runnerGl) {
      runner?.dispose();
      runner = gl ? createShaderExercise(gl) : null;
      runnerGl = gl;
    }
    return runner;
  };

  const check = () => {
    clearTimeout(checkTimer);
    try {
      const state = store.state;
      const u = shaderUniforms(state);
      const body = validateBody(field.value);
      if (!body.ok) {
        weights = null;
        showProblems(body.problems);
        setVerdict('Not checked: change the text as the messages beside the code say.', false);
        return;
      }
      const run = gpu();
      if (!run) {
        showProblems([]);
        setVerdict('Not checked: the shader exercise needs WebGL2, and the GPU view is off.', null);
        return;
      }
      const shader = assembleShader(TEMPLATE, body.body);
      const result = run.capture(shader.source, u.basis, u.geometry, ts);
      checkedBasis = u.basis;
      checkedGeometry = u.geometry;
      if (!result.ok) {
        weights = null;
        if (result.stage === 'gpu') {
          showProblems([]);
          setVerdict(`Not checked: ${result.log}. Try Check again in a moment.`, null);
          return;
        }
        const problems = mapCompileLog(result.log, shader);
        showProblems(problems.length > 0 ? problems : [{ line: null, message: result.log, severity: 'error' }]);
        setVerdict(
          result.stage === 'compile'
            ? 'Does not compile: see the messages beside the code.'
            : 'Does not link: see the messages beside the code.',
          false,
        );
        return;
      }
      showProblems([]);
      weights = result.weights;
      const v = checkCapture(result, ts, u.geometry, u.basis);
      setVerdict(v.message, v.pass);
    } catch (e) {
      // nothing a student types may break the app: say what happened and carry on
      weights = null;
      setVerdict(`Not checked: ${e instanceof Error ? e.message : String(e)}`, null);
    } finally {
      overlay.invalidate();
      hooks.invalidate();
    }
  };

  const save = () => {
    clearTimeout(saveTimer);
    // Saved: the pagehide flush has nothing left to write (it used to write the field again on
    // every close, over whatever another tab had saved since).
    saveTimer = 0;
    if (!hooks.storage) return;
    const now = hooks.storage.read(SHADER_EXERCISE_KEY);
    const over = now !== null && now !== mine && now !== field.value && keep(now);
    mine = field.value;
    // Its own message below the field says when this text is not kept; the scene's autosave
    // (and the session bar's warning about it) is another matter.
    const refused = hooks.storage.writeOwn(SHADER_EXERCISE_KEY, field.value);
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
    const work = current !== SHADER_EXERCISE_STARTER && current.trim() !== '';
    updateShared(storage, SHADER_EARLIER_KEY, (now) => {
      const rest = earlierTexts(now).filter((t) => t !== top && t !== current);
      const next = work ? [current, ...rest].slice(0, EARLIER_TEXTS) : rest;
      return next.length > 0 ? JSON.stringify(next) : null;
    });
    field.value = top;
    beforeReset = null;
    undoReset.hidden = true;
    showRestore();
    say('');
    edited();
  });

  const edited = () => {
    syncGutter();
    clearTimeout(saveTimer);
    saveTimer = window.setTimeout(save, SAVE_DELAY_MS);
    clearTimeout(checkTimer);
    checkTimer = window.setTimeout(check, CHECK_DELAY_MS);
  };
  field.addEventListener('input', () => {
    beforeReset = null;
    undoReset.hidden = true;
    edited();
  });
  // A page closed within the save delay still keeps the last keystrokes.
  const flush = () => {
    if (saveTimer) save();
  };
  window.addEventListener('pagehide', flush);
  checkButton.addEventListener('click', () => check());
  resetButton.addEventListener('click', () => {
    if (field.value === SHADER_EXERCISE_STARTER) return;
    beforeReset = field.value;
    field.value = SHADER_EXERCISE_STARTER;
    undoReset.hidden = false;
    edited();
  });
  undoReset.addEventListener('click', () => {
    if (beforeReset === null) return;
    field.value = beforeReset;
    beforeReset = null;
    undoReset.hidden = true;
    field.focus();
    edited();
  });
  drawBox.addEventListener('change', () => {
    overlay.invalidate();
    hooks.invalidate();
  });
  syncGutter();

  disclosure.addEventListener('toggle', () => {
    // opened for the first time: check what is there (a restored text), so the verdict and the curve show
    if (disclosure.open && verdict === '' && hooks.gl()) {
      clearTimeout(checkTimer);
      checkTimer = window.setTimeout(check, 0);
    }
    overlay.invalidate();
    hooks.invalidate();
  });

  let available: boolean | null = null;
  return {
    update(state, view, panelShown) {
      const shown = panelShown && disclosure.open;
      const gl = hooks.gl();
      if ((gl !== null) !== available) {
        available = gl !== null;
        needs.hidden = available;
        checkButton.disabled = !available;
        patchText(
          needs,
          available
            ? ''
            : 'The shader exercise needs WebGL2, and the GPU view is off (Canvas 2D): you can write your text, but it cannot be checked here.',
        );
      }
      const u = shaderUniforms(state);
      // A new basis changes the answer; a new G only the numbers in the message (re-checked once the drag ends).
      if (shown && available && checkedBasis !== null) {
        const newBasis = u.basis !== checkedBasis;
        if (newBasis || (u.geometry !== checkedGeometry && state.active === null)) {
          checkedBasis = u.basis;
          checkedGeometry = u.geometry;
          clearTimeout(checkTimer);
          checkTimer = window.setTimeout(check, newBasis ? 0 : 300);
        }
      }
      overlay.draw(shown && available && drawBox.checked ? weights : null, u.geometry, view, state.projector);
    },
    check,
    get verdict() {
      return verdict;
    },
    dispose() {
      clearTimeout(checkTimer);
      flush();
      window.removeEventListener('pagehide', flush);
      window.removeEventListener('storage', onStorage);
      runner?.dispose();
      overlay.dispose();
    },
  };
}
