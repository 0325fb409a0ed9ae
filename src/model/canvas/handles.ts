/**
 * The draggable handles: a handle is a knot reference, written as a string so equality checks
 * (`state.hover === id`) keep working: `k3` is knot 3's point, `k3.in` / `k3.out` its tangents.
 * Points sit where they are; tangents on the equivalent Bézier control points p + s·out and
 * p − s·in (s = TANGENT_DISPLAY_SCALE = 1/3), so each arrow points the way the curve travels.
 * The segment under u names its four handles with the lecture's entries: knot i.p ↔ p0,
 * knot i.out ↔ p′0, knot i+1.p ↔ p1, knot i+1.in ↔ p′1.
 *
 * Allocation convention: ids are cached strings (no allocation per call); `handlePositionInto`
 * and `hitTest` write into module scratch, so a pointer move allocates nothing per knot;
 * `handlePosition` and `entryForHandleAt` return fresh tuples (one per call).
 */

import { matrixProperties } from '../../math/basis';
import type { GeometryKey } from '../../math/hermite';
import { type CssPt, type View, type WorldPt, worldPt } from '../../math/space';
import type { MutVec2, Vec2 } from '../../math/vec';
import { type Knot, knotTangents, segmentCount } from '../spline/spline';
import type { Intent } from '../state/intents';
import { otherBasis, type Scene, sceneRows, segmentIndex, TANGENT_DISPLAY_SCALE } from '../state/scene';
import type { KnotRole } from '../state/sceneEdit';
import type { HandleId } from './handleId';

export type { KnotRole };

/** A handle taken apart. */
export interface HandleRef {
  readonly knot: number;
  readonly role: KnotRole;
}

/** Smallest hit radius in CSS px: a 44 px target. */
export const HIT_RADIUS_CSS = 22;

/** A finger's hit radius in CSS px: touch gets a slightly larger target than the 44 px minimum. */
export const TOUCH_HIT_RADIUS_CSS = HIT_RADIUS_CSS + 8;

/**
 * The handle discs as displayMarks draws them, CSS px at handle scale 1 (the projector's is 1.5):
 * the segment under u's knots, its tangent tips, and the white outline around each.
 */
export const HANDLE_DISC_CSS = Object.freeze({ knot: 9, tangent: 7, ring: 2 });

/** Closer than this to its knot (CSS px at handle scale 1), a tangent tip's disc would overlap the knot's. */
const FOLD_CSS = HANDLE_DISC_CSS.knot + HANDLE_DISC_CSS.tangent + 2 * HANDLE_DISC_CSS.ring;

/**
 * Is the tangent (vx, vy) (world units per unit t) folded into its knot? It is when the rule
 * derives it (the tension slider is what changes it) and its tip is drawn closer to the knot
 * than the two discs' radii at `cssPerUnit` and handle scale `scale`: the canvas draws no tip
 * disc then (its arrow stays) and a press there takes the knot. A manual tangent never folds, so
 * a zero one stays grabbable on its knot (ties go to the tangent, see hitTest). The one rule
 * displayMarks and hitTest both ask.
 */
export function tangentFolded(scene: Scene, vx: number, vy: number, cssPerUnit: number, scale: number): boolean {
  if (scene.spline.rule.kind === 'manual' || otherBasis(scene)) return false;
  return TANGENT_DISPLAY_SCALE * Math.hypot(vx, vy) * cssPerUnit < FOLD_CSS * scale;
}

/** The roles in a knot's order (point, then the tangent arriving, then the one leaving). */
export const KNOT_ROLES: readonly KnotRole[] = Object.freeze(['p', 'in', 'out']);

const ROLE_INDEX: Readonly<Record<KnotRole, number>> = { p: 0, in: 1, out: 2 };
const idCache: HandleId[][] = [[], [], []];

