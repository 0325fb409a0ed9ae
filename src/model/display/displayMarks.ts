/**
 * What marks the canvas shows for a state (the lecture step's policy), written into the display
 * list's preallocated array in world units and CSS px (no allocation per frame; layout in
 * display.ts, MARK_FLOATS). Paint order = array order: weighted vectors, the other knots' tangent
 * arrows, the segment under u's tangent arrows, p′(t), the selected knot's ring, the hover/active
 * halo, the other knots' discs, the segment's handles, p(t).
 *
 * The segment under u is drawn as the lecture draws its one segment (p0, p1, p′0, p′1 in their
 * colours, tangent tips as discs unless a derived one folds into its knot, see tangentFolded); every other knot costs at most three marks (a neutral disc and
 * its tangent arrows, whose heads are the tangent handles), so a spline needs 3 · knots + 16.
 * Until the renderers take that many, a smaller list shows the segment under u whole and as many
 * of the other knots' marks as fit after it (knot order); the segment's own marks never overflow.
 */
import type { Basis } from '../../math/basis';
import { basisAt, basisDerivativeAt, combine, GEOMETRY_KEYS, type GeometryKey } from '../../math/hermite';
import { type MutVec2, vec2, vec4 } from '../../math/vec';
import {
  entryAt,
  entryKnots,
  HANDLE_DISC_CSS,
  handleEntry,
  handlePositionInto,
  hasHandle,
  type KnotRole,
  knotValue,
  parseHandle,
  rowAnchorInto,
  rowPositionInto,
  rowSign,
  tangentFolded,
} from '../canvas/handles';
import { stepAt } from '../lessons/lecture';
import { knotTangents } from '../spline/spline';
import type { AppState } from '../state/intents';
import {
  drawMatrix,
  otherBasis,
  sceneRows,
  sceneRowsGeometry,
  sceneSegmentCount,
  sceneT,
  segmentIndex,
  TANGENT_DISPLAY_SCALE,
} from '../state/scene';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from './palette';

/** Marks the segment under u can need beyond the knots' own: weights 4, arrows 2, p′(t), halo, ring, tips 2, p(t). */
export const SEGMENT_MARKS = 16;
/** Marks a state can need at most for a spline of `knots` knots. */
export const marksNeeded = (knots: number): number => 3 * knots + SEGMENT_MARKS;

/** Floats per mark (the layout is documented in display.ts). */
export const MARK_FLOATS = 12;
const FLOATS = MARK_FLOATS;
/**
 * Where each field of a mark sits within its MARK_FLOATS floats: the ends a, b (world), the
 * straight colour (0..1), then the sizes in CSS px (radius, arrow-head length, white outline,
 * how far b is pulled back toward a). `put` writes them; `markAt` is the one reader of the 2D
 * outputs; marks.vert reads the same layout as three vec4s.
 */
export const MARK_FIELD = {
  ax: 0,
  ay: 1,
  bx: 2,
  by: 3,
  r: 4,
  g: 5,
  b: 6,
  alpha: 7,
  radius: 8,
  head: 9,
  ring: 10,
  inset: 11,
} as const;
const F = MARK_FIELD;

/** One mark, decoded: world ends, straight colour 0..1, sizes in CSS px (see MARK_FIELD). */
export interface Mark {
  ax: number;
  ay: number;
  bx: number;
  by: number;
  r: number;
  g: number;
  b: number;
  alpha: number;
  radius: number;
  head: number;
  ring: number;
  inset: number;
}

/** A record for `markAt` to fill (make one per consumer, not per mark). */
export const createMark = (): Mark => ({
  ax: 0,
  ay: 0,
  bx: 0,
  by: 0,
  r: 0,
  g: 0,
  b: 0,
  alpha: 0,
  radius: 0,
  head: 0,
  ring: 0,
  inset: 0,
});

