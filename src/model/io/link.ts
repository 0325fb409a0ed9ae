/**
 * The shareable link: the URL hash holds the whole scene, in a form a lecturer can write by hand:
 *   #p0=-1.5,-0.2&p1=1.5,0.2&dp0=1.5,3&dp1=1.5,3&t=0.5&mode=hermite&step=coordinates&projector=1&ex=loop
 * A step is named by its stable id (`step=coordinates`); the numbered forms links carried before
 * (`step=3`, `lesson=splines&step=2`) still open the same steps (stepKey.ts has the grammar).
 * The grammar is written down in docs/links.md; this file follows it exactly. Missing
 * keys take the default scene's values; unknown keys are ignored entirely (their values are not
 * even %-decoded); any invalid value of a known key rejects the whole link with sentences naming
 * the key and the limit, and the caller keeps the current state. Nothing here throws.
 */

import { hermiteOfRows } from '../bases/basisGeometry';
import { groupDigits, quote } from '../core/format';
import { COORD_LIMIT } from '../core/limits';
import type { Parsed } from '../core/parsed';
import type { DotsOptions, PlayBy } from '../derivatives/dotsOptions';
import type { DerivOverlays } from '../derivatives/overlays';
import { EXERCISES, type ExerciseId } from '../exercises/exercises';
import { COURSE, LESSONS, type LessonId, PANEL_IDS, type PanelId } from '../lessons/lecture';
import { defaultWorkspaceFor, WORKSPACE_IDS, type WorkspaceId } from '../lessons/workspaces';
import type { LessonScenes } from '../state/intents';
import { defaultScene, lectureScene, type Mode, type Scene, splineScene } from '../state/scene';
import { sceneBasisRows } from '../state/sceneBasis';
import { BASIS_KEYS, readBasisKeys, writeBasisKeys } from './basisLink';
import { dotsOfKeys, readDotsCount, readDotsOn, readPlayBy, writeDotsKeys } from './dotsLink';
import { OVERLAY_READERS, overlaysOfFields, overlaysOpenDerivatives, writeOverlayKeys } from './overlayLink';
import { LEGACY_KEYS, linkNumber, readSplineKeys, SPLINE_KEYS, writeSplineKeys } from './splineLink';
import { readStepKey, type StepKey, stepKeyFor, stepOfKey } from './stepKey';

/** Everything a link carries. */
export interface LinkState {
  readonly scene: Scene;
  readonly step: number;
  readonly projector: boolean;
  readonly exercise: ExerciseId | null;
  /** `renderer=2d` asks for the Canvas 2D view instead of WebGL2 (read at start; absent = gl). */
  readonly renderer?: 'gl' | '2d';
  /** The chrome-free view for an iframe or a slide (`embed=1`); absent: false. */
  readonly embed?: boolean;
  /** The panels an embed shows beside the canvas (`panels=`), in the link's order; absent: none. */
  readonly panels?: readonly PanelId[];
  /** The side column's workspace in Explore (`view=`); absent: the scene's own (workspaces.ts). */
  readonly view?: WorkspaceId;
  /** The other lessons' scenes: the autosave carries them (savedWork.ts), a link never does. */
  readonly lessons?: LessonScenes;
  /** De Casteljau's construction is drawn (`casteljau=1`); absent: off. */
  readonly casteljau?: boolean;
  /** The equal-t and equal-distance dots (`dots=1`, `dotsN=`; dotsLink.ts); absent: off, the default count. */
  readonly dots?: DotsOptions;
  /** Play's pace (`play=arc`); absent: by t. */
  readonly playBy?: PlayBy;
  /** The curvature overlays (`comb=1`, `combScale=`, `osc=1`, `bbox=1`; overlayLink.ts); absent: none. */
  readonly overlays?: DerivOverlays;
}

/** The workspace `casteljau=1` opens (its toggle and list live there) unless `view=` names another. */
const CASTELJAU_WORKSPACE: WorkspaceId = 'bases';

/** The workspace the curvature overlays open (their toggles live there) unless `view=` or `casteljau=1` names another. */
const OVERLAYS_WORKSPACE: WorkspaceId = 'derivatives';

/** Longest hash accepted (characters, without the '#'). */
export const MAX_LINK_LENGTH = 2000;

/** The link version this app writes (links carry no `v` while it is 1, so they stay short). */
export const LINK_VERSION = 1;

