/**
 * De Casteljau's construction at t on the canvas, as display-list marks (so the GL and Canvas 2D
 * renderers, SVG, PNG and TikZ draw it like every other mark): the segment under u's Bézier
 * control polygon (level 0, thin solid), level 1's three points and two dashed segments, level
 * 2's two points and dotted segment, and a ring round p(t) (level 3); with the halves on, the
 * two halves' control polygons under it all, the left in p0's colour and the right in p1's.
 * Written before the other marks, so the handles and p(t) stay on top (display.ts).
 *
 * Each level has its own colour *and* line style, so the levels read apart without colour. Dashes
 * and dots are short capsules and discs along the segment, spaced in CSS px (`cssPerUnit`) and
 * capped per segment, so the construction never needs more than CASTELJAU_MARKS marks.
 *
 * Allocation convention: world points go through module-level buffers; nothing allocates per frame.
 */
import { bezierFromBasis } from '../../math/bezier';
import {
  CASTELJAU_FLOATS,
  casteljauKnotHalf,
  casteljauKnotSide,
  casteljauNeighbourIndex,
  casteljauOfBasis,
  type KnotSide,
} from '../../math/casteljau';
import type { Geometry } from '../../math/hermite';
import { stepAt } from '../lessons/lecture';
import { segments } from '../spline/spline';
import type { AppState } from '../state/intents';
import { drawMatrix, otherBasis, type Scene, sceneRowsGeometry, sceneT, segmentIndex } from '../state/scene';
import { writeMark } from './displayMarks';
import { ENTRY_COLOR, rgb } from './palette';

/**
 * The construction's colours, as CSS hex: level 0 a neutral dark grey, level 1 olive, level 2
 * indigo, the ring round p(t) near-black (the moving point keeps its orange). Each ≥ 4.5:1 on
 * white and on the canvas background, so the panel's list can print its points in them.
 */
export const CASTELJAU_COLOR = {
  level0: '#55554F',
  level1: '#6B6B00',
  level2: '#3A2A91',
  level3: '#1F2430',
} as const;

/** The most marks the construction writes (polygon, levels, ring, halves; see the module note). */
export const CASTELJAU_MARKS = 48;
/** Dashes per level-1 segment and dots on level 2's segment, at most. */
const MAX_DASHES = 8;
const MAX_DOTS = 12;
/** Dash period and dot period along a segment, CSS px at scale 1. */
const DASH_PERIOD_PX = 14;
const DOT_PERIOD_PX = 9;

type Rgb = readonly [number, number, number];
const L0: Rgb = rgb(CASTELJAU_COLOR.level0);
const L1: Rgb = rgb(CASTELJAU_COLOR.level1);
const L2: Rgb = rgb(CASTELJAU_COLOR.level2);
const L3: Rgb = rgb(CASTELJAU_COLOR.level3);
const LEFT_HALF: Rgb = rgb(ENTRY_COLOR.p0);
const RIGHT_HALF: Rgb = rgb(ENTRY_COLOR.p1);

/**
 * Is the construction on the canvas and in the panel for `state`: in Explore its toggle, in a
 * lecture step only if the step shows it (the toggle's panel is not in the steps, so a toggle left
 * on in Explore must not draw over a step where nothing could turn it off).
 */
export const casteljauShown = (state: AppState): boolean =>
  state.step > 0 ? stepAt(state.step).casteljau !== undefined : state.casteljau;
/** Are the two halves shown (in Explore the toggle with the construction; in a step, a step that ends with them)? */
export const casteljauHalvesShown = (state: AppState): boolean =>
  state.step > 0 ? stepAt(state.step).casteljau === 'halves' : state.casteljau && state.casteljauHalves;

/**
 * Is the construction collapsed onto an end of its segment (casteljauKnotSide)? Its levels and
 * their names are then left out; the halves are the two segments that meet at the knot.
 */
export const casteljauCollapsed = (scene: Scene): boolean => casteljauKnotSide(sceneT(scene)) !== 0;

/**
 * The other segment at the knot the construction collapsed onto (casteljauNeighbourIndex); null
 * when there is none, and in another basis (one segment).
 */
function neighbourSegment(scene: Scene, side: KnotSide): Geometry | null {
  if (otherBasis(scene)) return null;
  const all = segments(scene.spline);
  const k = casteljauNeighbourIndex(segmentIndex(scene), all.length, scene.spline.closed, side);
  return k === null ? null : (all[k] ?? null);
}

const c = new Float64Array(CASTELJAU_FLOATS);
/** The neighbouring segment's Bézier control points (8 floats). */
const other = new Float64Array(8);
let target: Float64Array = new Float64Array(0);
let n = 0;
let px = 1;

/** Append one mark (a capsule, or a disc when a = b) to the list's array; sizes in CSS px before the scale. */
function put(ax: number, ay: number, bx: number, by: number, col: Rgb, alpha: number, radius: number, ring: number) {
  writeMark(target, n++, px, ax, ay, bx, by, col, alpha, radius, 0, ring, 0);
}

const at = (i: number): number => c[i] ?? 0;

/** A segment between the points at float indices i and j, as one capsule. */
function solid(i: number, j: number, col: Rgb, alpha: number, radius: number) {
  put(at(i), at(i + 1), at(j), at(j + 1), col, alpha, radius, 0);
}

