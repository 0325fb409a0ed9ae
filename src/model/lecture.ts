/**
 * The lecture, step by step, in the order of the slides (CS 418 "Hermite Curves"). Step 0 is free
 * exploration with everything on. Each step says what the canvas shows and which panel to look at.
 */
import type { Mode } from './scene';

/** Panels a step can point at. */
export type PanelId = 'step' | 'basis' | 'coords' | 'matrix' | 'coef' | 'geometry';

/** Every panel id, in the page's order (the `panels=` link key takes these). */
export const PANEL_IDS: readonly PanelId[] = ['step', 'basis', 'coords', 'geometry', 'matrix', 'coef'];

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
