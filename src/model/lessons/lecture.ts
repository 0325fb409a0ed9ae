/**
 * The lessons in order and everything derived from their lists of step records: the global step
 * numbers (0 is Explore, then the seed lecture's steps 1–8, then each following lesson's), the
 * clicker order, the "3 / 8" labels and the lookups by number and by id. Nothing here names a
 * step by its number: adding a step is adding a record to its lesson's list (lessonStep.ts).
 */
import type { ChoiceId } from '../bases/basisChoice';
import type { Mode } from '../state/scene';
import { BASES_STEPS } from './basesSteps';
import { EXPLORE_STEP, HERMITE_STEPS } from './hermiteSteps';
import type { LectureStep, LessonId, LessonSpec } from './lessonStep';
import { SPLINE_STEPS } from './splineSteps';

export type { LectureStep, LessonId, PanelId } from './lessonStep';
export { PANEL_IDS } from './lessonStep';

/** A lesson with its steps' global numbers, first … last. */
export interface Lesson extends LessonSpec {
  readonly first: number;
  readonly last: number;
}

/** Lessons numbered one after another, Explore first. */
export interface Course {
  /** Every step by its global number (0 is Explore). */
  readonly steps: readonly LectureStep[];
  readonly lessons: readonly Lesson[];
  /** Global number by step id. */
  readonly numbers: ReadonlyMap<string, number>;
}

/** Number the lessons' steps in order after `explore` (step 0). A repeated id keeps its first step. */
export function courseOf(explore: LectureStep, specs: readonly LessonSpec[]): Course {
  const steps: LectureStep[] = [explore];
  const lessons: Lesson[] = [];
  for (const spec of specs) {
    const first = steps.length;
    steps.push(...spec.steps);
    lessons.push({ ...spec, first, last: steps.length - 1 });
  }
  const numbers = new Map<string, number>();
  for (const [n, s] of steps.entries()) if (!numbers.has(s.id)) numbers.set(s.id, n);
  return { steps, lessons, numbers };
}

/** The lessons as taught: the seed lecture, then splines, then other bases. */
export const COURSE: Course = courseOf(EXPLORE_STEP, [
  { id: 'hermite', title: 'Hermite curves', slotPrefix: 'st', steps: HERMITE_STEPS },
  { id: 'splines', title: 'Splines', slotPrefix: 'sp', steps: SPLINE_STEPS },
  { id: 'bases', title: 'Other bases', slotPrefix: 'bs', steps: BASES_STEPS },
]);

/** Every step by its global number; index 0 is "explore". */
export const STEPS: readonly LectureStep[] = COURSE.steps;

/** The lessons in order. */
export const LESSONS: readonly Lesson[] = COURSE.lessons;

/** The lesson named `id`. */
export const lessonById = (id: LessonId): Lesson => LESSONS.find((l) => l.id === id) ?? (LESSONS[0] as Lesson);

/** Number of steps of the seed lecture, Hermite curves (excluding explore). */
export const LECTURE_LENGTH = lessonById('hermite').steps.length;

/** The splines lesson's last step (the bases lesson follows). */
export const SPLINES_LAST = lessonById('splines').last;

/** The last step of all lessons. */
export const LAST_STEP = STEPS.length - 1;

/** The global number of the step named `id`, if there is one. */
export const stepNumber = (id: string): number | undefined => COURSE.numbers.get(id);

/** The step of the bases lesson that teaches basis `id`, if one does (Hermite: the lesson's first). */
export function basisStep(id: ChoiceId): number | null {
  const l = lessonById('bases');
  for (let n = l.first; n <= l.last; n++) if (stepAt(n).basis === id) return n;
  return null;
}

/** The seed lecture's first step drawn in `mode` (Linear → its linear step, Hermite → the first Hermite one). */
export function modeStep(mode: Mode): number {
  const l = lessonById('hermite');
  const k = l.steps.findIndex((s) => s.mode === mode);
  return k < 0 ? l.first : l.first + k;
}

/** The lesson a (global) step belongs to; explore (0) counts as the first lesson's. */
export const lessonOf = (step: number): Lesson =>
  LESSONS.find((l) => step >= l.first && step <= l.last) ?? (LESSONS[0] as Lesson);

/** "3 / 8" or "Splines 2 / 5": the step as its lesson counts it. */
export function stepLabel(step: number): string {
  if (step === 0) return 'Explore';
  const l = lessonOf(step);
  const count = `${step - l.first + 1} / ${l.last - l.first + 1}`;
  return l.id === 'hermite' ? count : `${l.title} ${count}`;
}

/** A step as a heading (a print page's, a figure's title): "Step 3 / 8", "Other bases 3 / 7", "Explore". */
export function stepHeading(step: number): string {
  const label = stepLabel(step);
  return lessonOf(step).id === 'hermite' && step !== 0 ? `Step ${label}` : label;
}

/**
 * Whether the "Hᵢ(t)·Gᵢ tip to tail" switch is offered: it names H and G, which the basis
 * functions step introduces, so the lecture's steps before it leave it out; Explore and every
 * step from it on offer it.
 */
export const weightsSwitchShown = (step: number): boolean => step === 0 || step >= (stepNumber('basis-functions') ?? 0);

/** The step record for a step number (clamped). */
export const stepAt = (n: number): LectureStep =>
  STEPS[Math.max(0, Math.min(LAST_STEP, n))] ?? (STEPS[0] as LectureStep);

/** Next/previous step from the current one (explore counts as before step 1; lessons follow on). */
export function stepAfter(step: number, direction: 1 | -1): number {
  if (direction > 0) return Math.min(LAST_STEP, step + 1);
  return step <= 1 ? step : step - 1;
}
