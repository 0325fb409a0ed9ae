/**
 * The tangent rule's parameters as labelled range + number pairs (α with the uniform /
 * centripetal / chordal presets; cardinal tension c; Kochanek–Bartels T, B, C). Built once from
 * data; each row shows only under its rule. A refused value (out of range, not a number) is
 * explained through the notice and changes nothing.
 */
import type { TangentRule } from '../../math/splineRules';
import { readTyped } from '../../model/core/number';
import { ruleProblem } from '../../model/state/sceneEdit';
import type { Store } from '../../model/state/store';
import { h, patchAttr } from '../kit/dom';
import { createMemo } from '../kit/memo';
import type { Notice } from '../kit/notice';

type Field = 'alpha' | 'tension' | 'bias' | 'continuity';
interface ParamSpec {
  readonly rule: TangentRule['kind'];
  readonly field: Field;
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly presets?: readonly (readonly [string, number])[];
}

const SPECS: readonly ParamSpec[] = [
  {
    rule: 'catmull-rom',
    field: 'alpha',
    label: 'α (parametrisation)',
    min: 0,
    max: 1,
    presets: [
      ['Uniform 0', 0],
      ['Centripetal 0.5', 0.5],
      ['Chordal 1', 1],
    ],
  },
  { rule: 'cardinal', field: 'tension', label: 'Tension c', min: -1, max: 1 },
  { rule: 'kb', field: 'tension', label: 'Tension T', min: -1, max: 1 },
  { rule: 'kb', field: 'bias', label: 'Bias B', min: -1, max: 1 },
  { rule: 'kb', field: 'continuity', label: 'Continuity C', min: -1, max: 1 },
];

/** The parameter rows. */
export interface SplineParams {
  update(rule: TangentRule): void;
}

/** A rule's field, or undefined when it has none. */
const fieldOf = (rule: TangentRule, field: Field): number | undefined =>
  (rule as unknown as Partial<Record<Field, number>>)[field];

/** Build the rows into `host`; `idPrefix` keeps the ids unique when a lesson step shows a second copy. */
export function createSplineParams(
  host: HTMLElement,
  store: Store,
  notice: Notice,
  idPrefix = 'spline-param',
): SplineParams {
  const setField = (spec: ParamSpec, v: number) => {
    const rule = store.state.scene.spline.rule;
    if (rule.kind !== spec.rule) return;
    const next = { ...rule, [spec.field]: v } as TangentRule;
    const problem = ruleProblem(next);
    if (problem !== null) {
      notice.show(`${problem} Nothing was changed.`, 'error');
      return;
    }
    store.dispatch({ type: 'spline', edit: { type: 'setRule', rule: next } });
  };
  const rows = SPECS.map((spec, n) => {
    const id = `${idPrefix}-${n}`;
    const row = h('div', { class: 'spline-param' });
    const label = h('label', { for: id, class: 'spline-param__label' }, spec.label);
    const range = h('input', {
      type: 'range',
      id,
      min: String(spec.min),
      max: String(spec.max),
      step: '0.01',
      class: 'spline-range',
    });
    // Text, as the Geometry table's fields: a number field drops what it does not know before
    // readTyped sees it, so a pasted "−0.5" (U+2212, as the panels write it) became 0.5.
    const number = h('input', {
      type: 'text',
      inputmode: 'decimal',
      autocomplete: 'off',
      spellcheck: 'false',
      class: 'spline-number',
      'aria-label': `${spec.label}, exact value`,
    });
    range.addEventListener('input', () => setField(spec, range.valueAsNumber));
    const commit = () => {
      const read = readTyped(number.value, Math.max(Math.abs(spec.min), Math.abs(spec.max)));
      if (!read.ok) {
        notice.show(`${spec.label}: ${read.errors.join('; ')}. Nothing was changed.`, 'error');
        return;
      }
      setField(spec, read.value);
    };
    number.addEventListener('change', commit);
    number.addEventListener('keydown', (e) => e.stopPropagation()); // typing never steps the lecture
    row.append(label, range, number);
    if (spec.presets) {
      const group = h('div', { class: 'spline-presets', role: 'group', 'aria-label': `${spec.label} presets` });
      for (const [text, v] of spec.presets) {
        const b = h('button', { type: 'button', class: 'button button--small', 'aria-pressed': 'false' }, text);
        b.dataset.value = String(v);
        b.addEventListener('click', () => setField(spec, v));
        group.append(b);
      }
      row.append(group);
    }
    host.append(row);
    return { spec, row, range, number };
  });

  const shown = createMemo<[TangentRule]>();
  return {
    update(rule) {
      if (!shown.changed(rule)) return;
      for (const { spec, row, range, number } of rows) {
        const v = fieldOf(rule, spec.field);
        row.hidden = rule.kind !== spec.rule || v === undefined;
        if (row.hidden || v === undefined) continue;
        if (range.valueAsNumber !== v) range.value = String(v);
        const text = v.toFixed(2);
        if (number.ownerDocument.activeElement !== number && number.value !== text) number.value = text;
        patchAttr(range, 'aria-valuetext', `${spec.label} ${text}`);
        for (const b of row.querySelectorAll<HTMLButtonElement>('.spline-presets button'))
          patchAttr(b, 'aria-pressed', String(Number(b.dataset.value) === v));
      }
    },
  };
}
