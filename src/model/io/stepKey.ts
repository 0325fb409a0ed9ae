/**
 * The `step` key of links (and of embed messages): which step a link opens. The app writes the
 * step's stable id, `step=matrix-form`, so inserting a step in a lesson later never moves what a
 * link opens. It reads that and every form it wrote before steps had names:
 *   step = id                      any lesson's step by its id (`step=tension`)
 *        | digits                  the seed lecture's step 0 … 8 (`step=3`)
 *   lesson=splines&step=digits     the splines lesson's step 1 … 5 (bases: 1 … 6; no step: 1)
 *   lesson=<lesson>&step=id        allowed when the id is that lesson's
 * Numbers go through NUMBERED_STEPS, frozen as the lessons stood when links carried numbers.
 */
import { quote } from '../core/format';
import { readInteger } from '../core/number';
import type { Parsed } from '../core/parsed';
import type { Course, LessonId } from '../lessons/lecture';

/**
 * The step each number named in links written before steps had ids (index = the number; the
 * seed lecture's 0 is Explore). Frozen: never edit, never reorder — add steps to the lessons'
 * lists instead, and old links still open the same step.
 */
export const NUMBERED_STEPS: Readonly<Record<LessonId, readonly string[]>> = {
  hermite: [
    'explore',
    'linear',
    'hermite',
    'coordinates',
    'cubic',
    'solve',
    'polynomial',
    'matrix-form',
    'basis-functions',
  ],
  splines: ['joins', 'continuity', 'neighbours', 'tension', 'centripetal'],
  bases: ['other-bases', 'bezier', 'b-spline', 'catmull-rom', 'custom-matrix', 'vertex-shader'],
};

/** The largest number a `step` value may have (the seed lecture's last numbered step). */
export const MAX_NUMBERED_STEP = NUMBERED_STEPS.hermite.length - 1;

/** A `step` value as written: an old number or a step's id. */
export type StepKey = { readonly kind: 'number'; readonly n: number } | { readonly kind: 'id'; readonly id: string };

/** What a step id looks like: lowercase words joined by hyphens (never digits, so never a number). */
export const STEP_ID = /^[a-z]+(-[a-z]+)*$/;

const notAStep = (value: string): string =>
  `${quote(value)} is not a whole number from 0 to ${MAX_NUMBERED_STEP} (digits only), nor the name of a step such as matrix-form`;

/** Read a `step` value's form (errors are fragments without the key, like readInteger's). */
export function readStepKey(value: string): Parsed<StepKey> {
  if (STEP_ID.test(value)) return { ok: true, value: { kind: 'id', id: value } };
  if (!/^[0-9]+$/.test(value)) return { ok: false, errors: [notAStep(value)] };
  const r = readInteger(value, { min: 0, max: MAX_NUMBERED_STEP });
  return r.ok ? { ok: true, value: { kind: 'number', n: r.value } } : r;
}

/**
 * The global step (in `course`) that `lesson` and `step` open; errors are whole sentences naming
 * the step key. Without `lesson` (or lesson=hermite) a number is the seed lecture's 0 … 8; in
 * another lesson a number counts from 1 and no step means its first.
 */
export function stepOfKey(course: Course, lesson: LessonId | undefined, step: StepKey | undefined): Parsed<number> {
  const l = course.lessons.find((x) => x.id === (lesson ?? 'hermite'));
  const name = (id: LessonId) => `the ${(course.lessons.find((x) => x.id === id)?.title ?? id).toLowerCase()} lesson`;
  const fail = (error: string): Parsed<number> => ({ ok: false, errors: [`step: ${error}.`] });
  if (step?.kind === 'id') {
    const n = course.numbers.get(step.id);
    if (n === undefined) return fail(notAStep(step.id));
    const home = course.lessons.find((x) => n >= x.first && n <= x.last);
    if (lesson !== undefined && home !== undefined && home.id !== lesson)
      return fail(`${step.id} is a step of ${name(home.id)}, not of ${name(lesson)}`);
    return { ok: true, value: n };
  }
  const table = NUMBERED_STEPS[l?.id ?? 'hermite'];
  const hermite = l === undefined || l.id === 'hermite';
  const k = step?.n ?? (hermite ? 0 : 1);
  const id = hermite ? table[k] : table[k - 1];
  if (id === undefined) {
    const length = table.length;
    return fail(`${k} is outside 1 … ${length} (${name(l?.id ?? 'hermite')} has ${length} steps)`);
  }
  const n = course.numbers.get(id);
  return n === undefined
    ? fail(`${k} names ${id}, which ${name(l?.id ?? 'hermite')} no longer has`)
    : { ok: true, value: n };
}

/** The `step` value the app writes for global step n (its id), or null for Explore (no key). */
export const stepKeyFor = (course: Course, n: number): string | null => {
  const s = n > 0 ? course.steps[n] : undefined;
  return s ? s.id : null;
};
