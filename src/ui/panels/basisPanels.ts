/**
 * The matrix-form, coefficient and four-forms panels in the active basis and convention
 * (docs/bases.md). The lecture's Hermite panels are built once and kept; another basis's are
 * typeset when the basis or the convention changes (never per drag frame: their numbers are
 * patched slots) and replace the previous other-basis panels, whose slot ids they reuse. The
 * spoken twins follow the same keys.
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import type { BasisChoice } from '../../model/bases/basisChoice';
import { FORM_IDS } from '../../model/bases/basisForms';
import { basisCoefficientsSpeech, basisMatrixFormSpeech, formsSpeech } from '../../model/bases/basisPanelSpeech';
import {
  basisCoefficientsTex,
  basisMatrixFormTex,
  FORM_TITLES,
  formsGridTex,
  formsTex,
  panelKey,
} from '../../model/bases/basisPanelTex';
import type { Convention } from '../../model/bases/basisTex';
import { coefficientsSpeech, matrixFormSpeech } from '../../model/lessons/lectureSpeech';
import { coefficientsTex, type LectureTex, matrixFormTex } from '../../model/lessons/lectureTex';
import type { Speech } from '../../model/lessons/speechWords';
import type { AppState } from '../../model/state/intents';
import { h, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createSpeechPanel, type SpeechPanel } from '../kit/speechPanel';
import { createTexPanel, type TexPanel } from '../kit/texPanel';

/** A typeset panel and its spoken twin. */
interface Pair {
  readonly tex: TexPanel;
  readonly speech: SpeechPanel;
}

/** A typeset panel that is not there (the compact forms share one block). */
const NO_TEX: TexPanel = {
  element: document.createElement('div'),
  update() {},
  fit() {},
  dispose() {},
};

/**
 * Which of the three panels show (their section is in the workspace on screen) and which are also
 * scrolled into view: a panel not shown does no work; one scrolled away keeps only its spoken
 * twin current (a screen reader reads it wherever the column is scrolled). Each catches up when it
 * shows, since its memo still holds what it last drew.
 */
export interface BasisPanelsShown {
  matrix: boolean;
  matrixInView: boolean;
  coef: boolean;
  coefInView: boolean;
  forms: boolean;
  formsInView: boolean;
}

/** Panels that follow the basis. */
export interface BasisPanels {
  /**
   * Show the panels of the state's basis in `convention` (typesetting them if new) and patch the
   * numbers of those `on` shows; `matrixShown`: the scene is a Hermite-form one (not linear).
   */
  update(state: AppState, convention: Convention, matrixShown: boolean, on: BasisPanelsShown): void;
  /**
   * Typeset `basis`'s panels in `convention` now, out of the page, for an `update` to put in
   * place later: the basis the clicker's next step shows (lecturePanel.ts, "typeset ahead"), so
   * that step's key press does not wait for KaTeX (docs/performance.md, "The clicker"). Kept
   * until used or another basis is prepared.
   */
  prepare(basis: BasisChoice, convention: Convention): void;
}

