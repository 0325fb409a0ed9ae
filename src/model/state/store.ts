/**
 * The store: the only place state changes. UI and renderers read `state` and send intents;
 * listeners are told after every change (and only when something changed).
 */
import { type BasisChoice, choiceExact, customChoice, HERMITE_CHOICE, registeredChoice } from '../bases/basisChoice';
import { fitFrame, handlesInFrame, lessonFrame } from '../canvas/camera';
import { DOTS_OFF, withDots } from '../derivatives/dotsOptions';
import { NO_OVERLAYS, withOverlays } from '../derivatives/overlays';
import { basisSwitchRefusal } from '../exercises/basesExercises';
import { exerciseById } from '../exercises/exercises';
import { NO_PLACED, sameRow, withPlaced } from '../exercises/placedRows';
import { basisStep, LAST_STEP, type LectureStep, lessonOf, modeStep, stepAt } from '../lessons/lecture';
import { DEFAULT_WORKSPACE, defaultWorkspaceFor } from '../lessons/workspaces';
import type { AppState, Intent, LeftScene } from './intents';
import { enteredScene, keptFor, stepOwnScene, stepStartScene, withoutLesson, withoutLessonSteps } from './lessonScenes';
import {
  COORD_LIMIT,
  DEFAULT_GEOMETRY,
  type Scene,
  sceneRows,
  sceneSegment,
  sceneSegmentCount,
  sceneWithEntry,
  sceneWithGeometry,
  WORLD_FRAME,
} from './scene';
import { oneSegmentProblem, withBasis, withBasisRow } from './sceneBasis';
import { sceneEdit } from './sceneEdit';

/** A listener gets the new and the previous state. */
export type Listener = (state: AppState, previous: AppState) => void;

/** A minimal intent store. */
export interface Store {
  readonly state: AppState;
  dispatch(intent: Intent): void;
  subscribe(listener: Listener): () => void;
}

const valid = (v: readonly [number, number]): boolean =>
  Number.isFinite(v[0]) && Number.isFinite(v[1]) && Math.abs(v[0]) <= COORD_LIMIT && Math.abs(v[1]) <= COORD_LIMIT;

/** Apply an intent to a scene; returns the same object when nothing changes or it is invalid. */
export function reduceScene(s: Scene, intent: Intent): Scene {
  switch (intent.type) {
    case 'setEntry': {
      const old = sceneSegment(s)[intent.key];
      if (!valid(intent.value) || (old[0] === intent.value[0] && old[1] === intent.value[1])) return s;
      return sceneWithEntry(s, intent.key, intent.value);
    }
    case 'setU': {
      if (!Number.isFinite(intent.u)) return s;
      const u = Math.min(sceneSegmentCount(s), Math.max(0, intent.u));
      return u === s.u ? s : { ...s, u };
    }
    case 'setMode':
      return intent.mode === s.mode ? s : { ...s, mode: intent.mode };
    case 'setScene':
      return intent.scene;
    case 'setBasis': {
      const r = withBasis(s, intent.basis, intent.keep);
      return r.ok ? r.value : s;
    }
    case 'setBasisRow': {
      const r = withBasisRow(s, intent.row, [intent.value[0], intent.value[1]]);
      return r.ok ? r.value : s;
    }
    case 'spline': {
      const r = sceneEdit(s, intent.edit);
      return r.ok ? r.value : s;
    }
    default:
      return s;
  }
}

