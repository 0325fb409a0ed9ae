/**
 * What the app's state is and what may be asked of it: the types the store (store.ts) applies and
 * every reader (canvas, panels, renderers) and writer of intents shares. Types only, so that any
 * model module may name an intent without importing the store.
 */
import type { GeometryKey } from '../../math/hermite';
import type { WorldFrame } from '../../math/space';
import type { BasisChoice } from '../bases/basisChoice';
import type { HandleId } from '../canvas/handleId';
import type { DotsOptions, PlayBy } from '../derivatives/dotsOptions';
import type { DerivOverlays } from '../derivatives/overlays';
import type { ExerciseId } from '../exercises/exercises';
import type { PlacedRows } from '../exercises/placedRows';
import type { LessonId } from '../lessons/lessonId';
import type { WorkspaceId } from '../lessons/workspaceId';
import type { Mode, Scene } from './scene';
import type { BasisKeep } from './sceneBasis';
import type { SplineEdit } from './sceneEdit';

/** A lesson's scene as the user left it, and the step it was left at (lessonScenes.ts). */
export interface LeftScene {
  readonly scene: Scene;
  readonly step: number;
}

/**
 * Where a step that sets up its own curve keeps the user's edits of it: `step-<id>`, id the stable
 * id of the first step of those that share that curve (lessonScenes.ts), so a step inserted into a
 * lesson later never moves the edits kept in an autosave onto another step.
 */
export type StepSceneKey = `step-${string}`;

/**
 * The scenes not on screen: each lesson's as it was left, by lesson id (the one on screen is
 * `AppState.scene`), and each own-curve step's as it was left, by StepSceneKey (lessonScenes.ts).
 */
export type LessonScenes = Readonly<Partial<Record<LessonId | StepSceneKey, LeftScene>>>;

/** Everything on screen: the scene (saved, shared) and the interaction around it (not saved). */
export interface AppState {
  readonly scene: Scene;
  /** The handle under the pointer, for hover feedback. */
  readonly hover: HandleId | null;
  /** The handle being dragged. */
  readonly active: HandleId | null;
  /** Show H0·p0, H1·p1, H2·p′0, H3·p′1 tip to tail on the canvas. */
  readonly showWeights: boolean;
  /** t is animating. */
  readonly playing: boolean;
  /** Lecture step 1..8, or 0 for free exploration. */
  readonly step: number;
  /** Projector mode: high contrast, large maths, thick curve, no chrome. */
  readonly projector: boolean;
  /** The open exercise, if any. */
  readonly exercise: ExerciseId | null;
  /** The world rectangle the canvas shows (zoom and pan; see camera.ts). */
  readonly frame: WorldFrame;
  /** Drags snap handles to the grid. */
  readonly snap: boolean;
  /**
   * The knot the spline tools act on (Delete, the join menu, the rule's formula): the last knot
   * clicked, focused or added. Always a knot of the scene's spline (kept in range by `reduce`).
   */
  readonly selectedKnot: number;
  /** Explore's workspace in the side column (a lecture step shows its own; see workspaces.ts). */
  readonly workspace: WorkspaceId;
  /** The scene each lesson not on screen was left with (lessonScenes.ts; saved with the work). */
  readonly lessonScenes: LessonScenes;
  /** The rows of G the user placed while the open exercise runs (placedRows.ts; not saved). */
  readonly placedRows: PlacedRows;
  /** De Casteljau's construction at t is drawn and listed (docs/bases.md; `casteljau=1` in links). */
  readonly casteljau: boolean;
  /** With the construction: the two halves' control polygons (a view; not saved). */
  readonly casteljauHalves: boolean;
  /** The equal-t and equal-distance dots on the canvas (docs/derivatives.md; `dots=1&dotsN=` in links). */
  readonly dots: DotsOptions;
  /** Play by t, or at constant speed along the curve (`play=arc` in links). */
  readonly playBy: PlayBy;
  /** The Derivatives workspace's canvas overlays: comb, osculating circle, bounding box (overlays.ts). */
  readonly overlays: DerivOverlays;
  /**
   * While a step with its own t is on screen (LectureStep.t): the t (u) and view its lesson had
   * when it was entered, given back on leaving it for another step (store.ts); else null. Not saved.
   */
  readonly beforeStepT: { readonly u: number; readonly frame: WorldFrame } | null;
}