/** The id of knot `knot`'s `role` handle (the same string object every time). */
export function handleId(knot: number, role: KnotRole): HandleId {
  const row = idCache[ROLE_INDEX[role]] as HandleId[];
  let id = row[knot];
  if (id === undefined) {
    id = (role === 'p' ? `k${knot}` : `k${knot}.${role}`) as HandleId;
    row[knot] = id;
  }
  return id;
}

const ID_PATTERN = /^k(0|[1-9]\d*)(?:\.(in|out))?$/;

/** A handle id taken apart, or null for a string that is not one. */
export function parseHandle(id: string): HandleRef | null {
  const m = ID_PATTERN.exec(id);
  if (!m) return null;
  return { knot: Number(m[1]), role: (m[2] as KnotRole | undefined) ?? 'p' };
}

/**
 * Does knot `knot` have a `role` handle in `scene`? Every knot has its point; in Hermite mode a
 * knot has its out-tangent when segment `knot` exists and its in-tangent when segment `knot − 1`
 * does (open ends have one tangent each; closed splines wrap). Linear mode has no tangents.
 */
export function hasHandle(scene: Scene, knot: number, role: KnotRole): boolean {
  const n = scene.spline.knots.length;
  if (!Number.isInteger(knot) || knot < 0 || knot >= n) return false;
  if (role === 'p') return true;
  // A B-spline's knots are control points: its tangents follow from them, there is nothing to drag.
  if (scene.mode === 'linear' || scene.spline.rule.kind === 'bspline') return false;
  if (scene.spline.closed) return true;
  return role === 'out' ? knot < n - 1 : knot > 0;
}

/**
 * In a basis other than Hermite the one segment's four handles edit the rows of G in that basis:
 * k0 → row 0, k1 → row 1, k0.out → row 2, k1.in → row 3 (the lecture's p0, p1, p′0, p′1 order,
 * so the colours and `data-entry` stay). A point row's handle sits at the point; a vector row's
 * (monomial's A, B, C; a typed matrix's) at anchor + v/3, the anchor being the first point row.
 * Returns the row, or null in Hermite (or for a handle that is not one of the four).
 */
export function handleRow(scene: Scene, knot: number, role: KnotRole): number | null {
  if (!otherBasis(scene)) return null;
  if (role === 'p') return knot === 0 ? 0 : knot === 1 ? 1 : null;
  return knot === 0 && role === 'out' ? 2 : knot === 1 && role === 'in' ? 3 : null;
}

/** The four handles of the rows, in row order (k0, k1, k0.out, k1.in). */
export const ROW_HANDLES: readonly (readonly [number, KnotRole])[] = Object.freeze([
  [0, 'p'],
  [1, 'p'],
  [0, 'out'],
  [1, 'in'],
] as const);

/** How a basis draws its vector rows: where each is anchored (weights of G in that point) and which way. */
interface VectorLayout {
  readonly anchor: readonly (readonly number[])[];
  readonly sign: readonly number[];
}
const layouts = new WeakMap<Scene['basis'], VectorLayout>();

/**
 * A vector row that is p′(0) itself is drawn from p(0) (as the lecture's p′0 leaves p0), one that
 * is p′(1) arrives at p(1) (as p′1 does); any other vector (monomial's A, B) leaves the first
 * point row. Read from the matrix, so a typed Hermite matrix draws like the lecture.
 */
function vectorLayout(basis: Scene['basis']): VectorLayout {
  const hit = layouts.get(basis);
  if (hit) return hit;
  const w = matrixProperties(basis.matrix, basis.roles);
  const unitRow = (ws: readonly number[]): number => {
    const i = ws.findIndex((x) => Math.abs(x - 1) < 1e-12);
    return i >= 0 && ws.every((x, j) => j === i || Math.abs(x) < 1e-12) ? i : -1;
  };
  const first = basis.roles.indexOf('point');
  const firstRow = [0, 1, 2, 3].map((j) => (j === first ? 1 : 0));
  const start = unitRow(w.dp0);
  const end = unitRow(w.dp1);
  const layout: VectorLayout = {
    anchor: [0, 1, 2, 3].map((i) => (i === start ? w.p0 : i === end ? w.p1 : firstRow)),
    sign: [0, 1, 2, 3].map((i) => (i === end && i !== start ? -1 : 1)),
  };
  layouts.set(basis, layout);
  return layout;
}

