/**
 * The splines lesson's exercises (docs/lessons.md): each checks itself from the spline's own
 * measured joins (measureJoin: the two segments' polynomials, not the stored tangents) or from
 * dense samples of the whole curve. Pure. Listed after the lecture's in exercises.ts.
 */
import { formatNumber } from '../core/format';
import { JOIN_TOLERANCE, knotOf, measureJoin, type Spline, segmentCount, splinePoint } from '../spline/spline';
import type { Scene } from '../state/scene';

/** What exercises.ts needs of one (its Exercise interface, without the import cycle). */
interface SplineExercise {
  readonly id: 'g1-join' | 'closed-c1' | 'match-spline';
  readonly title: string;
  readonly instructions: string;
  readonly start: {
    p0: readonly [number, number];
    p1: readonly [number, number];
    dp0: readonly [number, number];
    dp1: readonly [number, number];
  };
  readonly step: number;
  readonly spline: { readonly start: Spline; readonly target?: Spline };
  check(scene: Scene): { pass: boolean; message: string };
}

const knot = knotOf;

/** Three knots with a C0 corner at knot 1 (the lesson's step-9 curve). */
const CORNER: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [knot([-1.6, -0.6], [1.5, 2]), knot([0, 0.4], [2, 0.5], [1, -1.5]), knot([1.6, -0.4], [1.5, 1])],
};

/** Four knots, open, with hand-drawn tangents that do not match at the joins. */
const SQUARE: Spline = {
  closed: false,
  rule: { kind: 'manual' },
  knots: [
    knot([-1, -0.8], [1, 0]),
    knot([1, -0.8], [0, 1.5], [1, 1]),
    knot([1, 0.8], [-1.5, 0], [-1, 1]),
    knot([-1, 0.8], [0, -1]),
  ],
};

/** The dashed target: four knots under centripetal Catmull-Rom. */
const TARGET: Spline = {
  closed: false,
  rule: { kind: 'catmull-rom', alpha: 0.5 },
  knots: [knot([-1.6, -0.5], [0, 0]), knot([-0.5, 0.7], [0, 0]), knot([0.6, -0.6], [0, 0]), knot([1.6, 0.5], [0, 0])],
};
/** Where the match starts: the same rule, the knots moved. */
const TARGET_START: Spline = {
  ...TARGET,
  knots: [knot([-1.6, 0.3], [0, 0]), knot([-0.6, -0.3], [0, 0]), knot([0.5, 0.3], [0, 0]), knot([1.6, -0.3], [0, 0])],
};

/** Pass tolerance for matching the dashed spline, world units. */
export const SPLINE_MATCH_TOLERANCE = 0.05;

/** Dense samples of a whole spline: 48 per segment. */
function samples(s: Spline): Float64Array {
  const n = segmentCount(s) * 48;
  const out = new Float64Array(2 * (n + 1));
  const p: [number, number] = [0, 0];
  for (let k = 0; k <= n; k++) {
    splinePoint(s, (k / n) * segmentCount(s), p);
    out[2 * k] = p[0];
    out[2 * k + 1] = p[1];
  }
  return out;
}

/** Symmetric sampled distance between two splines (nearest sample, both ways), world units. */
export function splineDistance(a: Spline, b: Spline): number {
  const pa = samples(a);
  const pb = samples(b);
  const oneWay = (from: Float64Array, to: Float64Array) => {
    let worst = 0;
    for (let i = 0; i < from.length; i += 2) {
      let best = Number.POSITIVE_INFINITY;
      for (let j = 0; j < to.length; j += 2)
        best = Math.min(best, Math.hypot((from[i] ?? 0) - (to[j] ?? 0), (from[i + 1] ?? 0) - (to[j + 1] ?? 0)));
      worst = Math.max(worst, best);
    }
    return worst;
  };
  return Math.max(oneWay(pa, pb), oneWay(pb, pa));
}

const firstSegment = (s: Spline) => {
  const [a, b] = s.knots;
  return { p0: a?.p ?? [0, 0], p1: b?.p ?? [0, 0], dp0: a?.out ?? [0, 0], dp1: b?.in ?? [0, 0] } as const;
};

const degrees = (rad: number | null) => (rad === null ? '—' : `${formatNumber((rad * 180) / Math.PI, 1)}°`);

/** The splines lesson's exercises, in menu order. */
export const SPLINE_EXERCISES: readonly SplineExercise[] = [
  {
    id: 'g1-join',
    title: 'Make a join G1, not C1',
    instructions:
      'Make the two segments meet at knot 1 with in and out pointing the same way but with different lengths (G1, not C1). The join menu keeps G1 while you drag.',
    start: firstSegment(CORNER),
    step: 10,
    spline: { start: CORNER },
    check(scene) {
      const m = measureJoin(scene.spline, 1);
      if (!m) return { pass: false, message: 'Knot 1 is not a join: the spline needs at least three knots.' };
      const numbers = `the angle is ${degrees(m.g1)} and |Δp′| = ${formatNumber(m.c1, 3)}`;
      if (m.holds.C1)
        return { pass: false, message: `That join is C1 (${numbers}): give in and out different lengths.` };
      if (!m.holds.G1)
        return {
          pass: false,
          message: `Not G1 yet: ${numbers}. Set knot 1’s join to G1 (it makes the tangents parallel), then drag one tangent longer.`,
        };
      return { pass: true, message: `G1 but not C1: ${numbers}.` };
    },
  },
  {
    id: 'closed-c1',
    title: 'Close the loop, C1',
    instructions:
      'Close the spline and make every join C1 (equal in and out tangents), by hand with the join menu or with a rule that gives C1.',
    start: firstSegment(SQUARE),
    step: 11,
    spline: { start: SQUARE },
    check(scene) {
      const s = scene.spline;
      if (!s.closed) return { pass: false, message: 'The spline is still open: close it (the Closed toggle).' };
      const bad: string[] = [];
      let worst = 0;
      for (let i = 0; i < s.knots.length; i++) {
        const m = measureJoin(s, i);
        if (!m) continue;
        worst = Math.max(worst, m.c1);
        if (!m.holds.C1) bad.push(String(i));
      }
      return bad.length === 0
        ? {
            pass: true,
            message: `A closed C1 loop: every |Δp′| ≤ ${formatNumber(worst, 3)} (within ${JOIN_TOLERANCE} of the size).`,
          }
        : {
            pass: false,
            message: `Not C1 at knot${bad.length > 1 ? 's' : ''} ${bad.join(', ')} (the largest |Δp′| is ${formatNumber(worst, 3)}). Uniform Catmull-Rom (α = 0) or cardinal gives C1; centripetal gives only G1.`,
          };
    },
  },
  {
    id: 'match-spline',
    title: 'Match the dashed spline',
    instructions: `Move the four knots until your spline lies on the dashed one everywhere (within ${SPLINE_MATCH_TOLERANCE} units).`,
    start: firstSegment(TARGET_START),
    step: 11,
    spline: { start: TARGET_START, target: TARGET },
    check(scene) {
      if (scene.spline.knots.length !== 4)
        return { pass: false, message: `Use four knots (you have ${scene.spline.knots.length}).` };
      const d = splineDistance(scene.spline, TARGET);
      return d <= SPLINE_MATCH_TOLERANCE
        ? { pass: true, message: `Matched: the splines are at most ${formatNumber(d, 3)} units apart.` }
        : {
            pass: false,
            message: `Not yet: the splines are up to ${formatNumber(d, 2)} units apart (need ≤ ${SPLINE_MATCH_TOLERANCE}).`,
          };
    },
  },
];
