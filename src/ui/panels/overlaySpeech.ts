/**
 * The canvas overlays' spoken twins in the Derivatives workspace (docs/derivatives.md, "Spoken
 * twins"): one sentence per overlay that is on, beside its toggles — the dots' in the dots'
 * controls (the toggle's description), the comb's, the circle's and the box's in the overlays'
 * fieldset (the group's description) — so a screen reader finds what the canvas shows next to
 * the switch that shows it. Like the other twins they are not live regions: rewritten at once
 * when a toggle changes, on release after a drag, and at most twice a second while t is scrubbed
 * or played (ui/kit/speechThrottle.ts).
 *
 * The sentences are built only when due and when something they say changed: the overlays and
 * dots shown, the curve (for the comb and the box), the parameter (for the circle, only while it
 * is on), whether it is a spline. A drag's release or a scrub with only the comb on rewrites
 * nothing (the comb's sentence does not depend on t).
 *
 * Allocation convention: the sentences are built only when due (model/derivatives/overlaySpeech.ts).
 */
import { sceneDerivatives } from '../../model/derivatives/derivativeViews';
import type { DotsOptions } from '../../model/derivatives/dotsOptions';
import { dotsSpeech, overlaysSpeech } from '../../model/derivatives/overlaySpeech';
import { anyOverlay, type DerivOverlays } from '../../model/derivatives/overlays';
import { dotsShown, overlaysShown } from '../../model/lessons/stepViews';
import type { AppState } from '../../model/state/intents';
import { sceneSegmentCount, sceneT, segmentIndex } from '../../model/state/scene';
import { byId, h, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createSpeechThrottle } from '../kit/speechThrottle';

/** The overlays' spoken twins. */
export interface OverlaySpeech {
  update(state: AppState): void;
  /** The panel was hidden: write at once when shown again. */
  forget(): void;
}

/** What the twins say, as functions of the state (a test counts their calls). */
export interface OverlaySentences {
  readonly overlays: (state: AppState) => string;
  readonly dots: (state: AppState) => string;
}

const SENTENCES: OverlaySentences = { overlays: overlaysSpeech, dots: dotsSpeech };

/** Add the twins to the Derivatives panel in `doc`; `wake` asks for a frame (a held-back write). */
export function createOverlaySpeech(
  doc: Document,
  wake: () => void,
  sentences: OverlaySentences = SENTENCES,
): OverlaySpeech {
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
  // What the sentences say depends on (see the header): unchanged, they are not built again.
  const said = createMemo<[DerivOverlays, DotsOptions, unknown, number, boolean]>();
  return {
    update(state) {
      const toggled = toggles.changed(state.overlays, state.dots, state.step);
      // Both asked every frame: the throttle keeps its own clock for the scene.
      const due = spoken.due(state);
      if (!toggled && !due) return;
      const o = overlaysShown(state);
      const scene = state.scene;
      const curve = anyOverlay(o) ? sceneDerivatives(scene) : null;
      const at = o.osc ? segmentIndex(scene) + sceneT(scene) : 0;
      if (!said.changed(o, dotsShown(state), curve, at, sceneSegmentCount(scene) > 1)) return;
      patchText(overlaysText, sentences.overlays(state));
      if (dotsText) patchText(dotsText, sentences.dots(state));
    },
    forget() {
      spoken.forget();
      toggles.forget();
      said.forget();
    },
  };
}
