/**
 * The shader exercise's verdict (docs/shader.md), pure: the student's basis(t, M), captured by
 * transform feedback at 64 values of t, against the CPU maths (src/math/hermite.ts). The GPU
 * computes in float32, so "correct" allows float32 rounding (1e-5, scaled by the size of the
 * numbers); the t values compared are the float32 ones the GPU was given.
 *
 * Both the point p(t) = G · basis(t, M) and the four weights are compared: a wrong basis can draw
 * the right curve for one particular G (e.g. zero tangents), and "correct" must mean correct.
 *
 * Allocation convention: `exerciseTs` and `checkCapture` return fresh values (once per check).
 */
import { basisAt, curvePoint, type Geometry, type Mat4 } from '../../math/hermite';
import { formatNumber, MINUS } from '../core/format';

/** How many values of t the exercise checks: t = k / 63, k = 0 … 63 (both ends included). */
export const EXERCISE_SAMPLES = 64;

/** The exercise's values of t as float32 (what the GPU is given). */
export function exerciseTs(): Float32Array {
  const ts = new Float32Array(EXERCISE_SAMPLES);
  for (let k = 0; k < EXERCISE_SAMPLES; k++) ts[k] = k / (EXERCISE_SAMPLES - 1);
  return ts;
}

/** What the GPU gave back: per t, the point (x, y) and the weights (w0 … w3). */
export interface ExerciseCapture {
  /** 2 floats per t: G · basis(t, M), world units. */
  readonly points: ArrayLike<number>;
  /** 4 floats per t: basis(t, M). */
  readonly weights: ArrayLike<number>;
}

/** The verdict on a capture. */
export type ExerciseVerdict =
  | { readonly pass: true; readonly maxError: number; readonly message: string }
  | {
      readonly pass: false;
      /** The t with the largest error (the one the message names). */
      readonly t: number;
      readonly expected: readonly number[];
      readonly got: readonly number[];
      /** How many of the 64 values of t are wrong. */
      readonly wrongCount: number;
      readonly message: string;
    };

/** Float32 rounding allowance, relative to the largest magnitude involved. */
export const EXERCISE_TOLERANCE = 1e-5;

const largest = (xs: Iterable<number>): number => {
  let m = 1;
  for (const x of xs) if (Number.isFinite(x)) m = Math.max(m, Math.abs(x));
  return m;
};

/** Difference of two tuples (Infinity when the GPU gave a NaN or ±Infinity). */
const distance = (a: readonly number[], b: readonly number[]): number => {
  let d = 0;
  for (let i = 0; i < a.length; i++) {
    const x = b[i] ?? Number.NaN;
    const e = Math.abs((a[i] ?? 0) - x);
    d = Math.max(d, Number.isFinite(e) ? e : Number.POSITIVE_INFINITY);
  }
  return d;
};

/** t as the message writes it: 0, 1, or three decimals. */
export const formatT = (t: number): string => (t === 0 || t === 1 ? String(t) : t.toFixed(3));

/** An error like 3e−7 (one significant figure, U+2212), or 0. */
export const formatError = (e: number): string => (e === 0 ? '0' : e.toExponential(0).replace('e-', `e${MINUS}`));

/** Enough decimals that two different tuples read differently (2 … 7). */
const tupleText = (v: readonly number[], digits: number): string =>
  `(${v.map((x) => (Number.isFinite(x) ? formatNumber(x, digits) : Number.isNaN(x) ? 'NaN' : `${x < 0 ? MINUS : ''}∞`)).join(', ')})`;

/** Compare the capture with the CPU's p(t) and [t³ t² t 1] · M at each t of `ts`. */
export function checkCapture(capture: ExerciseCapture, ts: ArrayLike<number>, g: Geometry, m: Mat4): ExerciseVerdict {
  const n = ts.length;
  const pointTol = EXERCISE_TOLERANCE * largest([...g.p0, ...g.p1, ...g.dp0, ...g.dp1]);
  const weightTol = EXERCISE_TOLERANCE * largest(m);
  let maxError = 0;
  const worst = { point: -1, pointError: 0, weight: -1, weightError: 0 };
  let wrongPoints = 0;
  let wrongWeights = 0;
  for (let k = 0; k < n; k++) {
    const t = ts[k] ?? 0;
    const p = curvePoint(g, t, m, [0, 0]);
    const w = basisAt(t, m, [0, 0, 0, 0]);
    const dp = distance(p, [capture.points[2 * k] ?? Number.NaN, capture.points[2 * k + 1] ?? Number.NaN]);
    const dw = distance(
      w,
      [0, 1, 2, 3].map((i) => capture.weights[4 * k + i] ?? Number.NaN),
    );
    if (dp > pointTol) wrongPoints++;
    if (dw > weightTol) wrongWeights++;
    if (dp > pointTol && dp > worst.pointError) Object.assign(worst, { point: k, pointError: dp });
    if (dw > weightTol && dw > worst.weightError) Object.assign(worst, { weight: k, weightError: dw });
    maxError = Math.max(maxError, dp);
  }
  const digitsFor = (e: number, scale: number) =>
    Math.min(7, Math.max(2, Number.isFinite(e) && e > 0 ? Math.ceil(-Math.log10(e / scale)) + 1 : 2));
  if (worst.point >= 0) {
    const k = worst.point;
    const t = ts[k] ?? 0;
    const expected = [...curvePoint(g, t, m, [0, 0])];
    const got = [capture.points[2 * k] ?? Number.NaN, capture.points[2 * k + 1] ?? Number.NaN];
    const d = digitsFor(worst.pointError, 1);
    const many = wrongPoints > 1 ? ` (wrong at ${wrongPoints} of ${n} values of t; the largest error is here)` : '';
    return {
      pass: false,
      t,
      expected,
      got,
      wrongCount: wrongPoints,
      message: `wrong at t = ${formatT(t)}: expected ${tupleText(expected, d)}, got ${tupleText(got, d)}${many}`,
    };
  }
  if (worst.weight >= 0) {
    const k = worst.weight;
    const t = ts[k] ?? 0;
    const expected = [...basisAt(t, m, [0, 0, 0, 0])];
    const got = [0, 1, 2, 3].map((i) => capture.weights[4 * k + i] ?? Number.NaN);
    const d = digitsFor(worst.weightError, 1);
    return {
      pass: false,
      t,
      expected,
      got,
      wrongCount: wrongWeights,
      message: `wrong at t = ${formatT(t)}: the weights should be ${tupleText(expected, d)}, yours are ${tupleText(got, d)} (the curve matches only for this G)`,
    };
  }
  return { pass: true, maxError, message: `max error ${formatError(maxError)}: correct` };
}