/** Mark `i` of `marks` (MARK_FLOATS floats each) into `out`, which it returns; no allocation. */
export function markAt(marks: ArrayLike<number>, i: number, out: Mark): Mark {
  const o = i * FLOATS;
  out.ax = marks[o + F.ax] ?? 0;
  out.ay = marks[o + F.ay] ?? 0;
  out.bx = marks[o + F.bx] ?? 0;
  out.by = marks[o + F.by] ?? 0;
  out.r = marks[o + F.r] ?? 0;
  out.g = marks[o + F.g] ?? 0;
  out.b = marks[o + F.b] ?? 0;
  out.alpha = marks[o + F.alpha] ?? 0;
  out.radius = marks[o + F.radius] ?? 0;
  out.head = marks[o + F.head] ?? 0;
  out.ring = marks[o + F.ring] ?? 0;
  out.inset = marks[o + F.inset] ?? 0;
  return out;
}

type Rgb = readonly [number, number, number];
/**
 * The segment's entry colours, the same rule as the panels' (splineText.ts `entryColour`): the
 * lecture's four colours for one segment; in a spline each knot's colour (alternating, so a knot
 * keeps its colour across a join) for its point and its tangent. Tables built once; a frame picks
 * one by the parities of the segment's two knots.
 */
const rgbTable = (colour: (key: GeometryKey) => string): Readonly<Record<GeometryKey, Rgb>> => ({
  p0: rgb(colour('p0')),
  p1: rgb(colour('p1')),
  dp0: rgb(colour('dp0')),
  dp1: rgb(colour('dp1')),
});
const LECTURE_RGB = rgbTable((k) => ENTRY_COLOR[k]);
const KNOT_PARITY_RGB = [0, 1].map((a) =>
  [0, 1].map((b) => rgbTable((k) => ((k === 'p0' || k === 'dp0' ? a : b) === 0 ? ENTRY_COLOR.p0 : ENTRY_COLOR.p1))),
);
/** The entry colours of the segment under u (see above). */
export function segmentRgb(scene: AppState['scene']): Readonly<Record<GeometryKey, Rgb>> {
  const count = sceneSegmentCount(scene);
  if (count <= 1) return LECTURE_RGB;
  const i = segmentIndex(scene);
  const a = i % 2;
  const b = (i + 1) % 2; // as entryColour counts knots (a closed spline's last join is not wrapped)
  return KNOT_PARITY_RGB[a]?.[b] ?? LECTURE_RGB;
}
let ENTRY_RGB = LECTURE_RGB;
const POINT_RGB: Rgb = rgb(CANVAS_COLOR.point);
const KNOT_RGB: Rgb = rgb(CANVAS_COLOR.knot);
const KEYS = GEOMETRY_KEYS;

/** The weights chain's order of rows: as written, or the lecture's with each point's tangent after it. */
const ROW_CHAIN = [0, 1, 2, 3] as const;
const HERMITE_CHAIN = [0, 2, 1, 3] as const;
/** CSS px the chain's last arrow stops before p(t): the disc's radius (7) and ring (2). */
const CHAIN_END_INSET = 9;
const isHermiteLayout = (roles: Basis['roles']): boolean =>
  roles[0] === 'point' && roles[1] === 'point' && roles[2] === 'vector' && roles[3] === 'vector';

const basis = vec4();
const dbasis = vec4();
const partial = vec4();
const p = vec2();
const dp = vec2();
const from = vec2();
const to = vec2();
const hp: MutVec2 = vec2();

// The array being written and the style's size factor, module-level so `put` is not a new
// closure every frame.
let target: Float64Array = new Float64Array(0);
let px = 1;
let n = 0;

/**
 * Write one mark at index `i` of `out`, its sizes (CSS px) times `scale`; throws when the array is
 * full. The one writer of the mark layout (MARK_FIELD): every module that writes marks calls it.
 */
export function writeMark(
  out: Float64Array,
  i: number,
  scale: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  c: Rgb,
  alpha: number,
  radius: number,
  head: number,
  ring: number,
  inset: number,
): void {
  const o = i * FLOATS;
  if (o + FLOATS > out.length)
    throw new Error(`display list: more than ${out.length / FLOATS} marks (the preallocated array is full)`);
  out[o + F.ax] = ax;
  out[o + F.ay] = ay;
  out[o + F.bx] = bx;
  out[o + F.by] = by;
  out[o + F.r] = c[0];
  out[o + F.g] = c[1];
  out[o + F.b] = c[2];
  out[o + F.alpha] = alpha;
  out[o + F.radius] = radius * scale;
  out[o + F.head] = head * scale;
  out[o + F.ring] = ring * scale;
  out[o + F.inset] = inset * scale;
}

