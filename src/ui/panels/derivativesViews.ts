/**
 * Which of the Derivatives panel's views show (docs/derivatives.md): all of them in Explore, a
 * lesson step's own in a step (its record's `derivatives`, read through
 * model/lessons/stepViews.ts, the one source of truth). Each view's elements — its title, canvas
 * or list, spoken twin — are gathered once into a group of their own, so one `hidden` shows or
 * hides the view whatever its elements' own `hidden` says (the features list's "none" note). The
 * dots' and overlays' controls show in Explore only (in a step the record decides what the canvas
 * draws), and so does the hodograph's Bézier note (a step's TeX says what it needs, and the step
 * fits one projector screen). The panel asks `shown` before drawing a view, so a hidden one costs
 * nothing per frame, and does its work again when `update` says the set changed.
 *
 * Allocation convention: the groups are built once, all shown; `update` compares the step's frozen
 * answer by identity and allocates nothing.
 */
import type { DerivativeView } from '../../model/lessons/lessonStep';
import { ALL_DERIVATIVE_VIEWS, type DerivativeViewsShown, derivativeViewsShown } from '../../model/lessons/stepViews';
import type { AppState } from '../../model/state/intents';
import { setHidden } from '../kit/dom';

/** The panel's views as shown. */
export interface DerivativesViews {
  /** Show the views `state` asks for; true when that changed which views show. */
  update(state: AppState): boolean;
  /** The views shown after the last update. */
  readonly shown: DerivativeViewsShown;
}

/** Each view's elements in `#derivatives-panel`, in the page's order (index.html). */
const MEMBERS: readonly (readonly [DerivativeView | 'controls' | 'note', readonly string[]])[] = [
  ['matrix', ['#derivatives-tex', '#derivatives-text']],
  ['readouts', ['.deriv-readouts', '#deriv-readouts-text']],
  ['controls', ['.deriv-dots', '#deriv-overlays']],
  ['features', ['#deriv-features-title', '#deriv-features', '#deriv-none']],
  ['hodograph', ['#hodograph-title', '#hodograph-plot', '#hodograph-text']],
  // the hodograph's Bézier note: Explore's (a step's own TeX says what it needs, on one screen)
  ['note', ['#hodograph-text + .hint']],
  ['speed', ['#speed-title', '#speed-plot', '#speed-text']],
  ['kappa', ['#kappa-title', '#kappa-plot', '#kappa-text']],
];

/** Gather `section`'s views into groups (each where its first element was) and show them all. */
export function createDerivativesViews(section: HTMLElement): DerivativesViews {
  // every element found before any moves (a selector may name a neighbour another group takes)
  const found = MEMBERS.map(([view, selectors]) => ({
    view,
    els: selectors.map((sel) => {
      const el = section.querySelector(sel);
      if (!(el instanceof HTMLElement)) throw new Error(`#derivatives-panel has no ${sel}`);
      return el;
    }),
  }));
  const groups = found.map(({ view, els }) => {
    const group = section.ownerDocument.createElement('div');
    group.className = 'deriv-view';
    group.dataset.view = view;
    els[0]?.before(group);
    group.append(...els);
    return { view, group };
  });
  let shown: DerivativeViewsShown = ALL_DERIVATIVE_VIEWS;
  let inStep = false;
  return {
    update(state) {
      const next = derivativeViewsShown(state);
      const step = state.step > 0;
      if (next === shown && step === inStep) return false;
      shown = next;
      inStep = step;
      for (const { view, group } of groups)
        setHidden(group, view === 'controls' ? step : view === 'note' ? step || !next.hodograph : !next[view]);
      return true;
    },
    get shown() {
      return shown;
    },
  };
}