function reduceApp(s: AppState, intent: Intent): AppState {
  switch (intent.type) {
    case 'hover':
      return s.hover === intent.handle ? s : { ...s, hover: intent.handle };
    case 'activate':
      return s.active === intent.handle ? s : { ...s, active: intent.handle };
    case 'showWeights':
      return s.showWeights === intent.on ? s : { ...s, showWeights: intent.on };
    case 'play':
      return s.playing === intent.on ? s : { ...s, playing: intent.on };
    case 'setStep': {
      if (!Number.isInteger(intent.step)) return s;
      const step = Math.max(0, Math.min(LAST_STEP, intent.step));
      if (step === s.step) return s;
      const from = leftStepT(s, step);
      return withStepT(from, enterStep(from, step));
    }
    case 'setBasis': {
      // In a lesson step the basis belongs to the step: asking for another moves to the bases
      // step that teaches it (or to Explore, for a basis no step teaches), so the canvas and the
      // step's equations never disagree. Refused switches (a spline of many knots, an exercise
      // that stays in its basis) change nothing.
      if (basisSwitchRefusal(s.exercise, intent.basis.id, intent.keep) !== null) return s;
      const scene = reduceScene(s.scene, intent);
      if (scene === s.scene) return s;
      const want = stepAt(s.step).basis ?? 'hermite';
      if (s.step === 0 || want === 'any' || want === scene.basis.id) return { ...s, scene };
      const step = basisStep(scene.basis.id) ?? 0;
      return { ...s, scene, step, showWeights: step > 0 ? stepAt(step).weights : s.showWeights };
    }
    case 'setMode': {
      // In a lecture step the mode belongs to the step: asking for the other mode moves to the
      // lecture's first step in that mode (Linear → linear interpolation, Hermite from there →
      // Hermite interpolation), so the canvas and the equations never disagree.
      if (s.step === 0 || intent.mode === stepAt(s.step).mode) break;
      const step = modeStep(intent.mode);
      return { ...s, step, showWeights: stepAt(step).weights };
    }
    case 'setFrame': {
      const f = intent.frame;
      const ok = [f.xMin, f.xMax, f.yMin, f.yMax].every(Number.isFinite) && f.xMax > f.xMin && f.yMax > f.yMin;
      return ok ? { ...s, frame: f } : s;
    }
    case 'setSnap':
      return s.snap === intent.on ? s : { ...s, snap: intent.on };
    case 'spline': {
      // A new knot is selected: the tools act on what was just made.
      const scene = reduceScene(s.scene, intent);
      if (scene === s.scene) return s;
      const e = intent.edit;
      const selectedKnot =
        e.type === 'addKnot' ? scene.spline.knots.length - 1 : e.type === 'insertKnot' ? e.segment + 1 : s.selectedKnot;
      return { ...s, scene, selectedKnot };
    }
    case 'selectKnot':
      if (!Number.isInteger(intent.knot) || !s.scene.spline.knots[intent.knot]) return s;
      return s.selectedKnot === intent.knot ? s : { ...s, selectedKnot: intent.knot };
    case 'setWorkspace':
      return s.workspace === intent.workspace ? s : { ...s, workspace: intent.workspace };
    case 'setProjector':
      return s.projector === intent.on ? s : { ...s, projector: intent.on };
    // De Casteljau's construction and its halves are views of the segment under u: no scene changes.
    case 'casteljau':
      return s.casteljau === intent.on ? s : { ...s, casteljau: intent.on };
    case 'casteljauHalves':
      return s.casteljauHalves === intent.on ? s : { ...s, casteljauHalves: intent.on };
    // The dots and Play's pace are views too (dotsOptions.ts).
    case 'setDots': {
      const dots = withDots(s.dots, intent.on, intent.count);
      return dots === s.dots ? s : { ...s, dots };
    }
    case 'setPlayBy':
      return s.playBy === intent.by || (intent.by !== 't' && intent.by !== 'arc') ? s : { ...s, playBy: intent.by };
    case 'overlays': {
      const overlays = withOverlays(s.overlays, intent.change);
      return overlays === s.overlays ? s : { ...s, overlays };
    }
    case 'setExercise': {
      if (s.exercise === intent.id) return s;
      // Exercises are Hermite curves: opened from the linear step, they go to their own step; a
      // splines exercise opened during the seed lecture (or the other way round) goes to its lesson.
      const home = exerciseById(intent.id)?.step ?? s.step;
      const elsewhere = stepAt(s.step).mode !== stepAt(home).mode || lessonOf(s.step) !== lessonOf(home);
      const step = s.step > 0 && elsewhere ? home : s.step;
      return { ...s, exercise: intent.id, step };
    }
    case 'load': {
      const step = Number.isInteger(intent.step) ? Math.max(0, Math.min(LAST_STEP, intent.step)) : 0;
      const showWeights = step > 0 ? stepAt(step).weights : s.showWeights;
      // A link carries the scene of its step's lesson only: the lesson on screen until now keeps
      // its scene; an autosave brings every lesson's back (savedWork.ts).
      const here = lessonOf(s.step).id;
      const there = lessonOf(step).id;
      const lessons =
        intent.lessons ??
        (here === there ? s.lessonScenes : { ...s.lessonScenes, [here]: { scene: s.scene, step: s.step } });
      const scene = loadedScene(intent.scene, step, here === there ? undefined : lessons[there]);
      const lessonScenes = withoutLesson(lessons, there);
      const workspace = intent.workspace ?? defaultWorkspaceFor(intent.scene);
      return {
        ...s,
        scene,
        step,
        projector: intent.projector,
        exercise: intent.exercise,
        showWeights,
        lessonScenes,
        workspace,
        casteljau: intent.casteljau ?? s.casteljau,
        dots: intent.dots ?? s.dots,
        playBy: intent.playBy ?? s.playBy,
        overlays: intent.overlays ?? s.overlays,
        // A link opens a step with its own t at the link's t (link.ts: the step's when it gives
        // none) and in the step's view; there is no earlier t of the lesson to give back.
        frame: step > 0 ? stepView(scene, stepAt(step).view, s.frame) : s.frame,
        beforeStepT: null,
      };
    }
    case 'resetLesson': {
      // The lesson as it starts, for a lecturer after a rehearsal: the step's own curve, else the
      // lesson's first; the other steps' curves are set up again when they are entered.
      const scene = stepStartScene(s.step);
      return { ...s, scene, lessonScenes: withoutLessonSteps(s.lessonScenes, lessonOf(s.step).id) };
    }
  }
  const scene = reduceScene(s.scene, intent);
  return scene === s.scene ? s : { ...s, scene };
}

