/**
 * The seed lecture, Hermite curves (CS 418 "Hermite Curves"), step by step in the order of the
 * slides, and Explore, free exploration with everything on (not a lesson step: step 0). Each
 * record names its equations (lectureTex.ts, lectureSpeech.ts).
 */

import { WORLD_FRAME } from '../state/scene';
import {
  basisStepSpeech,
  coordinatesStepSpeech,
  cubicStepSpeech,
  hermiteStepSpeech,
  linearStepSpeech,
  matrixFormSpeech,
  matrixStepSpeech,
  polynomialStepSpeech,
  solveStepSpeech,
} from './lectureSpeech';
import {
  basisStepTex,
  coordinatesStepTex,
  cubicStepTex,
  hermiteStepTex,
  linearStepTex,
  matrixFormTex,
  matrixStepTex,
  polynomialStepTex,
  solveStepTex,
} from './lectureTex';
import type { LectureStep } from './lessonStep';

/** Step 0: everything on; its equations are the Explore matrix panel's. */
export const EXPLORE_STEP: LectureStep = {
  id: 'explore',
  title: 'Explore',
  say: 'Everything on: drag the points and tangents, scrub t, read the matrix.',
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
  focus: [],
  tex: (m) => matrixFormTex(m),
  speech: matrixFormSpeech,
};

/** The eight lecture steps, in the slides' order. */
export const HERMITE_STEPS: readonly LectureStep[] = [
  {
    id: 'linear',
    title: 'Linear interpolation',
    say: 'A parametric function with p(0) = p0 and p(1) = p1; separate it into x(t) and y(t) and interpolate each.',
    mode: 'linear',
    tangents: false,
    movingPoint: true,
    weights: false,
    focus: ['step', 'basis', 'coords'],
    tex: linearStepTex,
    speech: linearStepSpeech,
  },
  {
    id: 'hermite',
    title: 'Hermite interpolation',
    say: 'From p0 along p′0 to p1 toward p′1: two points and two tangents.',
    mode: 'hermite',
    tangents: true,
    movingPoint: false,
    weights: false,
    focus: ['step', 'geometry'],
    tex: hermiteStepTex,
    speech: hermiteStepSpeech,
  },
  {
    id: 'coordinates',
    title: 'Coordinate functions',
    say: 'Separate into x(t) and y(t): each has an end value and an end slope at t = 0 and t = 1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
    tex: coordinatesStepTex,
    speech: coordinatesStepSpeech,
  },
  {
    id: 'cubic',
    title: 'A cubic is needed',
    say: 'Four conditions need four unknowns: x(t) = At³ + Bt² + Ct + D.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
    tex: cubicStepTex,
    speech: cubicStepSpeech,
  },
  {
    id: 'solve',
    title: 'Solve for A, B, C, D',
    say: 'Put the four conditions into x(t) and x′(t): four linear equations in A, B, C, D. Solve them.',
    mode: 'hermite',
    tangents: true,
    movingPoint: false,
    weights: false,
    focus: ['step', 'coords'],
    tex: solveStepTex,
    speech: solveStepSpeech,
  },
  {
    id: 'polynomial',
    title: 'Polynomial in the points',
    say: 'Do it for x and y at once: the coefficients are combinations of p0, p1, p′0, p′1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
    tex: polynomialStepTex,
    speech: polynomialStepSpeech,
  },
  {
    id: 'matrix-form',
    title: 'Matrix form',
    say: 'The same polynomial as [t³ t² t 1] · M · G: M is the inverse of the conditions matrix of step 5, G the geometry p0, p1, p′0, p′1.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: false,
    focus: ['step', 'coords'],
    tex: matrixStepTex,
    speech: matrixStepSpeech,
  },
  {
    id: 'basis-functions',
    title: 'Basis functions',
    say: 'Multiply [t³ t² t 1] · M first: each row Gᵢ of G gets a weight Hᵢ(t), drawn tip to tail on the canvas.',
    mode: 'hermite',
    tangents: true,
    movingPoint: true,
    weights: true,
    focus: ['step', 'basis'],
    // Tip to tail at 0.6 on the lecture's curve, in the lecture's view: the four weighted arrows
    // separate (at ½ p(t) is the origin and the chain walks out and back; at the default 0.3 the
    // short H3·p′1 arrow hides under the p(t) disc).
    t: 0.6,
    view: WORLD_FRAME,
    tex: basisStepTex,
    speech: basisStepSpeech,
  },
];
