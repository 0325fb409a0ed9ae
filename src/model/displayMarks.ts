/**
 * What marks the canvas shows for a state (the lecture step's policy), written into the display
 * list's preallocated array in world units and CSS px (no allocation per frame; layout in
 * display.ts, MARK_FLOATS). Paint order = array order: weighted vectors, tangent arrows, p′(t),
 * the hover/active halo, handles, p(t).
 */
import { basisAt, basisDerivativeAt, combine, GEOMETRY_KEYS, type GeometryKey } from '../math/hermite';
import { vec2, vec4 } from '../math/vec';
import { handlePosition } from './handles';
import { stepAt } from './lecture';
import { CANVAS_COLOR, ENTRY_COLOR, rgb } from './palette';
import { basisFor, sceneSegment, sceneT, TANGENT_DISPLAY_SCALE } from './scene';
import type { AppState } from './store';

/** Floats per mark (the layout is documented in display.ts). */
export const MARK_FLOATS = 12;
const FLOATS = MARK_FLOATS;

type Rgb = readonly [number, number, number];
const ENTRY_RGB: Readonly<Record<GeometryKey, Rgb>> = {
  p0: rgb(ENTRY_COLOR.p0),
  p1: rgb(ENTRY_COLOR.p1),
  dp0: rgb(ENTRY_COLOR.dp0),
  dp1: rgb(ENTRY_COLOR.dp1),
};
const POINT_RGB: Rgb = rgb(CANVAS_COLOR.point);
const KEYS = GEOMETRY_KEYS;

const basis = vec4();
const dbasis = vec4();
const partial = vec4();
const p = vec2();
const dp = vec2();
const from = vec2();
const to = vec2();

// The array being written and the style's size factor, module-level so `put` is not a new
// closure every frame.
let target: Float64Array = new Float64Array(0);
let px = 1;
let n = 0;

/** Append one mark (sizes in CSS px before the style's scale); throws when the array is full. */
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
  const o = n * FLOATS;
  if (o + FLOATS > target.length)
    throw new Error(`display list: more than ${target.length / FLOATS} marks (the preallocated array is full)`);
  target[o] = ax;
  target[o + 1] = ay;
  target[o + 2] = bx;
  target[o + 3] = by;
  target[o + 4] = c[0];
  target[o + 5] = c[1];
  target[o + 6] = c[2];
  target[o + 7] = alpha;
  target[o + 8] = radius * px;
  target[o + 9] = head * px;
  target[o + 10] = ring * px;
  target[o + 11] = inset * px;
  n++;
}

/** Fill `out` with the marks for `state` at size factor `scale`; returns how many were written. */
export function writeMarks(state: AppState, scale: number, out: Float64Array): number {
  const { scene } = state;
  const g = sceneSegment(scene);
  target = out;
  px = scale;
  n = 0;
  const m = basisFor(scene.mode);
  basisAt(sceneT(scene), m, basis);
  combine(g, basis, p);
  const hermite = scene.mode === 'hermite';
  const step = stepAt(state.step);
  const tangents = hermite && step.tangents;

  // The matrix product as geometry: H0·p0, then + H1·p1, + H2·p′0, + H3·p′1, ending at p(t).
  if (state.showWeights) {
    from[0] = 0;
    from[1] = 0;
    const keys = hermite ? 4 : 2;
    for (let i = 0; i < keys; i++) {
      partial[0] = i === 0 ? (basis[0] ?? 0) : 0;
      partial[1] = i === 1 ? (basis[1] ?? 0) : 0;
      partial[2] = i === 2 ? (basis[2] ?? 0) : 0;
      partial[3] = i === 3 ? (basis[3] ?? 0) : 0;
      combine(g, partial, to);
      to[0] += from[0];
      to[1] += from[1];
      const key = KEYS[i] ?? 'p0';
      put(from[0], from[1], to[0], to[1], ENTRY_RGB[key], 1, 2.5, 14, 1.5, 0);
      from[0] = to[0];
      from[1] = to[1];
    }
  }

  if (tangents) {
    const s = TANGENT_DISPLAY_SCALE;
    // p′0 leaves p0; p′1 arrives at p1 (stopping short of p1's disc).
    put(g.p0[0], g.p0[1], g.p0[0] + s * g.dp0[0], g.p0[1] + s * g.dp0[1], ENTRY_RGB.dp0, 1, 2.5, 16, 1.5, 0);
    put(g.p1[0] - s * g.dp1[0], g.p1[1] - s * g.dp1[1], g.p1[0], g.p1[1], ENTRY_RGB.dp1, 1, 2.5, 16, 1.5, 11);
    // The tangent at the moving point, at the same display scale.
    if (step.movingPoint) {
      basisDerivativeAt(sceneT(scene), m, dbasis);
      combine(g, dbasis, dp);
      put(p[0], p[1], p[0] + s * dp[0], p[1] + s * dp[1], POINT_RGB, 1, 2, 13, 1.5, 0);
    }
  }

  // Handles: a halo under the hovered/active one, then the discs.
  const halo = state.active ?? state.hover;
  if (halo && (tangents || halo === 'p0' || halo === 'p1')) {
    const h = handlePosition(scene, halo);
    put(h[0], h[1], h[0], h[1], ENTRY_RGB[halo], state.active ? 0.35 : 0.22, 20, 0, 0, 0);
  }
  for (const key of KEYS) {
    if (!tangents && (key === 'dp0' || key === 'dp1')) continue;
    const h = handlePosition(scene, key);
    const point = key === 'p0' || key === 'p1';
    put(h[0], h[1], h[0], h[1], ENTRY_RGB[key], 1, point ? 9 : 7, 0, 2, 0);
  }
  // The moving point p(t) on top.
  if (step.movingPoint) put(p[0], p[1], p[0], p[1], POINT_RGB, 1, 7, 0, 2, 0);
  return n;
}
