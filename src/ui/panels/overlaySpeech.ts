/**
 * The canvas overlays' spoken twins in the Derivatives workspace (docs/derivatives.md, "Spoken
 * twins"): one sentence per overlay that is on, beside its toggles — the dots' in the dots'
 * controls (the toggle's description), the comb's, the circle's and the box's in the overlays'
 * fieldset (the group's description) — so a screen reader finds what the canvas shows next to
 * the switch that shows it. Like the other twins they are not live regions: rewritten at once
 * when a toggle changes, on release after a drag, and at most twice a second while t is scrubbed
 * or played (ui/kit/speechThrottle.ts).
 *
 * Allocation convention: the sentences are built only when due (model/derivatives/overlaySpeech.ts).
 */
import { dotsSpeech, overlaysSpeech } from '../../model/derivatives/overlaySpeech';
import type { AppState } from '../../model/state/intents';
import { byId, h, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createSpeechThrottle } from '../kit/speechThrottle';

/** The overlays' spoken twins. */
export interface OverlaySpeech {
  update(state: AppState): void;
  /** The panel was hidden: write at once when shown again. */
  forget(): void;
}

/** Add the twins to the Derivatives panel in `doc`; `wake` asks for a frame (a held-back write). */
export function createOverlaySpeech(doc: Document, wake: () => void): OverlaySpeech {
  const fieldset = byId(doc, 'deriv-overlays', HTMLFieldSetElement);
  const overlaysText = fieldset.appendChild(h('p', { class: 'sr-only', id: 'deriv-overlays-text' }));
  fieldset.setAttribute('aria-describedby', overlaysText.id);
  const toggle = byId(doc, 'dots-toggle', HTMLInputElement);
  const dotsText = toggle.closest('div')?.appendChild(h('p', { class: 'sr-only', id: 'dots-text' })) ?? null;
  if (dotsText) {
    const was = toggle.getAttribute('aria-describedby');
    toggle.setAttribute('aria-describedby', was ? `${was} ${dotsText.id}` : dotsText.id);
  }
  const spoken = createSpeechThrottle(wake);
  const toggles = createMemo<[AppState['overlays'], AppState['dots'], number]>();
  return {
    update(state) {
      const toggled = toggles.changed(state.overlays, state.dots, state.step);
      // Both asked every frame: the throttle keeps its own clock for the scene.
      const due = spoken.due(state);
      if (!toggled && !due) return;
      patchText(overlaysText, overlaysSpeech(state));
      if (dotsText) patchText(dotsText, dotsSpeech(state));
    },
    forget() {
      spoken.forget();
      toggles.forget();
    },
  };
}
