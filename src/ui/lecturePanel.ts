/**
 * The lecture panel: "3 / 8 · Coordinate functions", what to say, the step's equations with live
 * numbers (typeset the first time the step is shown, then only patched), previous/next, and the
 * panels that matter highlighted (the others dimmed).
 */

import { LECTURE_LENGTH, type PanelId, stepAfter, stepAt } from '../model/lecture';
import { stepTex } from '../model/lectureTex';
import type { AppState, Store } from '../model/store';
import { byId, patchText } from './dom';
import { createTexPanel, type TexPanel } from './texPanel';

/** The lecture panel. */
export interface LecturePanel {
  update(state: AppState): void;
}

/** Bind the lecture panel markup. */
export function createLecturePanel(doc: Document, store: Store): LecturePanel {
  const indicator = byId(doc, 'step-indicator', HTMLElement);
  const title = byId(doc, 'step-title', HTMLElement);
  const say = byId(doc, 'step-say', HTMLElement);
  const host = byId(doc, 'step-tex', HTMLElement);
  const prev = byId(doc, 'step-prev', HTMLButtonElement);
  const next = byId(doc, 'step-next', HTMLButtonElement);
  const explore = byId(doc, 'step-explore', HTMLButtonElement);
  const panels = Array.from(doc.querySelectorAll<HTMLElement>('[data-panel]'));
  const typeset = new Map<number, TexPanel>();

  prev.addEventListener('click', () => store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, -1) }));
  next.addEventListener('click', () => store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, 1) }));
  explore.addEventListener('click', () => store.dispatch({ type: 'setStep', step: 0 }));

  let lastStep = -1;
  return {
    update(state) {
      const n = state.step;
      if (n !== lastStep) {
        lastStep = n;
        const step = stepAt(n);
        patchText(indicator, n === 0 ? 'Explore' : `${n} / ${LECTURE_LENGTH}`);
        patchText(title, step.title);
        patchText(say, step.say);
        prev.disabled = n <= 1;
        next.disabled = n >= LECTURE_LENGTH;
        patchText(next, n === 0 ? 'Start the lecture ▶' : 'Next ▶');
        explore.hidden = n === 0;
        for (const [k, p] of typeset) p.element.hidden = k !== n;
        if (n > 0 && !typeset.has(n)) {
          const el = doc.createElement('div');
          host.appendChild(el);
          typeset.set(n, createTexPanel(el, stepTex(n)));
        }
        const focus: readonly PanelId[] = step.focus;
        for (const p of panels) {
          const id = p.dataset.panel as PanelId;
          p.classList.toggle('is-focus', n > 0 && focus.includes(id));
          p.classList.toggle('is-dim', n > 0 && !focus.includes(id));
        }
        // Bring the step's main side panel into view (the side column may scroll).
        const main = panels.find(
          (p) => p.classList.contains('is-focus') && p.dataset.panel !== 'step' && p.closest('#panels'),
        );
        main?.scrollIntoView({ block: 'nearest' });
      }
      typeset.get(n)?.update(state);
    },
  };
}
