/**
 * Printing: the print stylesheet (style.css, @media print) shows only a print sheet, built here —
 * one page per lecture step: its title, its sentence, its typeset equations (with the numbers of
 * the current curve) and the canvas view as an SVG figure (a WebGL canvas has no drawing buffer
 * to print, so the figure is the SVG writer's, inserted with DOMParser + importNode: synchronous,
 * so it is there for `beforeprint`). Ctrl+P prints the current step; "Print step" does the same,
 * "Print all steps" prints the current lesson's steps one per page (from Explore: the lecture's
 * eight). Each page is headed with the step as the screen counts it. The sheet is emptied on
 * `afterprint`.
 */
import type { View } from '../../math/space';
import { stateSvg } from '../../model/figures/figures';
import { lessonOf, stepAt, stepHeading } from '../../model/lessons/lecture';
import { lessonStepTex } from '../../model/lessons/lessonContent';
import type { AppState } from '../../model/state/intents';
import { reduce, type Store } from '../../model/state/store';
import { byId, h, importSvg } from '../kit/dom';
import { lessonTexTable, prefetchLessonTex } from '../kit/lessonTexTable';
import { createTexPanel, type TexPanel } from '../kit/texPanel';

/** Bind printing: Ctrl+P / "Print step" print the current step, "Print all steps" every step of its lesson. */
export function attachPrint(doc: Document, store: Store, view: () => View): void {
  const sheet = h('div', { class: 'print-sheet', id: 'print-sheet' });
  doc.body.append(sheet);
  // One typeset panel per step, made on first print and reused (typesetting is the slow part).
  const tex = new Map<number, TexPanel>();
  const texFor = (n: number): TexPanel => {
    let p = tex.get(n);
    if (!p) {
      p = createTexPanel(h('div', { class: 'print-page__tex tex' }), lessonStepTex(n));
      tex.set(n, p);
    }
    return p;
  };

  const page = (state: AppState): HTMLElement => {
    const n = state.step;
    const step = stepAt(n);
    const el = h('section', { class: 'print-page', 'data-step': String(n) });
    el.append(
      h('p', { class: 'print-page__indicator' }, stepHeading(n)),
      h('h2', { class: 'print-page__title' }, step.title),
      h('p', { class: 'print-page__say' }, step.say),
    );
    const t = texFor(n);
    t.update(state);
    el.append(t.element);
    const figure = importSvg(doc, stateSvg(state, view()));
    if (figure) {
      figure.removeAttribute('width');
      figure.removeAttribute('height');
      figure.classList.add('print-page__figure');
      el.append(figure);
    }
    return el;
  };

  const fill = (steps: readonly number[]) => {
    sheet.replaceChildren(
      ...steps.map((n) =>
        page(n === store.state.step ? store.state : reduce(store.state, { type: 'setStep', step: n })),
      ),
    );
    sheet.dataset.pages = String(steps.length);
  };

  // Ctrl+P (or the browser's menu): the current step, unless a button already filled the sheet.
  window.addEventListener('beforeprint', () => {
    if (!sheet.dataset.pages) fill([store.state.step]);
  });
  window.addEventListener('afterprint', () => {
    sheet.replaceChildren();
    delete sheet.dataset.pages;
  });
  byId(doc, 'print-step', HTMLButtonElement).addEventListener('click', () => {
    fill([store.state.step]);
    window.print();
  });
  // Every step's maths is typeset from the build's tables, the lessons' a chunk of its own
  // (lessonTexTable.ts): opening the Export menu, where Print all steps is, asks for it, and a
  // click before it has arrived prints once it has (or failed: KaTeX typesets the pages then).
  byId(doc, 'export-button', HTMLButtonElement).addEventListener('click', prefetchLessonTex);
  byId(doc, 'print-all', HTMLButtonElement).addEventListener('click', () => {
    const lesson = lessonOf(store.state.step);
    const print = () => {
      fill(Array.from({ length: lesson.last - lesson.first + 1 }, (_, i) => lesson.first + i));
      window.print();
    };
    if (lessonTexTable.value !== null) print();
    else lessonTexTable.load().then(print, print);
  });
}
