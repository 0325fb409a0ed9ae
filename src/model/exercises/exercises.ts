/**
 * Exercises that check themselves. Each check is pure: a scene in, a verdict and a sentence out.
 */

import { arcLengthOf } from '../../math/arcLength';
import { derivativeOf } from '../../math/derivative';
import { CUSP_TOLERANCE, cuspsOf, inflectionsOf } from '../../math/features';
import {
  coefficients,
  curvePoint,
  curveTangent,
  GEOMETRY_KEYS,
  type Geometry,
  type GeometryKey,
  type Mat4,
} from '../../math/hermite';
import { distanceToSegment, vec2 } from '../../math/vec';
import { choiceExact, customChoice, HERMITE_CHOICE, registeredChoice } from '../bases/basisChoice';
import { formatNumber } from '../core/format';
import { type Spline, segments } from '../spline/spline';
import { basisFor, ENTRY_LABEL, lectureScene, type Scene, sceneSegment, sceneT, splineScene } from '../state/scene';
import { withBasis } from '../state/sceneBasis';
import { BASES_EXERCISES } from './basesExercises';
import { CLOSE_LOOP } from './featureExercises';
import { NO_PLACED, type PlacedRows } from './placedRows';
import { SPLINE_EXERCISES } from './splineExercises';

/** The exercises' ids (link key `ex`): the lecture's, then the splines lesson's. */
export type ExerciseId =
  | 'match'
  | 'loop'
  | 'cusp'
  | 'linear-x'
  | 'one-inflection'
  | 'close-loop'
  | 'g1-join'
  | 'closed-c1'
  | 'match-spline'
  | 'bezier-points'
  | 'type-matrix';

/** A verdict. */
export interface Verdict {
  readonly pass: boolean;
  readonly message: string;
}

/** One exercise. */
export interface Exercise {
  readonly id: ExerciseId;
  readonly title: string;
  readonly instructions: string;
  /** The geometry the exercise starts from. */
  readonly start: Geometry;
  /** A dashed target curve to match, if any. */
  readonly target?: Geometry;
  /** The lecture step the exercise belongs to (opened from a step in the other mode, it goes there). */
  readonly step: number;
  /** The exercise may change only these entries (the check refuses a curve that moved the others). */
  readonly edits?: readonly GeometryKey[];
  /**
   * A splines-lesson exercise starts from this spline (and `start` is its first segment), and
   * may draw a dashed target spline.
   */
  readonly spline?: { readonly start: Spline; readonly target?: Spline };
  /** A bases-lesson exercise starts in this basis (its start geometry shown in it: the same curve). */
  readonly basis?: 'bezier' | 'custom';
  /** `placed`: the rows the student placed since the exercise opened (placedRows.ts). */
  check(scene: Scene, placed: PlacedRows): Verdict;
}

/** The scene an exercise starts from (keeping the current local t and mode for the lecture's). */
export function exerciseStart(e: Exercise, current: Scene): Scene {
  if (e.spline) return splineScene(e.spline.start, 0.5, 'hermite');
  const lecture = lectureScene(e.start, sceneT(current), 'hermite');
  if (!e.basis) return lecture;
  // The lecture's Hermite matrix typed as a custom one (the same curve), or the registered basis.
  const choice =
    e.basis === 'custom'
      ? customChoice(choiceExact(HERMITE_CHOICE))
      : { ok: true as const, value: registeredChoice(e.basis) };
  const r = choice.ok ? withBasis(lecture, choice.value, 'curve') : null;
  return r?.ok ? r.value : lecture;
}

/** The dashed target's segments, if the exercise has one (shared, memoised; no allocation). */
export function exerciseTarget(e: Exercise | undefined): readonly Geometry[] | undefined {
  if (!e) return undefined;
  if (e.spline?.target) return segments(e.spline.target);
  return e.target ? (targetMemo.get(e) ?? memoTarget(e, e.target)) : undefined;
}
const targetMemo = new WeakMap<Exercise, readonly Geometry[]>();
const memoTarget = (e: Exercise, g: Geometry): readonly Geometry[] => {
  const list = Object.freeze([g]);
  targetMemo.set(e, list);
  return list;
};

/**
 * Check `scene` against exercise `e`: first that only the allowed entries changed from the start,
 * then the exercise's own test, with the curve drawn in the scene's own mode.
 */
