/**
 * The Derivatives workspace's canvas-overlay controls (docs/derivatives.md, "Overlays"): the
 * curvature comb, its scale, the osculating circle and the tight bounding box, each a control with
 * an accessible name (index.html's #deriv-overlays). They only send intents; the canvas draws what
 * the state says. The comb scale's readout shows two decimals.
 *
 * Allocation convention: `update` writes the controls only when the overlays object changed.
 */
import { COMB_SCALE } from '../../model/derivatives/overlays';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** The overlay controls. */
export interface OverlayControls {
  update(state: AppState): void;
}

/** Bind the controls in `doc` to `store`. */
export function createOverlayControls(doc: Document, store: Store): OverlayControls {
  const comb = byId(doc, 'deriv-comb', HTMLInputElement);
  const scale = byId(doc, 'deriv-comb-scale', HTMLInputElement);
  const scaleOut = byId(doc, 'deriv-comb-scale-value', HTMLOutputElement);
  const osc = byId(doc, 'deriv-osc', HTMLInputElement);
  const bbox = byId(doc, 'deriv-bbox', HTMLInputElement);
  // The slider's range is the model's (the link reads the same limits).
  scale.min = String(COMB_SCALE.min);
  scale.max = String(COMB_SCALE.max);
  scale.step = String(COMB_SCALE.step);
  comb.addEventListener('change', () => store.dispatch({ type: 'overlays', change: { comb: comb.checked } }));
  osc.addEventListener('change', () => store.dispatch({ type: 'overlays', change: { osc: osc.checked } }));
  bbox.addEventListener('change', () => store.dispatch({ type: 'overlays', change: { bbox: bbox.checked } }));
  scale.addEventListener('input', () => {
    const v = Number(scale.value);
    // Moving the scale shows the comb: what it scales is then on the canvas.
    if (Number.isFinite(v)) store.dispatch({ type: 'overlays', change: { combScale: v, comb: true } });
  });
  const shown = createMemo<[AppState['overlays']]>();
  return {
    update(state) {
      const o = state.overlays;
      if (!shown.changed(o)) return;
      comb.checked = o.comb;
      osc.checked = o.osc;
      bbox.checked = o.bbox;
      // A value the slider's steps cannot show exactly (a typed link) is shown as it is.
      if (Number(scale.value) !== o.combScale) scale.value = String(o.combScale);
      patchText(scaleOut, o.combScale.toFixed(2));
    },
  };
}
