/**
 * What a lesson step is: one record holding everything the step says and shows — its stable id,
 * title, sentence, mode, canvas switches, panels, the rule or basis it enforces, and its
 * equations as TeX and as speech. A lesson is a readonly list of these records
 * (hermiteSteps.ts, splineSteps.ts, basesSteps.ts); lecture.ts derives the step numbers, the
 * clicker order and the lookups from the lists, so adding a step is adding a record.
 */
import type { Mat4 } from '../../math/hermite';
import type { WorldFrame } from '../../math/space';
import type { TangentRule } from '../../math/splineRules';
import type { ChoiceId } from '../bases/basisChoice';
import type { Spline } from '../spline/spline';
import type { Mode } from '../state/scene';
import type { LectureTex } from './lectureTex';
import type { LessonId } from './lessonId';
import type { Speech } from './speechWords';

/** Panels a step can point at. */
export type PanelId =
  | 'step'
  | 'basis'
  | 'coords'
  | 'matrix'
  | 'coef'
  | 'geometry'
  | 'bases'
  | 'custom'
  | 'forms'
  | 'shader'
  | 'derivatives';

/** Every panel id, in the page's order (the `panels=` link key takes these). */
export const PANEL_IDS: readonly PanelId[] = [
  'step',
  'basis',
  'coords',
  'geometry',
  'bases',
  'custom',
  'matrix',
  'coef',
  'forms',
  'shader',
  'derivatives',
];

export type { LessonId } from './lessonId';

/**
 * The Derivatives panel's views a step can show one by one (docs/derivatives.md): the
 * derivative's matrix form, the readouts |p′|, s, length and κ, the features list, and the
 * hodograph, speed and κ plots. The panel's controls (the dots' and overlays' toggles) are not
 * among them: in a step the record decides what the canvas draws (`dots`, `overlays`).
 */
export type DerivativeView = 'matrix' | 'readouts' | 'features' | 'hodograph' | 'speed' | 'kappa';

/** Every derivative view, in the panel's order (Explore's Derivatives workspace shows them all). */
export const DERIVATIVE_VIEWS: readonly DerivativeView[] = [
  'matrix',
  'readouts',
  'features',
  'hodograph',
  'speed',
  'kappa',
];

/** One step, whole. */
export interface LectureStep {
  /**
   * The step's name in links (`step=matrix-form`): lowercase words joined by hyphens, unique
   * across all lessons, never a number, and never renamed (links and saved work name it).
   */
  readonly id: string;
  readonly title: string;
  /** One sentence for the lecturer to say (shown under the title). */
  readonly say: string;
  readonly mode: Mode;
  /** Canvas: the tangent arrows and handles, the moving point p(t) and its tangent, the weights. */
  readonly tangents: boolean;
  readonly movingPoint: boolean;
  readonly weights: boolean;
  /**
   * The panels this step shows. In a lecture step the side column holds only the step (its TeX
   * carries all of the slide's maths); under the canvas only these plots show, in a row of fixed
   * height, so the canvas never moves between steps. (The Geometry table stays as an input tool
   * in normal mode; Explore shows everything.)
   */
  readonly focus: readonly PanelId[];
  /** Splines lesson only: the rule the step teaches (set on entering the step). */
  readonly rule?: TangentRule;
  /**
   * Splines lesson only: the step's panel shows its rule's parameter (cardinal c, Catmull-Rom α)
   * as a slider, so the lecturer can change what the step talks about live.
   */
  readonly ruleControl?: boolean;
  /**
   * The spline the step starts from (lessonScenes.ts): a splines step's when the scene is the
   * lecture's single segment, a bases step's (the lesson's one arch) in place of the lecture's curve.
   */
  readonly start?: Spline;
  /**
   * Bases lesson only: the basis the step shows (set on entering it, keeping the curve). Steps
   * without one teach the Hermite basis, and show any other basis as Hermite.
   */
  readonly basis?: ChoiceId | 'any';
  /**
   * Bases lesson: the step draws de Casteljau's construction at t (casteljauMarks.ts), and with
   * 'halves' the two halves' control polygons too, whatever the toggles say.
   */
  readonly casteljau?: 'construction' | 'halves';
  /**
   * The step marks and names the curve's features on the canvas (cusp, inflection, loop, extrema;
   * derivatives/featureLabels.ts), as the Derivatives workspace does, whatever workspace it shows.
   */
  readonly features?: boolean;
  /**
   * The Derivatives panel's views the step shows when it focuses 'derivatives' (absent: all of
   * them, the panel whole); stepViews.ts reads it, the panel shows exactly those.
   */
  readonly derivatives?: readonly DerivativeView[];
  /**
   * The equal-t and equal-distance dots the step draws, `n` of each (2 … 64): the step's own, so
   * they show whatever Explore's toggle says (stepViews.ts reads this and the toggles alike).
   */
  readonly dots?: StepDots;
  /** The curvature overlays the step draws (comb, osculating circle at t, tight box), whatever the toggles say. */
  readonly overlays?: StepOverlays;
  /**
   * The t the step opens at (the lecture's one segment), on every entry — clicker, link, menu —
   * unless a link gives its own t; the lesson's t comes back on leaving it (store.ts, 'setStep').
   */
  readonly t?: number;
  /** The world rectangle the step opens in (with its t): its drawing reads there (camera.ts fits handles outside it). */
  readonly view?: WorldFrame;
  /**
   * The step's equations with live slots, from the lecture's matrix M (the app passes the
   * Hermite matrix; tests pass others to show nothing is hand-typed). `prefix` makes the slot
   * ids unique on the page; lecture.ts hands it out (`lessonStepTex`).
   */
  readonly tex: (m: Mat4, prefix: string) => LectureTex;
  /** The same equations as sentences, parallel to `tex`. */
  readonly speech: (m: Mat4) => Speech;
}

/**
 * The dots a step draws: `n` at equal steps of t and `n` at equal arc length; with `arc`, Play
 * moves the point at constant speed (by arc length) in the step, else by equal steps of t.
 */
export interface StepDots {
  readonly n: number;
  readonly arc?: boolean;
}

/** The overlays a step draws (absent: off) and the comb's scale (absent: the toggles' default). */
export interface StepOverlays {
  readonly comb?: boolean;
  readonly osc?: boolean;
  readonly bbox?: boolean;
  readonly combScale?: number;
}

/** Alias: every lesson's steps are the same kind of record. */
export type LessonStep = LectureStep;

/** A lesson as written: its link name, title, slot-id prefix and its steps in order. */
export interface LessonSpec {
  readonly id: LessonId;
  readonly title: string;
  /** Slot ids of its steps are `${slotPrefix}${global number}-k` (st, sp, bs: as they have always been). */
  readonly slotPrefix: string;
  readonly steps: readonly LectureStep[];
}

/**
 * The `tex` and `speech` fields of a step whose equations are built side by side by one function
 * (the splines and bases lessons): each field builds and keeps its half.
 */
export const sideBySide = (
  build: (prefix: string) => { readonly tex: LectureTex; readonly speech: Speech },
): Pick<LectureStep, 'tex' | 'speech'> => ({
  tex: (_m, prefix) => build(prefix).tex,
  speech: () => build('speech').speech,
});