/** The value each known key reads to. */
interface LinkFields {
  readonly v: number;
  readonly mode: Mode;
  readonly step: StepKey;
  readonly lesson: LessonId;
  readonly projector: boolean;
  readonly ex: ExerciseId;
  readonly renderer: 'gl' | '2d';
  readonly embed: boolean;
  readonly panels: readonly PanelId[];
  readonly view: WorkspaceId;
  readonly casteljau: boolean;
  readonly dots: boolean;
  readonly dotsN: number;
  readonly play: PlayBy;
  // The curvature overlays (overlayLink.ts).
  readonly comb: boolean;
  readonly combScale: number;
  readonly osc: boolean;
  readonly bbox: boolean;
}
type LinkKey = keyof LinkFields;

/** Reads one key's (already %-decoded) value; errors are whole sentences naming the key. */
type KeyReader<T> = (value: string, key: string) => Parsed<T>;

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });
const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
/** Prefix a reader's fragments with the key: "t: 2 is outside 0 … 1." */
const about = <T>(key: string, r: Parsed<T>): Parsed<T> =>
  r.ok ? r : { ok: false, errors: r.errors.map((e) => `${key}: ${e}.`) };

/** One of a fixed list of words, exactly (case matters). */
const oneOf =
  <T extends string>(words: readonly T[]): KeyReader<T> =>
  (value, key) => {
    const found = words.find((w) => w === value);
    return found !== undefined ? ok(found) : fail(`${key} must be one of ${words.join(', ')}, not ${quote(value)}.`);
  };

/**
 * Version 1's keys and how each is read. Adding a key is one entry here (plus its field in
 * LinkFields, and a line in `linkFor` if the app writes it).
 */
const READERS: { readonly [K in LinkKey]: KeyReader<LinkFields[K]> } = {
  v: (value, key) => {
    const n = /^[0-9]+$/.test(value) ? Number(value) : Number.NaN; // v = digits
    if (n === LINK_VERSION) return ok(n);
    if (n > LINK_VERSION)
      return fail(
        `This link was made by a newer Hermite Lab (link version ${value}); this one reads version ${LINK_VERSION}.`,
      );
    return fail(`${key} must be the link version ${LINK_VERSION}, not ${quote(value)}.`);
  },
  mode: oneOf<Mode>(['hermite', 'linear']),
  step: (value, key) => about(key, readStepKey(value)),
  lesson: oneOf<LessonId>(LESSONS.map((l) => l.id)),
  projector: (value, key) =>
    value === '1' ? ok(true) : value === '0' ? ok(false) : fail(`${key} must be 0 or 1, not ${quote(value)}.`),
  ex: oneOf(EXERCISES.map((e) => e.id)),
  renderer: oneOf<'gl' | '2d'>(['gl', '2d']),
  embed: (value, key) =>
    value === '1' ? ok(true) : value === '0' ? ok(false) : fail(`${key} must be 0 or 1, not ${quote(value)}.`),
  panels: (value, key) => {
    // panels = panel *( "," panel ), each once; read always, used only with embed=1
    const ids: PanelId[] = [];
    for (const part of value.split(',')) {
      const id = PANEL_IDS.find((p) => p === part);
      if (id === undefined)
        return fail(`${key} must be a comma-separated list of ${PANEL_IDS.join(', ')}, not ${quote(value)}.`);
      if (ids.includes(id)) return fail(`${key} names ${id} more than once; name each panel once.`);
      ids.push(id);
    }
    return ok(ids);
  },
  view: oneOf(WORKSPACE_IDS),
  casteljau: (value, key) =>
    value === '1' ? ok(true) : value === '0' ? ok(false) : fail(`${key} must be 0 or 1, not ${quote(value)}.`),
  dots: readDotsOn,
  dotsN: readDotsCount,
  play: readPlayBy,
  ...OVERLAY_READERS,
};

const isLinkKey = (key: string): key is LinkKey => Object.hasOwn(READERS, key);
/** The spline's keys (splineLink.ts reads them together: which ones may appear depends on the others). */
const SCENE_KEYS: ReadonlySet<string> = new Set([...SPLINE_KEYS, ...LEGACY_KEYS]);
/** The basis keys (basisLink.ts reads them together). */
const BASIS_KEY_SET: ReadonlySet<string> = new Set(BASIS_KEYS);