/** Something the user (or a test) wants to happen. */
export type Intent =
  | { readonly type: 'setEntry'; readonly key: GeometryKey; readonly value: readonly [number, number] }
  /** The parameter u (for the lecture's one segment, t). */
  | { readonly type: 'setU'; readonly u: number }
  | { readonly type: 'setMode'; readonly mode: Mode }
  /** Show the segment in another basis, keeping the curve (rows converted) or the numbers (see sceneBasis.ts). */
  | { readonly type: 'setBasis'; readonly basis: BasisChoice; readonly keep: BasisKeep }
  /** Row `row` (0 … 3) of the segment's G in the active basis (a Bézier control point, a B-spline point, …). */
  | { readonly type: 'setBasisRow'; readonly row: number; readonly value: readonly [number, number] }
  /** A spline edit (knots, joins, rule, closed; see sceneEdit.ts): refused edits change nothing. */
  | { readonly type: 'spline'; readonly edit: SplineEdit }
  | { readonly type: 'setScene'; readonly scene: Scene }
  | { readonly type: 'hover'; readonly handle: HandleId | null }
  | { readonly type: 'activate'; readonly handle: HandleId | null }
  | { readonly type: 'showWeights'; readonly on: boolean }
  | { readonly type: 'play'; readonly on: boolean }
  | { readonly type: 'setStep'; readonly step: number }
  | { readonly type: 'setProjector'; readonly on: boolean }
  | { readonly type: 'setExercise'; readonly id: ExerciseId | null }
  | { readonly type: 'setFrame'; readonly frame: WorldFrame }
  | { readonly type: 'setSnap'; readonly on: boolean }
  | { readonly type: 'selectKnot'; readonly knot: number }
  | { readonly type: 'setWorkspace'; readonly workspace: WorkspaceId }
  /** De Casteljau's construction on or off, and its two halves (views: the scene stays). */
  | { readonly type: 'casteljau'; readonly on: boolean }
  | { readonly type: 'casteljauHalves'; readonly on: boolean }
  /** The dots on or off and/or their count (a count outside DOTS_MIN … DOTS_MAX changes nothing). */
  | { readonly type: 'setDots'; readonly on?: boolean; readonly count?: number }
  | { readonly type: 'setPlayBy'; readonly by: PlayBy }
  /** Turn the curvature overlays on or off, or set the comb scale (views: the scene stays). */
  | { readonly type: 'overlays'; readonly change: Partial<DerivOverlays> }
  /** The current lesson's scene back to how the lesson starts (one undo step). */
  | { readonly type: 'resetLesson' }
  /** Everything a link or saved session holds, at once (one undo step). */
  | {
      readonly type: 'load';
      readonly scene: Scene;
      readonly step: number;
      readonly projector: boolean;
      readonly exercise: ExerciseId | null;
      /** Absent: the scene's own (workspaces.ts, defaultWorkspaceFor). */
      readonly workspace?: WorkspaceId;
      /** Every other lesson's scene (an autosave); absent: a link, which carries its own lesson's only. */
      readonly lessons?: LessonScenes;
      /** De Casteljau's construction (`casteljau=1`); absent: as it is. */
      readonly casteljau?: boolean;
      /** The dots (`dots=`, `dotsN=`) and Play's pace (`play=`); absent: as they are. */
      readonly dots?: DotsOptions;
      readonly playBy?: PlayBy;
      /** The curvature overlays (`comb=1`, `osc=1`, `bbox=1`, `combScale=`); absent: as they are. */
      readonly overlays?: DerivOverlays;
    };