/** Append one mark to `target` (sizes in CSS px before the style's scale). */
function put(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  c: Rgb,
  alpha: number,
  radius: number,
  head: number,
  ring: number,
  inset: number,
): void {
  writeMark(target, n, px, ax, ay, bx, by, c, alpha, radius, head, ring, inset);
  n++;
}

/**
 * Fill `out` with the marks for `state` at size factor `scale` seen at `cssPerUnit` (CSS px per
 * world unit: a derived tangent too short to clear its knot's disc gets no tip disc, see
 * tangentFolded), from mark `start` (marks drawn under these, e.g. de Casteljau's construction,
 * come first); returns the count written in all.
 * `velocity` false leaves out the arrow p′(t)/3 at the moving point: de Casteljau's level 2 draws
 * that same line (R₁ − R₀ = p′(t)/3, through p(t)), and the arrow over it hid R₁.
 */
export function writeMarks(
  state: AppState,
  scale: number,
  cssPerUnit: number,
  out: Float64Array,
  start = 0,
  velocity = true,
): number {
  const { scene } = state;
  // The segment's rows in the active basis and that basis's M: p(t) and the weights diagram are
  // the same products the shader forms ([t³ t² t 1] · M · G), whatever the basis.
  const g = sceneRowsGeometry(scene);
  ENTRY_RGB = segmentRgb(scene);
  target = out;
  px = scale;
  n = start;
  const m = drawMatrix(scene);
  basisAt(sceneT(scene), m, basis);
  combine(g, basis, p);
  const hermite = scene.mode === 'hermite';
  const step = stepAt(state.step);
  const bspline = scene.spline.rule.kind === 'bspline';
  const tangents = hermite && step.tangents && !bspline;

  // The matrix product as geometry, tip to tail from the origin and ending at p(t). The lecture's
  // rows are added as H0·p0, + H2·p′0, + H1·p1, + H3·p′1: in the row order the two point terms of
  // the lecture's symmetric curve (p1 = −p0) lie on one line and the second hid the first. The
  // last arrow stops short of the p(t) disc drawn over its tip.
  if (state.showWeights) {
    from[0] = 0;
    from[1] = 0;
    const keys = hermite ? 4 : 2;
    const order = keys === 4 && isHermiteLayout(scene.basis.roles) ? HERMITE_CHAIN : ROW_CHAIN;
    for (let j = 0; j < keys; j++) {
      const i = order[j] ?? j;
      partial[0] = i === 0 ? (basis[0] ?? 0) : 0;
      partial[1] = i === 1 ? (basis[1] ?? 0) : 0;
      partial[2] = i === 2 ? (basis[2] ?? 0) : 0;
      partial[3] = i === 3 ? (basis[3] ?? 0) : 0;
      combine(g, partial, to);
      to[0] += from[0];
      to[1] += from[1];
      const key = KEYS[i] ?? 'p0';
      const last = j === keys - 1 && step.movingPoint;
      put(from[0], from[1], to[0], to[1], ENTRY_RGB[key], 1, 2.5, 14, 1.5, last ? CHAIN_END_INSET : 0);
      from[0] = to[0];
      from[1] = to[1];
    }
  }

  if (bspline && hermite) {
    writeBsplineMarks(state, step.movingPoint);
    return n;
  }

  // The other knots: as many as fit after the segment's own marks (all of them in a list of
  // marksNeeded(knots); see the module note).
  const knots = scene.spline.knots.length;
  const many = knots > 2 || scene.spline.closed;
  // The selected knot's ring is Explore's: a lecture step shows only what it teaches.
  const showRing = many && state.step === 0;
  const halo = state.active ?? state.hover;
  const ref = halo ? parseHandle(halo) : null;
  const haloOn = ref !== null && hasHandle(scene, ref.knot, ref.role) && (tangents || ref.role === 'p');
  // The segment's tangent tips that fold into their knots (drawn as the arrow alone).
  const tip0 = tangents && !tangentFolded(scene, g.dp0[0], g.dp0[1], cssPerUnit, scale);
  const tip1 = tangents && !tangentFolded(scene, g.dp1[0], g.dp1[1], cssPerUnit, scale);
  const own =
    (tangents ? 2 + (step.movingPoint && velocity ? 1 : 0) + 2 : 2) +
    (tip0 ? 1 : 0) +
    (tip1 ? 1 : 0) +
    (showRing ? 1 : 0) +
    (haloOn ? 1 : 0) +
    (step.movingPoint ? 1 : 0);
  const others = many ? otherKnotsThatFit(state, tangents, Math.floor(out.length / FLOATS) - n - own) : 0;
  if (others > 0) writeOtherKnots(state, tangents, others, 'arrows');

  const s = TANGENT_DISPLAY_SCALE;
  if (otherBasis(scene)) {
    writeBasisMarks(state, haloOn ? ref : null, step.movingPoint, velocity);
    return n;
  }
  if (tangents) {
    // p′0 leaves p0; p′1 arrives at p1 (stopping short of p1's disc).
    put(g.p0[0], g.p0[1], g.p0[0] + s * g.dp0[0], g.p0[1] + s * g.dp0[1], ENTRY_RGB.dp0, 1, 2.5, 16, 1.5, 0);
    put(g.p1[0] - s * g.dp1[0], g.p1[1] - s * g.dp1[1], g.p1[0], g.p1[1], ENTRY_RGB.dp1, 1, 2.5, 16, 1.5, 11);
    // The tangent at the moving point, at the same display scale.
    if (step.movingPoint && velocity) {
      basisDerivativeAt(sceneT(scene), m, dbasis);
      combine(g, dbasis, dp);
      put(p[0], p[1], p[0] + s * dp[0], p[1] + s * dp[1], POINT_RGB, 1, 2, 13, 1.5, 0);
    }
  }

  // The selected knot (what Delete and the spline tools act on) gets a faint ring, once there is
  // more than the lecture's one segment to choose from (in Explore).
  if (showRing) {
    handlePositionInto(scene, state.selectedKnot, 'p', hp);
    const e = handleEntry(scene, state.selectedKnot, 'p');
    put(hp[0], hp[1], hp[0], hp[1], e ? ENTRY_RGB[e] : KNOT_RGB, 0.18, 16, 0, 0, 0);
  }

  // Handles: a halo under the hovered/active one, then the discs (the other knots' under the segment's).
  if (ref && haloOn) {
    handlePositionInto(scene, ref.knot, ref.role, hp);
    const e = handleEntry(scene, ref.knot, ref.role);
    put(hp[0], hp[1], hp[0], hp[1], e ? ENTRY_RGB[e] : KNOT_RGB, state.active ? 0.35 : 0.22, 20, 0, 0, 0);
  }
  if (others > 0) writeOtherKnots(state, tangents, others, 'discs');
  const { knot: kr, tangent: tr, ring } = HANDLE_DISC_CSS;
  put(g.p0[0], g.p0[1], g.p0[0], g.p0[1], ENTRY_RGB.p0, 1, kr, 0, ring, 0);
  put(g.p1[0], g.p1[1], g.p1[0], g.p1[1], ENTRY_RGB.p1, 1, kr, 0, ring, 0);
  if (tip0) {
    const x0 = g.p0[0] + s * g.dp0[0];
    const y0 = g.p0[1] + s * g.dp0[1];
    put(x0, y0, x0, y0, ENTRY_RGB.dp0, 1, tr, 0, ring, 0);
  }
  if (tip1) {
    const x1 = g.p1[0] - s * g.dp1[0];
    const y1 = g.p1[1] - s * g.dp1[1];
    put(x1, y1, x1, y1, ENTRY_RGB.dp1, 1, tr, 0, ring, 0);
  }
  // The moving point p(t) on top.
  if (step.movingPoint) put(p[0], p[1], p[0], p[1], POINT_RGB, 1, 7, 0, 2, 0);
  return n;
}

