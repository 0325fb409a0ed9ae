/**
 * What the browser keeps for the user, decided in pure code (src/ui/session/session.ts does the storage):
 * the autosave and whether it can be read, the earlier work a link displaced (a small stack, kept
 * until the user chooses), and where an unreadable autosave is copied so it can still be recovered.
 * All stored values are link texts (`linkFor`), one per line in the stack, read with a limit made
 * for storage (MAX_SAVED_LENGTH), not the address's: whatever the app writes here it reads back,
 * a 1 000-knot spline included (about 100 000 characters at full precision).
 */
import { GEOMETRY_KEYS } from '../../math/hermite';
import { quote } from '../core/format';
import type { LessonId } from '../lessons/lessonId';
import { sameSpline } from '../spline/spline';
import type { LeftScene, LessonScenes } from '../state/intents';
import { stepOfSceneKey, stepSceneKey } from '../state/lessonScenes';
import { defaultScene, type Scene } from '../state/scene';
import { type LinkState, linkFor, parseLink } from './link';

/** The autosave (a link text). */
export const SAVE_KEY = 'hermite-lab/v1/work';
/** Earlier work displaced by links, oldest first, one link text per line. */
export const PREVIOUS_KEY = 'hermite-lab/v1/previous';
/** The last link opened, as written back by `linkFor` (an unedited link scene is not work to keep). */
export const OPENED_KEY = 'hermite-lab/v1/opened';
/** Where an unreadable autosave is copied; further ones go to `…-2`, `…-3`, … */
export const RECOVERY_KEY = 'hermite-lab/v1/unreadable';
/** Pieces of earlier work kept at most (the oldest goes first). */
export const EARLIER_LIMIT = 8;
/** Recovery keys tried before giving up. */
export const RECOVERY_SLOTS = 10;
/**
 * Longest saved text read, characters: a scene of MAX_KNOTS manual knots at full float precision
 * is ~100 000, so ten times that leaves room; a browser's storage quota (~5 MB) is larger still.
 */
export const MAX_SAVED_LENGTH = 1_000_000;

/** The key prefix of a lesson's kept scene in the autosave: `kept-splines=<its link text, %-escaped>`. */
const KEPT_PREFIX = 'kept-';

/**
 * The autosave's text: the link of what is on screen, then each other lesson's scene as it was
 * left (`kept-<lesson>=…`, a link text with its step, %-escaped). Links ignore unknown keys, so a
 * reader without lessons reads the scene on screen; an autosave written before lessons kept
 * their scenes has no `kept-` keys and reads as before.
 */
export function saveText(work: LinkState): string {
  const kept = Object.entries(work.lessons ?? {}).flatMap(([id, left]) =>
    left === undefined
      ? []
      : `${KEPT_PREFIX}${id}=${encodeURIComponent(linkFor({ scene: left.scene, step: left.step, projector: false, exercise: null }))}`,
  );
  return [linkFor({ ...work, lessons: undefined }), ...kept].join('&');
}

const LESSON_IDS: ReadonlySet<string> = new Set<LessonId>(['hermite', 'splines', 'bases']);

/** The `kept-` pairs of an autosave read back (an unreadable one is dropped: the scene on screen is the work). */
function keptLessons(pairs: readonly string[]): LessonScenes {
  const out: Partial<Record<keyof LessonScenes, LeftScene>> = {};
  for (const pair of pairs) {
    const eq = pair.indexOf('=');
    const id = pair.slice(KEPT_PREFIX.length, eq < 0 ? pair.length : eq);
    // a lesson's scene, or a step's own curve as left: step-<id>, id the first step sharing that
    // curve; step-<n> as the build before step ids wrote it, n a global step number, is read
    // through the kept link's own step (written as its id, so a step inserted since moves nothing)
    const step = id.startsWith('step-') && (stepOfSceneKey(id) !== undefined || /^step-\d{1,3}$/.test(id));
    if ((!LESSON_IDS.has(id) && !step) || eq < 0) continue;
    let text: string;
    try {
      text = decodeURIComponent(pair.slice(eq + 1));
    } catch {
      continue;
    }
    const r = parseLink(text, MAX_SAVED_LENGTH);
    if (!r.ok) continue;
    const key = step ? stepSceneKey(r.value.step) : (id as keyof LessonScenes);
    // a step's curve kept under another step's key (or left at a step with none) is not that step's
    if (key === null || (step && !/^step-\d/.test(id) && key !== id)) continue;
    out[key] = { scene: r.value.scene, step: r.value.step };
  }
  return out;
}

