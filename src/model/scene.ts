/** The app's pure state: one Hermite segment plus what the lecture needs around it. */
import type { Geometry, GeometryKey } from '../math/hermite';
import type { WorldFrame } from '../math/space';

/** Which interpolation the canvas teaches: the lecture's first slides (linear) or Hermite. */
export type Mode = 'linear' | 'hermite';

/** Everything that defines what is on screen; serialisable, immutable. */
export interface Scene {
  readonly geometry: Geometry;
  /** The curve parameter, 0..1. */
  readonly t: number;
  readonly mode: Mode;
  /**
   * Tangent arrows are drawn at this fraction of p′ (default 1/3, so their tips sit on the
   * equivalent Bézier control points). The numbers shown are always the true p′.
   */
  readonly tangentScale: number;
}

/** The world rectangle the canvas always shows. */
export const WORLD_FRAME: WorldFrame = { xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 };

/** The default S-shaped curve: both tangents point up-right, so the curve rises, dips and rises. */
export const DEFAULT_GEOMETRY: Geometry = {
  p0: [-1.5, -0.2],
  p1: [1.5, 0.2],
  dp0: [2, 5],
  dp1: [2, 5],
};

/** The scene the app opens with. */
export function defaultScene(): Scene {
  return { geometry: DEFAULT_GEOMETRY, t: 0.5, mode: 'hermite', tangentScale: 1 / 3 };
}

/** A geometry with one entry replaced. */
export function withEntry(g: Geometry, key: GeometryKey, value: readonly [number, number]): Geometry {
  return { ...g, [key]: [value[0], value[1]] };
}
