/**
 * What the canvas draws of the derivative views — the equal-t / equal-distance dots and the
 * curvature overlays (docs/derivatives.md) — for a state: one question with one answer, read by
 * the display list, Save SVG / TikZ and the panels alike. In Explore the user's toggles (the link
 * keys `dots=`, `comb=`, …); in a lesson step the step's record (`dots`, `overlays` in
 * lessonStep.ts), whatever the toggles say, since their controls (the Derivatives workspace) are
 * not in the steps: a toggle left on in Explore never draws over a step, and a step that shows
 * "equal t is not equal distance" shows it in one click. Pure.
 *
 * Allocation convention: a step's answer is built once per step record and frozen; a frame reads
 * it and allocates nothing.
 */
import { DOTS_OFF, type DotsOptions, withDots } from '../derivatives/dotsOptions';
import { type DerivOverlays, NO_OVERLAYS, withOverlays } from '../derivatives/overlays';
import type { AppState } from '../state/intents';
import { stepAt } from './lecture';
import type { LectureStep } from './lessonStep';

const stepDotsMemo = new WeakMap<LectureStep, DotsOptions>();
const stepOverlaysMemo = new WeakMap<LectureStep, DerivOverlays>();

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
