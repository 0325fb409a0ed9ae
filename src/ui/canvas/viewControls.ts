/**
 * The view's own controls: zoom in/out about the centre, fit the curve, back to the lecture's
 * frame, snap to grid — buttons over the canvas and the keys + − F 0 (not while typing).
 */
import { cssPt, fitView, type View } from '../../math/space';
import { defaultFrame, zoomAt } from '../../model/canvas/camera';
import { fitClearFrame } from '../../model/canvas/clearView';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId } from '../kit/dom';
import { canvasOverlays } from './overlays';

/** The view bar. */
export interface ViewControls {
  update(state: AppState): void;
  dispose(): void;
}

const ZOOM_STEP = 1.5;

/** Bind the view bar's markup; `view` gives the canvas size. */
export function createViewControls(doc: Document, store: Store, view: () => View): ViewControls {
  const snap = byId(doc, 'snap', HTMLInputElement);
  const zoom = (factor: number) => {
    const v = view();
    const cur = fitView(store.state.frame, v.cssWidth, v.cssHeight, v.dpr);
    store.dispatch({ type: 'setFrame', frame: zoomAt(cur, cssPt(cur.cssWidth / 2, cur.cssHeight / 2), factor) });
  };
  // the curve's fit, moved so that no handle is left under the view bar or a note
  const fit = () => {
    const v = view();
    const canvas = doc.getElementById('canvas');
    const overlays = canvas ? canvasOverlays(canvas) : [];
    store.dispatch({ type: 'setFrame', frame: fitClearFrame(store.state.scene, v.cssWidth, v.cssHeight, overlays) });
  };
  const reset = () => store.dispatch({ type: 'setFrame', frame: defaultFrame() });
  byId(doc, 'zoom-in', HTMLButtonElement).addEventListener('click', () => zoom(ZOOM_STEP));
  byId(doc, 'zoom-out', HTMLButtonElement).addEventListener('click', () => zoom(1 / ZOOM_STEP));
  byId(doc, 'fit-view', HTMLButtonElement).addEventListener('click', fit);
  byId(doc, 'reset-view', HTMLButtonElement).addEventListener('click', reset);
  snap.addEventListener('change', () => store.dispatch({ type: 'setSnap', on: snap.checked }));

  const typing = (t: EventTarget | null) =>
    t instanceof HTMLElement &&
    (t.isContentEditable || t instanceof HTMLTextAreaElement || (t instanceof HTMLInputElement && t.type !== 'range'));
  const onKey = (e: KeyboardEvent) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || typing(e.target)) return;
    const act: Record<string, () => void> = {
      '+': () => zoom(ZOOM_STEP),
      '=': () => zoom(ZOOM_STEP),
      '-': () => zoom(1 / ZOOM_STEP),
      f: fit,
      F: fit,
      '0': reset,
    };
    const f = act[e.key];
    if (!f) return;
    e.preventDefault();
    f();
  };
  doc.addEventListener('keydown', onKey);
  return {
    update(state) {
      if (snap.checked !== state.snap) snap.checked = state.snap;
    },
    dispose: () => doc.removeEventListener('keydown', onKey),
  };
}