/** Step `step` entered from `s` (the same step number checked by the caller): mode, weights, scene and view. */
function enterStep(s: AppState, step: number): AppState {
  // A lecture step decides the mode and the weights diagram; leaving to explore keeps what is
  // on screen. Each lesson keeps its own scene, and a step with its own curve sets it up
  // (lessonScenes.ts).
  const showWeights = step > 0 ? stepAt(step).weights : s.showWeights;
  const moved = enteredScene(s.scene, s.lessonScenes, s.step, step);
  const entered = { ...s, step, showWeights, scene: moved.scene, lessonScenes: moved.lessons };
  // A bases step shows every row of G (they can lie outside the lecture's view); leaving the
  // lesson returns to the lecture's view when the handles fit it.
  const bases = lessonOf(step).id === 'bases';
  const leaving = !bases && s.step > 0 && lessonOf(s.step).id === 'bases';
  if (step === 0 || !(bases || leaving)) return entered;
  return { ...entered, frame: lessonFrame(stepMode(entered).scene, s.frame, bases) };
}

/**
 * Leaving a step with its own t for step `to`: another lesson step gets back the t and view the
 * lesson had before (a lecturer who scrubbed t in step 7, looked at step 8 and went back finds
 * step 7 as they left it, and the lesson kept on leaving it holds that t); Explore keeps what is
 * on screen, as it always does.
 */
function leftStepT(s: AppState, to: number): AppState {
  const was = s.beforeStepT;
  if (was === null || (to > 0 && stepAt(to).t !== undefined)) return s;
  if (to === 0) return { ...s, beforeStepT: null };
  return { ...s, scene: reduceScene(s.scene, { type: 'setU', u: was.u }), frame: was.frame, beforeStepT: null };
}

/**
 * A step with its own t (LectureStep.t) opens at it, in its own view, on every entry (clicker,
 * menu, embed API): like a slide, it looks the same each time it is shown, whatever t was
 * scrubbed to there before. The t and view it replaces are kept for leftStepT.
 */
