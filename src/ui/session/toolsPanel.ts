/**
 * Presets, exercises, and the Export menu's items (index.html): PNG of the canvas, the scene as JSON (and back), the
 * matrix and coefficients as LaTeX or plain text. Files are size-checked and validated; nothing
 * read from a file reaches innerHTML.
 */

import type { View } from '../../math/space';
import { CANVAS_COLOR } from '../../model/display/palette';
import {
  checkExercise,
  EXERCISES,
  type ExerciseId,
  exerciseById,
  exerciseStart,
} from '../../model/exercises/exercises';
import { sceneLatex, sceneText } from '../../model/figures/exportText';
import { type FigureText, figureTexts } from '../../model/figures/figureText';
import { fileTooLarge, MAX_FILE_BYTES, sceneFromJson, sceneToJson } from '../../model/io/sceneFile';
import type { AppState } from '../../model/state/intents';
import { PRESETS } from '../../model/state/presets';
import { lectureScene, type Scene, sceneT } from '../../model/state/scene';
import { opensSplineWorkspace, type Store } from '../../model/state/store';
import { byId, h, patchAttr, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { attachMenuButton } from '../kit/menuButton';
import type { Notice } from '../kit/notice';

/** The exercise menu's first item, and its button's label while no exercise is open. */
const NO_EXERCISE = 'No exercise';

/** The tools panel. */
export interface ToolsPanel {
  update(state: AppState): void;
  /** The exercise verdict on screen, or null while none is shown. */
  readonly verdict: ExerciseVerdict | null;
  /** Call `fn` each time a verdict is shown (the embed posts it to its parent). */
  onVerdict(fn: (v: ExerciseVerdict) => void): void;
}

/** A verdict shown for an exercise. */
export interface ExerciseVerdict {
  readonly exercise: ExerciseId;
  readonly pass: boolean;
  readonly message: string;
}

/** Offer `blob` as a download called `name`. */
export function download(doc: Document, blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = doc.createElement('a');
  a.href = url;
  a.download = name;
  doc.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Copy text, falling back to a selected text field where the clipboard API is unavailable. */
export async function copyText(text: string, notice: Notice, what: string): Promise<void> {
  try {
    await navigator.clipboard.writeText(text);
    notice.show(`${what} copied to the clipboard.`);
  } catch {
    notice.show(`${what}: the clipboard is not available here; select and copy it from the box below.`, 'error');
    const box = document.getElementById('copy-fallback');
    if (box instanceof HTMLTextAreaElement) {
      box.hidden = false;
      box.value = text;
      box.select();
    }
  }
}

/**
 * The canvas with its labels and axis numbers drawn in: on screen they are a DOM layer over it
 * (ui/canvas/canvasLabels.ts), so the bare canvas has none. `texts` are in CSS px (figureText.ts),
 * drawn as the SVG figure draws them (figureSvg.ts textsSvg), scaled to device px.
 */
export function labelledCanvas(
  doc: Document,
  canvas: HTMLCanvasElement,
  texts: readonly FigureText[],
): HTMLCanvasElement {
  const out = doc.createElement('canvas');
  out.width = canvas.width;
  out.height = canvas.height;
  const c = out.getContext('2d');
  if (!c) return canvas;
  const scale = canvas.width / Math.max(1, canvas.clientWidth); // device px per CSS px
  c.drawImage(canvas, 0, 0);
  c.scale(scale, scale);
  c.textBaseline = 'alphabetic';
  for (const t of texts) {
    const label = t.kind !== 'axis';
    if (label) {
      c.globalAlpha = 0.8;
      c.fillStyle = CANVAS_COLOR.background;
      c.beginPath();
      c.roundRect(t.x, t.y, t.w, t.h, 3);
      c.fill();
      c.globalAlpha = 1;
    }
    c.font = label
      ? `700 ${t.size}px KaTeX_Main, Georgia, "Times New Roman", serif`
      : `${t.size}px system-ui, "DejaVu Sans", Arial, sans-serif`;
    c.fillStyle = t.color;
    // Baseline ~0.8 em below the top of a 1.2-line box, as in the SVG figure.
    c.fillText(t.text, t.x + 2, t.y + (t.h - t.size) / 2 + t.size * 0.8);
  }
  return out;
}

/**
 * The whole view as one PNG for homework: the canvas, the two plots beneath it, and the matrix,
 * coefficients and numbers as text on the right (the same text "Copy as text" gives).
 */
export function composeViewPng(
  doc: Document,
  canvas: HTMLCanvasElement,
  text: string,
  picture: HTMLCanvasElement = canvas,
): Promise<Blob | null> {
  const plots = ['basis-plot', 'coord-plot']
    .map((id) => doc.getElementById(id))
    .filter((c): c is HTMLCanvasElement => c instanceof HTMLCanvasElement && c.width > 1);
  const scale = canvas.width / Math.max(1, canvas.clientWidth); // device px per CSS px
  const plotH = Math.max(0, ...plots.map((p) => p.height));
  const textW = Math.round(660 * scale);
  const out = doc.createElement('canvas');
  out.width = canvas.width + textW;
  out.height = Math.max(canvas.height + plotH, Math.round(520 * scale));
  const c = out.getContext('2d');
  if (!c) return Promise.resolve(null);
  c.fillStyle = '#ffffff';
  c.fillRect(0, 0, out.width, out.height);
  c.drawImage(picture, 0, 0); // the canvas with its texts (labelledCanvas); sizes come from the one on screen
  let x = 0;
  for (const p of plots) {
    c.drawImage(p, x, canvas.height);
    x += p.width;
  }
  c.fillStyle = '#1f2430';
  c.font = `${Math.round(15 * scale)}px ui-monospace, "DejaVu Sans Mono", monospace`;
  c.textBaseline = 'top';
  text.split('\n').forEach((line, i) => {
    c.fillText(line, canvas.width + 16 * scale, (16 + i * 22) * scale, textW - 24 * scale);
  });
  return new Promise((resolve) => out.toBlob(resolve, 'image/png'));
}

/** Bind the tools markup. */
export function createToolsPanel(
  doc: Document,
  store: Store,
  canvas: () => HTMLCanvasElement,
  notice: Notice,
  view: () => View,
  plotsCurrent: () => void = () => {},
): ToolsPanel {
  const presetButton = byId(doc, 'preset', HTMLButtonElement);
  const presetMenu = byId(doc, 'preset-menu', HTMLElement);
  const presetSays = byId(doc, 'preset-says', HTMLElement);
  const exerciseButton = byId(doc, 'exercise', HTMLButtonElement);
  const exerciseMenu = byId(doc, 'exercise-menu', HTMLElement);
  const exerciseValue = byId(doc, 'exercise-value', HTMLElement);
  const exerciseText = byId(doc, 'exercise-text', HTMLElement);
  const check = byId(doc, 'exercise-check', HTMLButtonElement);
  const feedback = byId(doc, 'exercise-feedback', HTMLElement);
  const fileInput = byId(doc, 'import-file', HTMLInputElement);
  // The Export menu's "Open scene…" item opens the file chooser (the input is not in the menu).
  byId(doc, 'import-scene', HTMLButtonElement).addEventListener('click', () => fileInput.click());

  // Menu buttons, not <select>s: a native popup swallows PageDown and then applies the option
  // under the next click (kit/menuButton.ts closes its menu on the clicker's keys instead).
  const menuItem = (role: 'menuitem' | 'menuitemradio', id: string, label: string) =>
    h('button', { type: 'button', class: 'menu__item', role, tabindex: '-1', id }, label);
  for (const p of PRESETS) {
    const item = menuItem('menuitem', `preset-${p.id}`, p.name);
    item.addEventListener('click', () => {
      // A preset is a geometry: the mode stays the step's (in explore, presets are Hermite curves).
      const mode = store.state.step > 0 ? store.state.scene.mode : 'hermite';
      // Presets are one-segment curves: they replace the spline with the lecture's segment.
      store.dispatch({ type: 'setScene', scene: lectureScene(p.geometry, sceneT(store.state.scene), mode) });
      // a demo preset opens its workspace in Explore (a lecture step keeps its own)
      if (p.workspace && store.state.step === 0) store.dispatch({ type: 'setWorkspace', workspace: p.workspace });
      // and the view it is about (a view: undo of the preset leaves it on, as the toggle would)
      if (p.dots) store.dispatch({ type: 'setDots', on: true });
      presetSays.textContent = p.says;
    });
    presetMenu.append(item);
  }
  attachMenuButton(presetButton, presetMenu);

  // The lecture's exercises, then the splines lesson's under their own heading.
  const exerciseItems: { id: ExerciseId | null; el: HTMLButtonElement }[] = [
    { id: null, el: menuItem('menuitemradio', 'exercise-none', NO_EXERCISE) },
  ];
  for (const e of EXERCISES)
    exerciseItems.push({ id: e.id, el: menuItem('menuitemradio', `exercise-${e.id}`, e.title) });
  const splines = h('div', { role: 'group', class: 'menu__group', 'aria-labelledby': 'exercise-splines' });
  splines.append(h('div', { class: 'menu__heading', id: 'exercise-splines', role: 'presentation' }, 'Splines'));
  for (const { id, el } of exerciseItems) (exerciseById(id)?.spline ? splines : exerciseMenu).append(el);
  exerciseMenu.append(h('div', { role: 'separator', class: 'menu__separator' }), splines);
  attachMenuButton(exerciseButton, exerciseMenu);
  // The verdict on screen is always about the curve on screen: once Check was pressed, every
  // finished edit (a drag released, a typed value) re-checks; while dragging it is cleared.
  let checkedScene: Scene | null = null;
  let asked = false; // Check was pressed for the open exercise
  let verdict: ExerciseVerdict | null = null;
  const verdictListeners: ((v: ExerciseVerdict) => void)[] = [];
  const showVerdict = (scene: Scene) => {
    const e = exerciseById(store.state.exercise);
    if (!e) return;
    const v = checkExercise(e, scene, store.state.placedRows);
    checkedScene = scene;
    patchText(feedback, `${v.pass ? '✓ Passed. ' : '✗ '}${v.message}`);
    feedback.dataset.pass = String(v.pass);
    verdict = { exercise: e.id, pass: v.pass, message: v.message };
    for (const fn of verdictListeners) fn(verdict);
  };
  const clearVerdict = () => {
    verdict = null;
    patchText(feedback, '');
    delete feedback.dataset.pass;
  };
  for (const { id, el } of exerciseItems) {
    el.addEventListener('click', () => {
      const e = exerciseById(id);
      store.dispatch({ type: 'setExercise', id: e ? e.id : null });
      if (e) store.dispatch({ type: 'setScene', scene: exerciseStart(e, store.state.scene) });
      asked = false;
      clearVerdict();
    });
  }
  check.addEventListener('click', () => {
    asked = true;
    showVerdict(store.state.scene);
  });

  byId(doc, 'export-png', HTMLButtonElement).addEventListener('click', () => {
    labelledCanvas(doc, canvas(), figureTexts(store.state, view())).toBlob((blob) => {
      if (blob) download(doc, blob, 'hermite-lab.png');
      else notice.show('The canvas could not be saved as PNG.', 'error');
    }, 'image/png');
  });
  byId(doc, 'export-view', HTMLButtonElement).addEventListener('click', async () => {
    // the plots the picture copies, brought up to the state (one scrolled out of view is not drawn per frame)
    plotsCurrent();
    const shown = canvas();
    const picture = labelledCanvas(doc, shown, figureTexts(store.state, view()));
    const blob = await composeViewPng(doc, shown, sceneText(store.state.scene), picture);
    if (blob) download(doc, blob, 'hermite-lab-view.png');
    else notice.show('The view could not be saved as PNG.', 'error');
  });
  byId(doc, 'export-json', HTMLButtonElement).addEventListener('click', () => {
    download(doc, new Blob([sceneToJson(store.state.scene)], { type: 'application/json' }), 'hermite-lab-scene.json');
  });
  byId(doc, 'copy-latex', HTMLButtonElement).addEventListener('click', () => {
    void copyText(sceneLatex(store.state.scene), notice, 'LaTeX');
  });
  byId(doc, 'copy-text', HTMLButtonElement).addEventListener('click', () => {
    void copyText(sceneText(store.state.scene), notice, 'Plain text');
  });
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    if (file.size > MAX_FILE_BYTES) {
      notice.show(`That file could not be imported, so nothing changed: ${fileTooLarge(file.size)}`, 'error');
      return;
    }
    const parsed = sceneFromJson(await file.text());
    if (!parsed.ok) {
      notice.show(`That file could not be imported, so nothing changed: ${parsed.errors.join(' ')}`, 'error');
      return;
    }
    // A long spline opens the Spline workspace (store.ts, splineAsked). In Explore it is opened one
    // frame before the scene arrives, so the side column's new layout and the canvas's first
    // drawing of every segment are two frames, not one long task (docs/performance.md, "A 1 000-knot
    // scene file"); the scene, the undo entry and the autosave are those of one import.
    if (
      store.state.step === 0 &&
      store.state.workspace !== 'spline' &&
      opensSplineWorkspace(store.state, parsed.value)
    ) {
      store.dispatch({ type: 'setWorkspace', workspace: 'spline' });
      await new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0)));
    }
    store.dispatch({ type: 'setScene', scene: parsed.value });
    notice.show('Scene imported. Undo brings back what you had.');
  });

  const shownExercise = createMemo<[ExerciseId | null]>();
  return {
    update(state) {
      const seen = checkedScene;
      if (asked && seen && (state.scene.spline !== seen.spline || state.scene.mode !== seen.mode)) {
        if (!state.active) showVerdict(state.scene);
        else if (feedback.textContent !== '') clearVerdict();
      }
      if (!shownExercise.changed(state.exercise)) return;
      const e = exerciseById(state.exercise);
      for (const item of exerciseItems) patchAttr(item.el, 'aria-checked', String(item.id === (e?.id ?? null)));
      patchText(exerciseValue, e ? e.title : NO_EXERCISE);
      patchText(exerciseText, e ? e.instructions : 'Pick an exercise: each checks itself.');
      check.hidden = !e;
      asked = false;
      clearVerdict();
    },
    get verdict() {
      return verdict;
    },
    onVerdict(fn) {
      verdictListeners.push(fn);
    },
  };
}
