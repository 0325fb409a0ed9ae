/** The toolbar under the canvas: Linear/Hermite, Play, the t slider, p(t) and p′(t) readouts. */
import { basisDerivativeAt, combine, curvePoint } from '../math/hermite';
import { vec2, vec4 } from '../math/vec';
import { formatNumber, formatPoint } from '../model/format';
import { basisFor, type Mode, sceneSegment, sceneT } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { byId, patchAttr, patchText } from './dom';

/** The toolbar's live parts. */
export interface Toolbar {
  update(state: AppState): void;
}

const p = vec2();
const dp = vec2();
const db = vec4();

/** Wire the toolbar markup in `root` to the store. */
export function createToolbar(root: Document, store: Store): Toolbar {
  const slider = byId(root, 't', HTMLInputElement);
  const tValue = byId(root, 't-value', HTMLOutputElement);
  const play = byId(root, 'play', HTMLButtonElement);
  const pt = byId(root, 'pt', HTMLOutputElement);
  const dpt = byId(root, 'dpt', HTMLOutputElement);
  const weights = byId(root, 'weights', HTMLInputElement);
  const modes = Array.from(root.querySelectorAll<HTMLInputElement>('input[name="mode"]'));

  slider.addEventListener('input', () => store.dispatch({ type: 'setU', u: slider.valueAsNumber }));
  play.addEventListener('click', () => store.dispatch({ type: 'play', on: !store.state.playing }));
  weights.addEventListener('change', () => store.dispatch({ type: 'showWeights', on: weights.checked }));
  for (const m of modes) {
    m.addEventListener('change', () => {
      if (m.checked) store.dispatch({ type: 'setMode', mode: m.value as Mode });
    });
  }

  let lastScene: AppState['scene'] | null = null;
  return {
    update(state) {
      patchText(play, state.playing ? 'Pause' : 'Play');
      patchAttr(play, 'aria-pressed', String(state.playing));
      if (weights.checked !== state.showWeights) weights.checked = state.showWeights;
      const { scene } = state;
      if (scene === lastScene) return;
      lastScene = scene;
      const t = sceneT(scene);
      if (slider.valueAsNumber !== t) slider.value = String(t);
      patchText(tValue, t.toFixed(3));
      const m = basisFor(scene.mode);
      curvePoint(sceneSegment(scene), t, m, p);
      combine(sceneSegment(scene), basisDerivativeAt(t, m, db), dp);
      patchText(pt, formatPoint(p));
      patchText(dpt, formatPoint(dp));
      for (const r of modes) if (r.checked !== (r.value === scene.mode)) r.checked = r.value === scene.mode;
      patchAttr(slider, 'aria-valuetext', `t = ${formatNumber(t, 3)}`);
    },
  };
}