export function checkExercise(e: Exercise, scene: Scene, placed: PlacedRows = NO_PLACED): Verdict {
  if (e.edits) {
    const moved = GEOMETRY_KEYS.filter(
      (k) =>
        !e.edits?.includes(k) &&
        (sceneSegment(scene)[k][0] !== e.start[k][0] || sceneSegment(scene)[k][1] !== e.start[k][1]),
    );
    if (moved.length > 0) {
      const names = moved.map((k) => ENTRY_LABEL[k]).join(' and ');
      return {
        pass: false,
        message: `This exercise changes only ${e.edits.map((k) => ENTRY_LABEL[k]).join(' and ')}, but ${names} moved. Put ${moved.length > 1 ? 'them' : 'it'} back (Undo, or choose the exercise again).`,
      };
    }
  }
  return e.check(scene, placed);
}

const SAMPLES = 200;

/** Points p(k/SAMPLES), k = 0..SAMPLES, as a flat array. */
export function samplePolyline(g: Geometry, m: Mat4, n = SAMPLES): Float64Array {
  const out = new Float64Array(2 * (n + 1));
  const p = vec2();
  for (let k = 0; k <= n; k++) {
    curvePoint(g, k / n, m, p);
    out[2 * k] = p[0];
    out[2 * k + 1] = p[1];
  }
  return out;
}

function distanceToPolyline(x: number, y: number, poly: Float64Array): number {
  let best = Number.POSITIVE_INFINITY;
  for (let i = 0; i + 3 < poly.length; i += 2) {
    const d = distanceToSegment([x, y], [poly[i] ?? 0, poly[i + 1] ?? 0], [poly[i + 2] ?? 0, poly[i + 3] ?? 0]);
    if (d < best) best = d;
  }
  return best;
}

/** The maximum distance between two curves (symmetric Hausdorff distance of dense samples). */
export function curveDistance(a: Geometry, ma: Mat4, b: Geometry, mb: Mat4): number {
  const pa = samplePolyline(a, ma);
  const pb = samplePolyline(b, mb);
  let worst = 0;
  for (let i = 0; i < pa.length; i += 2) worst = Math.max(worst, distanceToPolyline(pa[i] ?? 0, pa[i + 1] ?? 0, pb));
  for (let i = 0; i < pb.length; i += 2) worst = Math.max(worst, distanceToPolyline(pb[i] ?? 0, pb[i + 1] ?? 0, pa));
  return worst;
}

const cross = (ax: number, ay: number, bx: number, by: number) => ax * by - ay * bx;

/** Does the curve cross itself? (Non-adjacent chords of a dense polyline intersect.) */
export function selfIntersects(g: Geometry, m: Mat4): boolean {
  const p = samplePolyline(g, m, 160);
  const n = p.length / 2 - 1;
  for (let i = 0; i < n; i++) {
    const ax = p[2 * i] ?? 0;
    const ay = p[2 * i + 1] ?? 0;
    const bx = p[2 * i + 2] ?? 0;
    const by = p[2 * i + 3] ?? 0;
    for (let j = i + 2; j < n; j++) {
      const cx = p[2 * j] ?? 0;
      const cy = p[2 * j + 1] ?? 0;
      const dx = p[2 * j + 2] ?? 0;
      const dy = p[2 * j + 3] ?? 0;
      const d1 = cross(bx - ax, by - ay, cx - ax, cy - ay);
      const d2 = cross(bx - ax, by - ay, dx - ax, dy - ay);
      const d3 = cross(dx - cx, dy - cy, ax - cx, ay - cy);
      const d4 = cross(dx - cx, dy - cy, bx - cx, by - cy);
      if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    }
  }
  return false;
}

/** Slowest interior point: t and |p′(t)| relative to the mean speed, plus the turn there (degrees). */
export function slowestPoint(g: Geometry, m: Mat4): { t: number; relativeSpeed: number; turnDegrees: number } {
  const v = vec2();
  let bestT = 0.5;
  let best = Number.POSITIVE_INFINITY;
  let sum = 0;
  const n = 400;
  for (let k = 0; k <= n; k++) {
    const t = k / n;
    const s = Math.hypot(...curveTangent(g, t, m, v));
    sum += s;
    if (t > 0.02 && t < 0.98 && s < best) {
      best = s;
      bestT = t;
    }
  }
  const mean = sum / (n + 1);
  const a = curveTangent(g, Math.max(0, bestT - 0.04), m);
  const b = curveTangent(g, Math.min(1, bestT + 0.04), m);
  const cos = (a[0] * b[0] + a[1] * b[1]) / (Math.hypot(...a) * Math.hypot(...b) || 1);
  return {
    t: bestT,
    relativeSpeed: mean > 0 ? best / mean : 0,
    turnDegrees: (Math.acos(Math.max(-1, Math.min(1, cos))) * 180) / Math.PI,
  };
}

/** Pass tolerance for "match the target", world units. */
export const MATCH_TOLERANCE = 0.05;

const START: Geometry = { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, 3] };