/** The point vector row `row` is drawn from (or arrives at, see rowSign), into `out`. */
export function rowAnchorInto(scene: Scene, row: number, out: MutVec2): MutVec2 {
  const rows = sceneRows(scene);
  const w = vectorLayout(scene.basis).anchor[row] ?? [];
  out[0] = 0;
  out[1] = 0;
  for (let j = 0; j < 4; j++) {
    out[0] += (w[j] ?? 0) * (rows[j]?.[0] ?? 0);
    out[1] += (w[j] ?? 0) * (rows[j]?.[1] ?? 0);
  }
  return out;
}

/** +1: the vector leaves its anchor (handle at anchor + v/3); −1: it arrives there (handle at anchor − v/3). */
export const rowSign = (scene: Scene, row: number): number => vectorLayout(scene.basis).sign[row] ?? 1;

const anchorScratch: MutVec2 = [0, 0];

/** Where row `row`'s handle is drawn (see handleRow), into `out`. */
export function rowPositionInto(scene: Scene, row: number, out: MutVec2): MutVec2 {
  const v = sceneRows(scene)[row] ?? ZERO;
  if (scene.basis.roles[row] === 'vector') {
    const a = rowAnchorInto(scene, row, anchorScratch);
    const k = rowSign(scene, row) * TANGENT_DISPLAY_SCALE;
    out[0] = a[0] + k * v[0];
    out[1] = a[1] + k * v[1];
  } else {
    out[0] = v[0];
    out[1] = v[1];
  }
  return out;
}

/** The value a handle edits: the knot's point, or its tangent as the rule gives it (world units per unit t); in another basis, its row. */
export function knotValue(scene: Scene, knot: number, role: KnotRole): Vec2 {
  const row = handleRow(scene, knot, role);
  if (row !== null) return sceneRows(scene)[row] ?? ZERO;
  const k = scene.spline.knots[knot];
  if (!k) return ZERO;
  if (role === 'p') return k.p;
  const t = knotTangents(scene.spline);
  return (role === 'in' ? t.ins[knot] : t.outs[knot]) ?? ZERO;
}
const ZERO: Vec2 = Object.freeze([0, 0]) as Vec2;

/** Is knot `knot`'s `role` handle a tangent folded into its knot (tangentFolded; a point never is)? */
export function handleFolded(scene: Scene, knot: number, role: KnotRole, cssPerUnit: number, scale: number): boolean {
  if (role === 'p') return false;
  const v = knotValue(scene, knot, role);
  return tangentFolded(scene, v[0], v[1], cssPerUnit, scale);
}

/** Where knot `knot`'s `role` handle is drawn, in world coordinates, written into `out`. */
export function handlePositionInto(scene: Scene, knot: number, role: KnotRole, out: MutVec2): MutVec2 {
  const row = handleRow(scene, knot, role);
  if (row !== null) return rowPositionInto(scene, row, out);
  const p = scene.spline.knots[knot]?.p ?? ZERO;
  if (role === 'p') {
    out[0] = p[0];
    out[1] = p[1];
    return out;
  }
  const v = knotValue(scene, knot, role);
  const s = role === 'out' ? TANGENT_DISPLAY_SCALE : -TANGENT_DISPLAY_SCALE;
  out[0] = p[0] + s * v[0];
  out[1] = p[1] + s * v[1];
  return out;
}

/**
 * How a handle moves on screen when its value grows: +1 or −1 on both axes. A point or an
 * out-tangent's tip moves with its value; an in-tangent is drawn behind its knot (p − s·in), so
 * it moves against it; a vector row as its basis draws it. A keyboard nudge multiplies by this, so
 * the arrows move every handle the way they point, as a drag would.
 */
