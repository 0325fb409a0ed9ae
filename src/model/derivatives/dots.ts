/**
 * The dots' parameter values (docs/derivatives.md): N values of u at equal steps of u (equal t on
 * one segment) and N at equal steps of arc length, u(k · L / (N − 1)) by Newton's method on the
 * quadrature (splineArc.ts; no lookup table). The renderers evaluate the curve at them themselves
 * (the GPU from a uniform array, dots.vert), so this is all the CPU computes.
 *
 * Allocation convention: one record per (curve derivatives, count), memoised by the derivatives'
 * identity (itself memoised per segments and matrix), so a frame that only moves t or the view
 * allocates nothing and hands the renderers the same arrays.
 */
import type { Geometry, Mat4 } from '../../math/hermite';
import { equalLengthFill, equalParameterFill } from '../../math/splineArc';
import { type CurveDerivatives, curveDerivatives } from './derivativeViews';
import { DOTS_MAX } from './dotsOptions';

/** The two sets of parameter values, u ∈ [0, n] (frozen in use: never written after they are made). */
export interface DotParameters {
  /** Dots per set. */
  readonly count: number;
  /** u at equal steps of u: k · n / (N − 1). */
  readonly equalT: Float64Array;
  /** u at equal steps of arc length: s(u) = k · L / (N − 1). */
  readonly equalS: Float64Array;
}

const memo = new WeakMap<CurveDerivatives, Map<number, DotParameters>>();

/** The dots of the curve `segs` in basis m, `count` per set (2 … DOTS_MAX; memoised). */
export function dotParameters(segs: readonly Geometry[], m: Mat4, count: number): DotParameters {
  const n = Math.max(2, Math.min(DOTS_MAX, Math.round(count)));
  const d = curveDerivatives(segs, m);
  let byCount = memo.get(d);
  const hit = byCount?.get(n);
  if (hit) return hit;
  const equalT = new Float64Array(n);
  const equalS = new Float64Array(n);
  equalParameterFill(d.arc, n, equalT);
  equalLengthFill(d.arc, n, equalS);
  const made: DotParameters = Object.freeze({ count: n, equalT, equalS });
  if (!byCount) {
    byCount = new Map();
    memo.set(d, byCount);
  }
  byCount.set(n, made);
  return made;
}
