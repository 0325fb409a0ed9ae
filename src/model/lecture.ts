/**
 * The lecture, step by step, in the order of the slides (CS 418 "Hermite Curves"). Step 0 is free
 * exploration with everything on. Each step says what the canvas shows and which panel to look at.
 */
import type { Mode } from './scene';

/** Panels a step can point at. */
export type PanelId = 'step' | 'basis' | 'coords' | 'matrix' | 'coef' | 'geometry';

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
  /** The panels that matter in this step (others are dimmed). */
  readonly focus: readonly PanelId[];
}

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
    say: 'A parametric function with p(0) = p0 and p(1) = p1, one coordinate at a time.',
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
    say: 'Put the four conditions into x(t) and x′(t) and solve.',
    mode: 'hermite',
    tangents: true,
    movingPoint: false,
    weights: false,
    focus: ['step', 'coef'],
  },
  {
    title: 'Polynomial in the points',
    say: 'Do it for x and y at once: the coefficients are combinations of p0, p1, p′0, p′1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coef'],
  },
  {
    title: 'Matrix form',
    say: 'The same polynomial as [t³ t² t 1] times the Hermite matrix times the geometry.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'matrix'],
  },
  {
    title: 'Basis functions',
    say: 'Multiply the row by the matrix first: each point and tangent gets a weight Hᵢ(t).',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: true,
    focus: ['step', 'basis', 'matrix'],
  },
];

/** Number of lecture steps (excluding explore). */
export const LECTURE_LENGTH = STEPS.length - 1;

/** The step record for a step number (clamped). */
export const stepAt = (n: number): LectureStep =>
  STEPS[Math.max(0, Math.min(LECTURE_LENGTH, n))] ?? (STEPS[0] as LectureStep);

/** Next/previous lecture step from the current one (explore counts as before step 1). */
export function stepAfter(step: number, direction: 1 | -1): number {
  if (direction > 0) return Math.min(LECTURE_LENGTH, step + 1);
  return step <= 1 ? step : step - 1;
}