export function nudgeSign(scene: Scene, knot: number, role: KnotRole): 1 | -1 {
  const row = handleRow(scene, knot, role);
  if (row !== null) return scene.basis.roles[row] === 'vector' && rowSign(scene, row) < 0 ? -1 : 1;
  return role === 'in' ? -1 : 1;
}

/** Where a handle is drawn, in world coordinates (the origin for an id that names no knot). */
export function handlePosition(scene: Scene, id: HandleId): WorldPt {
  const r = parseHandle(id);
  if (!r) return worldPt(0, 0);
  const out: MutVec2 = [0, 0];
  handlePositionInto(scene, r.knot, r.role, out);
  return worldPt(out[0], out[1]);
}

/**
 * The value that puts handle `id` at world position `at`: a point moves to `at` (its tangents are
 * vectors and come along); an out-tangent tip at `at` means out = (at − p)/s, an in-tangent's
 * tail at `at` means in = (p − at)/s.
 */
export function entryForHandleAt(scene: Scene, id: HandleId, at: WorldPt): [number, number] {
  const r = parseHandle(id);
  const row = r ? handleRow(scene, r.knot, r.role) : null;
  if (row !== null) {
    if (scene.basis.roles[row] !== 'vector') return [at[0], at[1]];
    const a = rowAnchorInto(scene, row, anchorScratch);
    const s = rowSign(scene, row) * TANGENT_DISPLAY_SCALE;
    return [(at[0] - a[0]) / s, (at[1] - a[1]) / s];
  }
  const p = (r && scene.spline.knots[r.knot]?.p) ?? ZERO;
  if (!r || r.role === 'p') return [at[0], at[1]];
  const s = TANGENT_DISPLAY_SCALE;
  return r.role === 'out' ? [(at[0] - p[0]) / s, (at[1] - p[1]) / s] : [(p[0] - at[0]) / s, (p[1] - at[1]) / s];
}

/** The handle of the segment under u that edits entry `key` (p0 → knot i, p′1 → knot i+1's in, …). */
export function entryHandle(scene: Scene, key: GeometryKey): HandleId {
  const i = segmentIndex(scene);
  const n = scene.spline.knots.length;
  const next = n > 0 ? (i + 1) % n : 0;
  switch (key) {
    case 'p0':
      return handleId(i, 'p');
    case 'dp0':
      return handleId(i, 'out');
    case 'p1':
      return handleId(next, 'p');
    case 'dp1':
      return handleId(next, 'in');
  }
}

/** The lecture's entry a handle is in the segment under u, or null for another knot's handle. */
export function handleEntry(scene: Scene, knot: number, role: KnotRole): GeometryKey | null {
  const [i, next] = entryKnots(scene);
  return entryAt(i, next, knot, role);
}

/** The knots the segment under u runs between ([−1, −1] when there is no segment): handleEntry's, computed once for a loop over knots. */
export function entryKnots(scene: Scene): readonly [number, number] {
  const n = scene.spline.knots.length;
  if (segmentCount(scene.spline) <= 0) return [-1, -1];
  const i = segmentIndex(scene);
  return [i, (i + 1) % n];
}

/** handleEntry for a segment under u from knot `i` to knot `next` (see entryKnots). */
export function entryAt(i: number, next: number, knot: number, role: KnotRole): GeometryKey | null {
  if (knot === i && role === 'p') return 'p0';
  if (knot === i && role === 'out') return 'dp0';
  if (knot === next && role === 'p') return 'p1';
  if (knot === next && role === 'in') return 'dp1';
  return null;
}

/**
 * The handle under a pointer at CSS position `q`: the nearest existing handle within `radius` CSS
 * px, or null. Points are tried first, then tangents, and ties go to the later one (tangent tips
 * sit on top). A tangent folded into its knot at handle scale `scale` (tangentFolded: the canvas
 * draws no tip for it) is not a target. O(knots), no allocation; the same positions as
 * `handlePositionInto`.
 */