/**
 * The one segment in another basis: the control polygon through the point rows (in row order:
 * Bézier P0–P1–P2–P3, B-spline and Catmull-Rom their four points), each vector row as an arrow
 * from the anchor (monomial's A, B, C from D) at a third of its length, the halo, the four row
 * handles in the lecture's entry colours (row i ↔ p0, p1, p′0, p′1), then p(t) and its tangent.
 */
function writeBasisMarks(
  state: AppState,
  halo: { knot: number; role: KnotRole } | null,
  moving: boolean,
  velocity: boolean,
): void {
  const { scene } = state;
  const rows = sceneRows(scene);
  const roles = scene.basis.roles;
  let last = -1;
  for (let i = 0; i < 4; i++) {
    if (roles[i] !== 'point') continue;
    const a = rows[last];
    const b = rows[i];
    if (a && b) put(a[0], a[1], b[0], b[1], KNOT_RGB, 0.7, 1.5, 0, 0, 0);
    last = i;
  }
  for (let i = 0; i < 4; i++) {
    if (roles[i] !== 'vector') continue;
    rowAnchorInto(scene, i, from);
    rowPositionInto(scene, i, hp);
    // A vector leaves its anchor, or (p′(1)) arrives at it, stopping short of the disc like p′1.
    if (rowSign(scene, i) > 0) put(from[0], from[1], hp[0], hp[1], ENTRY_RGB[KEYS[i] ?? 'p0'], 1, 2.5, 16, 1.5, 0);
    else put(hp[0], hp[1], from[0], from[1], ENTRY_RGB[KEYS[i] ?? 'p0'], 1, 2.5, 16, 1.5, 11);
  }
  if (moving && velocity) {
    const t = sceneT(scene);
    const m = drawMatrix(scene);
    const g = sceneRowsGeometry(scene);
    basisDerivativeAt(t, m, dbasis);
    combine(g, dbasis, dp);
    const s = TANGENT_DISPLAY_SCALE;
    put(p[0], p[1], p[0] + s * dp[0], p[1] + s * dp[1], POINT_RGB, 1, 2, 13, 1.5, 0);
  }
  if (halo) {
    handlePositionInto(scene, halo.knot, halo.role, hp);
    const e = handleEntry(scene, halo.knot, halo.role);
    put(hp[0], hp[1], hp[0], hp[1], e ? ENTRY_RGB[e] : KNOT_RGB, state.active ? 0.35 : 0.22, 20, 0, 0, 0);
  }
  for (let i = 0; i < 4; i++) {
    rowPositionInto(scene, i, hp);
    put(hp[0], hp[1], hp[0], hp[1], ENTRY_RGB[KEYS[i] ?? 'p0'], 1, roles[i] === 'point' ? 9 : 7, 0, 2, 0);
  }
  if (moving) put(p[0], p[1], p[0], p[1], POINT_RGB, 1, 7, 0, 2, 0);
}

