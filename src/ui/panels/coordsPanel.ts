/**
 * Exact entry: a table of the geometry's coordinates. Type a value; Enter (or leaving the field)
 * applies it, Escape restores the current value. Invalid text changes nothing and explains why.
 */
import { GEOMETRY_KEYS, type Geometry, type GeometryKey } from '../../math/hermite';
import { formatNumber } from '../../model/core/format';
import { COORD_RANGE, rangeText, readTyped } from '../../model/core/number';

/** Two decimals, or up to six when the value has more: what a focused field shows to edit. */
const formatEntry = (v: number): string => {
  for (const d of [2, 3, 4, 5, 6]) if (Math.abs(Number(v.toFixed(d)) - v) < 1e-12) return formatNumber(v, d);
  return formatNumber(v, 6);
};
/**
 * What a field shows when it is not being edited: two decimals, as every panel shows them, so a
 * computed tangent (−0.190476…) fits its box at 1024×768. Focusing it shows formatEntry's digits;
 * a field left with the text it was given changes nothing (the rounding never edits the curve).
 */
const formatShown = (v: number): string => formatNumber(v, 2);
/** Put text in a field and remember it: committing it unchanged is not an edit. */
const setText = (input: HTMLInputElement, text: string): void => {
  if (input.value !== text) input.value = text;
  input.dataset.shown = text;
};

