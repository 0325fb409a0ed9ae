/**
 * Validation shared by every parser (link, JSON file, typed values): what a valid scene is, and
 * the sentences that say what was wrong. Nothing here throws.
 */
import type { Geometry, GeometryKey } from '../math/hermite';
import { COORD_LIMIT, type Mode, type Scene } from './scene';

/** A parse result: a value, or the problems found (for the user, in plain words). */
export type Parsed<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly errors: string[] };

/** Is `v` a usable coordinate? */
export const isCoord = (v: unknown): v is number =>
  typeof v === 'number' && Number.isFinite(v) && Math.abs(v) <= COORD_LIMIT;

/** Show at most 40 characters of untrusted text inside a message (it is only ever textContent). */
export const quote = (s: string): string => `“${s.length > 40 ? `${s.slice(0, 40)}…` : s}”`;

/** A point from JSON-ish data: a two-element array of coordinates. */
export function pointFrom(v: unknown, name: string, errors: string[]): [number, number] | null {
  if (!Array.isArray(v) || v.length !== 2) {
    errors.push(`${name} must be a pair of numbers [x, y].`);
    return null;
  }
  const [x, y] = v;
  if (!isCoord(x) || !isCoord(y)) {
    errors.push(`${name} must hold finite numbers no larger than ${COORD_LIMIT.toLocaleString('en')} in size.`);
    return null;
  }
  return [x === 0 ? 0 : x, y === 0 ? 0 : y];
}

/** A t value in [0, 1]. */
export function tFrom(v: unknown, errors: string[]): number | null {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > 1) {
    errors.push('t must be a number from 0 to 1.');
    return null;
  }
  return v;
}

/** A mode name. */
export function modeFrom(v: unknown, errors: string[]): Mode | null {
  if (v === 'linear' || v === 'hermite') return v;
  errors.push(`mode must be "linear" or "hermite", not ${quote(String(v))}.`);
  return null;
}

/** Build a scene from checked parts, or report. */
export function sceneFrom(
  parts: Partial<Record<GeometryKey, [number, number] | null>>,
  t: number | null,
  mode: Mode | null,
  base: Scene,
  errors: string[],
): Parsed<Scene> {
  if (errors.length > 0) return { ok: false, errors };
  const geometry: Geometry = {
    p0: parts.p0 ?? base.geometry.p0,
    p1: parts.p1 ?? base.geometry.p1,
    dp0: parts.dp0 ?? base.geometry.dp0,
    dp1: parts.dp1 ?? base.geometry.dp1,
  };
  return { ok: true, value: { geometry, t: t ?? base.t, mode: mode ?? base.mode } };
}
