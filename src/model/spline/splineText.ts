/**
 * The spline panel's words (pure): the knot and segment count, the rule's name, and each join's
 * badge — what actually holds there, measured from the two segments' polynomials by
 * `measureJoin`, with the numbers (|Δp′|, the angle between the tangents, |Δp″|), never only the
 * badge. Allocation convention: fresh strings per call (joins are written when the spline changes).
 */

import type { Geometry, GeometryKey } from '../../math/hermite';
import type { TangentRule } from '../../math/splineRules';
import { formatNumber, groupDigits } from '../core/format';
import { ENTRY_COLOR } from '../display/palette';
import { type JoinMeasure, measureJoin, type Spline, segmentCount, segments, splineSize } from './spline';

/** "5 knots, 4 segments" (singular where it is one). */
export function countText(s: Spline): string {
  const k = s.knots.length;
  const n = segmentCount(s);
  return `${groupDigits(k)} knot${k === 1 ? '' : 's'}, ${groupDigits(n)} segment${n === 1 ? '' : 's'}`;
}

/** "segment 2: knots 2 → 3" (the last segment of a closed curve ends at knot 0). */
export const segmentName = (i: number, knots: number): string =>
  `segment ${i}: knots ${i} → ${knots > 0 ? (i + 1) % knots : 0}`;

/**
 * The colour of a segment entry: one segment (the lecture) keeps the four entry colours; in a
 * spline the entries take their knot's colour — p0, p′0 knot i's, p1, p′1 knot i + 1's — alternating
 * by knot parity, so a knot keeps its colour as u crosses a join (style.css .by-knot does the same
 * for the typeset G rows).
 */
export function entryColour(key: GeometryKey, segment: number, segmentsInSpline: number): string {
  if (segmentsInSpline <= 1) return ENTRY_COLOR[key];
  const knot = key === 'p0' || key === 'dp0' ? segment : segment + 1;
  return knot % 2 === 0 ? ENTRY_COLOR.p0 : ENTRY_COLOR.p1;
}

/** The rules as the menu names them. */
export const RULE_NAMES: Readonly<Record<TangentRule['kind'], string>> = {
  manual: 'Manual (drag the tangents)',
  'catmull-rom': 'Catmull-Rom (α)',
  cardinal: 'Cardinal (tension c)',
  kb: 'Kochanek–Bartels',
  natural: 'Natural C2',
  bspline: 'B-spline (approximating, C2)',
};

/** The strongest continuity that holds at a join: C2 (with C1), C1, G1, C0, or none. */
export type JoinBadge = 'C2' | 'C1' | 'G1' | 'C0' | 'none';

/** The badge a measured join earns. */
export function joinBadge(m: JoinMeasure): JoinBadge {
  if (!m.holds.C0) return 'none';
  if (m.holds.C1) return m.holds.C2 ? 'C2' : 'C1';
  return m.holds.G1 ? 'G1' : 'C0';
}

/** The knots that have a join: every knot when closed, the interior ones when open. */
export function joinKnots(s: Spline): { readonly first: number; readonly last: number } {
  return s.closed ? { first: 0, last: s.knots.length - 1 } : { first: 1, last: s.knots.length - 2 };
}

/** The angle in degrees, one decimal; "—" when a tangent vanishes (no direction to compare). */
const degrees = (g1: number | null): string => (g1 === null ? '—' : `${formatNumber((g1 * 180) / Math.PI, 1)}°`);

/** A join's numbers as shown: "|Δp′| = 0.000 · ∠ 0.0° · |Δp″| = 1.234". */
export function joinNumbersText(m: JoinMeasure): string {
  return `|Δp′| = ${formatNumber(m.c1, 3)} · ∠ ${degrees(m.g1)} · |Δp″| = ${formatNumber(m.c2, 3)}`;
}

/** A join as one sentence for screen readers. */
export function joinSpoken(knot: number, m: JoinMeasure): string {
  const angle =
    m.g1 === null ? 'no angle (a tangent vanishes)' : `angle ${formatNumber((m.g1 * 180) / Math.PI, 1)} degrees`;
  const said = (v: number) => formatNumber(v, 3).replace('\u2212', 'minus ');
  return `Knot ${knot}: ${joinBadge(m)} holds; tangent jump ${said(m.c1)}, ${angle}, second-derivative jump ${said(m.c2)}.`;
}

/** One join, measured: its knot, badge and texts; null where the knot has no join (an open end). */
export interface JoinRow {
  readonly knot: number;
  readonly badge: JoinBadge;
  readonly numbers: string;
  readonly spoken: string;
}

/** Knot i's join row, or null. */
export function joinRow(s: Spline, knot: number): JoinRow | null {
  const m = measureJoin(s, knot);
  if (!m) return null;
  return { knot, badge: joinBadge(m), numbers: joinNumbersText(m), spoken: joinSpoken(knot, m) };
}

