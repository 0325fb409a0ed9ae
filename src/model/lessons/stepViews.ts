/**
 * What is shown of the derivative views — the equal-t / equal-distance dots, Play's pace and the
 * curvature overlays on the canvas, and the Derivatives panel's views (docs/derivatives.md) — for
 * a state: one question with one answer, read by the display list, Save SVG / TikZ, Play and the
 * panels alike. In Explore the user's toggles (the link
 * keys `dots=`, `comb=`, …); in a lesson step the step's record (`dots`, `overlays` in
 * lessonStep.ts), whatever the toggles say, since their controls (the Derivatives workspace) are
 * not in the steps: a toggle left on in Explore never draws over a step, and a step that shows
 * "equal t is not equal distance" shows it in one click. Pure.
 *
 * Allocation convention: a step's answer is built once per step record and frozen; a frame reads
 * it and allocates nothing.
 */
import { DOTS_OFF, type DotsOptions, type PlayBy, withDots } from '../derivatives/dotsOptions';
import { type DerivOverlays, NO_OVERLAYS, withOverlays } from '../derivatives/overlays';
import type { AppState } from '../state/intents';
import { stepAt } from './lecture';
import { DERIVATIVE_VIEWS, type DerivativeView, type LectureStep } from './lessonStep';

/** Which of the Derivatives panel's views show (every one of DERIVATIVE_VIEWS, true or false). */
export type DerivativeViewsShown = Readonly<Record<DerivativeView, boolean>>;

const viewsOf = (shown: readonly DerivativeView[]): DerivativeViewsShown =>
  Object.freeze(
    Object.fromEntries(DERIVATIVE_VIEWS.map((v) => [v, shown.includes(v)])) as Record<DerivativeView, boolean>,
  );

/** Every view: Explore's Derivatives workspace, and a step that names the panel but no views. */
export const ALL_DERIVATIVE_VIEWS: DerivativeViewsShown = viewsOf(DERIVATIVE_VIEWS);

const stepDotsMemo = new WeakMap<LectureStep, DotsOptions>();
const stepOverlaysMemo = new WeakMap<LectureStep, DerivOverlays>();
const stepViewsMemo = new WeakMap<LectureStep, DerivativeViewsShown>();

/** The dots step `s` draws (off unless its record asks; a count outside 2 … 64 is refused, as a toggle's would be). */
export function stepDots(s: LectureStep): DotsOptions {
  const hit = stepDotsMemo.get(s);
  if (hit) return hit;
  const made = s.dots ? withDots(DOTS_OFF, true, s.dots.n) : DOTS_OFF;
  stepDotsMemo.set(s, made);
  return made;
}

/** The overlays step `s` draws (none unless its record asks). */
export function stepOverlays(s: LectureStep): DerivOverlays {
  const hit = stepOverlaysMemo.get(s);
  if (hit) return hit;
  const o = s.overlays;
  const made = o ? withOverlays(NO_OVERLAYS, { ...o }) : NO_OVERLAYS;
  stepOverlaysMemo.set(s, made);
  return made;
}

/** The dots drawn for `state`: Explore's toggles, a step's record. */
export const dotsShown = (state: Pick<AppState, 'step' | 'dots'>): DotsOptions =>
  state.step > 0 ? stepDots(stepAt(state.step)) : state.dots;

/** The curvature overlays drawn for `state`: Explore's toggles, a step's record. */
export const overlaysShown = (state: Pick<AppState, 'step' | 'overlays'>): DerivOverlays =>
  state.step > 0 ? stepOverlays(stepAt(state.step)) : state.overlays;

/** The Derivatives panel's views step `s` shows: its record's list, or all of them without one. */
export function stepDerivativeViews(s: LectureStep): DerivativeViewsShown {
  const hit = stepViewsMemo.get(s);
  if (hit) return hit;
  const made = s.derivatives ? viewsOf(s.derivatives) : ALL_DERIVATIVE_VIEWS;
  stepViewsMemo.set(s, made);
  return made;
}

/** The Derivatives panel's views shown for `state`: all in Explore, a step's record's in a step. */
export const derivativeViewsShown = (state: Pick<AppState, 'step'>): DerivativeViewsShown =>
  state.step > 0 ? stepDerivativeViews(stepAt(state.step)) : ALL_DERIVATIVE_VIEWS;

/** How Play moves step `s`'s point: at constant speed when its dots say `arc`, else by t. */
export const stepPlayBy = (s: LectureStep): PlayBy => (s.dots?.arc === true ? 'arc' : 't');

/**
 * Play's pace for `state`: Explore's "at constant speed" option, a step's record (so a toggle left
 * on in Explore never changes how a step plays).
 */
export const playByShown = (state: Pick<AppState, 'step' | 'playBy'>): PlayBy =>
  state.step > 0 ? stepPlayBy(stepAt(state.step)) : state.playBy;