/** Build on the matrix panel's and coefficient panel's hosts, and the forms panel's. */
export function createBasisPanels(
  hosts: {
    matrixTex: HTMLElement;
    matrixText: HTMLElement;
    coefTex: HTMLElement;
    coefText: HTMLElement;
    formsTex: HTMLElement;
    formsText: HTMLElement;
  },
  invalidate: () => void,
  lecture: { matrix: Pair; coef: Pair },
): BasisPanels {
  const doc = hosts.matrixTex.ownerDocument;
  const pair = (texHost: HTMLElement, textHost: HTMLElement, made: () => [Pair['tex'], Pair['speech']]) => {
    const [tex, speech] = made();
    texHost.append(tex.element);
    textHost.append(speech.element);
    return { tex, speech };
  };
  const box = () => doc.createElement('div');
  let key = 'hermite|lecture';
  let matrix: Pair | null = null;
  let coef: Pair | null = null;
  let formsKey = '';
  let forms: Pair[] = [];
  const written = createMemo<[AppState['scene']['basis'], Convention]>();
  const compactness = createMemo<[boolean]>();
  const drop = (p: Pair | null) => {
    p?.tex.dispose();
    p?.speech.element.remove();
  };
  const matrixPair = (basis: BasisChoice, convention: Convention): Pair => ({
    tex: createTexPanel(box(), basisMatrixFormTex(basis, convention)),
    speech: createSpeechPanel(box(), basisMatrixFormSpeech(basis, convention), invalidate),
  });
  const coefPair = (basis: BasisChoice, convention: Convention): Pair => ({
    tex: createTexPanel(box(), basisCoefficientsTex(basis, convention)),
    speech: createSpeechPanel(box(), basisCoefficientsSpeech(basis, convention), invalidate),
  });
  const place = (texHost: HTMLElement, textHost: HTMLElement, p: Pair): Pair =>
    pair(texHost, textHost, () => [p.tex, p.speech]);
  // What `prepare` typeset ahead: the matrix and coefficient panels (for `key`), and a step's
  // compact forms grid (for the forms' key), each taken by the first update that wants it.
  let ahead: { key: string; matrix: Pair; coef: Pair } | null = null;
  let aheadGrid: { key: string; grid: TexPanel } | null = null;

  return {
    update(state, convention, matrixShown, on) {
      const basis = state.scene.basis;
      const changed = written.changed(basis, convention);
      const k = changed ? panelKey(basis, convention) : key;
      const lectureForm = basis.id === 'hermite' && convention === 'lecture';
      if (k !== key) {
        key = k;
        drop(matrix);
        drop(coef);
        matrix = null;
        coef = null;
        if (!lectureForm) {
          const made = ahead?.key === k ? ahead : null;
          ahead = null;
          matrix = place(hosts.matrixTex, hosts.matrixText, made?.matrix ?? matrixPair(basis, convention));
          coef = place(hosts.coefTex, hosts.coefText, made?.coef ?? coefPair(basis, convention));
        }
      }
      const m = matrix ?? lecture.matrix;
      const c = coef ?? lecture.coef;
      const lectureHidden = !matrixShown || m !== lecture.matrix;
      setHidden(lecture.matrix.tex.element, lectureHidden);
      setHidden(lecture.matrix.speech.element, lectureHidden);
      setHidden(lecture.coef.tex.element, c !== lecture.coef);
      setHidden(lecture.coef.speech.element, c !== lecture.coef);
      if (matrix) {
        setHidden(matrix.tex.element, !matrixShown);
        setHidden(matrix.speech.element, !matrixShown);
      }
      if (matrixShown) {
        if (on.matrix) {
          if (on.matrixInView) m.tex.update(state);
          m.speech.update(state);
        }
        if (on.coef) {
          if (on.coefInView) c.tex.update(state);
          c.speech.update(state);
        }
      }
      // The four forms: the conversions depend on the basis only, not on how M is written.
      // In a lecture step the step's own maths typesets the conversion it teaches: the forms show their rows only.
      const compact = state.step > 0;
      const compactChanged = compactness.changed(compact);
      const fk = changed || compactChanged ? `${panelKey(basis, 'lecture')}|${compact}` : formsKey;
      if (fk !== formsKey) {
        formsKey = fk;
        for (const f of forms) drop(f);
        hosts.formsTex.replaceChildren();
        const texs = formsTex(basis);
        const speeches = formsSpeech(basis);
        if (compact) {
          // one typeset block of the four rows' tables; the spoken forms as in Explore
          const made = aheadGrid?.key === fk ? aheadGrid.grid : null;
          aheadGrid = null;
          const grid = made ?? createTexPanel(box(), formsGridTex(basis));
          hosts.formsTex.append(grid.element);
          forms = speeches.map((speech, i) => {
            const spoken = createSpeechPanel(box(), speech, invalidate);
            hosts.formsText.append(spoken.element);
            return { tex: i === 0 ? grid : NO_TEX, speech: spoken };
          });
        } else
          forms = FORM_IDS.map((id, i) => {
            hosts.formsTex.append(h('h3', { class: 'forms__title' }, FORM_TITLES[id]));
            const tex = texs[i];
            const speech = speeches[i];
            return pair(hosts.formsTex, hosts.formsText, () => [
              createTexPanel(box(), tex ?? { tex: '', slots: [] }),
              createSpeechPanel(box(), speech ?? { lines: [] }, invalidate),
            ]);
          });
      }
      // (the spoken text is always current: a screen reader reads it wherever the column is scrolled)
      if (matrixShown && on.forms)
        for (const f of forms) {
          if (on.formsInView) f.tex.update(state);
          f.speech.update(state);
        }
    },
    prepare(basis, convention) {
      const k = panelKey(basis, convention);
      if ((basis.id === 'hermite' && convention === 'lecture') || k === key || ahead?.key === k) return;
      if (ahead) {
        drop(ahead.matrix);
        drop(ahead.coef);
      }
      ahead = { key: k, matrix: matrixPair(basis, convention), coef: coefPair(basis, convention) };
      // a lesson step's forms are the compact grid (update: compact when state.step > 0)
      const fk = `${panelKey(basis, 'lecture')}|true`;
      if (fk === formsKey || aheadGrid?.key === fk) return;
      aheadGrid?.grid.dispose();
      aheadGrid = { key: fk, grid: createTexPanel(box(), formsGridTex(basis)) };
    },
  };
}

/** A typeset panel in `texHost` and its spoken twin in `textHost`, each in a box of its own. */
function pairIn(
  texHost: HTMLElement,
  textHost: HTMLElement,
  tex: LectureTex,
  speech: Speech,
  invalidate: () => void,
): Pair {
  const doc = texHost.ownerDocument;
  const panel = createTexPanel(doc.createElement('div'), tex);
  texHost.append(panel.element);
  return { tex: panel, speech: createSpeechPanel(textHost.appendChild(doc.createElement('div')), speech, invalidate) };
}

/** The lecture's own matrix and coefficient panels (built once; unchanged from before the bases). */
export function lecturePairs(
  hosts: { matrixTex: HTMLElement; matrixText: HTMLElement; coefTex: HTMLElement; coefText: HTMLElement },
  invalidate: () => void,
): { matrix: Pair; coef: Pair } {
  return {
    matrix: pairIn(
      hosts.matrixTex,
      hosts.matrixText,
      matrixFormTex(HERMITE_MATRIX),
      matrixFormSpeech(HERMITE_MATRIX),
      invalidate,
    ),
    coef: pairIn(
      hosts.coefTex,
      hosts.coefText,
      coefficientsTex(HERMITE_MATRIX),
      coefficientsSpeech(HERMITE_MATRIX),
      invalidate,
    ),
  };
}
