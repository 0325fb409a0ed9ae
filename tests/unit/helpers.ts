import fc from 'fast-check';
import { expect } from 'vitest';
import type { Geometry } from '../../src/math/hermite';
import type { Vec2 } from '../../src/math/vec';
import { lectureScene } from '../../src/model/state/scene';

/** Assert two points agree within `tol` on both coordinates, with a readable failure. */
export function expectClosePoint(actual: Vec2, expected: Vec2, tol = 1e-9): void {
  const dx = Math.abs(actual[0] - expected[0]);
  const dy = Math.abs(actual[1] - expected[1]);
  if (!(dx <= tol && dy <= tol)) {
    expect.fail(`expected (${expected[0]}, ${expected[1]}) ± ${tol}, got (${actual[0]}, ${actual[1]})`);
  }
}

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
/** Arbitrary points with coordinates in [−100, 100]. */
export const arbPoint = fc.tuple(coord, coord);
/** Arbitrary Hermite geometry. */
export const arbGeometry: fc.Arbitrary<Geometry> = fc.record({
  p0: arbPoint,
  p1: arbPoint,
  dp0: arbPoint,
  dp1: arbPoint,
});
/** Arbitrary t in [0, 1]. */
export const arbT = fc.double({ min: 0, max: 1, noNaN: true });

/** Four knots of a wave through y = 0, ±0.8 with zero tangents and C1 joins: the figure tests' spline. */
export const WAVE_KNOTS = (
  [
    [-1.5, 0],
    [-0.5, 0.8],
    [0.5, -0.8],
    [1.5, 0],
  ] as const
).map(([x, y]) => ({ p: [x, y] as Vec2, in: [0, 0] as const, out: [0, 0] as const, join: 'C1' as const }));

/** For `segments[0] ?? noSegment()`: a curve the test made always has a segment, so this never runs. */
export function noSegment(): never {
  throw new Error('the curve has no segment');
}

/** A number in ±1e6 with at most six decimals (what a link or a file writes back exactly). */
const storedCoord = fc.double({ min: -1e6, max: 1e6, noNaN: true }).map((v) => Math.round(v * 1e6) / 1e6 || 0);
const storedPoint = fc.tuple(storedCoord, storedCoord);
/** Arbitrary lecture scenes whose numbers survive a link or a scene file exactly. */
export const arbStoredScene = fc
  .record({
    geometry: fc.record({ p0: storedPoint, p1: storedPoint, dp0: storedPoint, dp1: storedPoint }),
    t: fc.double({ min: 0, max: 1, noNaN: true }).map((v) => Math.round(v * 1e6) / 1e6 || 0),
    mode: fc.constantFrom('linear' as const, 'hermite' as const),
  })
  .map((r) => lectureScene(r.geometry, r.t, r.mode));
