/**
 * The lessons, step by step. Steps 1–8 are the seed lecture in the order of the slides (CS 418
 * "Hermite Curves"); steps 9–13 are the second lesson, Splines, which goes on from the last slide
 * with the same navigation and clicker keys. Step 0 is free exploration with everything on. Each
 * step says what the canvas shows and which panel to look at; a spline step also names the tangent
 * rule it teaches and the spline it starts from when the canvas holds only the lecture's segment.
 */
import type { TangentRule } from '../../math/splineRules';
import type { ChoiceId } from '../bases/basisChoice';
import { knotOf, type Spline } from '../spline/spline';
import type { Mode } from '../state/scene';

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
  | 'shader';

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
];

/** What one step shows. */
export interface LectureStep {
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
  /** Splines lesson only: the spline to start from when the scene is the lecture's single segment. */
  readonly start?: Spline;
  /**
   * Bases lesson only: the basis the step shows (set on entering it, keeping the curve). Steps
   * without one teach the Hermite basis, and show any other basis as Hermite.
   */
  readonly basis?: ChoiceId | 'any';
}

const knot = knotOf;

/**
 * The splines lesson's curve: three knots, the middle one a C0 corner (in and out differ), so
 * step 9 shows two segments meeting and step 10 has something to repair.
 */
const JOIN_START: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [knot([-1.6, -0.6], [1.5, 2]), knot([0, 0.4], [2, 0.5], [1, -1.5]), knot([1.6, -0.4], [1.5, 1])],
};

/** Five knots for the neighbour rules (steps 11–12): a wave. */
const WAVE_START: Spline = {
  closed: false,
  rule: { kind: 'catmull-rom', alpha: 0 },
  knots: [
    knot([-1.8, -0.5], [0, 0]),
    knot([-0.9, 0.6], [0, 0]),
    knot([0, -0.4], [0, 0]),
    knot([0.9, 0.7], [0, 0]),
    knot([1.8, -0.3], [0, 0]),
  ],
};

/**
 * Uneven spacing for step 13: two knots close together between long chords. Uniform Catmull-Rom
 * overshoots into a loop there; centripetal (α = ½) does not (Yuksel et al. 2011).
 */
const LOOP_START: Spline = {
  closed: false,
  rule: { kind: 'catmull-rom', alpha: 0.5 },
  knots: [knot([-1.8, -0.9], [0, 0]), knot([-0.2, 0.9], [0, 0]), knot([0.05, 0.75], [0, 0]), knot([1.8, -0.9], [0, 0])],
};

/** What every splines step shows: the Hermite curve, its tangents, the moving point and the coordinate plot. */
const SPLINE_STEP = {
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
  focus: ['step', 'coords'],
} as const satisfies Partial<LectureStep>;

/** What every bases step shows: one segment with its handles (the basis's rows), the moving point. */
const BASES_STEP = {
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
} as const satisfies Partial<LectureStep>;