/** The neighbouring segment's control polygon as a half (wide, translucent, like the halves). */
function otherPolygon(col: Rgb) {
  for (let i = 0; i < 6; i += 2)
    put(other[i] ?? 0, other[i + 1] ?? 0, other[i + 2] ?? 0, other[i + 3] ?? 0, col, 0.4, 4.5, 0);
}

/** The segment `pieces` last measured: its start and its direction, world units. */
let sx = 0;
let sy = 0;
let sdx = 0;
let sdy = 0;

/**
 * How many pieces of `periodPx` CSS px (at scale 1) the segment from point i to point j holds, at
 * least 1 and at most `most`; leaves the segment in sx, sy, sdx, sdy for the pieces' ends.
 */
function pieces(i: number, j: number, periodPx: number, most: number, cssPerUnit: number): number {
  sx = at(i);
  sy = at(i + 1);
  sdx = at(j) - sx;
  sdy = at(j + 1) - sy;
  const len = Math.hypot(sdx, sdy) * cssPerUnit;
  return Math.max(1, Math.min(most, Math.round(len / (periodPx * px))));
}

/** Dashes (capsules on 55 % of each period) from point i to point j. */
function dashed(i: number, j: number, col: Rgb, cssPerUnit: number) {
  const k = pieces(i, j, DASH_PERIOD_PX, MAX_DASHES, cssPerUnit);
  for (let d = 0; d < k; d++) {
    const s0 = d / k;
    const s1 = (d + 0.55) / k;
    put(sx + s0 * sdx, sy + s0 * sdy, sx + s1 * sdx, sy + s1 * sdy, col, 1, 1.5, 0);
  }
}

/** Dots (discs) from point i to point j, both ends included. */
function dotted(i: number, j: number, col: Rgb, cssPerUnit: number) {
  const k = pieces(i, j, DOT_PERIOD_PX, MAX_DOTS - 1, cssPerUnit);
  for (let d = 0; d <= k; d++)
    put(sx + (d / k) * sdx, sy + (d / k) * sdy, sx + (d / k) * sdx, sy + (d / k) * sdy, col, 1, 1.8, 0);
}

/** A point of the construction (float index i) as a disc with a white outline. */
function disc(i: number, col: Rgb, radius: number) {
  put(at(i), at(i + 1), at(i), at(i + 1), col, 1, radius, 1.5);
}

/**
 * Write the construction's marks for `state` into `out` from mark 0 (sizes × `scale`; dashes
 * spaced at `cssPerUnit` CSS px per world unit); returns how many were written (0 when it is off).
 */
export function writeCasteljauMarks(state: AppState, scale: number, cssPerUnit: number, out: Float64Array): number {
  if (!casteljauShown(state)) return 0;
  const { scene } = state;
  casteljauOfBasis(sceneRowsGeometry(scene), drawMatrix(scene), sceneT(scene), c);
  target = out;
  n = 0;
  px = scale;
  const side = casteljauKnotSide(sceneT(scene));
  const collapsed = side !== 0;
  if (casteljauHalvesShown(state) && side !== 0) {
    // On a knot (after Split at t): the halves are the two segments meeting there, each its own
    // Bézier polygon; the segment under u is one, the neighbour the other.
    const mine = casteljauKnotHalf(side) === 'left' ? LEFT_HALF : RIGHT_HALF;
    solid(0, 2, mine, 0.4, 4.5);
    solid(2, 4, mine, 0.4, 4.5);
    solid(4, 6, mine, 0.4, 4.5);
    const g = neighbourSegment(scene, side);
    if (g) {
      bezierFromBasis(g, drawMatrix(scene), other);
      otherPolygon(mine === LEFT_HALF ? RIGHT_HALF : LEFT_HALF);
    }
  } else if (casteljauHalvesShown(state)) {
    // Left half P0 Q0 R0 S, right half S R1 Q2 P3 (casteljau.ts), wide and translucent underneath.
    solid(0, 8, LEFT_HALF, 0.4, 4.5);
    solid(8, 14, LEFT_HALF, 0.4, 4.5);
    solid(14, 18, LEFT_HALF, 0.4, 4.5);
    solid(18, 16, RIGHT_HALF, 0.4, 4.5);
    solid(16, 12, RIGHT_HALF, 0.4, 4.5);
    solid(12, 6, RIGHT_HALF, 0.4, 4.5);
  }
  // Level 0: the control polygon P0 P1 P2 P3.
  solid(0, 2, L0, 0.85, 1.2);
  solid(2, 4, L0, 0.85, 1.2);
  solid(4, 6, L0, 0.85, 1.2);
  // Level 1: Q0 Q1 and Q1 Q2, dashed; level 2: R0 R1, dotted (collapsed, all on an end point).
  if (!collapsed) {
    dashed(8, 10, L1, cssPerUnit);
    dashed(10, 12, L1, cssPerUnit);
    dotted(14, 16, L2, cssPerUnit);
  }
  for (let i = 0; i <= 6; i += 2) disc(i, L0, 4);
  if (!collapsed) {
    for (let i = 8; i <= 12; i += 2) disc(i, L1, 5);
    for (let i = 14; i <= 16; i += 2) disc(i, L2, 5);
  }
  // Level 3 is p(t): a ring the moving point's own disc sits in.
  disc(18, L3, 10);
  return n;
}
