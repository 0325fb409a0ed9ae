/**
 * Each lesson's own scene (docs/lessons.md): the scene a lesson was left with is kept under its
 * id, so coming back (clicker, link, menu) shows it as the user left it; a step that sets up its
 * own curve (a `start` in its record) shows that curve however it is reached, so the clicker and
 * the step's link agree; once the user has edited it, coming back to it (within the session, or
 * after a reload: the kept scenes are saved with the work) shows their edits, kept under the step's
 * StepSceneKey; "Reset lesson" forgets them all. Pure: the store (store.ts) applies these on 'setStep', 'load' and
 * 'resetLesson'.
 */
import { lessonById, lessonOf, stepAt, stepNumber } from '../lessons/lecture';
import type { LessonId } from '../lessons/lessonStep';
import type { LeftScene, LessonScenes, StepSceneKey } from './intents';
import { defaultScene, type Scene, splineScene } from './scene';
import { sceneEdit } from './sceneEdit';

/** The parameter a step's own spline opens at (the first segment's middle). */
const START_U = 0.5;

/** `scene` under the rule step `step` teaches (a manual rule bakes the tangents in, so nothing jumps). */
export function withStepRule(scene: Scene, step: number): Scene {
  const rule = stepAt(step).rule;
  if (step === 0 || !rule) return scene;
  const r = sceneEdit(scene, { type: 'setRule', rule });
  return r.ok ? r.value : scene;
}

/** The scene a step sets up itself (its record's start spline under its rule), or null for none. */
export function stepOwnScene(step: number): Scene | null {
  const start = step > 0 ? stepAt(step).start : undefined;
  return start ? withStepRule(splineScene(start, START_U, 'hermite'), step) : null;
}

/** How lesson `id` starts: its first step's own scene, else the lecture's curve. */
export function lessonStartScene(id: LessonId): Scene {
  const lesson = lessonById(id);
  for (let n = lesson.first; n <= lesson.last; n++) {
    const own = stepOwnScene(n);
    if (own) return own;
  }
  return defaultScene();
}

/** How the current step of a lesson starts over ("Reset lesson"): its own scene, else the lesson's start. */
export const stepStartScene = (step: number): Scene =>
  stepOwnScene(step) ?? (step === 0 ? defaultScene() : lessonStartScene(lessonOf(step).id));

/**
 * The key step `step`'s own curve is kept under (the first step sharing its start), or null for a
 * step that sets up none.
 */
export function stepSceneKey(step: number): StepSceneKey | null {
  const start = step > 0 ? stepAt(step).start : undefined;
  if (start === undefined) return null;
  let first = step;
  const lesson = lessonOf(step);
  while (first > lesson.first && stepAt(first - 1).start === start) first--;
  return `step-${stepAt(first).id}`;
}

/** The step a StepSceneKey names (its first step), or undefined for a key that names none. */
export function stepOfSceneKey(key: string): number | undefined {
  if (!key.startsWith('step-')) return undefined;
  const n = stepNumber(key.slice(5));
  return n !== undefined && n > 0 && stepSceneKey(n) === key ? n : undefined;
}

/** `lessons` with `scene` kept as step `step`'s own curve left (unchanged for a step without one). */
function keepStep(lessons: LessonScenes, step: number, scene: Scene): LessonScenes {
  const key = stepSceneKey(step);
  return key ? { ...lessons, [key]: { scene, step } } : lessons;
}

/** The user's edits of step `to`'s own curve, if kept, and `lessons` without them (they go on screen). */
function takeStep(lessons: LessonScenes, to: number): { scene: Scene | null; lessons: LessonScenes } {
  const key = stepSceneKey(to);
  const left = key ? lessons[key] : undefined;
  if (!key || !left) return { scene: null, lessons };
  const { [key]: _on, ...rest } = lessons;
  return { scene: withStepRule(left.scene, to), lessons: rest };
}

/**
 * The scene a lesson left with `left` shows again on entering step `to`: the kept scene, unless
 * `to` sets up its own curve and the scene was left at a step with another one (the clicker then
 * shows the step's curve, as its link does).
 */
export function keptFor(left: LeftScene | undefined, to: number): Scene | null {
  if (!left) return null;
  const own = stepAt(to).start;
  return own === undefined || stepAt(left.step).start === own ? withStepRule(left.scene, to) : null;
}

/**
 * The scene on moving from step `from` to step `to` with `scene` on screen, and the lesson scenes
 * kept: the lesson left keeps its scene; a lesson entered shows its kept scene (keptFor), or the
 * step's own curve, or how the lesson starts; within a lesson a step with its own curve sets it
 * up, unless the step before shares it (joins → continuity keeps the edits). Explore keeps what
 * is on screen.
 */
export function enteredScene(
  scene: Scene,
  lessons: LessonScenes,
  from: number,
  to: number,
): { readonly scene: Scene; readonly lessons: LessonScenes } {
  const left = lessonOf(from).id;
  const entered = lessonOf(to).id;
  const crossing = left !== entered;
  if (to === 0)
    return {
      scene,
      lessons: crossing ? withoutLesson({ ...lessons, [left]: { scene, step: from } }, entered) : lessons,
    };
  const own = stepOwnScene(to);
  if (crossing) {
    const kept = withoutLesson({ ...lessons, [left]: { scene, step: from } }, entered);
    const back = keptFor(lessons[entered], to);
    if (back) return { scene: back, lessons: kept };
    // The lesson was left at a step with another curve: that step keeps it, for when it comes back.
    const was = lessons[entered];
    const parked = was ? keepStep(kept, was.step, was.scene) : kept;
    const mine = takeStep(parked, to);
    return { scene: mine.scene ?? own ?? lessonStartScene(entered), lessons: mine.lessons };
  }
  const shared = own !== null && stepAt(from).start === stepAt(to).start;
  if (!own || shared) return { scene: withStepRule(scene, to), lessons };
  // Another curve of the lesson: the one left is kept for its step, the one entered is the user's
  // edits of it if they were kept (this session, or the autosave), else the step's own.
  const mine = takeStep(keepStep(lessons, from, scene), to);
  return { scene: mine.scene ?? own, lessons: mine.lessons };
}

/** `lessons` without lesson `id`'s scenes: its own and its steps' ("Reset lesson"). */
export function withoutLessonSteps(lessons: LessonScenes, id: LessonId): LessonScenes {
  const lesson = lessonById(id);
  const out: { -readonly [K in keyof LessonScenes]: LessonScenes[K] } = {};
  let dropped = false;
  for (const [key, left] of Object.entries(lessons)) {
    const step = stepOfSceneKey(key) ?? Number.NaN;
    if (key === id || (step >= lesson.first && step <= lesson.last)) dropped = true;
    else out[key as keyof LessonScenes] = left;
  }
  return dropped ? out : lessons;
}

/** `lessons` without lesson `id`'s entry (it is on screen). */
export function withoutLesson(lessons: LessonScenes, id: LessonId): LessonScenes {
  if (!(id in lessons)) return lessons;
  const { [id]: _on, ...rest } = lessons;
  return rest;
}
