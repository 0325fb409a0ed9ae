/**
 * The third lesson, the same matrix in other bases. Each step names the basis it shows (set on
 * entering it, keeping the curve); its equations are in basesLesson.ts.
 */

import type { WorldFrame } from '../../math/space';
import { knotOf, type Spline } from '../spline/spline';
import {
  bezierStep,
  bsplineStep,
  catmullRomBasisStep,
  customMatrixStep,
  manyBasesStep,
  vertexShaderStep,
} from './basesLesson';
import { repeatedLerpStep } from './casteljauLesson';
import { type LectureStep, sideBySide } from './lessonStep';

/**
 * The bases lesson's curve, one arch shared by every step (so the edits carry from step to step,
 * as the basis changes), its rows in every basis near it. A B-spline's or Catmull-Rom's outer rows
 * reach about one chord beyond the curve along its end tangents: the lecture's S (tangents twice
 * its chord, through an inflection) puts them at y = ±8.4, so a view holding every handle left the
 * curve a few px wide on a projector. This arch's rows stay within 3.5 units of it (docs/lessons.md).
 */
const BASES_START: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [knotOf([-1.5, -0.25], [2, 1.5]), knotOf([1.5, -0.25], [2, -1.5])],
};

/** Hermite's and Bézier's rows of the arch lie within the lecture's view (the curve spans ⅔ of its width). */
const NEAR_VIEW: WorldFrame = { xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 };

/**
 * The B-spline's and Catmull-Rom's rows of the arch (y from −3.25 to 0.25, out to x = ±2.5), the
 * curve, the typed matrix's rows and the p′(t) arrow (up to y ≈ 0.26): one view for the four steps
 * that show them, so switching basis moves the rows, not the camera. About 0.9 units above and 1.1
 * below them, so on a 1024×768 projector (~72 px a unit) the rows' discs and labels keep 24 px
 * from the canvas edges (a label sits up to ~41 px above or below its handle), and Catmull-Rom's
 * P3 stays clear of where the arrows note is while the page boots (it was 16 px from it, and a
 * link opened that step panned up). The old y from −3.7 to 0.7 put P2's label 2 px from the top.
 */
const FAR_VIEW: WorldFrame = { xMin: -3, xMax: 3, yMin: -4.32, yMax: 1.18 };

/** What every bases step shows: one segment with its handles (the basis's rows), the moving point. */
const BASES_STEP = {
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
  start: BASES_START,
  // a slide's t, off the arch's top so p(t)'s label keeps clear of the rows' polygon
  t: 0.3,
} as const;

/** The bases lesson's steps, in order. */
export const BASES_STEPS: readonly LectureStep[] = [
  {
    id: 'other-bases',
    title: 'One cubic, many bases',
    say: 'Any invertible M draws every cubic: the same curve in another basis has Gb = Mb⁻¹ · M · G, and the shader only needs the other M.',
    ...BASES_STEP,
    view: NEAR_VIEW,
    focus: ['step', 'basis'],
    basis: 'hermite',
    ...sideBySide(manyBasesStep),
  },
  {
    id: 'bezier',
    title: 'Bézier: why p0 + p′0/3',
    say: 'A Bézier curve leaves P0 with velocity 3(P1 − P0); to leave p0 with p′0, put P1 = p0 + p′0/3 (and P2 = p1 − p′1/3).',
    ...BASES_STEP,
    view: NEAR_VIEW,
    focus: ['step', 'basis'],
    basis: 'bezier',
    ...sideBySide(bezierStep),
  },
  {
    id: 'repeated-lerp',
    title: 'Bézier as repeated lerp',
    say: 'Lerp the four Bézier points at t, then the three results, then the two: the lecture’s step 1 three times over lands on p(t), and the outer points are the two halves.',
    ...BASES_STEP,
    view: NEAR_VIEW,
    focus: ['step', 'basis'],
    basis: 'bezier',
    casteljau: 'halves',
    ...sideBySide(repeatedLerpStep),
  },
  {
    id: 'b-spline',
    title: 'B-spline: near, not through',
    say: 'The uniform B-spline matrix (⅙ ·) passes near its control points, not through them; in exchange its splines are C2.',
    ...BASES_STEP,
    view: FAR_VIEW,
    focus: ['step', 'basis'],
    basis: 'bspline',
    ...sideBySide(bsplineStep),
  },
  {
    id: 'catmull-rom',
    title: 'Catmull-Rom: through the middle two',
    say: 'Catmull-Rom (½ ·) runs from P1 to P2 with tangents (P2 − P0)/2 and (P3 − P1)/2: Hermite with the tangents taken from the neighbours.',
    ...BASES_STEP,
    view: FAR_VIEW,
    focus: ['step', 'basis'],
    basis: 'catmull-rom',
    ...sideBySide(catmullRomBasisStep),
  },
  {
    id: 'custom-matrix',
    title: 'Type your own matrix',
    say: 'Type any invertible M: the matrix itself says whether the curve interpolates its ends and whether it moves with its points.',
    ...BASES_STEP,
    view: FAR_VIEW,
    focus: ['step', 'custom', 'basis'],
    basis: 'custom',
    ...sideBySide(customMatrixStep),
  },
  {
    id: 'vertex-shader',
    title: 'The vertex shader',
    say: 'Per vertex the shader forms [t³ t² t 1] · u_basis · G: the same product in every basis, only the uniform changes.',
    ...BASES_STEP,
    view: FAR_VIEW,
    focus: ['step', 'shader'],
    basis: 'any',
    ...sideBySide(vertexShaderStep),
  },
];
