/**
 * The basis panel (docs/bases.md): choose the basis the segment is shown and drawn in
 * (Hermite first, Bézier, B-spline, Catmull-Rom, cardinal with an exact s, monomial, a typed
 * matrix), whether switching keeps the curve or the numbers, how the product is written (a
 * display preference, kept in localStorage, never in the link), and what the active matrix says
 * about its curve (basisSummary.ts).
 *
 * A refused switch (a spline of many knots, a row past the limits, a bad s) keeps the scene and
 * shows the pure function's sentence in the panel. During the lecture's steps (which teach
 * Hermite) the panel is hidden with the other unfocused panels; if a step focuses it without
 * choosing a basis of its own, the controls are disabled with a note saying why.
 */

import {
  type BasisChoice,
  CHOICE_IDS,
  type ChoiceId,
  cardinalChoice,
  customChoice,
  REGISTERED_CHOICES,
  readExact,
  S_RANGE,
} from '../../model/bases/basisChoice';
import { basisSummary } from '../../model/bases/basisSummary';
import { CONVENTION_NOTE, CONVENTIONS, type Convention } from '../../model/bases/basisTex';
import { typedLiteral } from '../../model/core/number';
import type { Parsed } from '../../model/core/parsed';
import { basisSwitchRefusal } from '../../model/exercises/basesExercises';
import { stepAt } from '../../model/lessons/lecture';
import type { AppState } from '../../model/state/intents';
import { type BasisKeep, withBasis } from '../../model/state/sceneBasis';
import type { Store } from '../../model/state/store';
import { byId, h, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** The menu's names (the registry's, shortened where the menu needs a hint). */
const MENU_NAMES: Readonly<Record<ChoiceId, string>> = {
  hermite: 'Hermite (the lecture)',
  bezier: 'Bézier (Bernstein)',
  bspline: 'B-spline (uniform cubic)',
  'catmull-rom': 'Catmull-Rom',
  cardinal: 'Cardinal (parameter s)',
  monomial: 'Monomial (power basis)',
  custom: 'Custom (type M)',
};

const CONVENTION_NAMES: Readonly<Record<Convention, string>> = {
  lecture: 'Lecture: [t³ t² t 1] · M · G',
  reversed: 'Reversed powers: [1 t t² t³] · M′ · G',
  column: 'Column form: Gᵀ · Mᵀ · [t³ t² t 1]ᵀ',
};

/** Why the controls are off in a lecture step that shows the panel without a basis of its own. */
export const LECTURE_BASIS_NOTE = 'This step teaches the Hermite basis; choose another basis in Explore.';

const CONVENTION_KEY = 'hermiteLab.convention';

/** The basis panel: its convention is read by the matrix panels. */
export interface BasisPanel {
  update(state: AppState): void;
  readonly convention: Convention;
  /** The grid (or anything else) asks for a refusal sentence to be shown here. */
  showError(text: string): void;
}

function readConvention(): Convention {
  try {
    const v = window.localStorage.getItem(CONVENTION_KEY);
    return CONVENTIONS.find((c) => c === v) ?? 'lecture';
  } catch {
    return 'lecture';
  }
}

