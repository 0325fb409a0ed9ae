/**
 * The shader exercise (docs/shader.md), DOM side: the student's body of basis(t, M) in a textarea with
 * line numbers, checked on a debounce after typing and by the Check button; the compiler's messages
 * on the student's lines beside the code; the verdict against the CPU; the student's curve dashed
 * over the reference on an overlay canvas; the text kept under its own storage key (./shaderTextKeeper.ts). Anything the
 * student types is bounded and validated first (src/model/shader/shaderExercise.ts) and every GPU step is
 * caught (src/render/gl/shaderExercise.ts): a hostile text never breaks the main view or hangs the page.
 */

import type { View } from '../../math/space';
import { checkCapture, exerciseTs } from '../../model/shader/shaderCheck';
import { assembleShader, mapCompileLog, parseTemplate, validateBody } from '../../model/shader/shaderExercise';
import { shaderUniforms } from '../../model/shader/shaderUniforms';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { createShaderExercise, EXERCISE_TEMPLATE_SOURCE, type ShaderExerciseGl } from '../../render/gl/shaderExercise';
import { createExerciseOverlay } from '../canvas/exerciseOverlay';
import { byId, patchText } from '../kit/dom';
import type { SafeStorage } from '../session/storage';
import { createShaderEditor } from './shaderEditor';
import { keepShaderText } from './shaderTextKeeper';

export { SHADER_EXERCISE_KEY } from './shaderTextKeeper';

/** Milliseconds after the last keystroke before the text is checked. */
const CHECK_DELAY_MS = 800;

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
  const drawBox = byId(doc, 'shader-ex-draw', HTMLInputElement);
  const verdictEl = byId(doc, 'shader-ex-verdict', HTMLElement);
  const errors = byId(doc, 'shader-ex-errors', HTMLElement);
  const needs = byId(doc, 'shader-ex-needs', HTMLElement);
  // The exercise lives in a disclosure: closed, it neither checks nor draws (Explore's canvas
  // shows no dashed curve until a student opens it).
  const disclosure = byId(doc, 'shader-exercise', HTMLDetailsElement);
  const overlay = createExerciseOverlay(byId(doc, 'shader-overlay', HTMLCanvasElement));
  const ts = exerciseTs();

  let runner: ShaderExerciseGl | null = null;
  let runnerGl: WebGL2RenderingContext | null = null;
  let checkTimer = 0;
  let weights: Float32Array | null = null;
  let checkedBasis: readonly number[] | null = null;
  let checkedGeometry: unknown = null;
  let verdict = '';
  let beforeReset: string | null = null;

  const kept = keepShaderText(doc, field, SHADER_EXERCISE_STARTER, hooks.storage, () => {
    beforeReset = null;
    undoReset.hidden = true;
    edited();
  });

  const { syncGutter, showProblems } = createShaderEditor(field, gutter, errors);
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

  const edited = () => {
    syncGutter();
    kept.edited();
    clearTimeout(checkTimer);
    checkTimer = window.setTimeout(check, CHECK_DELAY_MS);
  };
  field.addEventListener('input', () => {
    beforeReset = null;
    undoReset.hidden = true;
    edited();
  });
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
      kept.dispose();
      runner?.dispose();
      overlay.dispose();
    },
  };
}
