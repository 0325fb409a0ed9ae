/** The scene as a JSON file (export/import), validated on the way in. */
import { GEOMETRY_KEYS } from '../math/hermite';
import type { Scene } from './scene';
import { defaultScene } from './scene';
import { modeFrom, type Parsed, pointFrom, sceneFrom, tFrom } from './validate';

/** Largest file read, bytes. */
export const MAX_FILE_BYTES = 100_000;
/** The format tag written into every file. */
export const FILE_FORMAT = 'hermite-lab-scene';

/** The JSON text for a scene. */
export function sceneToJson(scene: Scene): string {
  const g = scene.geometry;
  return `${JSON.stringify(
    { format: FILE_FORMAT, version: 1, p0: g.p0, p1: g.p1, dp0: g.dp0, dp1: g.dp1, t: scene.t, mode: scene.mode },
    null,
    2,
  )}\n`;
}

/** Parse a scene file. Never throws; unknown keys are ignored, missing ones are errors. */
export function sceneFromJson(text: string): Parsed<Scene> {
  if (text.length > MAX_FILE_BYTES)
    return { ok: false, errors: [`The file is larger than ${MAX_FILE_BYTES / 1000} kB.`] };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return { ok: false, errors: ['The file is not valid JSON.'] };
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    return { ok: false, errors: ['The file does not hold a Hermite Lab scene.'] };
  }
  const o = data as Record<string, unknown>;
  if (o.format !== FILE_FORMAT)
    return { ok: false, errors: ['The file does not hold a Hermite Lab scene (no "format" tag).'] };
  const errors: string[] = [];
  const parts = Object.fromEntries(GEOMETRY_KEYS.map((k) => [k, pointFrom(o[k], k, errors)]));
  const t = tFrom(o.t, errors);
  const mode = modeFrom(o.mode, errors);
  return sceneFrom(parts, t, mode, defaultScene(), errors);
}