function withStepT(from: AppState, next: AppState): AppState {
  const own = next.step > 0 ? stepAt(next.step) : null;
  if (own?.t === undefined) return next;
  const beforeStepT = from.beforeStepT ?? { u: next.scene.u, frame: next.frame };
  const scene = reduceScene(next.scene, { type: 'setU', u: own.t });
  return { ...next, scene, frame: stepView(scene, own.view, next.frame), beforeStepT };
}

/** A step's own view for `scene`: `view` when every handle is inside it, else the handles' fit (none hides). */
const stepView = (scene: Scene, view: LectureStep['view'], frame: AppState['frame']): AppState['frame'] =>
  view === undefined ? frame : handlesInFrame(scene, view) ? view : fitFrame(scene);

/**
 * The scene a link or a file opens in step `step`: its own spline and rule, except that the
 * lecture's lone segment (fewer than 3 knots, what a bare `#step=neighbours` holds; in a bases
 * step the lecture's curve, what a bare `#step=b-spline` holds) becomes what the clicker shows there: the lesson's scene as it was left (`left`, see keptFor), else the
 * step's own curve.
 */
function loadedScene(scene: Scene, step: number, left: LeftScene | undefined): Scene {
  const own = step === 0 ? null : stepOwnScene(step);
  if (!own) return scene;
  // A splines step (it has a rule) holds many knots; a bases step holds the lesson's arch, and the
  // lecture's own curve is what a bare `#step=b-spline` holds (basesSteps.ts).
  const splines = stepAt(step).rule !== undefined;
  const bare = splines ? scene.spline.knots.length < 3 : isLectureCurve(scene);
  if (!bare) return scene;
  const shown = keptFor(left, step) ?? own;
  // a bases step keeps the link's t (its own t when the link gives none), as its clicker does
  return splines ? shown : reduceScene(shown, { type: 'setU', u: scene.u });
}

/** Is `scene` the lecture's curve as a link without scene keys opens it (its default segment, in Hermite)? */
function isLectureCurve(scene: Scene): boolean {
  const { knots, closed, rule } = scene.spline;
  if (scene.basis.id !== 'hermite' || knots.length !== 2 || closed || rule.kind !== 'manual') return false;
  const g = sceneSegment(scene);
  const d = DEFAULT_GEOMETRY;
  const same = (a: readonly number[], b: readonly number[]) => a[0] === b[0] && a[1] === b[1];
  return same(g.p0, d.p0) && same(g.p1, d.p1) && same(g.dp0, d.dp0) && same(g.dp1, d.dp1);
}

/**
 * The one invariant between the lecture and the scene: in a lecture step the scene is drawn in
 * the step's mode, whatever put it there (a preset, a link, an import, undo, an exercise).
 */
function stepMode(s: AppState): AppState {
  if (s.step === 0) return s;
  const st = stepAt(s.step);
  const mode = st.mode;
  // The seed lecture and the splines lesson teach the Hermite basis, each bases step its own: a
  // scene in another basis (a link, an import, undo) is shown in the step's basis, the same curve.
  const scene = stepBasis(s.scene.mode === mode ? s.scene : { ...s.scene, mode }, st.basis);
  return scene === s.scene ? s : { ...s, scene };
}

/**
 * The scene shown in a step's basis (see LectureStep.basis), keeping the curve: Hermite when the
 * step names none, any basis for 'any', a typed matrix for 'custom' (the current M, typed: the
 * same curve). A spline of many knots becomes its segment under u first (other bases hold one).
 */
function stepBasis(scene: Scene, want: LectureStep['basis']): Scene {
  const choice = stepBasisChoice(scene, want);
  if (!choice) return scene;
  const lone =
    oneSegmentProblem(scene) === null || choice.id === 'hermite'
      ? scene
      : sceneWithGeometry(scene, sceneSegment(scene));
  const r = withBasis(lone, choice, 'curve');
  return r.ok ? r.value : scene;
}

/**
 * The basis a step asking for `want` shows `scene` in, or null when it keeps the scene's (see
 * stepBasis): what a step change will typeset, known before the key (panels.ts typesets it ahead).
 */