/** Read one known key into `into` (a generic so the key and its value's type stay paired). */
function readKey<K extends LinkKey>(key: K, value: string, into: { [P in LinkKey]?: LinkFields[P] }, errors: string[]) {
  const r = READERS[key](value, key);
  if (r.ok) into[key] = r.value;
  else errors.push(...r.errors);
}

/** The hash (without '#') for a state: the one writer, always the current version. */
export function linkFor(s: LinkState): string {
  // The spline keys (the lecture's one segment is written the old way: p0, p1, dp0, dp1, t); a
  // segment in another basis as that basis's rows g (and t).
  const parts =
    s.scene.basis.id === 'hermite'
      ? writeSplineKeys(s.scene.spline, s.scene.u)
      : [...writeBasisKeys({ basis: s.scene.basis, g: sceneBasisRows(s.scene) }), `t=${linkNumber(s.scene.u)}`];
  parts.push(`mode=${s.scene.mode}`);
  // The step by its id, which names it in every lesson (Explore writes none).
  const step = stepKeyFor(COURSE, s.step);
  if (step !== null) parts.push(`step=${step}`);
  if (s.projector) parts.push('projector=1');
  if (s.exercise) parts.push(`ex=${s.exercise}`);
  // The workspace only when it is not the one the scene opens in anyway (links stay short); the
  // construction opens where its toggle and list are.
  if (s.casteljau) parts.push('casteljau=1');
  parts.push(...writeOverlayKeys(s.overlays));
  const home = s.casteljau
    ? CASTELJAU_WORKSPACE
    : overlaysOpenDerivatives(s.overlays)
      ? OVERLAYS_WORKSPACE
      : defaultWorkspaceFor(s.scene);
  if (s.view !== undefined && s.view !== home) parts.push(`view=${s.view}`);
  parts.push(...writeDotsKeys(s.dots, s.playBy));
  if (s.renderer === '2d') parts.push('renderer=2d');
  if (s.embed) {
    parts.push('embed=1');
    if (s.panels && s.panels.length > 0) parts.push(`panels=${s.panels.join(',')}`);
  }
  return parts.join('&');
}

/**
 * Is a state's link surely longer than MAX_LINK_LENGTH, without writing it? Every knot writes at
 * least "x,y" and a separator (4 characters) into `knots`, and into `in` and `out` too under the
 * manual rule. The autosave asks before writing the address, so a 1 000-knot spline's pause does
 * not write a link of ~40 000 characters only to leave the address bare.
 */
export function linkSurelyTooLong(s: LinkState): boolean {
  if (s.scene.basis.id !== 'hermite') return false;
  const { knots, rule } = s.scene.spline;
  return (4 * knots.length - 1) * (rule.kind === 'manual' ? 3 : 1) > MAX_LINK_LENGTH;
}

