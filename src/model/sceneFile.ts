/**
 * The scene as a JSON file (export/import), validated on the way in. Files are versioned: one
 * writer for the current version, and a reader for every version ever written (READERS), so a
 * version 2 adds a reader and keeps version 1's.
 */
import { GEOMETRY_KEYS } from '../math/hermite';
import { groupDigits, quote } from './format';
import type { Scene } from './scene';
import { defaultScene } from './scene';
import { modeFrom, type Parsed, pointFrom, sceneFrom, tFrom } from './validate';

/** Largest file read, bytes (UTF-8). */
export const MAX_FILE_BYTES = 100_000;
/** The format tag written into every file. */
export const FILE_FORMAT = 'hermite-lab-scene';
/** The version this app writes. */
export const FILE_VERSION = 1;

/** The JSON text for a scene, in the current version. */
export function sceneToJson(scene: Scene): string {
  const g = scene.geometry;
  return `${JSON.stringify(
    {
      format: FILE_FORMAT,
      version: FILE_VERSION,
      p0: g.p0,
      p1: g.p1,
      dp0: g.dp0,
      dp1: g.dp1,
      t: scene.t,
      mode: scene.mode,
    },
    null,
    2,
  )}\n`;
}

/** The sentence for a file over the limit, in exact bytes (100 001 B is not "100 kB, under 100 kB"). */
export const fileTooLarge = (bytes: number): string =>
  `The file is ${groupDigits(bytes)} bytes; scene files can be at most ${groupDigits(MAX_FILE_BYTES)} bytes.`;

/** UTF-8 length of a string, in bytes (the pure layer has no TextEncoder in its types). */
function utf8Bytes(text: string): number {
  let n = 0;
  for (const ch of text) {
    const c = ch.codePointAt(0) ?? 0;
    n += c < 0x80 ? 1 : c < 0x800 ? 2 : c < 0x10000 ? 3 : 4;
  }
  return n;
}

type FileReader = (o: Readonly<Record<string, unknown>>) => Parsed<Scene>;

/** Version 1: p0, p1, dp0, dp1 as [x, y]; t; mode. Unknown keys are ignored, missing ones are errors. */
const readV1: FileReader = (o) => {
  const errors: string[] = [];
  const parts = Object.fromEntries(GEOMETRY_KEYS.map((k) => [k, pointFrom(o[k], k, errors)]));
  const t = tFrom(o.t, errors);
  const mode = modeFrom(o.mode, errors);
  return sceneFrom(parts, t, mode, defaultScene(), errors);
};

/** A reader for every version ever written. */
const READERS: ReadonlyMap<number, FileReader> = new Map([[1, readV1]]);

/** The file's version, or the sentence saying why it has none this app reads. */
function versionOf(v: unknown): Parsed<FileReader> {
  const wants = `Hermite Lab scene files say "version": ${FILE_VERSION}`;
  if (v === undefined) return { ok: false, errors: [`The file has no "version"; ${wants}.`] };
  if (typeof v !== 'number') {
    const shown = v === null ? 'null' : typeof v === 'string' ? `the text ${quote(v)}` : `a ${typeof v}`;
    return { ok: false, errors: [`The file’s "version" is ${shown}, not a number; ${wants}.`] };
  }
  const reader = READERS.get(v);
  if (reader) return { ok: true, value: reader };
  if (Number.isInteger(v) && v > FILE_VERSION)
    return {
      ok: false,
      errors: [`The file was made by a newer Hermite Lab (version ${v}); this one reads version ${FILE_VERSION}.`],
    };
  return { ok: false, errors: [`The file’s "version" ${v} is not a Hermite Lab version; ${wants}.`] };
}

/** Parse a scene file. Never throws. */
export function sceneFromJson(text: string): Parsed<Scene> {
  const bytes = utf8Bytes(text); // the limit is in bytes, as the file's size is
  if (bytes > MAX_FILE_BYTES) return { ok: false, errors: [fileTooLarge(bytes)] };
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
    return { ok: false, errors: [`The file does not hold a Hermite Lab scene (no "format": "${FILE_FORMAT}").`] };
  const reader = versionOf(o.version);
  return reader.ok ? reader.value(o) : reader;
}