/** Same curve (spline and mode)? u, step and projector are not work. */
export const sameWork = (a: Scene, b: Scene): boolean => a.mode === b.mode && sameSpline(a.spline, b.spline);

/** The autosave as read back. */
export type SaveReading =
  | { readonly kind: 'none' }
  | { readonly kind: 'ok'; readonly value: LinkState }
  | { readonly kind: 'unreadable'; readonly reason: string };

/**
 * Read an autosave. The app always writes the whole curve — all four geometry entries of the
 * lecture's segment, or a spline's knots — so a value with neither (e.g. `garbage`, which as a
 * link would mean "the default scene") is not a save: never report the default scene as "your
 * work restored".
 */
export function readSave(saved: string | null): SaveReading {
  if (saved === null) return { kind: 'none' };
  const all = saved.split('&');
  const keptPairs = all.filter((p) => p.startsWith(KEPT_PREFIX));
  const text = keptPairs.length > 0 ? all.filter((p) => !p.startsWith(KEPT_PREFIX)).join('&') : saved;
  const keys = new Set(text.split('&').map((pair) => pair.split('=', 1)[0]));
  // the three forms linkFor writes a curve in: a spline's knots, the lecture's four entries, or a
  // segment's rows in another basis (basis=…&g=…)
  if (!keys.has('knots') && !(keys.has('basis') && keys.has('g')) && !GEOMETRY_KEYS.every((k) => keys.has(k)))
    return {
      kind: 'unreadable',
      reason: `it is not a scene: ${quote(text.length > 200 ? `${text.slice(0, 200)}…` : text)}`,
    };
  const parsed = parseLink(text, MAX_SAVED_LENGTH);
  if (!parsed.ok) return { kind: 'unreadable', reason: parsed.errors.join(' ') };
  // Saved work is the work only: a renderer=2d in it (an older autosave, a hand edit) is not a
  // link asking for Canvas 2D, so it does not choose the renderer.
  const { renderer: _renderer, ...work } = parsed.value;
  return { kind: 'ok', value: keptPairs.length > 0 ? { ...work, lessons: keptLessons(keptPairs) } : work };
}

/** The stored stack of earlier work (unreadable lines are dropped). */
export function earlierFrom(text: string | null): LinkState[] {
  if (!text) return [];
  const kept: LinkState[] = [];
  for (const line of text.split('\n')) {
    const r = readSave(line);
    if (r.kind === 'ok') kept.push(r.value);
  }
  return kept;
}

/** The stack as stored. */
export const earlierText = (kept: readonly LinkState[]): string => kept.map(linkFor).join('\n');

/** What opening a link does to what is kept. */
export interface Displacement {
  /** The new stack of earlier work (most recent last). */
  readonly kept: readonly LinkState[];
  /** The link now open (to store under OPENED_KEY). */
  readonly opened: LinkState;
}

/**
 * Open `link` over `work` (what is on screen, or the autosave on a fresh load). Returns null when
 * it displaces nothing (the same curve, e.g. a reload of the app's own address). The work is kept
 * unless it can be had again without it: the unedited scene of the last link opened (so link C
 * after link B keeps A, not B), or the untouched default scene (Reset). Edited link scenes are work.
 */
export function displace(
  kept: readonly LinkState[],
  opened: LinkState | null,
  work: LinkState | null,
  link: LinkState,
): Displacement | null {
  if (work && sameWork(work.scene, link.scene)) return null;
  return { kept: keepWork(kept, opened, work), opened: link };
}

/**
 * The stack with `work` on top, if it is work worth keeping (see displace); `kept` itself when
 * it is not. Applying it twice gives the same stack, so a tab may re-apply it after a race.
 */