/** Does this hash say anything about a scene? (An empty hash means "no link".) */
export const linkHasState = (hash: string): boolean => hash.replace(/^#/, '').trim().length > 0;

/** Can `text` (a `linkFor` result) travel as a link: the address, Copy link, an embed message? */
export const fitsInLink = (text: string): boolean => text.replace(/^#/, '').length <= MAX_LINK_LENGTH;

/**
 * Parse a hash (with or without '#'). Never throws. `maxLength` is the medium's limit: links are
 * read up to MAX_LINK_LENGTH; the browser's own storage of the same text allows more
 * (savedWork.ts), since a 1 000-knot spline is far longer than any link.
 */
export function parseLink(hash: string, maxLength: number = MAX_LINK_LENGTH): Parsed<LinkState> {
  const raw = hash.replace(/^#/, '');
  if (raw.length > maxLength) {
    return fail(
      maxLength === MAX_LINK_LENGTH
        ? `This link is ${groupDigits(raw.length)} characters long; links of more than ${groupDigits(MAX_LINK_LENGTH)} characters are not read.`
        : `This text is ${groupDigits(raw.length)} characters long; at most ${groupDigits(maxLength)} are read.`,
    );
  }
  const errors: string[] = [];
  const fields: { [P in LinkKey]?: LinkFields[P] } = {};
  const seen = new Map<string, number>();
  const sceneValues = new Map<string, string>();
  const basisValues = new Map<string, string>();
  for (const pair of raw.split('&')) {
    const eq = pair.indexOf('=');
    const key = eq < 0 ? pair : pair.slice(0, eq);
    const sceneKey = SCENE_KEYS.has(key);
    const basisKey = BASIS_KEY_SET.has(key);
    if (!sceneKey && !basisKey && !isLinkKey(key)) continue; // unknown (or empty) keys are ignored, value and all
    seen.set(key, (seen.get(key) ?? 0) + 1);
    if (seen.get(key) === 2) errors.push(`${key} is given more than once; give each key once.`);
    if ((seen.get(key) ?? 0) > 1) continue;
    const encoded = eq < 0 ? '' : pair.slice(eq + 1);
    let value: string;
    try {
      value = decodeURIComponent(encoded);
    } catch {
      errors.push(`${key}: ${quote(encoded)} has a broken %-escape (a % must start a UTF-8 byte like %2C).`);
      continue;
    }
    if (sceneKey) sceneValues.set(key, value);
    else if (basisKey) basisValues.set(key, value);
    else if (isLinkKey(key)) readKey(key, value, fields, errors);
  }
  const spline = readSplineKeys(sceneValues);
  const basis = readBasisKeys(basisValues);
  // The scene's sentences first: links (and the app's writer) put the scene keys first.
  if (!spline.ok) errors.unshift(...spline.errors);
  if (basis && !basis.ok) errors.unshift(...basis.errors);
  const both = [...sceneValues.keys()].filter((k) => k !== 't' && k !== 'u');
  if (basis?.ok && both.length > 0)
    errors.unshift(
      `g gives the segment in basis=${basis.value.basis.id}, so ${both.join(', ')} cannot give it too; use one or the other.`,
    );
  if (!spline.ok || errors.length > 0) return { ok: false, errors };
  const opened = stepOfKey(COURSE, fields.lesson, fields.step);
  if (!opened.ok) return opened;
  const step = opened.value;
  const casteljau = fields.casteljau ?? false;
  const overlays = overlaysOfFields(fields);
  const view =
    fields.view ??
    (casteljau ? CASTELJAU_WORKSPACE : overlaysOpenDerivatives(overlays) ? OVERLAYS_WORKSPACE : undefined);
  const mode = fields.mode ?? defaultScene().mode;
  // A link that gives no t (u) opens a step with its own t at it (`#step=basis-functions`), as
  // the clicker does; a link that gives one keeps it (the link written in the step round-trips).
  const given = sceneValues.has('t') || sceneValues.has('u');
  const u = given ? spline.value.u : (COURSE.steps[step]?.t ?? spline.value.u);
  let scene: Scene = splineScene(spline.value.spline, u, mode);
  if (basis?.ok) {
    // The segment the rows draw in their basis, stored as Hermite (the same curve).
    const g = hermiteOfRows(basis.value.g, basis.value.basis.matrix);
    const far = [g.p0, g.p1, g.dp0, g.dp1].some((p) => p.some((v) => !(Math.abs(v) <= COORD_LIMIT)));
    if (far)
      return fail(
        `g: in basis=${basis.value.basis.id} these rows give a curve beyond the canvas’s limits (points and tangents within ±1 000 000).`,
      );
    scene = { ...lectureScene(g, u, mode), basis: basis.value.basis };
  }
  return {
    ok: true,
    value: {
      scene,
      step,
      projector: fields.projector ?? false,
      exercise: fields.ex ?? null,
      ...(view !== undefined ? { view } : {}),
      ...(casteljau ? { casteljau } : {}),
      ...(fields.dots !== undefined || fields.dotsN !== undefined
        ? { dots: dotsOfKeys(fields.dots, fields.dotsN) }
        : {}),
      ...(fields.play === 'arc' ? { playBy: fields.play } : {}),
      ...(overlays ? { overlays } : {}),
      ...(fields.renderer === '2d' ? { renderer: '2d' as const } : {}),
      ...(fields.embed ? { embed: true, panels: fields.panels ?? [] } : {}),
    },
  };
}

/**
 * Does this hash ask for the embedded view (an exact `embed=1` pair)? Checked before the link is
 * read, so an embed whose link is refused still never opens the student's saved work.
 */
export const wantsEmbed = (hash: string): boolean => hash.replace(/^#/, '').split('&').includes('embed=1');
