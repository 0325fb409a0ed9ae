/**
 * The second lesson, Splines: it goes on from the seed lecture's last slide with the same
 * navigation and clicker keys. Each step names the tangent rule it teaches and the spline it
 * starts from when the canvas holds only the lecture's segment; its equations are in
 * splineLesson.ts.
 */
import { knotOf, type Spline } from '../spline/spline';
import { cuspStep } from './cuspLesson';
import type { LectureStep } from './lessonStep';
import { sideBySide } from './lessonStep';
import { cardinalStep, catmullRomStep, centripetalStep, continuityStep, joinStep, speedStep } from './splineLesson';

const knot = knotOf;

/**
 * The splines lesson's curve: three knots, the middle one a C0 corner (in and out differ), so
 * the first step shows two segments meeting and the second has something to repair.
 */
const JOIN_START: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [knot([-1.6, -0.6], [1.5, 2]), knot([0, 0.4], [2, 0.5], [1, -1.5]), knot([1.6, -0.4], [1.5, 1])],
};

/** Five knots for the neighbour rules (Catmull-Rom and cardinal): a wave. */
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
 * Uneven spacing for the centripetal step: two knots close together between long chords. Uniform Catmull-Rom
 * overshoots into a loop there; centripetal (α = ½) does not (Yuksel et al. 2011).
 */
const LOOP_START: Spline = {
  closed: false,
  rule: { kind: 'catmull-rom', alpha: 0.5 },
  knots: [knot([-1.8, -0.9], [0, 0]), knot([-0.2, 0.9], [0, 0]), knot([0.05, 0.75], [0, 0]), knot([1.8, -0.9], [0, 0])],
};

/**
 * One segment, the Cusp preset's (presets.ts): p′0 + p′1 = 6(p1 − p0), so p′(½) = 0 and the
 * curve stops and turns back at t = ½.
 */
const CUSP_START: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [knot([-1, -0.5], [6, 4.5]), knot([1, -0.5], [6, -4.5])],
};

/** What every splines step shows: the Hermite curve, its tangents, the moving point and the coordinate plot. */
const SPLINE_STEP = {
  mode: 'hermite',
  tangents: true,
  movingPoint: true,
  weights: false,
  focus: ['step', 'coords'],
} as const;

/** The splines lesson's steps, in order. */
export const SPLINE_STEPS: readonly LectureStep[] = [
  {
    id: 'joins',
    title: 'Joining two segments',
    say: 'A spline is Hermite segments end to end: segment i uses G = [pᵢ, pᵢ₊₁, outᵢ, inᵢ₊₁] and the same matrix M.',
    ...SPLINE_STEP,
    rule: { kind: 'manual' },
    start: JOIN_START,
    ...sideBySide(joinStep),
  },
  {
    id: 'continuity',
    title: 'C0, G1, C1',
    say: 'The segments always meet (C0); the join is G1 when in and out point the same way, C1 when they are equal.',
    ...SPLINE_STEP,
    rule: { kind: 'manual' },
    start: JOIN_START,
    ...sideBySide(continuityStep),
  },
  {
    id: 'neighbours',
    title: 'Catmull-Rom: tangents from the neighbours',
    say: 'Let the neighbours choose: the tangent at pᵢ is half the chord from pᵢ₋₁ to pᵢ₊₁, so every join is C1.',
    ...SPLINE_STEP,
    rule: { kind: 'catmull-rom', alpha: 0 },
    start: WAVE_START,
    ...sideBySide(catmullRomStep),
  },
  {
    id: 'tension',
    title: 'Cardinal splines: tension',
    say: 'Scale those tangents by (1 − c): c = 0 is Catmull-Rom, c = 1 gives zero tangents and corners at the knots.',
    ...SPLINE_STEP,
    rule: { kind: 'cardinal', tension: 0.5 },
    ruleControl: true,
    start: WAVE_START,
    ...sideBySide(cardinalStep),
  },
  {
    // The tension step's curve and rule, pushed toward c = 1 (the slider goes on to it): the dots
    // and the comb show what the tangents' length does, in one click (docs/lessons.md).
    id: 'slow-knots',
    title: 'Speed: equal t is not equal distance',
    say: 'The point moves at speed |p′|: as c → 1 it slows to a stop at every knot, so equal steps of t bunch there (the larger dots) and equal distances do not; the comb’s teeth grow until a zero tangent turns a corner.',
    ...SPLINE_STEP,
    rule: { kind: 'cardinal', tension: 0.8 },
    ruleControl: true,
    start: WAVE_START,
    dots: { n: 17 },
    overlays: { comb: true, combScale: 0.1 },
    // the speed plot beside the dots: |p′| dips toward 0 at every knot (docs/lessons.md)
    focus: ['step', 'coords', 'derivatives'],
    derivatives: ['speed'],
    ...sideBySide(speedStep),
  },
  {
    // Where the speed step's tangents end up: a zero velocity, inside one segment (docs/lessons.md).
    id: 'zero-tangent',
    title: 'A zero tangent makes a cusp',
    say: 'Where p′(t) = 0 the point stops and can turn back: a cusp. Here p′0 + p′1 = 6(p1 − p0), so p′(½) = 0 and the hodograph passes through the origin.',
    ...SPLINE_STEP,
    focus: ['step', 'derivatives'],
    // the hodograph through the origin and the list naming the cusp; the TeX carries the speed
    derivatives: ['features', 'hodograph'],
    features: true,
    rule: { kind: 'manual' },
    start: CUSP_START,
    tex: (m, prefix) => cuspStep(m, prefix).tex,
    speech: (m) => cuspStep(m, 'speech').speech,
  },
  {
    id: 'centripetal',
    title: 'Centripetal: no cusps, no loops',
    say: 'Space the knots by distance to the power α: α = ½ (centripetal) never loops within a segment; uniform (α = 0) can.',
    ...SPLINE_STEP,
    rule: { kind: 'catmull-rom', alpha: 0.5 },
    ruleControl: true,
    start: LOOP_START,
    ...sideBySide(centripetalStep),
  },
];
