/**
 * The Bases workspace's de Casteljau panel: the construction's toggle, the two halves' toggle
 * (with the sentence naming their points), the list "de Casteljau construction" (one item per
 * level, casteljauText.ts), and the construction's labels on the canvas (Q0 … Q2, R0, R1 in
 * their level's colour; p(t) and the handles keep their own labels).
 *
 * The list is text for reading, not a live region: like the spoken panels (speechPanel.ts) it is
 * rewritten when a drag ends, when it is first shown, and otherwise at most every
 * SPEECH_THROTTLE_MS while t is scrubbed or played, with a trailing write so the last value lands.
 * The labels follow every frame the scene or view changes (a transform per label, no layout read).
 */
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../math/casteljau';
import { type View, worldToCssInto } from '../../math/space';
import { CASTELJAU_HALVES_TEXT, CASTELJAU_NAMES, casteljauItems } from '../../model/bases/casteljauText';
import { CASTELJAU_COLOR, casteljauHalvesShown, casteljauShown } from '../../model/display/casteljauMarks';
import { stepAt } from '../../model/lessons/lecture';
import type { AppState } from '../../model/state/intents';
import { drawMatrix, sceneRowsGeometry, sceneT } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { byId, h, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { SPEECH_THROTTLE_MS } from '../kit/speechPanel';

/** The panel. */
export interface CasteljauPanel {
  update(state: AppState, view: View): void;
}

/** Labelled points: level 1's three and level 2's two (float index in a construction, name, colour). */
const LABELLED: readonly { readonly at: number; readonly name: string; readonly color: string }[] = [
  ...[0, 1, 2].map((i) => ({ at: 8 + 2 * i, name: CASTELJAU_NAMES[1]?.[i] ?? '', color: CASTELJAU_COLOR.level1 })),
  ...[0, 1].map((i) => ({ at: 14 + 2 * i, name: CASTELJAU_NAMES[2]?.[i] ?? '', color: CASTELJAU_COLOR.level2 })),
];
/** How far a label sits from its point, CSS px (up and to the left, clear of the 5 px disc). */
const LABEL_OFFSET_PX = 8;

/** Build the panel on index.html's #casteljau-panel and the canvas label layer. */
export function createCasteljauPanel(doc: Document, store: Store, invalidate: () => void): CasteljauPanel {
  const on = byId(doc, 'casteljau-on', HTMLInputElement);
  const halves = byId(doc, 'casteljau-halves', HTMLInputElement);
  const halvesField = byId(doc, 'casteljau-halves-field', HTMLElement);
  const halvesNote = byId(doc, 'casteljau-halves-note', HTMLElement);
  const list = byId(doc, 'casteljau-list', HTMLOListElement);
  patchText(halvesNote, CASTELJAU_HALVES_TEXT);
  on.addEventListener('change', () => store.dispatch({ type: 'casteljau', on: on.checked }));
  halves.addEventListener('change', () => store.dispatch({ type: 'casteljauHalves', on: halves.checked }));
  const items = [0, 1, 2, 3].map(() => list.appendChild(doc.createElement('li')));

  const layer = byId(doc, 'canvas-labels', HTMLElement);
  const labels = LABELLED.map(({ name, color }) => {
    const m = /^(.*?)(\d+)$/.exec(name);
    const el = h('span', { class: 'canvas-label canvas-label--casteljau', 'data-label': `casteljau-${name}` });
    el.append(m?.[1] ?? name, h('sub', {}, m?.[2] ?? ''));
    el.style.color = color;
    el.hidden = true;
    layer.append(el);
    return el;
  });
  const k = new Float64Array(CASTELJAU_FLOATS);
  const css: [number, number] = [0, 0];

  const toggles = createMemo<[boolean, boolean, boolean, boolean]>();
  const placed = createMemo<[AppState['scene'], View, boolean]>();
  const written = createMemo<[AppState['scene']]>();
  let lastWrite = Number.NEGATIVE_INFINITY;
  let due = false;
  const wake = () => {
    due = false;
    invalidate();
  };
  const write = (state: AppState) => {
    written.remember(state.scene);
    lastWrite = performance.now();
    casteljauItems(state.scene).forEach((text, i) => {
      const li = items[i];
      if (li) patchText(li, text);
    });
  };

  return {
    update(state, view) {
      const shown = casteljauShown(state);
      const halvesOn = casteljauHalvesShown(state);
      // A step that draws the construction owns it: its toggles show what the step shows.
      const fixed = stepAt(state.step).casteljau !== undefined;
      if (toggles.changed(shown, halvesOn, fixed, state.casteljau)) {
        on.checked = shown;
        on.disabled = fixed;
        halves.checked = halvesOn;
        halves.disabled = fixed || !shown;
        setHidden(halvesField, false);
        setHidden(halvesNote, !halvesOn);
        setHidden(list, !shown);
        if (!shown) written.forget();
      }
      if (placed.changed(state.scene, view, shown)) {
        if (shown) casteljauOfBasis(sceneRowsGeometry(state.scene), drawMatrix(state.scene), sceneT(state.scene), k);
        LABELLED.forEach(({ at }, i) => {
          const el = labels[i];
          if (!el) return;
          el.hidden = !shown;
          if (!shown) return;
          worldToCssInto(view, k[at] ?? 0, k[at + 1] ?? 0, css);
          el.style.transform = `translate(calc(${(css[0] - LABEL_OFFSET_PX).toFixed(1)}px - 100%), calc(${(css[1] - LABEL_OFFSET_PX).toFixed(1)}px - 100%))`;
        });
      }
      if (!shown || !written.differs(state.scene)) return;
      if (state.active !== null) return; // mid-drag: the release writes
      const wait = lastWrite + SPEECH_THROTTLE_MS - performance.now();
      if (wait <= 0 || written.last(0) === undefined) write(state);
      else if (!due) {
        due = true; // the last value of a scrub still lands
        setTimeout(wake, wait);
      }
    },
  };
}
