/**
 * The shareable link: the URL hash holds the whole scene, in a form a lecturer can write by hand:
 *   #p0=-1.5,-0.2&p1=1.5,0.2&dp0=1.5,3&dp1=1.5,3&t=0.5&mode=hermite&step=3&projector=1&ex=loop
 * Missing keys take the default scene's values; unknown keys are ignored; any invalid value
 * rejects the whole link with a message (the current state is kept).
 */
import { GEOMETRY_KEYS, type GeometryKey } from '../math/hermite';
import { EXERCISES, type ExerciseId } from './exercises';
import { LECTURE_LENGTH } from './lecture';
import { defaultScene, type Scene } from './scene';
import { isCoord, modeFrom, type Parsed, quote, sceneFrom, tFrom } from './validate';

/** Everything a link carries. */
export interface LinkState {
  readonly scene: Scene;
  readonly step: number;
  readonly projector: boolean;
  readonly exercise: ExerciseId | null;
}

/** Longest hash accepted (characters). */
export const MAX_LINK_LENGTH = 2000;

/** Shortest decimal that round-trips to 6 decimals, e.g. 1.5 → "1.5", −0 → "0". */
const num = (v: number): string => {
  const r = Math.round(v * 1e6) / 1e6;
  return String(r === 0 ? 0 : r);
};

/** The hash (without '#') for a state. */
export function linkFor(s: LinkState): string {
  const g = s.scene.geometry;
  const parts = GEOMETRY_KEYS.map((k) => `${k}=${num(g[k][0])},${num(g[k][1])}`);
  parts.push(`t=${num(s.scene.t)}`, `mode=${s.scene.mode}`);
  if (s.step > 0) parts.push(`step=${s.step}`);
  if (s.projector) parts.push('projector=1');
  if (s.exercise) parts.push(`ex=${s.exercise}`);
  return parts.join('&');
}

/** Does this hash say anything about a scene? (An empty hash means "no link".) */
export const linkHasState = (hash: string): boolean => hash.replace(/^#/, '').trim().length > 0;

/** Parse a hash (with or without '#'). Never throws. */
export function parseLink(hash: string): Parsed<LinkState> {
  const raw = hash.replace(/^#/, '');
  if (raw.length > MAX_LINK_LENGTH) {
    return {
      ok: false,
      errors: [`This link is ${raw.length} characters long; links over ${MAX_LINK_LENGTH} are not read.`],
    };
  }
  const errors: string[] = [];
  const values = new Map<string, string>();
  for (const pair of raw.split('&')) {
    if (pair === '') continue;
    const eq = pair.indexOf('=');
    const key = eq < 0 ? pair : pair.slice(0, eq);
    let value = eq < 0 ? '' : pair.slice(eq + 1);
    try {
      value = decodeURIComponent(value.replace(/\+/g, ' '));
    } catch {
      errors.push(`The value of ${quote(key)} is not valid URL text.`);
      continue;
    }
    values.set(key, value);
  }
  const point = (key: GeometryKey): [number, number] | null => {
    const v = values.get(key);
    if (v === undefined) return null;
    const m = /^\s*([^,]+),([^,]+)\s*$/.exec(v);
    const x = m ? Number(m[1]) : Number.NaN;
    const y = m ? Number(m[2]) : Number.NaN;
    if (!m || !isCoord(x) || !isCoord(y) || m[1]?.trim() === '' || m[2]?.trim() === '') {
      errors.push(`${key} should be two numbers like ${key}=1.5,-0.25, not ${quote(v)}.`);
      return null;
    }
    return [x === 0 ? 0 : x, y === 0 ? 0 : y];
  };
  const parts = { p0: point('p0'), p1: point('p1'), dp0: point('dp0'), dp1: point('dp1') };
  const tText = values.get('t');
  const t = tText === undefined ? null : tFrom(tText.trim() === '' ? Number.NaN : Number(tText), errors);
  const modeText = values.get('mode');
  const mode = modeText === undefined ? null : modeFrom(modeText, errors);
  let step = 0;
  const stepText = values.get('step');
  if (stepText !== undefined) {
    const n = Number(stepText);
    if (!Number.isInteger(n) || n < 0 || n > LECTURE_LENGTH)
      errors.push(`step must be a whole number from 0 to ${LECTURE_LENGTH}, not ${quote(stepText)}.`);
    else step = n;
  }
  const projector = values.get('projector') === '1' || values.get('projector') === 'true';
  let exercise: ExerciseId | null = null;
  const ex = values.get('ex');
  if (ex !== undefined && ex !== '') {
    const found = EXERCISES.find((e) => e.id === ex);
    if (!found) errors.push(`There is no exercise called ${quote(ex)}.`);
    else exercise = found.id;
  }
  const scene = sceneFrom(parts, t, mode, defaultScene(), errors);
  if (!scene.ok) return scene;
  return { ok: true, value: { scene: scene.value, step, projector, exercise } };
}