/** The eight lecture steps; index 0 is "explore". */
export const STEPS: readonly LectureStep[] = [
  {
    title: 'Explore',
    say: 'Everything on: drag the points and tangents, scrub t, read the matrix.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: [],
  },
  {
    title: 'Linear interpolation',
    say: 'A parametric function with p(0) = p0 and p(1) = p1; separate it into x(t) and y(t) and interpolate each.',
    mode: 'linear',
    tangents: false,
    movingPoint: true,
    weights: false,
    focus: ['step', 'basis', 'coords'],
  },
  {
    title: 'Hermite interpolation',
    say: 'From p0 along p′0 to p1 toward p′1: two points and two tangents.',
    mode: 'hermite',
    tangents: true,
    movingPoint: false,
    weights: false,
    focus: ['step', 'geometry'],
  },
  {
    title: 'Coordinate functions',
    say: 'Separate into x(t) and y(t): each has an end value and an end slope at t = 0 and t = 1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
  },
  {
    title: 'A cubic is needed',
    say: 'Four conditions need four unknowns: x(t) = At³ + Bt² + Ct + D.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
  },
  {
    title: 'Solve for A, B, C, D',
    say: 'Put the four conditions into x(t) and x′(t): four linear equations in A, B, C, D. Solve them.',
    mode: 'hermite',
    tangents: true,
    movingPoint: false,
    weights: false,
    focus: ['step', 'coords'],
  },
  {
    title: 'Polynomial in the points',
    say: 'Do it for x and y at once: the coefficients are combinations of p0, p1, p′0, p′1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
  },
  {
    title: 'Matrix form',
    say: 'The same polynomial as [t³ t² t 1] · M · G: M is the inverse of the conditions matrix of step 5, G the geometry p0, p1, p′0, p′1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
  },
  {
    title: 'Basis functions',
    say: 'Multiply [t³ t² t 1] · M first: each row Gᵢ of G gets a weight Hᵢ(t), drawn tip to tail on the canvas.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: true,
    focus: ['step', 'basis'],
  },
  // ---- Lesson 2: Splines (steps 9–13) ----
  {
    title: 'Joining two segments',
    say: 'A spline is Hermite segments end to end: segment i uses G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁] and the same matrix M.',
    ...SPLINE_STEP,
    rule: { kind: 'manual' },
    start: JOIN_START,
  },
  {
    title: 'C0, G1, C1',
    say: 'The segments always meet (C0); the join is G1 when in and out point the same way, C1 when they are equal.',
    ...SPLINE_STEP,
    rule: { kind: 'manual' },
    start: JOIN_START,
  },
  {
    title: 'Catmull-Rom: tangents from the neighbours',
    say: 'Let the neighbours choose: the tangent at pᵢ is half the chord from pᵢ₋₁ to pᵢ₊₁, so every join is C1.',
    ...SPLINE_STEP,
    rule: { kind: 'catmull-rom', alpha: 0 },
    start: WAVE_START,
  },
  {
    title: 'Cardinal splines: tension',
    say: 'Scale those tangents by (1 − c): c = 0 is Catmull-Rom, c = 1 gives zero tangents and corners at the knots.',
    ...SPLINE_STEP,
    rule: { kind: 'cardinal', tension: 0.5 },
    start: WAVE_START,
  },
  {
    title: 'Centripetal: no cusps, no loops',
    say: 'Space the knots by distance to the power α: α = ½ (centripetal) never loops within a segment; uniform (α = 0) can.',
    ...SPLINE_STEP,
    rule: { kind: 'catmull-rom', alpha: 0.5 },
    start: LOOP_START,
  },
  // ---- Lesson 3: The same matrix, other bases (steps 14–19) ----
  {
    title: 'One cubic, many bases',
    say: 'Any invertible M draws every cubic: the same curve in another basis has G_b = M_b⁻¹ · M · G, and the shader only needs the other M.',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'hermite',
  },
  {
    title: 'Bézier: why p0 + p′0/3',
    say: 'A Bézier curve leaves P0 with velocity 3(P1 − P0); to leave p0 with p′0, put P1 = p0 + p′0/3 (and P2 = p1 − p′1/3).',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'bezier',
  },
  {
    title: 'B-spline: near, not through',
    say: 'The uniform B-spline matrix (⅙ ·) passes near its control points, not through them; in exchange its splines are C2.',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'bspline',
  },
  {
    title: 'Catmull-Rom: through the middle two',
    say: 'Catmull-Rom (½ ·) runs from P1 to P2 with tangents (P2 − P0)/2 and (P3 − P1)/2: Hermite with the tangents taken from the neighbours.',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'catmull-rom',
  },
  {
    title: 'Type your own matrix',
    say: 'Type any invertible M: the matrix itself says whether the curve interpolates its ends and whether it moves with its points.',
    ...BASES_STEP,
    focus: ['step', 'custom'],
    basis: 'custom',
  },
  {
    title: 'The vertex shader',
    say: 'Per vertex the shader forms [t³ t² t 1] · u_basis · G: the same product in every basis, only the uniform changes.',
    ...BASES_STEP,
    focus: ['step', 'shader'],
    basis: 'any',
  },
];

/** Number of steps of the seed lecture, Hermite curves (excluding explore). */
export const LECTURE_LENGTH = 8;

/** The splines lesson's last step (the bases lesson follows). */
export const SPLINES_LAST = 13;

/** The last step of all lessons. */
export const LAST_STEP = STEPS.length - 1;

/** A lesson: its link name, its title and its steps (global numbers first … last). */
export interface Lesson {
  readonly id: 'hermite' | 'splines' | 'bases';
  readonly title: string;
  readonly first: number;
  readonly last: number;
}

/** The step of the bases lesson that teaches basis `id`, if one does (Hermite: the lesson's first). */
export function basisStep(id: ChoiceId): number | null {
  for (let n = SPLINES_LAST + 1; n <= LAST_STEP; n++) if (stepAt(n).basis === id) return n;
  return null;
}

/** The lessons in order: the seed lecture, then splines, then other bases. */
export const LESSONS: readonly Lesson[] = [
  { id: 'hermite', title: 'Hermite curves', first: 1, last: LECTURE_LENGTH },
  { id: 'splines', title: 'Splines', first: LECTURE_LENGTH + 1, last: SPLINES_LAST },
  { id: 'bases', title: 'Other bases', first: SPLINES_LAST + 1, last: LAST_STEP },
];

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

/**
 * Whether the "Hᵢ(t)·Gᵢ tip to tail" switch is offered: it names H and G, which step 8 introduces,
 * so the lecture's steps before it (1–7) leave it out; Explore and every step from 8 on offer it.
 */
export const weightsSwitchShown = (step: number): boolean => step === 0 || step >= LECTURE_LENGTH;

/** The step record for a step number (clamped). */
export const stepAt = (n: number): LectureStep =>
  STEPS[Math.max(0, Math.min(LAST_STEP, n))] ?? (STEPS[0] as LectureStep);

/** Next/previous step from the current one (explore counts as before step 1; lessons follow on). */
export function stepAfter(step: number, direction: 1 | -1): number {
  if (direction > 0) return Math.min(LAST_STEP, step + 1);
  return step <= 1 ? step : step - 1;
}