/**
 * A B-spline rule's spline: the control polygon through the knots (its control points, off the
 * curve), the halo, every knot's disc (the segment under u's Pᵢ and Pᵢ₊₁ in p0's and p1's
 * colours, its outer two Pᵢ₋₁, Pᵢ₊₂ ringed), then p(t) and its tangent. 2 marks per knot + 6.
 */
function writeBsplineMarks(state: AppState, moving: boolean): void {
  const { scene } = state;
  const { knots, closed } = scene.spline;
  const count = knots.length;
  for (let k = 1; k <= (closed ? count : count - 1); k++) {
    const a = knots[k - 1]?.p;
    const b = knots[k % count]?.p;
    if (a && b) put(a[0], a[1], b[0], b[1], KNOT_RGB, 0.7, 1.5, 0, 0, 0);
  }
  if (moving) {
    basisDerivativeAt(sceneT(scene), drawMatrix(scene), dbasis);
    combine(sceneRowsGeometry(scene), dbasis, dp);
    const s = TANGENT_DISPLAY_SCALE;
    put(p[0], p[1], p[0] + s * dp[0], p[1] + s * dp[1], POINT_RGB, 1, 2, 13, 1.5, 0);
  }
  const halo = state.active ?? state.hover;
  const ref = halo ? parseHandle(halo) : null;
  if (ref && ref.role === 'p' && knots[ref.knot]) {
    handlePositionInto(scene, ref.knot, 'p', hp);
    put(hp[0], hp[1], hp[0], hp[1], KNOT_RGB, state.active ? 0.35 : 0.22, 20, 0, 0, 0);
  }
  const i = segmentIndex(scene);
  const wrap = (j: number) => (closed ? (j + count) % count : j);
  const own = [wrap(i - 1), i, wrap(i + 1), wrap(i + 2)];
  for (let k = 0; k < count; k++) {
    const q = knots[k]?.p;
    if (!q) continue;
    const c = k === own[1] ? ENTRY_RGB.p0 : k === own[2] ? ENTRY_RGB.p1 : KNOT_RGB;
    put(q[0], q[1], q[0], q[1], c, 1, k === own[0] || k === own[3] ? 9 : 8, 0, 2, 0);
  }
  if (moving) put(p[0], p[1], p[0], p[1], POINT_RGB, 1, 7, 0, 2, 0);
}

