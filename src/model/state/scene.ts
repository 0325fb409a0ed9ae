/**
 * The app's pure state: a spline of Hermite segments plus what the lecture needs around it. The
 * lecture's one segment (p0, p1, p′0, p′1 at t) is the 2-knot manual spline at u = t: there is no
 * separate one-segment scene. Panels that teach one segment read the segment under u
 * (`sceneSegment`) at its local t (`sceneT`), named with the lecture's p0, p1, p′0, p′1.
 */
import { type Geometry, type GeometryKey, HERMITE_MATRIX, LERP_MATRIX, type Mat4 } from '../../math/hermite';
import type { WorldFrame } from '../../math/space';
import { type BasisChoice, HERMITE_CHOICE } from '../bases/basisChoice';
import { geometryOfRows, hermiteRows, type Rows, rowsInBasis, tidyRows } from '../bases/basisGeometry';
import { locate, type Spline, type SplineLocation, segmentCount, segments } from '../spline/spline';
import { splineFromGeometry, withKnotMoved, withTangentDragged } from '../spline/splineEdit';

/** Which interpolation the canvas teaches: the lecture's first slides (linear) or Hermite. */
export type Mode = 'linear' | 'hermite';

/** Everything that defines the curve on screen; serialisable, immutable. */
export interface Scene {
  readonly spline: Spline;
  /** The spline's parameter, 0 … segment count (segment ⌊u⌋ at local t = u − ⌊u⌋; see spline.ts). */
  readonly u: number;
  readonly mode: Mode;
  /**
   * The basis the segment is shown and drawn in (docs/bases.md): the lecture's Hermite, or Bézier,
   * B-spline, … The spline itself is always stored as Hermite knots (one source of truth); the
   * segment's rows in this basis are M_b⁻¹ · M_h · G_h (`sceneRows`), the same curve. A basis
   * other than Hermite holds one segment (two knots, open; see sceneBasis.ts).
   */
  readonly basis: BasisChoice;
}

/**
 * Tangent arrows are drawn at this fraction of p′, so their tips sit on the equivalent Bézier
 * control points (p0 + p′0/3, p1 − p′1/3). The numbers shown are always the true p′.
 */
export const TANGENT_DISPLAY_SCALE = 1 / 3;

export { COORD_LIMIT } from '../core/limits';

/** The world rectangle the canvas always shows. */
export const WORLD_FRAME: WorldFrame = { xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 };

/** The default S-shaped curve: both tangents point up-right, so the curve rises, dips and rises. */
export const DEFAULT_GEOMETRY: Geometry = {
  p0: [-1.5, -0.2],
  p1: [1.5, 0.2],
  dp0: [1.5, 3],
  dp1: [1.5, 3],
};

/**
 * The parameter the app opens at. Not ½: on the default curve p(½) is the origin and the weights
 * diagram H0·p0 + H1·p1 would walk out and straight back; at 0.3 every weighted vector reads.
 */
export const DEFAULT_T = 0.3;

/** The scene the app opens with. */
export function defaultScene(): Scene {
  return lectureScene(DEFAULT_GEOMETRY, DEFAULT_T, 'hermite');
}

/** The lecture's scene: one segment with geometry g at t, as the 2-knot manual spline at u = t. */
export function lectureScene(g: Geometry, t: number, mode: Mode): Scene {
  return { spline: splineFromGeometry(g), u: t, mode, basis: HERMITE_CHOICE };
}

/** A scene of a spline in the lecture's Hermite basis (lesson starts, exercises, files). */
export const splineScene = (spline: Spline, u: number, mode: Mode): Scene => ({
  spline,
  u,
  mode,
  basis: HERMITE_CHOICE,
});

/** The scene with its spline replaced by the lecture's one segment g (same local t and mode): presets, exercise starts. */
export const sceneWithGeometry = (scene: Scene, g: Geometry): Scene => lectureScene(g, sceneT(scene), scene.mode);

/** Where u falls: the segment and the local t in it. */
export const sceneLocation = (scene: Scene): SplineLocation => locate(scene.spline, scene.u);

/** Index of the segment under u. */
export const segmentIndex = (scene: Scene): number => locate(scene.spline, scene.u).segment;

/** How many segments the scene's spline has (1 for the lecture). */
export const sceneSegmentCount = (scene: Scene): number => segmentCount(scene.spline);

/**
 * The Hermite geometry of the segment under u, G = [p0 p1 p′0 p′1] in the lecture's names
 * (shared and frozen: the same object while the spline is unchanged, so identity means "unchanged").
 */
export function sceneSegment(scene: Scene): Geometry {
  const all = segments(scene.spline);
  return all[segmentIndex(scene)] ?? all[0] ?? EMPTY_SEGMENT;
}
const ZERO = Object.freeze([0, 0] as const);
const EMPTY_SEGMENT: Geometry = Object.freeze({ p0: ZERO, p1: ZERO, dp0: ZERO, dp1: ZERO });

/** The local t of the segment under u, 0..1 (for the lecture, t itself). */
export const sceneT = (scene: Scene): number => locate(scene.spline, scene.u).t;

/**
 * The u that puts local t (clamped to 0..1) on the segment under u: scrubbing a plot of one
 * segment stays in that segment (t = 1 is its end, just before the next one starts).
 */