/** Bind index.html's #basis-panel; `changed` asks for a frame when only the convention changed. */
export function createBasisPanel(doc: Document, store: Store, changed: () => void): BasisPanel {
  const select = byId(doc, 'basis-select', HTMLSelectElement);
  const sField = byId(doc, 'basis-s-field', HTMLElement);
  const sInput = byId(doc, 'basis-s', HTMLInputElement);
  const keepSet = byId(doc, 'basis-keep', HTMLFieldSetElement);
  const conventionSelect = byId(doc, 'basis-convention', HTMLSelectElement);
  const conventionNote = byId(doc, 'basis-convention-note', HTMLElement);
  const note = byId(doc, 'basis-note', HTMLElement);
  const error = byId(doc, 'basis-error', HTMLElement);
  const props = byId(doc, 'basis-props', HTMLUListElement);
  for (const id of CHOICE_IDS) select.append(h('option', { value: id }, MENU_NAMES[id]));
  for (const c of CONVENTIONS) conventionSelect.append(h('option', { value: c }, CONVENTION_NAMES[c]));
  let convention = readConvention();
  conventionSelect.value = convention;
  patchText(conventionNote, CONVENTION_NOTE[convention]);

  const keep = (): BasisKeep =>
    keepSet.querySelector<HTMLInputElement>('input[value="numbers"]')?.checked ? 'numbers' : 'curve';
  const showError = (text: string) => patchText(error, text);

  /** The choice the menu names now, or the sentence saying why there is none. */
  const chosen = (id: ChoiceId): { ok: true; value: BasisChoice } | { ok: false; errors: string[] } => {
    if (id === 'cardinal') {
      const s = readExact(typedLiteral(sInput.value), S_RANGE);
      return s.ok ? cardinalChoice(s.value) : { ok: false, errors: [`s: ${s.errors.join(' ')}.`] };
    }
    if (id === 'custom') {
      // The active matrix, now as a typed one: edit it in the grid below.
      const current = store.state.scene.basis;
      if (current.id === 'custom') return { ok: true, value: current };
      const entries = current.entries.map((t) => readExact(t, { min: -1e9, max: 1e9 }));
      const exact = entries.flatMap((r) => (r.ok ? [r.value] : []));
      return customChoice(exact);
    }
    const hit = REGISTERED_CHOICES.find((c) => c.id === id);
    return hit ? { ok: true, value: hit } : { ok: false, errors: [`There is no basis ${id}.`] };
  };

  const apply = () => {
    const id = CHOICE_IDS.find((c) => c === select.value) ?? 'hermite';
    const refusal = basisSwitchRefusal(store.state.exercise, id, keep());
    const c: Parsed<BasisChoice> = refusal === null ? chosen(id) : { ok: false, errors: [refusal] };
    const r = c.ok ? withBasis(store.state.scene, c.value, keep()) : c;
    if (!r.ok || !c.ok) {
      showError(r.ok ? '' : r.errors.join(' '));
      select.value = store.state.scene.basis.id; // the menu says what is drawn
      setHidden(sField, select.value !== 'cardinal');
      return;
    }
    showError('');
    store.dispatch({ type: 'setBasis', basis: c.value, keep: keep() });
  };
  select.addEventListener('change', () => {
    setHidden(sField, select.value !== 'cardinal');
    apply();
  });
  sInput.addEventListener('change', () => {
    if (select.value === 'cardinal') apply();
  });
  conventionSelect.addEventListener('change', () => {
    convention = CONVENTIONS.find((c) => c === conventionSelect.value) ?? 'lecture';
    patchText(conventionNote, CONVENTION_NOTE[convention]);
    try {
      window.localStorage.setItem(CONVENTION_KEY, convention);
    } catch {
      // a display preference: not keeping it is harmless
    }
    changed();
  });

  const shownBasis = createMemo<[BasisChoice]>();
  const shownStep = createMemo<[number]>();
  const controls = [select, sInput, ...keepSet.querySelectorAll('input')];
  return {
    get convention() {
      return convention;
    },
    showError,
    update(state) {
      if (shownStep.changed(state.step)) {
        const locked = state.step > 0 && stepAt(state.step).basis === undefined;
        for (const c of controls) c.disabled = locked;
        setHidden(note, !locked);
        patchText(note, locked ? LECTURE_BASIS_NOTE : '');
      }
      const basis = state.scene.basis;
      // The menu may say what the user picked before any frame drew it (a clicker press can undo
      // it first): compare with the DOM, not with what this function last wrote.
      if (select.value !== basis.id) select.value = basis.id;
      if (select.value === basis.id) setHidden(sField, basis.id !== 'cardinal');
      if (!shownBasis.changed(basis)) return;
      select.value = basis.id;
      setHidden(sField, basis.id !== 'cardinal');
      if (basis.s && doc.activeElement !== sInput)
        sInput.value = `${basis.s.num}${basis.s.den === 1 ? '' : `/${basis.s.den}`}`;
      const summary = basisSummary(basis);
      props.replaceChildren(
        ...[summary.interpolation, summary.affine, summary.convexHull].map((t) => h('li', {}, t)),
        h('li', { class: 'basis-props__ends' }, `${summary.ends.join('; ')}.`),
      );
    },
  };
}
