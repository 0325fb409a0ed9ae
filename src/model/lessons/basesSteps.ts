/**
 * The third lesson, the same matrix in other bases. Each step names the basis it shows (set on
 * entering it, keeping the curve); its equations are in basesLesson.ts.
 */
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

/** What every bases step shows: one segment with its handles (the basis's rows), the moving point. */
const BASES_STEP = {
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
} as const;

/** The bases lesson's steps, in order. */
export const BASES_STEPS: readonly LectureStep[] = [
  {
    id: 'other-bases',
    title: 'One cubic, many bases',
    say: 'Any invertible M draws every cubic: the same curve in another basis has Gb = Mb⁻¹ · M · G, and the shader only needs the other M.',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'hermite',
    ...sideBySide(manyBasesStep),
  },
  {
    id: 'bezier',
    title: 'Bézier: why p0 + p′0/3',
    say: 'A Bézier curve leaves P0 with velocity 3(P1 − P0); to leave p0 with p′0, put P1 = p0 + p′0/3 (and P2 = p1 − p′1/3).',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'bezier',
    ...sideBySide(bezierStep),
  },
  {
    id: 'repeated-lerp',
    title: 'Bézier as repeated lerp',
    say: 'Lerp the four Bézier points at t, then the three results, then the two: the lecture’s step 1 three times over lands on p(t), and the outer points are the two halves.',
    ...BASES_STEP,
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
    focus: ['step', 'basis'],
    basis: 'bspline',
    ...sideBySide(bsplineStep),
  },
  {
    id: 'catmull-rom',
    title: 'Catmull-Rom: through the middle two',
    say: 'Catmull-Rom (½ ·) runs from P1 to P2 with tangents (P2 − P0)/2 and (P3 − P1)/2: Hermite with the tangents taken from the neighbours.',
    ...BASES_STEP,
    focus: ['step', 'basis'],
    basis: 'catmull-rom',
    ...sideBySide(catmullRomBasisStep),
  },
  {
    id: 'custom-matrix',
    title: 'Type your own matrix',
    say: 'Type any invertible M: the matrix itself says whether the curve interpolates its ends and whether it moves with its points.',
    ...BASES_STEP,
    focus: ['step', 'custom', 'basis'],
    basis: 'custom',
    ...sideBySide(customMatrixStep),
  },
  {
    id: 'vertex-shader',
    title: 'The vertex shader',
    say: 'Per vertex the shader forms [t³ t² t 1] · u_basis · G: the same product in every basis, only the uniform changes.',
    ...BASES_STEP,
    focus: ['step', 'shader'],
    basis: 'any',
    ...sideBySide(vertexShaderStep),
  },
];