const BADGES: readonly JoinBadge[] = ['C2', 'C1', 'G1', 'C0', 'none'];
const NO_JOIN = 255;

/** Every join's badge of one spline, and how many of each (see tallyJoins). */
export interface JoinTally {
  readonly spline: Spline;
  readonly segments: readonly Geometry[];
  readonly size: number;
  /** Per knot: its badge's index in BADGES, or NO_JOIN. */
  readonly badges: Uint8Array;
  readonly counts: Readonly<Record<JoinBadge, number>>;
}

/**
 * A tally of `s`'s joins measured a slice at a time, so a long spline's count can be spread over
 * idle tasks (the spline panel, after an import). With `prev` (a tally of a spline of as many
 * knots, as closed and of the same size) only the joins next to a segment that is another object
 * than prev's are measured again — a knot drag of a 1 000-knot spline measures five joins, not
 * 999 (segments are memoised and a drag patches them, spline.ts) — and the rest copied; without,
 * all are measured.
 */
export interface JoinTallyWork {
  readonly spline: Spline;
  /** Joins measured so far (measureJoin calls): what the work has cost. */
  readonly measured: number;
  /** Measure at most `budget` more joins: the finished tally, or null while joins are left. */
  step(budget: number): JoinTally | null;
}

/** Start tallying `s`'s joins (nothing is measured until `step`). */
export function joinTallyWork(s: Spline, prev: JoinTally | null): JoinTallyWork {
  const segs = segments(s);
  const size = splineSize(s);
  const n = s.knots.length;
  const { first, last } = joinKnots(s);
  const base =
    prev &&
    prev.badges.length === n &&
    prev.spline.closed === s.closed &&
    prev.size === size &&
    prev.segments.length === segs.length
      ? prev
      : null;
  const badges = base ? base.badges.slice() : new Uint8Array(n).fill(NO_JOIN);
  let next = first; // the next join to look at
  let measured = 0;
  let done: JoinTally | null = null;
  return {
    spline: s,
    get measured() {
      return measured;
    },
    step(budget) {
      let spent = 0;
      for (; next <= last && spent < budget; next++) {
        const i = next;
        const before = (i - 1 + n) % n;
        if (base && segs[i] === base.segments[i] && segs[before] === base.segments[before]) continue;
        const m = measureJoin(s, i);
        badges[i] = m ? BADGES.indexOf(joinBadge(m)) : NO_JOIN;
        spent++;
        measured++;
      }
      if (next <= last) return null;
      if (!done) {
        const counts: Record<JoinBadge, number> = { C2: 0, C1: 0, G1: 0, C0: 0, none: 0 };
        for (let i = first; i <= last; i++) {
          const b = BADGES[badges[i] ?? NO_JOIN];
          if (b) counts[b]++;
        }
        done = { spline: s, segments: segs, size, badges, counts };
      }
      return done;
    },
  };
}

/** Every join's badge of `s`, measured at once (see joinTallyWork for `prev`). */
export function tallyJoins(s: Spline, prev: JoinTally | null): JoinTally {
  const tally = joinTallyWork(s, prev).step(Number.POSITIVE_INFINITY);
  if (!tally) throw new Error('Hermite Lab: an unbounded join tally stopped early');
  return tally;
}

/** "12 joins: 3 C2, 8 C1, 1 C0" — a finished tally's badges counted. */
export function tallySummary(tally: JoinTally): string {
  const { first, last } = joinKnots(tally.spline);
  const total = Math.max(0, last - first + 1);
  const parts = BADGES.filter((b) => tally.counts[b] > 0).map((b) => `${tally.counts[b]} ${b}`);
  return `${groupDigits(total)} join${total === 1 ? '' : 's'}${parts.length ? `: ${parts.join(', ')}` : ''}`;
}

/** What the summary says while a long spline's joins are still being measured. */
export function tallyPending(s: Spline): string {
  const { first, last } = joinKnots(s);
  const total = Math.max(0, last - first + 1);
  return `${groupDigits(total)} join${total === 1 ? '' : 's'}: measuring…`;
}

// The last spline summarised: the next one (a drag frame) is tallied from it.
let lastTally: JoinTally | null = null;

/** "12 joins: 3 C2, 8 C1, 1 C0" — the badges counted (for splines with too many joins to list). */
export function joinSummary(s: Spline): string {
  const tally = tallyJoins(s, lastTally);
  lastTally = tally;
  return tallySummary(tally);
}

/** The hint under the panel's title. */
export const SPLINE_HINT = 'Double-click empty canvas to add a knot; double-click the curve to insert one.';

/** Why the join menu is off under a computed rule. */
export const JOINS_MANUAL_ONLY = 'Joins apply to hand-drawn tangents: choose the manual rule to set them.';