/** The exercises, in the order the menu lists them. */
export const EXERCISES: readonly Exercise[] = [
  {
    id: 'match',
    title: 'Match the dashed curve',
    instructions: `Move the points and tangents until your curve lies on the dashed target everywhere (within ${MATCH_TOLERANCE} units).`,
    start: START,
    step: 2,
    target: { p0: [-1.2, -0.7], p1: [1.3, 0.5], dp0: [0.6, 4.2], dp1: [3, -1.5] },
    check(scene) {
      const d = curveDistance(sceneSegment(scene), basisFor(scene.mode), this.target ?? START, basisFor('hermite'));
      return d <= MATCH_TOLERANCE
        ? { pass: true, message: `Matched: the curves are at most ${formatNumber(d, 3)} units apart.` }
        : {
            pass: false,
            message: `Not yet: the curves are up to ${formatNumber(d, 2)} units apart (need ≤ ${MATCH_TOLERANCE}).`,
          };
    },
  },
  {
    id: 'loop',
    title: 'Make a loop',
    instructions: 'Change only the tangents p′0 and p′1 so that the curve crosses itself.',
    start: START,
    step: 2,
    edits: ['dp0', 'dp1'],
    check(scene) {
      return selfIntersects(sceneSegment(scene), basisFor(scene.mode))
        ? { pass: true, message: 'A loop: the curve crosses itself.' }
        : { pass: false, message: 'No crossing yet. Hint: make the tangents long and point them across each other.' };
    },
  },
  {
    id: 'cusp',
    title: 'Make a cusp',
    instructions: 'Make the curve stop and turn back sharply: a point where p′(t) = 0 in the middle of the curve.',
    start: START,
    step: 2,
    check(scene) {
      // The features list's own test (one cusp tolerance, src/math/features.ts), so the exercise
      // passes exactly when the Derivatives workspace lists a cusp.
      const g = sceneSegment(scene);
      const m = basisFor(scene.mode);
      const cusp = cuspsOf(arcLengthOf(g, m))[0];
      const s = slowestPoint(g, m);
      const need = formatNumber(CUSP_TOLERANCE * 100, 0);
      return cusp !== undefined
        ? {
            pass: true,
            message: `A cusp at t ≈ ${formatNumber(cusp, 2)}: the speed drops to ${formatNumber(s.relativeSpeed * 100, 1)}% of its mean and the curve turns back.`,
          }
        : {
            pass: false,
            message: `Slowest at t ≈ ${formatNumber(s.t, 2)} with ${formatNumber(s.relativeSpeed * 100, 0)}% of the mean speed (need ≤ ${need}%, with the curve turning back there). Hint: p′(½) = 1.5(p1 − p0) − 0.25(p′0 + p′1).`,
          };
    },
  },
  {
    id: 'linear-x',
    title: 'Make x(t) linear in t',
    instructions: 'Make x(t) a straight line in the coordinate-functions plot: A = B = 0 for x.',
    start: START,
    step: 4,
    check(scene) {
      const c = coefficients(sceneSegment(scene), basisFor(scene.mode));
      const a = c.x[0];
      const b = c.x[1];
      return Math.abs(a) <= 0.02 && Math.abs(b) <= 0.02
        ? {
            pass: true,
            message: `x(t) = ${formatNumber(c.x[2])}t ${c.x[3] < 0 ? '−' : '+'} ${formatNumber(Math.abs(c.x[3]))}: linear.`,
          }
        : {
            pass: false,
            message: `A = ${formatNumber(a)}, B = ${formatNumber(b)} for x; both must be 0 (within 0.02). Hint: x′0 = x′1 = x1 − x0.`,
          };
    },
  },
  {
    id: 'one-inflection',
    title: 'Make exactly one inflection',
    instructions:
      'Starting from a curve that bends one way only, move the tangents until it bends first one way, then the other: exactly one inflection (the Derivatives workspace lists them).',
    start: { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, -3] },
    step: 2,
    check(scene) {
      // The features list's own root finding (src/math/features.ts): x′y″ − y′x″ changes sign.
      const found = inflectionsOf(derivativeOf(sceneSegment(scene), basisFor(scene.mode)));
      return found.length === 1
        ? {
            pass: true,
            message: `One inflection, at t = ${formatNumber(found[0] ?? 0, 3)}: the curve turns the other way there.`,
          }
        : {
            pass: false,
            message: `${found.length === 0 ? 'No inflection yet' : `${found.length} inflections`}: need exactly one. Hint: tangents pointing to the same side of the chord make an S.`,
          };
    },
  },
  CLOSE_LOOP,
  ...SPLINE_EXERCISES,
  ...BASES_EXERCISES,
];

/** An exercise by id. */
export const exerciseById = (id: string | null): Exercise | undefined => EXERCISES.find((e) => e.id === id);