import { ENTRY_COLOR } from '../../model/display/palette';
import { ROW_RANGE } from '../../model/io/basisLink';
import { entryColour } from '../../model/spline/splineText';
import type { AppState } from '../../model/state/intents';
import {
  COORD_LIMIT,
  entriesFor,
  entryKnot,
  otherBasis,
  sceneRowsGeometry,
  sceneSegmentCount,
  segmentIndex,
} from '../../model/state/scene';
import { withBasisRow } from '../../model/state/sceneBasis';
import type { Store } from '../../model/state/store';
import { ENTRY_DESCRIPTION, ENTRY_LABEL, entryLabelNodes, h, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';

const KEYS: readonly GeometryKey[] = GEOMETRY_KEYS;

/** The coordinates table. */
export interface CoordsPanel {
  update(state: AppState): void;
  /** Focus an entry's field (Enter on a canvas handle, or a click on a number, comes here). */
  focus(key: GeometryKey, axis?: 0 | 1): void;
}

/** Build rows into `tbody`; messages go to `error`. */
export function createCoordsPanel(
  tbody: HTMLTableSectionElement,
  error: HTMLElement,
  store: Store,
  hooks: { onCommit?(): void } = {},
): CoordsPanel {
  const inputs = new Map<string, HTMLInputElement>();
  const rows = new Map<GeometryKey, HTMLElement>();
  const cells = new Map<GeometryKey, HTMLElement[]>(KEYS.map((k) => [k, []]));
  const swatches = new Map<GeometryKey, HTMLElement>();
  // The table shows the segment's rows in the active basis (the lecture's p0, p1, p′0, p′1 in Hermite).
  const current = (key: GeometryKey, axis: 0 | 1) => sceneRowsGeometry(store.state.scene)[key][axis];

  const commit = (key: GeometryKey, axis: 0 | 1, input: HTMLInputElement): boolean => {
    if (input.value === input.dataset.shown) {
      // untouched since it was shown (rounded or not): nothing to apply
      input.removeAttribute('aria-invalid');
      error.textContent = '';
      return true;
    }
    const scene = store.state.scene;
    const other = otherBasis(scene);
    const label = other ? (scene.basis.rows[KEYS.indexOf(key)] ?? key) : ENTRY_LABEL[key];
    const read = readTyped(input.value, other ? ROW_RANGE.max : COORD_LIMIT);
    if (!read.ok) {
      input.setAttribute('aria-invalid', 'true');
      error.textContent = `${label} ${axis === 0 ? 'x' : 'y'}: ${read.errors.join('; ')}. Type a value like −1.25 or 1/3 within ${rangeText(other ? ROW_RANGE : COORD_RANGE)}. Nothing was changed.`;
      return false;
    }
    const v = read.value;
    const old = sceneRowsGeometry(scene)[key];
    const value: [number, number] = axis === 0 ? [v, old[1]] : [old[0], v];
    if (value[0] !== old[0] || value[1] !== old[1]) {
      if (other) {
        // A row of G in another basis: refused when the curve would leave the limits (say so).
        const row = KEYS.indexOf(key);
        const r = withBasisRow(scene, row, value);
        if (!r.ok) {
          input.setAttribute('aria-invalid', 'true');
          error.textContent = `${label} ${axis === 0 ? 'x' : 'y'}: ${r.errors.join(' ')} Nothing was changed.`;
          return false;
        }
        store.dispatch({ type: 'setBasisRow', row, value });
      } else store.dispatch({ type: 'setEntry', key, value });
      hooks.onCommit?.();
    }
    input.removeAttribute('aria-invalid');
    error.textContent = '';
    setText(input, formatEntry(v));
    return true;
  };

  // Transposed: one column per entry (p0 p1 p′0 p′1), rows x and y — fits the strip under the canvas.
  const head = tbody.parentElement?.querySelector('thead tr');
  if (head) {
    head.replaceChildren(h('th', { scope: 'col' }, ''));
    for (const key of KEYS) {
      const th = h('th', { scope: 'col', 'data-entry': key });
      const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
      swatch.style.background = ENTRY_COLOR[key];
      swatches.set(key, swatch);
      th.append(swatch, ...entryLabelNodes(key));
      head.appendChild(th);
      rows.set(key, th);
    }
  }
  for (const axis of [0, 1] as const) {
    const tr = h('tr');
    tr.appendChild(h('th', { scope: 'row' }, axis === 0 ? 'x' : 'y'));
    for (const key of KEYS) {
      const td = h('td', { 'data-entry': key });
      const input = h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        class: 'coord-input',
        'data-key': `${key}.${axis === 0 ? 'x' : 'y'}`,
        'aria-label': `${ENTRY_LABEL[key]} ${axis === 0 ? 'x' : 'y'} (${ENTRY_DESCRIPTION[key]})`,
        'aria-describedby': error.id,
      });
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          commit(key, axis, input);
        } else if (e.key === 'Escape') {
          e.preventDefault();
          setText(input, formatEntry(current(key, axis)));
          input.removeAttribute('aria-invalid');
          error.textContent = '';
        }
        e.stopPropagation(); // typing here never steps the lecture
      });
      input.addEventListener('focus', () => {
        // The digits to edit replace the rounded text; selecting them all keeps "focus, then
        // type a number" working (a changed value would otherwise drop the browser's selection).
        const text = formatEntry(current(key, axis));
        if (input.value === text) return;
        setText(input, text);
        input.select();
      });
      input.addEventListener('blur', () => {
        if (!commit(key, axis, input)) return;
        setText(input, formatShown(current(key, axis)));
      });
      inputs.set(`${key}${axis}`, input);
      cells.get(key)?.push(td);
      td.appendChild(input);
      tr.appendChild(td);
    }
    tbody.appendChild(tr);
  }

  // A spline: the swatches take the knot colours (as the G rows do) and the fields name their knot.
  const named = createMemo<[number, number, number, string]>();
  let namedByBasis = false;
  const nameSegment = (state: AppState) => {
    const n = sceneSegmentCount(state.scene);
    const i = segmentIndex(state.scene);
    const other = otherBasis(state.scene);
    if (!named.changed(n, i, state.scene.spline.knots.length, other ? state.scene.basis.name : '')) return;
    if (other) {
      namedByBasis = true;
      // Another basis: the columns are its rows (P0 … P3; A … D), in the lecture's colours.
      const b = state.scene.basis;
      KEYS.forEach((k, row) => {
        const th = rows.get(k);
        const swatch = swatches.get(k);
        if (swatch) swatch.style.background = ENTRY_COLOR[k];
        if (th && swatch) th.replaceChildren(swatch, b.rows[row] ?? k);
        for (const axis of [0, 1] as const)
          inputs
            .get(`${k}${axis}`)
            ?.setAttribute('aria-label', `${b.rows[row] ?? k} ${axis === 0 ? 'x' : 'y'} (${b.name} row ${row + 1})`);
      });
      return;
    }
    const restore = namedByBasis;
    namedByBasis = false;
    for (const k of KEYS) {
      const th = rows.get(k);
      const swatch = swatches.get(k);
      if (restore && th && swatch) th.replaceChildren(swatch, ...entryLabelNodes(k));
      if (swatch) swatch.style.background = entryColour(k, i, n);
      const knot = n > 1 ? `, knot ${entryKnot(state.scene, k)}` : '';
      for (const axis of [0, 1] as const)
        inputs
          .get(`${k}${axis}`)
          ?.setAttribute('aria-label', `${ENTRY_LABEL[k]} ${axis === 0 ? 'x' : 'y'} (${ENTRY_DESCRIPTION[k]}${knot})`);
    }
  };

  const shown = createMemo<[Geometry, AppState['scene']['mode']]>();
  return {
    update(state) {
      nameSegment(state);
      const g = sceneRowsGeometry(state.scene);
      const previous = shown.last(0);
      const modeChanged = state.scene.mode !== shown.last(1);
      if (!shown.changed(g, state.scene.mode)) return;
      const visible = entriesFor(state.scene.mode);
      for (const key of KEYS) {
        if (previous && previous[key] === g[key] && !modeChanged) continue; // only the entry that moved
        const shown = visible.includes(key);
        const th = rows.get(key);
        if (th) setHidden(th, !shown);
        for (const td of cells.get(key) ?? []) td.hidden = !shown;
        for (const axis of [0, 1] as const) {
          const input = inputs.get(`${key}${axis}`);
          if (!input) continue;
          if (document.activeElement !== input) {
            // The refused text a message was about is replaced (Undo, a drag, a link): so is the message.
            if (input.hasAttribute('aria-invalid')) {
              input.removeAttribute('aria-invalid');
              error.textContent = '';
            }
            setText(input, formatShown(g[key][axis]));
          }
          // A focused field follows a drag or a load until the person types in it (then what
          // they typed stays): it shows the digits to edit, as focusing it does.
          else if (input.value === input.dataset.shown) setText(input, formatEntry(g[key][axis]));
        }
      }
    },
    focus(key, axis = 0) {
      const input = inputs.get(`${key}${axis}`);
      input?.focus();
      input?.select();
    },
  };
}