export function stepBasisChoice(scene: Scene, want: LectureStep['basis']): BasisChoice | null {
  const id = want ?? 'hermite';
  if (id === 'any' || scene.basis.id === id) return null;
  if (id === 'hermite') return HERMITE_CHOICE;
  if (id !== 'custom') return registeredChoice(id);
  const typed = customChoice(choiceExact(scene.basis));
  return typed.ok ? typed.value : null;
}
/** The selected knot stays a knot of the spline (a deleted last knot moves the selection down). */
function selectionInRange(s: AppState): AppState {
  const k = Math.min(s.selectedKnot, s.scene.spline.knots.length - 1);
  return k === s.selectedKnot ? s : { ...s, selectedKnot: k };
}

/** Apply an intent to the whole app state (same object when nothing changes). */
export function reduce(s: AppState, intent: Intent): AppState {
  const next = reduceApp(s, intent);
  // A row typed as it already is changes no scene, but the student placed it.
  if (next === s && intent.type === 'setBasisRow') return placedFor(s, intent, s);
  return next === s
    ? s
    : placedFor(s, intent, selectionInRange(stepMode(intent.type === 'load' ? next : splineAsked(s, next))));
}

/**
 * Keep the rows the user placed (placedRows.ts) for the exercise open: a row edit in the same basis
 * adds its value as the scene now holds it (a value typed as it already is, too); opening or closing an exercise forgets them. Every
 * other path that changes the rows (a step's basis conversion, a link, an import, undo) adds none.
 */
function placedFor(prev: AppState, intent: Intent, next: AppState): AppState {
  if (next.exercise === null || next.exercise !== prev.exercise)
    return next.placedRows === NO_PLACED ? next : { ...next, placedRows: NO_PLACED };
  if (intent.type !== 'setBasisRow' || next.scene.basis.id !== prev.scene.basis.id) return next;
  // only a value the scene took (a refused one, beyond the limits, places nothing)
  const row = sceneRows(next.scene)[intent.row];
  return row && sameRow(row, intent.value)
    ? { ...next, placedRows: withPlaced(next.placedRows, intent.row, row) }
    : next;
}

/**
 * A scene that grows past the lecture's two knots (a knot added, a spline opened) without a step
 * change is the user asking for a spline: Explore's side column turns to the Spline workspace, where its controls are
 * (a link or a saved session says its own workspace: `load` sets it).
 */
function splineAsked(prev: AppState, next: AppState): AppState {
  // A step's own scene is the lesson's, not the user asking (and the step picks its own panels):
  // only a scene that grows while the step stays put opens the workspace.
  return next.step === prev.step && opensSplineWorkspace(prev, next.scene) && next.workspace !== 'spline'
    ? { ...next, workspace: 'spline' }
    : next;
}

/** Whether `scene` replacing `state`'s grows past the lecture's two knots (see splineAsked). */
export const opensSplineWorkspace = (state: AppState, scene: Scene): boolean =>
  state.scene.spline.knots.length <= 2 && scene.spline.knots.length > 2;

/** The app state around a scene, with no interaction going on. */
export const initialState = (scene: Scene): AppState => ({
  scene,
  hover: null,
  active: null,
  showWeights: false,
  playing: false,
  step: 0,
  projector: false,
  exercise: null,
  frame: WORLD_FRAME,
  snap: false,
  selectedKnot: 0,
  workspace: DEFAULT_WORKSPACE,
  lessonScenes: {},
  placedRows: NO_PLACED,
  casteljau: false,
  casteljauHalves: false,
  dots: DOTS_OFF,
  playBy: 't',
  overlays: NO_OVERLAYS,
  beforeStepT: null,
});

/** Create a store holding `initial`. */
export function createStore(initial: AppState): Store {
  let state = initial;
  const listeners = new Set<Listener>();
  return {
    get state() {
      return state;
    },
    dispatch(intent) {
      const previous = state;
      const next = reduce(state, intent);
      if (next === previous) return;
      state = next;
      for (const l of listeners) l(state, previous);
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