export function uAtLocalT(scene: Scene, t: number): number {
  const i = segmentIndex(scene);
  const c = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0));
  const last = i >= segmentCount(scene.spline) - 1;
  return i + (c < 1 || last ? c : 1 - Number.EPSILON * 4 * (i + 1));
}

/** The knot a segment entry belongs to: p0, p′0 to knot i; p1, p′1 to knot i + 1 (wrapping when closed). */
export function entryKnot(scene: Scene, key: GeometryKey): number {
  const i = segmentIndex(scene);
  return key === 'p0' || key === 'dp0' ? i : (i + 1) % scene.spline.knots.length;
}

/**
 * The scene with one entry of the segment under u replaced: p0/p1 move a knot, p′0 is the knot's
 * out-tangent, p′1 the next knot's in-tangent (the other tangent follows the knot's join; a
 * computed rule becomes manual, since a typed or dragged tangent is a manual edit).
 */
export function sceneWithEntry(scene: Scene, key: GeometryKey, value: readonly [number, number]): Scene {
  const k = entryKnot(scene, key);
  const v: [number, number] = [value[0], value[1]];
  const spline =
    key === 'p0' || key === 'p1'
      ? withKnotMoved(scene.spline, k, v)
      : withTangentDragged(scene.spline, k, key === 'dp0' ? 'out' : 'in', v);
  return spline === scene.spline ? scene : { ...scene, spline };
}

/** The entry's label as the lecture writes it: p0, p1, p′0, p′1. */
export const ENTRY_LABEL: Readonly<Record<GeometryKey, string>> = { p0: 'p0', p1: 'p1', dp0: 'p′0', dp1: 'p′1' };

/** A longer accessible description of each entry. */
export const ENTRY_DESCRIPTION: Readonly<Record<GeometryKey, string>> = {
  p0: 'start point',
  p1: 'end point',
  dp0: 'start tangent',
  dp1: 'end tangent',
};

/**
 * The matrix that evaluates the scene's stored Hermite segments in a mode: the lecture's Hermite
 * M, or lerp in the same form. Whatever the active basis, the stored segment is Hermite, so every
 * CPU evaluation of the curve (hit tests, plots, exports of points) goes through this one.
 */
export const basisFor = (mode: Mode): Mat4 => (mode === 'linear' ? LERP_MATRIX : HERMITE_MATRIX);

/** Is the scene shown in a basis other than the lecture's Hermite (and not in the linear mode)? */
export const otherBasis = (scene: Scene): boolean => scene.mode === 'hermite' && scene.basis.id !== 'hermite';

/**
 * The matrix the shader draws the segment under u with, paired with `sceneRows`: lerp in the
 * linear mode, else the active basis's M (the same curve as basisFor(mode) with the Hermite rows).
 */
export const drawMatrix = (scene: Scene): Mat4 => (otherBasis(scene) ? scene.basis.matrix : basisFor(scene.mode));

let rowsMemo: { g: Geometry; basis: BasisChoice; rows: Rows; geometry: Geometry } | null = null;

/**
 * The rows of G for a Hermite segment in the scene's basis (Hermite: p0, p1, p′0, p′1 themselves;
 * otherwise M_b⁻¹ · M_h · G_h). Memoised on the segment's and the basis's identity, so a frame
 * that changes neither allocates nothing.
 */
export const rowsOf = (scene: Scene, g: Geometry): Rows => memoRows(scene, g).rows;

function memoRows(scene: Scene, g: Geometry): { rows: Rows; geometry: Geometry } {
  const basis = otherBasis(scene) ? scene.basis : HERMITE_CHOICE;
  if (rowsMemo && rowsMemo.g === g && rowsMemo.basis === basis) return rowsMemo;
  const converted = basis === HERMITE_CHOICE ? null : rowsInBasis(g, basis.matrix);
  const rows = converted ? tidyRows(converted) : hermiteRows(g);
  const geometry = basis === HERMITE_CHOICE ? g : Object.freeze(geometryOfRows(rows));
  rowsMemo = { g, basis, rows, geometry };
  return rowsMemo;
}

/** The segment under u's rows in the active basis (`rowsOf` of `sceneSegment`). */
export const sceneRows = (scene: Scene): Rows => rowsOf(scene, sceneSegment(scene));

/** The segment under u's rows as the renderers take them (fields p0, p1, dp0, dp1 = rows 0…3). */
export const sceneRowsGeometry = (scene: Scene): Geometry => memoRows(scene, sceneSegment(scene)).geometry;

const LINEAR_ENTRIES: readonly GeometryKey[] = Object.freeze(['p0', 'p1']);
const HERMITE_ENTRIES: readonly GeometryKey[] = Object.freeze(['p0', 'p1', 'dp0', 'dp1']);

/** The geometry entries a mode uses (lerp has no tangents); constant arrays, no allocation. */
export const entriesFor = (mode: Mode): readonly GeometryKey[] =>
  mode === 'linear' ? LINEAR_ENTRIES : HERMITE_ENTRIES;

/** A geometry with one entry replaced. */
export function withEntry(g: Geometry, key: GeometryKey, value: readonly [number, number]): Geometry {
  return { ...g, [key]: [value[0], value[1]] };
}
