/** The app's pure state: one Hermite segment plus what the lecture needs around it. */
import { type Geometry, type GeometryKey, HERMITE_MATRIX, LERP_MATRIX, type Mat4 } from '../math/hermite';
import type { WorldFrame } from '../math/space';

/** Which interpolation the canvas teaches: the lecture's first slides (linear) or Hermite. */
export type Mode = 'linear' | 'hermite';

/** Everything that defines the curve on screen; serialisable, immutable. */
export interface Scene {
  readonly geometry: Geometry;
  /** The curve parameter, 0..1. */
  readonly t: number;
  readonly mode: Mode;
}

/**
 * Tangent arrows are drawn at this fraction of p′, so their tips sit on the equivalent Bézier
 * control points (p0 + p′0/3, p1 − p′1/3). The numbers shown are always the true p′.
 */
export const TANGENT_DISPLAY_SCALE = 1 / 3;

/** Largest coordinate magnitude the app accepts anywhere (typed, dragged, linked). */
export const COORD_LIMIT = 1e6;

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
  return { geometry: DEFAULT_GEOMETRY, t: DEFAULT_T, mode: 'hermite' };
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

/** The basis matrix a mode draws with: the lecture's Hermite M, or lerp in the same form. */
export const basisFor = (mode: Mode): Mat4 => (mode === 'linear' ? LERP_MATRIX : HERMITE_MATRIX);

const LINEAR_ENTRIES: readonly GeometryKey[] = Object.freeze(['p0', 'p1']);
const HERMITE_ENTRIES: readonly GeometryKey[] = Object.freeze(['p0', 'p1', 'dp0', 'dp1']);

/** The geometry entries a mode uses (lerp has no tangents); constant arrays, no allocation. */
export const entriesFor = (mode: Mode): readonly GeometryKey[] =>
  mode === 'linear' ? LINEAR_ENTRIES : HERMITE_ENTRIES;

/** A geometry with one entry replaced. */
export function withEntry(g: Geometry, key: GeometryKey, value: readonly [number, number]): Geometry {
  return { ...g, [key]: [value[0], value[1]] };
}
