/**
 * The Derivatives workspace's panel (docs/derivatives.md): the derivative's matrix form (typeset
 * once, live slots), the readouts |p′|, s, length and κ as `<output>`s named for the parameter
 * (t, or u on a spline), the features list, and the three plots. It does its work only while it
 * is on screen.
 *
 * Allocation convention: one readouts record reused every frame; the features list's items are
 * rebuilt only when the curve changes (they are memoised per curve in the model). A frame whose
 * inputs (scene, projector) are those of the last one does no work at all, unless a plot was
 * resized or KaTeX arrived since (docs/performance.md, "Only what is on screen").
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import { formatNumber } from '../../model/core/format';
import { readoutsSpeech } from '../../model/derivatives/derivativeSpeech';
import { derivativeLinearTex, derivativeTex, derivativeWords } from '../../model/derivatives/derivativeTex';
import { emptyReadouts, kappaText, readoutsInto, sceneDerivatives } from '../../model/derivatives/derivativeViews';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, h, patchAttr, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createSpeechThrottle } from '../kit/speechThrottle';
import { createTexPanel, onKatexLoaded } from '../kit/texPanel';
import { createDerivativePlots } from '../plots/derivativePlots';
import { createOverlayControls } from './overlayControls';
import { createOverlaySpeech } from './overlaySpeech';

/** The panel. */
export interface DerivativesPanel {
  /** Bring the panel up to `state`; true when that took any work (false: hidden, or nothing changed). */
  update(state: AppState): boolean;
}

/**
 * Build the panel on index.html's #derivatives-panel (`store`: the overlay toggles' intents go
 * there); `invalidate` asks for a frame (a plot resized).
 */
export function createDerivativesPanel(
  doc: Document,
  store: Store,
  invalidate: () => void = () => {},
): DerivativesPanel {
  const section = byId(doc, 'derivatives-panel', HTMLElement);
  // The cubic's rows times M, or in linear mode p′ = p1 − p0 (as the matrix panel shows the lerp).
  const texHost = byId(doc, 'derivatives-tex', HTMLElement);
  const cubicTex = createTexPanel(texHost.appendChild(doc.createElement('div')), derivativeTex(HERMITE_MATRIX));
  const linearTex = createTexPanel(texHost.appendChild(doc.createElement('div')), derivativeLinearTex());
  const texWords = byId(doc, 'derivatives-text', HTMLElement);
  const mode = createMemo<[AppState['scene']['mode']]>();
  const none = byId(doc, 'deriv-none', HTMLElement);
  const out = {
    speed: byId(doc, 'deriv-speed', HTMLOutputElement),
    s: byId(doc, 'deriv-s', HTMLOutputElement),
    length: byId(doc, 'deriv-length', HTMLOutputElement),
    kappa: byId(doc, 'deriv-kappa', HTMLOutputElement),
  };
  const names = {
    speed: byId(doc, 'deriv-speed-name', HTMLElement),
    s: byId(doc, 'deriv-s-name', HTMLElement),
    kappa: byId(doc, 'deriv-kappa-name', HTMLElement),
  };
  const list = byId(doc, 'deriv-features', HTMLUListElement);
  const plots = createDerivativePlots(
    {
      hodograph: {
        canvas: byId(doc, 'hodograph-plot', HTMLCanvasElement),
        text: byId(doc, 'hodograph-text', HTMLElement),
      },
      speed: { canvas: byId(doc, 'speed-plot', HTMLCanvasElement), text: byId(doc, 'speed-text', HTMLElement) },
      kappa: { canvas: byId(doc, 'kappa-plot', HTMLCanvasElement), text: byId(doc, 'kappa-text', HTMLElement) },
    },
    resized,
  );
  // The canvas overlays' toggles and comb scale (overlayControls.ts).
  const overlays = createOverlayControls(doc, store);
  // What the overlays and the dots show, spoken beside their toggles (overlaySpeech.ts).
  const overlaysSpoken = createOverlaySpeech(doc, invalidate);
  const r = emptyReadouts();
  // What the panel last did its work for; `stale` when something outside the state changed.
  const inputs = createMemo<[AppState['scene'], boolean, AppState['active']]>();
  let stale = true;
  function resized() {
    stale = true;
    invalidate();
  }
  onKatexLoaded(() => {
    stale = true;
  });
  // The spoken twins of the readouts and the plots (derivativeSpeech.ts): not live regions, and
  // rewritten at most twice a second while t is scrubbed, on release after a drag.
  const readoutsText = section.insertBefore(
    h('p', { class: 'sr-only', id: 'deriv-readouts-text' }),
    byId(doc, 'deriv-features-title', HTMLElement),
  );
  const spoken = createSpeechThrottle(resized);
  const named = createMemo<[string]>();
  const curve = createMemo<[unknown, unknown]>();
  return {
    update(state) {
      if (section.hidden) {
        inputs.forget(); // shown again, it catches up at once
        spoken.forget();
        overlaysSpoken.forget();
        return false;
      }
      overlays.update(state); // the toggles follow the state (a link, undo), whatever the curve does
      overlaysSpoken.update(state);
      const changed = inputs.changed(state.scene, state.projector, state.active);
      if (!changed && !stale) return false;
      stale = false;
      const linear = state.scene.mode === 'linear';
      if (mode.changed(state.scene.mode)) {
        setHidden(cubicTex.element, linear);
        setHidden(linearTex.element, !linear);
        patchText(texWords, derivativeWords(state.scene.mode));
      }
      (linear ? linearTex : cubicTex).update(state);
      readoutsInto(state.scene, r);
      if (named.changed(r.param)) {
        const p = r.param;
        patchAttr(out.speed, 'aria-label', `|p′(${p})|`);
        patchAttr(out.s, 'aria-label', `s(${p})`);
        patchAttr(out.kappa, 'aria-label', `κ(${p})`);
        patchText(names.speed, `|p′(${p})|`);
        patchText(names.s, `s(${p})`);
        patchText(names.kappa, `κ(${p})`);
      }
      patchText(out.speed, formatNumber(r.speed, 3));
      patchText(out.s, formatNumber(r.s, 3));
      patchText(out.length, formatNumber(r.length, 3));
      patchText(out.kappa, kappaText(r.kappa));
      const d = sceneDerivatives(state.scene);
      if (curve.changed(d, state.scene.mode)) {
        list.replaceChildren(...d.items.map((text) => Object.assign(doc.createElement('li'), { textContent: text })));
        none.hidden = d.items.length > 0;
      }
      plots.update(state);
      if (spoken.due(state)) {
        patchText(readoutsText, readoutsSpeech(state.scene, r));
        plots.speak(state.scene);
      }
      return true;
    },
  };
}
