/**
 * 2D vectors as tuples. Functions that return a vector write into `out` (allocation-free in hot
 * paths) and return it; callers that do not care pass nothing and get a fresh tuple.
 */

/** A 2D vector or point; the space it lives in is the caller's business (see space.ts). */
export type Vec2 = readonly [number, number];
/** A writable 2D vector, used as an output buffer. */
export type MutVec2 = [number, number];
/** A 4-vector, e.g. the monomial row [t³ t² t 1] or the basis values H0..H3. */
export type Vec4 = readonly [number, number, number, number];
/** A writable 4-vector output buffer. */
export type MutVec4 = [number, number, number, number];

/** A new zero 2-vector (for preallocated output buffers). */
export const vec2 = (x = 0, y = 0): MutVec2 => [x, y];

/** A new zero 4-vector (for preallocated output buffers). */
export const vec4 = (): MutVec4 => [0, 0, 0, 0];

/** a + b. */
export function add(a: Vec2, b: Vec2, out: MutVec2 = vec2()): MutVec2 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  return out;
}

/** a − b. */
export function sub(a: Vec2, b: Vec2, out: MutVec2 = vec2()): MutVec2 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  return out;
}

/** s·a. */
export function scale(a: Vec2, s: number, out: MutVec2 = vec2()): MutVec2 {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  return out;
}

/** Euclidean length |a|. */
export const length = (a: Vec2): number => Math.hypot(a[0], a[1]);

/** Euclidean distance |a − b|. */
export const distance = (a: Vec2, b: Vec2): number => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** Linear interpolation, the lecture's first slide: p(t) = p0 + t(p1 − p0) = (1 − t)p0 + t p1. */
export function lerp(p0: Vec2, p1: Vec2, t: number, out: MutVec2 = vec2()): MutVec2 {
  out[0] = p0[0] + t * (p1[0] - p0[0]);
  out[1] = p0[1] + t * (p1[1] - p0[1]);
  return out;
}

/** Distance from point q to the segment a–b. */
export function distanceToSegment(q: Vec2, a: Vec2, b: Vec2): number {
  const ex = b[0] - a[0];
  const ey = b[1] - a[1];
  const len2 = ex * ex + ey * ey;
  const u = len2 > 0 ? Math.max(0, Math.min(1, ((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / len2)) : 0;
  return Math.hypot(q[0] - (a[0] + u * ex), q[1] - (a[1] + u * ey));
}
