/**
 * Validation shared by the scene-file readers and the link: what a valid scene is, and the
 * sentences that say what was wrong. Nothing here throws.
 */
import type { Geometry, GeometryKey } from '../../math/hermite';
import { quote } from '../core/format';
import { COORD_RANGE, inRange, type Range, T_RANGE } from '../core/number';
import type { Parsed } from '../core/parsed';
import { COORD_LIMIT, lectureScene, type Mode, type Scene, sceneSegment, sceneT } from '../state/scene';

/** Is `v` a usable coordinate? */
export const isCoord = (v: unknown): v is number =>
  typeof v === 'number' && Number.isFinite(v) && Math.abs(v) <= COORD_LIMIT;

/** A number from JSON-ish data within a range; errors are "name: …" sentences. */
function numberFrom(v: unknown, name: string, range: Range, errors: string[]): number | null {
  if (typeof v !== 'number') {
    errors.push(`${name} must be a number, not ${v === null ? 'null' : typeof v === 'string' ? quote(v) : typeof v}.`);
    return null;
  }
  const r = inRange(v, String(v), range);
  if (r.ok) return r.value;
  errors.push(`${name}: ${r.errors.join('; ')}.`);
  return null;
}

/** A point from JSON-ish data: a two-element array of coordinates. */
export function pointFrom(v: unknown, name: string, errors: string[]): [number, number] | null {
  if (!Array.isArray(v) || v.length !== 2) {
    errors.push(`${name} must be a pair of numbers [x, y].`);
    return null;
  }
  const x = numberFrom(v[0], `${name} x`, COORD_RANGE, errors);
  const y = numberFrom(v[1], `${name} y`, COORD_RANGE, errors);
  return x === null || y === null ? null : [x, y];
}

/** A t value in [0, 1]. */
export function tFrom(v: unknown, errors: string[]): number | null {
  return numberFrom(v, 't', T_RANGE, errors);
}

/** A mode name. */
export function modeFrom(v: unknown, errors: string[]): Mode | null {
  if (v === 'linear' || v === 'hermite') return v;
  errors.push(`mode must be "linear" or "hermite", not ${quote(String(v))}.`);
  return null;
}

/** Build a scene from checked parts, or report. */
export function sceneFrom(
  parts: Partial<Record<GeometryKey, readonly [number, number] | null>>,
  t: number | null,
  mode: Mode | null,
  base: Scene,
  errors: string[],
): Parsed<Scene> {
  if (errors.length > 0) return { ok: false, errors };
  const g = sceneSegment(base);
  const geometry: Geometry = {
    p0: parts.p0 ?? g.p0,
    p1: parts.p1 ?? g.p1,
    dp0: parts.dp0 ?? g.dp0,
    dp1: parts.dp1 ?? g.dp1,
  };
  return { ok: true, value: lectureScene(geometry, t ?? sceneT(base), mode ?? base.mode) };
}
