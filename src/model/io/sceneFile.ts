/**
 * The scene as a JSON file (export/import), validated on the way in. Files are versioned: one
 * writer for the current version, and a reader for every version ever written (READERS), so a
 * version 2 adds a reader and keeps version 1's.
 */
import { GEOMETRY_KEYS } from '../../math/hermite';
import type { Vec2 } from '../../math/vec';
import { type BasisChoice, HERMITE_CHOICE } from '../bases/basisChoice';
import { groupDigits, quote } from '../core/format';
import type { Parsed } from '../core/parsed';
import type { Knot } from '../spline/spline';
import type { Scene } from '../state/scene';
import { defaultScene, splineScene } from '../state/scene';
import { oneSegmentProblem } from '../state/sceneBasis';
import { readBasisChoice, writeBasisChoice } from './basisLink';
import { readSplineKeys } from './splineLink';
import { modeFrom, pointFrom, sceneFrom, tFrom } from './validate';

/**
 * Largest file read, bytes (UTF-8). The app writes up to ~210 000 (MAX_KNOTS manual knots at full
 * float precision, pretty-printed), and every file it writes it must read back: 1 MB leaves room.
 */
export const MAX_FILE_BYTES = 1_000_000;
/** The format tag written into every file. */
export const FILE_FORMAT = 'hermite-lab-scene';
/** The version this app writes. */
export const FILE_VERSION = 2;

/** The JSON text for a scene, in the current version (2: the spline, as the link's keys say it). */
export function sceneToJson(scene: Scene): string {
  const sp = scene.spline;
  const r = sp.rule;
  const pts = (f: (k: Knot) => Vec2) => sp.knots.map((k) => [f(k)[0], f(k)[1]]);
  const spline: Record<string, unknown> = { knots: pts((k) => k.p), rule: r.kind, closed: sp.closed };
  if (r.kind === 'catmull-rom') spline.alpha = r.alpha;
  if (r.kind === 'cardinal') spline.tension = r.tension;
  if (r.kind === 'kb') Object.assign(spline, { tension: r.tension, bias: r.bias, continuity: r.continuity });
  if (r.kind === 'manual')
    Object.assign(spline, { in: pts((k) => k.in), out: pts((k) => k.out), joins: sp.knots.map((k) => k.join) });
  const file: Record<string, unknown> = {
    format: FILE_FORMAT,
    version: FILE_VERSION,
    spline,
    u: scene.u,
    mode: scene.mode,
  };
  // The basis the segment is shown in (the spline stays Hermite, so a reader that ignores it draws
  // the same curve): the link's keys basis, s, M as strings.
  if (scene.basis.id !== 'hermite')
    file.basis = Object.fromEntries(
      writeBasisChoice(scene.basis).map((pair) => [
        pair.slice(0, pair.indexOf('=')),
        pair.slice(pair.indexOf('=') + 1),
      ]),
    );
  return `${JSON.stringify(file, null, 2)}\n`;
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

/**
 * Version 2: `spline` (knots, rule and its parameters, in/out/joins for manual, closed), u, mode.
 * The spline is checked by the link's reader (splineLink.ts), so a file and a link accept exactly
 * the same splines with the same sentences; here only the JSON shapes are checked first.
 */
const readV2: FileReader = (o) => {
  const errors: string[] = [];
  const sp = o.spline;
  if (typeof sp !== 'object' || sp === null || Array.isArray(sp))
    return { ok: false, errors: ['The file’s "spline" must be an object with "knots" and "rule".'] };
  const fields = sp as Readonly<Record<string, unknown>>;
  const values = new Map<string, string>();
  const points = (key: string): void => {
    const v = fields[key];
    if (v === undefined) return;
    if (!Array.isArray(v) || !v.every((p) => Array.isArray(p) && p.length === 2 && p.every(isFiniteNumber))) {
      errors.push(`spline ${key} must be a list of [x, y] number pairs.`);
      return;
    }
    values.set(key, v.map((p: readonly number[]) => p.map(decimal).join(',')).join(';'));
  };
  points('knots');
  points('in');
  points('out');
  for (const key of ['alpha', 'tension', 'bias', 'continuity'] as const) {
    const v = fields[key];
    if (v === undefined) continue;
    if (isFiniteNumber(v)) values.set(key, decimal(v));
    else errors.push(`spline ${key} must be a number.`);
  }
  if (typeof fields.rule === 'string') values.set('rule', fields.rule);
  else errors.push('spline rule must be a name like "manual" or "catmull-rom".');
  if (fields.joins !== undefined) {
    // Each entry is one join: a ";" inside one would read as two once the list is joined.
    if (Array.isArray(fields.joins) && fields.joins.every((j) => typeof j === 'string' && !j.includes(';')))
      values.set('joins', fields.joins.join(';'));
    else errors.push('spline joins must be a list of "C0", "G1" or "C1".');
  }
  if (fields.closed !== undefined) {
    if (typeof fields.closed === 'boolean') values.set('closed', fields.closed ? '1' : '0');
    else errors.push('spline closed must be true or false.');
  }
  if (isFiniteNumber(o.u)) values.set('u', decimal(o.u));
  else errors.push('u must be a number.');
  const mode = modeFrom(o.mode, errors);
  if (errors.length > 0 || mode === null) return { ok: false, errors };
  const read = readSplineKeys(values);
  if (!read.ok) return read;
  const basis = basisFrom(o.basis);
  if (!basis.ok) return basis;
  const scene: Scene = { ...splineScene(read.value.spline, read.value.u, mode), basis: basis.value };
  if (basis.value.id !== 'hermite') {
    const problem = oneSegmentProblem(scene);
    if (problem !== null) return { ok: false, errors: [`The file’s "basis" is ${basis.value.id}: ${problem}`] };
  }
  return { ok: true, value: scene };
};

/** The optional "basis" object: {"basis": "bezier"}, with "s" (cardinal) or "M" (custom) as the link writes them. */
function basisFrom(v: unknown): Parsed<BasisChoice> {
  if (v === undefined) return { ok: true, value: HERMITE_CHOICE };
  if (typeof v !== 'object' || v === null || Array.isArray(v))
    return { ok: false, errors: ['The file’s "basis" must be an object like {"basis": "bezier"}.'] };
  const values = new Map<string, string>();
  for (const key of ['basis', 's', 'M'] as const) {
    const x = (v as Readonly<Record<string, unknown>>)[key];
    if (x === undefined) continue;
    if (typeof x !== 'string')
      return { ok: false, errors: [`The file’s basis ${key} must be a text, like the link’s.`] };
    values.set(key, x);
  }
  return readBasisChoice(values);
}

const isFiniteNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
/** A JSON number as the link grammar's decimal (the shortest round-trip text; −0 is 0). */
const decimal = (v: number): string => String(v === 0 ? 0 : v);

/** A reader for every version ever written. */
const READERS: ReadonlyMap<number, FileReader> = new Map([
  [1, readV1],
  [2, readV2],
]);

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
