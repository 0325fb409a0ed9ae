/**
 * Type your own M (docs/bases.md, "Type M"): a 4×4 grid of text fields, "M row r, column c", showing the active
 * basis's exact entries. Typing numbers or fractions ("-1/2", "0.25", "3") makes the basis a
 * custom one at once when all 16 read and M is invertible, keeping G's numbers (the rows stay, the
 * matrix changes, so the curve changes: that is the point of typing one). A field that does not
 * read, a singular M, or one that would throw the curve past the limits: the sentence, the field
 * marked aria-invalid, and the last good matrix kept (the scene is not touched).
 */

import type { Rational } from '../../math/rational';
import { type BasisChoice, customChoice, ENTRY_RANGE, exactText, readExact } from '../../model/bases/basisChoice';
import { typedLiteral } from '../../model/core/number';
import { basisSwitchRefusal } from '../../model/exercises/basesExercises';
import { stepAt } from '../../model/lessons/lecture';
import type { AppState } from '../../model/state/intents';
import { withBasis } from '../../model/state/sceneBasis';
import type { Store } from '../../model/state/store';
import { h, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** The grid panel. */
export interface CustomMatrix {
  update(state: AppState): void;
}

/** Read a field as the grammar wants it (what every typed number forgives: number.ts typedLiteral). */
const fieldText = (el: HTMLInputElement): string => typedLiteral(el.value);

/** Bind the grid host and its status line. */
export function createCustomMatrix(grid: HTMLElement, error: HTMLElement, store: Store): CustomMatrix {
  const fields: HTMLInputElement[] = [];
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) {
      const input = h('input', {
        type: 'text',
        class: 'mgrid__cell',
        'aria-label': `M row ${r + 1}, column ${c + 1}`,
        inputmode: 'decimal',
        spellcheck: 'false',
        autocomplete: 'off',
      });
      fields.push(input);
      grid.append(input);
    }
  const mark = (bad: ReadonlySet<number>) =>
    fields.forEach((f, i) => {
      if (bad.has(i)) f.setAttribute('aria-invalid', 'true');
      else f.removeAttribute('aria-invalid');
    });

  const typed = (edited: number) => {
    const exact: Rational[] = [];
    const bad = new Set<number>();
    const errors: string[] = [];
    fields.forEach((f, i) => {
      const r = readExact(fieldText(f), ENTRY_RANGE);
      if (r.ok) exact.push(r.value);
      else {
        bad.add(i);
        errors.push(`M row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}: ${r.errors.join(' ')}.`);
      }
    });
    if (bad.size > 0) {
      mark(bad);
      patchText(error, `${errors.join(' ')} The last good matrix is kept.`);
      return;
    }
    const refusal = basisSwitchRefusal(store.state.exercise, 'custom', 'numbers');
    const choice = refusal === null ? customChoice(exact) : { ok: false as const, errors: [refusal] };
    const r = choice.ok ? withBasis(store.state.scene, choice.value, 'numbers') : choice;
    if (!r.ok || !choice.ok) {
      mark(new Set([edited]));
      patchText(error, r.ok ? '' : r.errors.join(' '));
      return;
    }
    mark(new Set());
    patchText(error, '');
    store.dispatch({ type: 'setBasis', basis: choice.value, keep: 'numbers' });
  };
  fields.forEach((f, i) => {
    f.addEventListener('input', () => typed(i));
  });

  const shown = createMemo<[BasisChoice]>();
  const shownStep = createMemo<[number]>();
  return {
    update(state) {
      if (shownStep.changed(state.step)) {
        // a lecture step that teaches Hermite would show a typed matrix as Hermite: no typing there
        const locked = state.step > 0 && stepAt(state.step).basis === undefined;
        for (const f of fields) f.disabled = locked;
      }
      const basis = state.scene.basis;
      if (!shown.changed(basis)) return;
      const active = grid.ownerDocument.activeElement;
      fields.forEach((f, i) => {
        const entry = basis.entries[i] ?? '0';
        // the field being typed in keeps its text while it reads as the entry ("0.50" stays)
        if (f === active) {
          const r = readExact(fieldText(f), ENTRY_RANGE);
          if (r.ok && exactText(r.value) === entry) return;
        }
        f.value = entry.replace(/-/g, '\u2212');
      });
      mark(new Set());
      patchText(error, '');
    },
  };
}