export function keepWork(
  kept: readonly LinkState[],
  opened: LinkState | null,
  work: LinkState | null,
): readonly LinkState[] {
  if (!work || (opened && sameWork(work.scene, opened.scene)) || sameWork(work.scene, defaultScene())) return kept;
  const rest = kept.filter((k) => !sameWork(k.scene, work.scene));
  return [...rest, work].slice(-EARLIER_LIMIT);
}

/**
 * Is the autosave text `stored` another tab's different work? Each tab knows the text it last
 * wrote or read (`mine`); a different text holding other work than this tab's `own` means another
 * tab saved over it. Returns that save, read (`theirs` null when it is gone or unreadable), or
 * null when it is this tab's own save or the same work. The caller keeps whichever side would
 * otherwise be unreachable: its own work when told of their save (the `storage` event), theirs
 * before its next autosave writes over it.
 */
export function otherTabsSave(
  mine: string | null,
  stored: string | null,
  own: LinkState,
): { readonly theirs: LinkState | null } | null {
  if (stored === mine) return null;
  const r = readSave(stored);
  if (r.kind === 'ok' && sameWork(r.value.scene, own.scene)) return null;
  return { theirs: r.kind === 'ok' ? r.value : null };
}

/** Where a recovery of `text` goes. */
export type RecoverySlot =
  /** Already kept there: write nothing (reloading over the same unreadable save makes no copies). */
  | { readonly key: string; readonly write: false }
  /** A free key: copy it there (never over an earlier, different recovery). */
  | { readonly key: string; readonly write: true }
  /** Every slot holds something else. */
  | null;

/** The recovery key for `text`, given what each key holds now. */
export function recoverySlot(text: string, holds: (key: string) => string | null): RecoverySlot {
  let free: string | null = null;
  for (let i = 1; i <= RECOVERY_SLOTS; i++) {
    const key = i === 1 ? RECOVERY_KEY : `${RECOVERY_KEY}-${i}`;
    const v = holds(key);
    if (v === text) return { key, write: false };
    if (v === null && free === null) free = key;
  }
  return free === null ? null : { key: free, write: true };
}

/**
 * Bring back the most recent earlier work over `work`. What is on screen, if it is work (see
 * displace), goes to the bottom of the stack, so pressing Restore again walks through everything
 * kept and never drops the scene it replaces. Null when nothing is kept.
 */
export function restoreTop(
  kept: readonly LinkState[],
  opened: LinkState | null,
  work: LinkState,
): { readonly restored: LinkState; readonly kept: readonly LinkState[] } | null {
  const restored = kept[kept.length - 1];
  if (!restored) return null;
  const rest = kept.slice(0, -1);
  const d = displace(rest, opened, work, restored);
  const pushed = d && d.kept.length > 0 && d.kept !== rest ? d.kept[d.kept.length - 1] : undefined;
  const others = rest.filter((k) => !pushed || !sameWork(k.scene, pushed.scene));
  return { restored, kept: pushed ? [pushed, ...others].slice(0, EARLIER_LIMIT) : rest };
}

/** Earlier texts of the shader exercise another tab's save displaced, oldest first (a JSON array). */
export const SHADER_EARLIER_KEY = 'hermite-lab/v1/shader-exercise-earlier';

/** The stored earlier texts (anything but an array of strings reads as none). */
export function earlierTexts(stored: string | null): string[] {
  if (!stored || stored.length > MAX_SAVED_LENGTH) return [];
  try {
    const v: unknown = JSON.parse(stored);
    return Array.isArray(v) ? v.filter((t): t is string => typeof t === 'string') : [];
  } catch {
    return [];
  }
}

/**
 * The texts with `text` on top, unless it is not work (the template's `starter`, or empty) or
 * is on top already: then `kept` itself. Applying it twice gives the same list (sharedUpdate.ts).
 */
export function keepText(kept: readonly string[], text: string, starter: string): readonly string[] {
  if (text.trim() === '' || text === starter || kept[kept.length - 1] === text) return kept;
  return [...kept.filter((k) => k !== text), text].slice(-EARLIER_LIMIT);
}
