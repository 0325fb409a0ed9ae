/**
 * Each lesson's own scene (docs/lessons.md): the scene a lesson was left with is kept under its
 * id, so coming back (clicker, link, menu) shows it as the user left it; a step that sets up its
 * own curve (a `start` in its record) shows that curve however it is reached, so the clicker and
 * the step's link agree. Pure: the store (store.ts) applies these on 'setStep', 'load' and
 * 'resetLesson'.
 */
import { lessonById, lessonOf, stepAt } from '../lessons/lecture';
import type { LessonId } from '../lessons/lessonStep';
import type { LeftScene, LessonScenes } from './intents';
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
  const kept: LessonScenes = crossing ? withoutLesson({ ...lessons, [left]: { scene, step: from } }, entered) : lessons;
  if (to === 0) return { scene, lessons: kept };
  const own = stepOwnScene(to);
  if (crossing) return { scene: keptFor(lessons[entered], to) ?? own ?? lessonStartScene(entered), lessons: kept };
  const shared = own !== null && stepAt(from).start === stepAt(to).start;
  return { scene: own && !shared ? own : withStepRule(scene, to), lessons: kept };
}

/** `lessons` without lesson `id`'s entry (it is on screen). */
export function withoutLesson(lessons: LessonScenes, id: LessonId): LessonScenes {
  if (!(id in lessons)) return lessons;
  const { [id]: _on, ...rest } = lessons;
  return rest;
}
