/**
 * The Derivatives workspace's panel (docs/derivatives.md): the derivative's matrix form (typeset
 * once, live slots), the readouts |p′|, s, length and κ as `<output>`s named for the parameter
 * (t, or u on a spline), the features list, and the three plots. It does its work only while it
 * is on screen, and only for the views shown (a lesson step shows its own; derivativesViews.ts).
 *
 * Allocation convention: one readouts record reused every frame; the features list's elements
 * are kept and their texts patched when the curve's items change (memoised per curve in the
 * model); elements are made only when the list grows. A frame whose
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
import { byId, h, patchAttr, patchBoxedText, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createOnScreen } from '../kit/onScreen';
import { createSpeechThrottle } from '../kit/speechThrottle';
import { createTexPanel, onKatexLoaded, type TexPanel } from '../kit/texPanel';
import { createDerivativePlots, type PlotsShown } from '../plots/derivativePlots';
import { createDerivativesViews } from './derivativesViews';
import { createOverlayControls } from './overlayControls';
import { createOverlaySpeech } from './overlaySpeech';

// A readout of at most this many characters ("−1234.567") fits the fixed box style.css gives
// `.deriv-readout--boxed` (a relayout boundary: a new t lays out only that box); a longer one,
// as "undefined (p′ = 0)", grows.
const BOXED_CHARS = 9;
const readout = (el: HTMLOutputElement, text: string): void =>
  patchBoxedText(el, text, BOXED_CHARS, 'deriv-readout--boxed');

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
  // Typeset the first time the matrix view shows: a lesson step that shows only a plot (the
  // speed step) does not typeset and fit maths it hides, in the frame of its key press.
  const texHost = byId(doc, 'derivatives-tex', HTMLElement);
  let tex: { cubic: TexPanel; linear: TexPanel } | null = null;
  const typeset = () => {
    tex ??= {
      cubic: createTexPanel(texHost.appendChild(doc.createElement('div')), derivativeTex(HERMITE_MATRIX)),
      linear: createTexPanel(texHost.appendChild(doc.createElement('div')), derivativeLinearTex()),
    };
    return tex;
  };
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
  const plotCanvases = [
    byId(doc, 'hodograph-plot', HTMLCanvasElement),
    byId(doc, 'speed-plot', HTMLCanvasElement),
    byId(doc, 'kappa-plot', HTMLCanvasElement),
  ] as const;
  const [hodographCanvas, speedCanvas, kappaCanvas] = plotCanvases;
  const plots = createDerivativePlots(
    {
      hodograph: { canvas: hodographCanvas, text: byId(doc, 'hodograph-text', HTMLElement) },
      speed: { canvas: speedCanvas, text: byId(doc, 'speed-text', HTMLElement) },
      kappa: { canvas: kappaCanvas, text: byId(doc, 'kappa-text', HTMLElement) },
    },
    resized,
  );
  // The plots and the typeset maths scrolled out of view are not drawn (panels.ts does the same
  // for the other workspaces; docs/performance.md, "Only what is on screen"); coming back, they
  // catch up in the frame the observer asks for. The features list and the spoken twins are
  // read wherever the column is scrolled, so they stay current.
  const scrolled = createOnScreen(resized);
  for (const el of [...plotCanvases, texHost]) scrolled.watch(el);
  // each plot drawn only while its own canvas is in view: the hodograph at the column's foot
  // leaves the speed and κ plots below it out of the scroll box (kept, not made per frame)
  const inView = { hodograph: false, speed: false, kappa: false };
  const plotsInView = (shown: PlotsShown): boolean => {
    inView.hodograph = shown.hodograph && scrolled.shown(hodographCanvas);
    inView.speed = shown.speed && scrolled.shown(speedCanvas);
    inView.kappa = shown.kappa && scrolled.shown(kappaCanvas);
    return inView.hodograph || inView.speed || inView.kappa;
  };
  // The canvas overlays' toggles and comb scale (overlayControls.ts).
  const overlays = createOverlayControls(doc, store);
  // What the overlays and the dots show, spoken beside their toggles (overlaySpeech.ts).
  // Its held-back write comes in a frame of its own, which must get past the panel's memo.
  let speechWoken = false;
  const overlaysSpoken = createOverlaySpeech(doc, () => {
    speechWoken = true;
    invalidate();
  });
  const r = emptyReadouts();
  // What the panel last did its work for; `stale` when something outside the state changed.
  const inputs =
    createMemo<
      [AppState['scene'], boolean, AppState['active'], AppState['overlays'], AppState['dots'], AppState['step']]
    >();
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
  // which views show (a step's record, or all); a view shown again catches up at once
  const views = createDerivativesViews(section);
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
      if (views.update(state)) {
        stale = true;
        spoken.forget();
      }
      const shown = views.shown;
      // the overlays are an input too: their toggles follow the state (a link, undo) whatever the
      // curve does; the dots and the step for the overlays' spoken twins
      const changed = inputs.changed(
        state.scene,
        state.projector,
        state.active,
        state.overlays,
        state.dots,
        state.step,
      );
      // spoken beside the toggles, throttled on its own (and when its held-back write falls due)
      if (changed || stale || speechWoken) {
        speechWoken = false;
        overlaysSpoken.update(state);
      }
      if (!changed && !stale) return false;
      stale = false;
      overlays.update(state);
      const linear = state.scene.mode === 'linear';
      if (mode.changed(state.scene.mode)) patchText(texWords, derivativeWords(state.scene.mode));
      if (shown.matrix) {
        const { cubic, linear: lerp } = typeset();
        setHidden(cubic.element, linear);
        setHidden(lerp.element, !linear);
        if (scrolled.shown(texHost)) (linear ? lerp : cubic).update(state);
      }
      if (shown.readouts) {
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
        readout(out.speed, formatNumber(r.speed, 3));
        readout(out.s, formatNumber(r.s, 3));
        readout(out.length, formatNumber(r.length, 3));
        readout(out.kappa, kappaText(r.kappa));
      }
      const d = sceneDerivatives(state.scene);
      if (shown.features && curve.changed(d.items, state.scene.mode)) {
        // the list's items are kept and their text patched: a drag of a long spline changes a
        // few of them, not the hundreds of elements a rebuilt list would make every frame
        const items = d.items;
        while (list.children.length > items.length) list.lastElementChild?.remove();
        while (list.children.length < items.length) list.append(doc.createElement('li'));
        for (let i = 0; i < items.length; i++) {
          const li = list.children[i];
          if (li) patchText(li, items[i] ?? '');
        }
        none.hidden = items.length > 0;
      }
      if (plotsInView(shown)) plots.update(state, inView);
      if (spoken.due(state)) {
        if (shown.readouts) patchText(readoutsText, readoutsSpeech(state.scene, r));
        plots.speak(state.scene, shown);
      }
      return true;
    },
  };
}