/**
 * Marks knot k draws when it is not part of the segment under u (from knot i to knot next, see
 * entryKnots): its disc and its tangent arrows.
 */
function otherMarks(state: AppState, tangents: boolean, k: number, i: number, next: number): number {
  const { scene } = state;
  let c = entryAt(i, next, k, 'p') === null ? 1 : 0;
  if (tangents) {
    if (hasHandle(scene, k, 'in') && entryAt(i, next, k, 'in') === null) c++;
    if (hasHandle(scene, k, 'out') && entryAt(i, next, k, 'out') === null) c++;
  }
  return c;
}

/** How many knots (from knot 0) have all their other-knot marks within `room` marks. */
function otherKnotsThatFit(state: AppState, tangents: boolean, room: number): number {
  const knots = state.scene.spline.knots.length;
  const [i, next] = entryKnots(state.scene);
  let used = 0;
  for (let k = 0; k < knots; k++) {
    used += otherMarks(state, tangents, k, i, next);
    if (used > room) return k;
  }
  return knots;
}

/**
 * The first `count` knots' marks that the segment under u does not draw: tangent arrows (the
 * in-arrow ends short of the knot's disc, like p′1's) or the neutral discs.
 */
function writeOtherKnots(state: AppState, tangents: boolean, count: number, phase: 'arrows' | 'discs'): void {
  const { scene } = state;
  const s = TANGENT_DISPLAY_SCALE;
  // Once per call, not per knot: the segment under u's knots, and the tangents (knotValue's,
  // which in another basis are the rows of G).
  const [i, next] = entryKnots(scene);
  const t = otherBasis(scene) ? null : knotTangents(scene.spline);
  const value = (k: number, role: 'in' | 'out') =>
    t ? ((role === 'in' ? t.ins[k] : t.outs[k]) ?? ZERO) : knotValue(scene, k, role);
  for (let k = 0; k < count; k++) {
    const q = scene.spline.knots[k]?.p;
    if (!q) continue;
    if (phase === 'discs') {
      if (entryAt(i, next, k, 'p') === null) put(q[0], q[1], q[0], q[1], KNOT_RGB, 1, 8, 0, 2, 0);
      continue;
    }
    if (!tangents) continue;
    if (hasHandle(scene, k, 'in') && entryAt(i, next, k, 'in') === null) {
      const v = value(k, 'in');
      put(q[0] - s * v[0], q[1] - s * v[1], q[0], q[1], KNOT_RGB, 1, 2, 14, 1.5, 10);
    }
    if (hasHandle(scene, k, 'out') && entryAt(i, next, k, 'out') === null) {
      const v = value(k, 'out');
      put(q[0], q[1], q[0] + s * v[0], q[1] + s * v[1], KNOT_RGB, 1, 2, 14, 1.5, 0);
    }
  }
}
const ZERO = Object.freeze([0, 0] as const);
