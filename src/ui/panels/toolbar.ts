/**
 * The toolbar under the canvas: Linear/Hermite, Play, the parameter slider, p and p′ readouts.
 * One segment (the lecture): the slider is t ∈ [0, 1] with p(t), p′(t), exactly as the lecture
 * writes them. A spline of n > 1 segments: the slider is u ∈ [0, n] with p(u), p′(u) and
 * "segment i, t = …" beside it (p′ per unit u is p′ per unit local t: segments run over unit u).
 */
import { basisDerivativeAt, combine, curvePoint } from '../../math/hermite';
import { vec2, vec4 } from '../../math/vec';
import { functionLetter } from '../../model/bases/basisTex';
import { formatNumber, formatPoint } from '../../model/core/format';
import { weightsSwitchShown } from '../../model/lessons/lecture';
import type { AppState } from '../../model/state/intents';
import {
  basisFor,
  type Mode,
  otherBasis,
  sceneSegment,
  sceneSegmentCount,
  sceneT,
  segmentIndex,
} from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { byId, patchAttr, patchBoxedText, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** The toolbar's live parts. */
export interface Toolbar {
  update(state: AppState): void;
}

const p = vec2();
const dp = vec2();
const db = vec4();

// "(−10.00, −10.00)", the text .readout's minimum width was made for: a readout no longer than
// it keeps that width as a fixed box (.readout--boxed, a relayout boundary); a longer one grows.
const BOXED_CHARS = 16;

/** Write a point readout, with its box fixed while the text fits the readout's minimum width. */
const readout = (el: HTMLOutputElement, text: string): void => patchBoxedText(el, text, BOXED_CHARS, 'readout--boxed');

/** Wire the toolbar markup in `root` to the store. */
export function createToolbar(root: Document, store: Store): Toolbar {
  const slider = byId(root, 't', HTMLInputElement);
  const tValue = byId(root, 't-value', HTMLOutputElement);
  const play = byId(root, 'play', HTMLButtonElement);
  const pt = byId(root, 'pt', HTMLOutputElement);
  const dpt = byId(root, 'dpt', HTMLOutputElement);
  const weights = byId(root, 'weights', HTMLInputElement);
  const modes = Array.from(root.querySelectorAll<HTMLInputElement>('input[name="mode"]'));
  // The parameter's printed names (absent in markup that predates splines: then only the slider changes).
  const name = root.getElementById('t-name');
  const ptLabel = root.getElementById('pt-label');
  const dptLabel = root.getElementById('dpt-label');
  const bar = slider.closest('.toolbar');
  // The readout in parts: "segment i, " and "t = " are empty for one segment, so it reads "0.300"
  // as the lecture always did; style.css lays a spline's out on two lines.
  const segPart = root.createElement('span');
  segPart.className = 'readout__segment';
  const namePart = root.createElement('span');
  namePart.className = 'readout__name';
  const valuePart = root.createTextNode(tValue.textContent ?? '');
  // t's digits in a box of their own that style.css fixes to the readout's width: a relayout
  // boundary, so a new t lays out and repaints only that box (docs/performance.md).
  const valueBox = root.createElement('span');
  valueBox.className = 'readout__value';
  valueBox.append(valuePart);
  tValue.replaceChildren(segPart, namePart, valueBox);

  slider.addEventListener('input', () => store.dispatch({ type: 'setU', u: slider.valueAsNumber }));
  play.addEventListener('click', () => store.dispatch({ type: 'play', on: !store.state.playing }));
  weights.addEventListener('change', () => store.dispatch({ type: 'showWeights', on: weights.checked }));
  for (const m of modes) {
    m.addEventListener('change', () => {
      if (m.checked) store.dispatch({ type: 'setMode', mode: m.value as Mode });
    });
  }

  // The weights switch names the active basis's functions and rows: Hᵢ(t)·Gᵢ with G = p0 … p′1 in
  // the lecture, bᵢ(t)·Gᵢ with G = P0 … P3 for a B-spline, and so on.
  const weightsText = weights.nextSibling?.nodeType === 3 ? weights.nextSibling : null;
  const weightsHelp = root.getElementById('weights-help');
  const weightsLabel = weights.closest('label');
  let namedBasis = '';
  const namedFor = createMemo<[AppState['scene']['basis'], AppState['scene']['mode']]>();
  const nameWeights = (scene: AppState['scene']) => {
    // Per drag frame only two identity checks: the names change with the basis or the mode.
    if (!namedFor.changed(scene.basis, scene.mode)) return;
    const other = otherBasis(scene);
    const key = other ? `${scene.basis.id}:${scene.basis.rows.join(',')}` : 'hermite';
    if (key === namedBasis) return;
    namedBasis = key;
    const letter = other ? functionLetter(scene.basis.id) : 'H';
    const rows = other ? scene.basis.rows.join(', ') : 'p0, p1, p′0, p′1';
    if (weightsText) weightsText.textContent = ` ${letter}ᵢ(t)·Gᵢ tip to tail `;
    if (weightsHelp) patchText(weightsHelp, `(Gᵢ = ${rows})`);
    if (weightsLabel)
      patchAttr(
        weightsLabel,
        'title',
        `G = [${rows.replace(/, /g, ' ')}]ᵀ: Gᵢ is its i-th row, ${letter}ᵢ(t) the basis function that weights it`,
      );
  };

  const shown = createMemo<[AppState['scene']]>();
  return {
    update(state) {
      patchText(play, state.playing ? 'Pause' : 'Play');
      patchAttr(play, 'aria-pressed', String(state.playing));
      if (weights.checked !== state.showWeights) weights.checked = state.showWeights;
      // No symbol before its step: the switch names Hᵢ and Gᵢ, which step 8 introduces. It keeps
      // its room (visibility, not display), so the toolbar's height and the canvas never change.
      weightsLabel?.classList.toggle('check--later', !weightsSwitchShown(state.step));
      const { scene } = state;
      if (!shown.changed(scene)) return;
      nameWeights(scene);
      const t = sceneT(scene);
      const n = sceneSegmentCount(scene);
      const spline = n > 1;
      const v = spline ? 'u' : 't';
      patchAttr(slider, 'max', String(Math.max(1, n)));
      patchAttr(slider, 'aria-label', v);
      if (bar) patchAttr(bar, 'data-parameter', v); // style.css sets the two-line readout
      const value = spline ? scene.u : t;
      if (slider.valueAsNumber !== value) slider.value = String(value);
      const where = `segment ${segmentIndex(scene)}, t = ${t.toFixed(3)}`;
      patchText(segPart, spline ? `segment ${segmentIndex(scene)}, ` : '');
      patchText(namePart, spline ? 't = ' : '');
      patchText(valuePart, t.toFixed(3));
      patchAttr(tValue, 'aria-label', spline ? 'segment and t' : 't value');
      if (name) patchText(name, v);
      if (ptLabel) patchText(ptLabel, `p(${v}) =`);
      if (dptLabel) patchText(dptLabel, `p′(${v}) =`);
      patchAttr(pt, 'aria-label', `p(${v})`);
      patchAttr(dpt, 'aria-label', `p′(${v})`);
      const m = basisFor(scene.mode);
      curvePoint(sceneSegment(scene), t, m, p);
      combine(sceneSegment(scene), basisDerivativeAt(t, m, db), dp);
      readout(pt, formatPoint(p));
      readout(dpt, formatPoint(dp));
      for (const r of modes) if (r.checked !== (r.value === scene.mode)) r.checked = r.value === scene.mode;
      patchAttr(
        slider,
        'aria-valuetext',
        spline ? `u = ${formatNumber(scene.u, 3)}, ${where}` : `t = ${formatNumber(t, 3)}`,
      );
    },
  };
}