export function hitTest(scene: Scene, view: View, q: CssPt, radius = HIT_RADIUS_CSS, scale = 1): HandleId | null {
  if (otherBasis(scene)) return rowHit(scene, view, q, radius);
  const { knots, closed } = scene.spline;
  const n = knots.length;
  const { ins, outs } = knotTangents(scene.spline); // memoised per spline: one lookup per move
  const hermite = scene.mode === 'hermite' && scene.spline.rule.kind !== 'bspline';
  const s = TANGENT_DISPLAY_SCALE;
  // worldToCss inline, as pointer-relative offsets: no tuple per handle
  const ox = view.cssWidth / 2 - view.centerX * view.cssPerUnit - q[0];
  const oy = view.cssHeight / 2 + view.centerY * view.cssPerUnit - q[1];
  const k = view.cssPerUnit;
  let bestKnot = -1;
  let bestRole: KnotRole = 'p';
  let bestD = radius;
  for (let i = 0; i < n; i++) {
    const p = (knots[i] as Knot).p;
    const d = Math.hypot(ox + p[0] * k, oy - p[1] * k);
    if (d <= bestD) {
      bestKnot = i;
      bestD = d;
    }
  }
  if (hermite)
    for (let i = 0; i < n; i++) {
      const p = (knots[i] as Knot).p;
      const vi = ins[i];
      if (vi && (closed || i > 0) && !tangentFolded(scene, vi[0], vi[1], k, scale)) {
        const d = Math.hypot(ox + (p[0] - s * vi[0]) * k, oy - (p[1] - s * vi[1]) * k);
        if (d <= bestD) {
          bestKnot = i;
          bestRole = 'in';
          bestD = d;
        }
      }
      const vo = outs[i];
      if (vo && (closed || i < n - 1) && !tangentFolded(scene, vo[0], vo[1], k, scale)) {
        const d = Math.hypot(ox + (p[0] + s * vo[0]) * k, oy - (p[1] + s * vo[1]) * k);
        if (d <= bestD) {
          bestKnot = i;
          bestRole = 'out';
          bestD = d;
        }
      }
    }
  return bestKnot < 0 ? null : handleId(bestKnot, bestRole);
}

/** Every handle of `scene`, knot by knot (point, in, out): for lists and tests, not per frame. */
export function allHandles(scene: Scene): HandleId[] {
  const out: HandleId[] = [];
  for (let k = 0; k < scene.spline.knots.length; k++)
    for (const role of KNOT_ROLES) if (hasHandle(scene, k, role)) out.push(handleId(k, role));
  return out;
}

const rowScratch: MutVec2 = [0, 0];

/** hitTest in another basis: the nearest of the four row handles (ties to the later one). */
function rowHit(scene: Scene, view: View, q: CssPt, radius: number): HandleId | null {
  let best: HandleId | null = null;
  let bestD = radius;
  for (let row = 0; row < 4; row++) {
    const [knot, role] = ROW_HANDLES[row] ?? [0, 'p'];
    rowPositionInto(scene, row, rowScratch);
    const x = view.cssWidth / 2 + (rowScratch[0] - view.centerX) * view.cssPerUnit;
    const y = view.cssHeight / 2 - (rowScratch[1] - view.centerY) * view.cssPerUnit;
    const d = Math.hypot(x - q[0], y - q[1]);
    if (d <= bestD) {
      bestD = d;
      best = handleId(knot, role);
    }
  }
  return best;
}

/**
 * The store intent that puts handle (knot, role) at value `value` (what dragValue or a nudge
 * computed): a row of G in another basis, else the knot's point or tangent.
 */
export function handleIntent(
  scene: Scene,
  knot: number,
  role: KnotRole,
  value: readonly [number, number],
): Extract<Intent, { type: 'setBasisRow' } | { type: 'spline' }> {
  const row = handleRow(scene, knot, role);
  const v: [number, number] = [value[0], value[1]];
  return row !== null
    ? { type: 'setBasisRow', row, value: v }
    : { type: 'spline', edit: { type: 'setKnot', knot, role, value: v } };
}
