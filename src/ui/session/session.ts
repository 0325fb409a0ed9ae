/**
 * Never lose work: undo/redo (one step per drag, per typed value, per preset…), autosave to
 * localStorage, the URL hash following the scene (debounced replaceState, no history spam), and
 * links clicked from slides (hashchange). The decisions are pure (model/hashSync, model/savedWork);
 * this file reads and writes the address and the storage. Everything read back is validated.
 */
import { DOTS_OFF, type DotsOptions, type PlayBy } from '../../model/derivatives/dotsOptions';
import { NO_OVERLAYS } from '../../model/derivatives/overlays';
import { readHash } from '../../model/io/hashSync';
import { fitsInLink, type LinkState, linkFor, linkHasState, linkSurelyTooLong, parseLink } from '../../model/io/link';
import { anyOverlayKey } from '../../model/io/overlayLink';
import {
  displace,
  EARLIER_LIMIT,
  earlierFrom,
  earlierText,
  keepWork,
  OPENED_KEY,
  otherTabsSave,
  PREVIOUS_KEY,
  readSave,
  recoverySlot,
  restoreTop,
  SAVE_KEY,
  sameWork,
  saveText,
} from '../../model/io/savedWork';
import { emptyHistory, type History, record, redo, undo } from '../../model/state/history';
import type { AppState } from '../../model/state/intents';
import type { Scene } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import type { Notice } from '../kit/notice';
import { updateShared } from './sharedUpdate';
import type { SafeStorage } from './storage';

/** localStorage keys (the autosave, and the earlier work links displaced). */
export const STORAGE_KEY = SAVE_KEY;

export { PREVIOUS_KEY };

/** The pause (ms) after the last change before the address and the autosave are written. */
const SAVE_PAUSE_MS = 250;
/** Changes that never pause (a long scrub) are still written at least this often (ms). */
const SAVE_MAX_WAIT_MS = 2000;

/** The session services. */
export interface Session {
  undo(): void;
  redo(): void;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** Restore the most recent work a link displaced (kept one click away). */
  restorePrevious(): void;
  /** The user keeps the link's scene: forget the earlier work. */
  dismissPrevious(): void;
  /** Open a link found in the address, then write the hash and the autosave now (tests, unload). */
  flush(): void;
  dispose(): void;
}

const linkState = (s: AppState): LinkState => ({
  scene: s.scene,
  step: s.step,
  projector: s.projector,
  exercise: s.exercise,
  view: s.workspace,
  ...(s.casteljau ? { casteljau: true } : {}),
  dots: s.dots,
  playBy: s.playBy,
  ...(anyOverlayKey(s.overlays) ? { overlays: s.overlays } : {}),
});

/** What the autosave holds: the link's state and every other lesson's scene (saveText). */
const workText = (s: AppState): string => saveText({ ...linkState(s), lessons: s.lessonScenes });

/** Apply a parsed link to the store. */
export function applyLink(store: Store, l: LinkState): void {
  // A drag in progress ends first (an address's link or an embed's setScene), so it is an undo
  // step of its own and the link's scene is left as it came (the held button moves nothing
  // more: canvasInput.ts)
  if (store.state.active !== null) store.dispatch({ type: 'activate', handle: null });
  store.dispatch({
    type: 'load',
    scene: l.scene,
    step: l.step,
    projector: l.projector,
    exercise: l.exercise,
    ...(l.view !== undefined ? { workspace: l.view } : {}),
    casteljau: l.casteljau ?? false,
    ...dotsOfLink(l),
    overlays: l.overlays ?? NO_OVERLAYS,
  });
}

/** The dots and Play's pace a link asks for (absent keys: off, the default count, by t). */
const dotsOfLink = (l: LinkState): { dots: DotsOptions; playBy: PlayBy } => ({
  dots: l.dots ?? DOTS_OFF,
  playBy: l.playBy ?? 't',
});

/** The last link opened, as stored (an unedited link scene is not work to keep). */
const openedLink = (storage: SafeStorage): LinkState | null => {
  const r = readSave(storage.read(OPENED_KEY));
  return r.kind === 'ok' ? r.value : null;
};

/**
 * Change the earlier-work stack as other tabs may change it too (sharedUpdate.ts): `change`
 * maps the stack as stored now, never the one this tab read before, so their entries stay.
 */
const changeStack = (storage: SafeStorage, change: (kept: readonly LinkState[]) => readonly LinkState[]) =>
  updateShared(storage, PREVIOUS_KEY, (text) => {
    const kept = earlierFrom(text);
    const next = change(kept);
    if (next === kept) return text;
    return next.length > 0 ? earlierText(next) : null;
  });

/** Put `work` on the stack if it is work worth keeping (keepWork). True when it is. */
function keepOnStack(storage: SafeStorage, work: LinkState): boolean {
  const opened = openedLink(storage);
  const kept = earlierFrom(storage.read(PREVIOUS_KEY));
  if (keepWork(kept, opened, work) === kept) return false;
  changeStack(storage, (now) => keepWork(now, opened, work));
  return true;
}

/** Keep what `link` displaces from `work` (none: the unedited last link, the default). True when something is kept. */
function keepDisplaced(storage: SafeStorage, work: LinkState | null, link: LinkState): boolean {
  const before = earlierFrom(storage.read(PREVIOUS_KEY));
  const opened = openedLink(storage);
  const d = displace(before, opened, work, link);
  if (!d) return before.length > 0;
  if (d.kept !== before) changeStack(storage, (now) => keepWork(now, opened, work));
  storage.write(OPENED_KEY, linkFor(d.opened));
  return d.kept.length > 0;
}

/** How the app opens: the state to start with and one message for the user (or null). */
export interface Opening {
  readonly start: LinkState | null;
  readonly message: { readonly text: string; readonly kind: 'info' | 'error' } | null;
}

/**
 * Decide the starting state: the address's link if valid, else the autosave, else the default.
 * Work a link displaces is kept (see displace); an unreadable autosave is copied to a recovery key.
 */
export function openingState(hash: string, storage: SafeStorage): Opening {
  const savedText = storage.read(SAVE_KEY);
  const saved = readSave(savedText);
  const said: string[] = [];
  let error = false;
  if (saved.kind === 'unreadable' && savedText !== null) {
    error = true;
    const slot = recoverySlot(savedText, (k) => storage.read(k));
    const kept = slot !== null && (!slot.write || storage.write(slot.key, savedText));
    said.push(
      kept
        ? `Your saved work could not be read (${saved.reason}); it is kept under ${slot.key} in this browser’s storage.`
        : `Your saved work could not be read (${saved.reason}), and it could not be copied aside: it stays under ${SAVE_KEY} until the scene changes.`,
    );
  }
  const work = saved.kind === 'ok' ? saved.value : null;
  let start = work;
  if (linkHasState(hash)) {
    const link = parseLink(hash);
    if (link.ok) {
      keepDisplaced(storage, work, link.value);
      start = link.value;
    } else {
      error = true;
      said.push(`The link could not be read, so it was not applied: ${link.errors.join(' ')}`);
    }
  } else if (work) said.push('Restored your work from last time.');
  if (saved.kind === 'unreadable' && start === null) said.push('Starting from the default scene.');
  return { start, message: said.length > 0 ? { text: said.join(' '), kind: error ? 'error' : 'info' } : null };
}

/**
 * Where the autosave stands (docs/links.md): 'idle' nothing is waiting to be written, 'pending'
 * a write is due when the debounce runs, 'held' the work changed during a drag or Play and is
 * written when it ends. An observable signal for what waits on the autosave (tests, a save badge).
 */
export type SaveState = 'idle' | 'pending' | 'held';

/** Start the session services on a store; `storage` null: follow neither the address nor storage. */
export function createSession(
  store: Store,
  notice: Notice,
  ui: {
    onHistory(): void;
    onDisplaced(show: boolean): void;
    onStorageFailure(reason: string): void;
    /** The autosave's state changed (SaveState). */
    onSaveState?(state: SaveState): void;
  },
  storage: SafeStorage | null = null,
  /** Keys that are not app state but stay in the address's link (e.g. `renderer=2d`; not autosaved). */
  extra: Pick<LinkState, 'renderer'> = {},
  /**
   * The address the opening state was read from (boot.ts, before this session existed): if it
   * has changed since (Back, the address bar, an embedding page), the new one is read at once.
   */
  opened: string = window.location.hash,
): Session {
  let history: History = emptyHistory();
  let restoring = false;
  let dragStart: Scene | null = null;
  let timer = 0;
  let pendingSince = 0; // when the oldest change not yet written was made (Date.now, ms)
  let lastChangeAt = 0; // when the latest one was (Date.now, ms)
  // The exact hash the app last wrote or already handled; any other hash is a link (hashSync).
  let known = opened;
  // The autosave text this tab last wrote (or found): any other text there is another tab's save.
  let mine = storage?.read(SAVE_KEY) ?? null;
  // The work has changed since it was last written, or the autosave does not hold it, or the
  // address holds a link that is not what is on screen (one that was refused): the pagehide
  // flush writes only then. Rewriting an unchanged address cost ~25 ms (replaceState) of every
  // reload's way out, before the new page could start.
  const onScreen = linkFor({ ...linkState(store.state), ...extra });
  let dirty =
    storage !== null &&
    (storage.read(SAVE_KEY) !== workText(store.state) ||
      (linkHasState(window.location.hash) && window.location.hash !== `#${onScreen}`));

  let saveState: SaveState = 'idle';
  const report = () => {
    const busy = store.state.active !== null || store.state.playing;
    const now: SaveState = timer !== 0 ? 'pending' : dirty && busy ? 'held' : 'idle';
    if (now === saveState) return;
    saveState = now;
    ui.onSaveState?.(now);
  };

  const push = (before: Scene) => {
    history = record(history, before);
    ui.onHistory();
  };

  // Undo or redo during a drag or a burst of nudges ends it first, so the edit in progress is
  // recorded and is what Undo takes back (a nudge joined the history only 700 ms later, and
  // Undo before that took back the edit before it). A link ends it too (applyLink).
  const settle = () => {
    if (store.state.active !== null) store.dispatch({ type: 'activate', handle: null });
  };

  const openLink = (link: LinkState) => {
    const keeping = storage ? keepDisplaced(storage, linkState(store.state), link) : false;
    applyLink(store, link); // recorded in history like any edit: undo brings the old scene back
    ui.onDisplaced(keeping);
    notice.show(
      keeping
        ? 'Opened the scene from the link. Your earlier work is kept: “Restore my earlier work” brings it back.'
        : 'Opened the scene from the link. Undo brings back what you had.',
    );
  };

  // Write the scene to the address and the autosave.
  const write = () => {
    clearTimeout(timer);
    timer = 0;
    if (!storage) return;
    dirty = false;
    const shown = { ...linkState(store.state), ...extra };
    const link = linkSurelyTooLong(shown) ? null : linkFor(shown);
    // A scene too long for a link (a long spline) leaves the address bare rather than holding a
    // link no reader accepts: a reload then restores it from the autosave, which reads it whole.
    const address = link !== null && fitsInLink(link) ? `#${link}` : '';
    if (address !== window.location.hash) {
      try {
        const bare = window.location.pathname + window.location.search;
        window.history.replaceState(window.history.state, '', address || bare);
      } catch {
        // some file:// contexts refuse; the autosave still has the work
      }
    }
    known = window.location.hash; // as the browser spells it
    // Another tab's save, if it is there, is kept before this one writes over it: the storage
    // event kept this tab's work, and neither may become unreachable.
    const own = linkState(store.state);
    const other = otherTabsSave(mine, storage.read(SAVE_KEY), own);
    if (other?.theirs && keepOnStack(storage, other.theirs)) {
      ui.onDisplaced(true);
      notice.show(
        'This tab saved over work another tab had saved. That work is kept: “Restore my earlier work” brings it back.',
      );
    }
    // The autosave is the work only: a renderer choice stays with the link that made it.
    mine = workText(store.state);
    storage.write(SAVE_KEY, mine);
    report();
  };

  // Another tab wrote (docs/links.md, "Two tabs"): if it saved its work over this tab's, this
  // tab's work goes on the earlier-work stack and the tab says so; the screen stays as it is.
  const onStorage = (e: StorageEvent) => {
    if (!storage) return;
    if (e.key === PREVIOUS_KEY || e.key === null) ui.onDisplaced(earlierFrom(storage.read(PREVIOUS_KEY)).length > 0);
    if (e.key !== SAVE_KEY && e.key !== null) return;
    const own = linkState(store.state);
    if (!otherTabsSave(mine, storage.read(SAVE_KEY), own) || !keepOnStack(storage, own)) return;
    ui.onDisplaced(true);
    notice.show('Another tab saved its work over this tab’s. Yours is kept: “Restore my earlier work” brings it back.');
  };

  // Read the address before anything overwrites it: a link that arrived (even one whose
  // hashchange event has not run yet) is opened or refused now, never written over.
  const readAddress = () => {
    const hash = window.location.hash;
    const r = readHash(known, hash);
    known = hash;
    if (r.kind === 'open') openLink(r.link);
    else if (r.kind === 'refuse') {
      notice.show(`That link could not be read, so nothing changed: ${r.errors.join(' ')}`, 'error');
      write(); // the address shows what is on screen again, so opening the same link again says so again
    }
  };

  // The debounce's timer: SAVE_PAUSE_MS after the last change, or SAVE_MAX_WAIT_MS after the
  // oldest unwritten one, whichever comes first, it flushes.
  const saveWhenPaused = () => {
    const now = Date.now();
    const wait = Math.min(lastChangeAt + SAVE_PAUSE_MS, pendingSince + SAVE_MAX_WAIT_MS) - now;
    if (wait > 0) timer = window.setTimeout(saveWhenPaused, wait);
    else flush();
  };

  const flush = () => {
    // The debounce has run (or is overtaken): a later change must be able to schedule the next
    // one. A timer left set by a flush that had nothing to write froze the autosave and the
    // address for good (a click on a handle that moved nothing did it).
    clearTimeout(timer);
    timer = 0;
    if (storage && dirty) {
      readAddress();
      write();
    }
    report();
  };

  const unsubscribe = store.subscribe((s, prev) => {
    const saved =
      s.scene !== prev.scene ||
      s.step !== prev.step ||
      s.projector !== prev.projector ||
      s.exercise !== prev.exercise ||
      s.workspace !== prev.workspace ||
      s.casteljau !== prev.casteljau ||
      s.dots !== prev.dots ||
      s.playBy !== prev.playBy ||
      s.overlays !== prev.overlays ||
      s.lessonScenes !== prev.lessonScenes;
    // Not while a drag or Play runs (every frame would rewrite the address and the autosave, and
    // the browser re-reads the page's favicon on each address change): saved when it ends, and
    // on pagehide meanwhile.
    if (saved) dirty = true;
    const busy = s.active !== null || s.playing;
    const ended = !busy && (prev.active !== null || prev.playing);
    // Written once the changes pause: scrubbing the t slider is no drag, and a write every 250 ms
    // of it cost the scrub a replaceState, a favicon reload and a localStorage write each time
    // (docs/performance.md). A long run of changes is still written every SAVE_MAX_WAIT_MS.
    // The timer is armed once per pause, not re-armed per change (a scrub's change per frame was
    // a clearTimeout and a setTimeout each): when it fires early it waits out the rest (saveWhenPaused).
    if ((saved || ended) && !busy) {
      const now = Date.now();
      lastChangeAt = now;
      if (timer === 0) {
        pendingSince = now;
        timer = window.setTimeout(saveWhenPaused, SAVE_PAUSE_MS);
      }
    }
    if (saved || ended) report();
    if (restoring) return;
    // One undo step per drag: remember the scene when a drag starts, record it when it ends.
    if (s.active && !prev.active) {
      dragStart = prev.scene;
      return;
    }
    if (s.active) return;
    if (prev.active && !s.active) {
      if (dragStart && !sameWork(dragStart, s.scene)) push(dragStart);
      dragStart = null;
      return;
    }
    if (s.scene !== prev.scene && !sameWork(s.scene, prev.scene)) push(prev.scene);
  });

  const replace = (scene: Scene) => {
    restoring = true;
    store.dispatch({ type: 'setScene', scene });
    restoring = false;
    ui.onHistory();
  };

  ui.onSaveState?.(saveState);
  if (storage) {
    window.addEventListener('hashchange', readAddress);
    // a hashchange that came while the app was starting had no listener yet
    if (window.location.hash !== known) readAddress();
    window.addEventListener('pagehide', flush);
    window.addEventListener('storage', onStorage);
    storage.onFailure(ui.onStorageFailure);
    // Earlier work stays offered until the user chooses, across reloads too.
    ui.onDisplaced(earlierFrom(storage.read(PREVIOUS_KEY)).length > 0);
  }

  return {
    undo() {
      settle();
      const r = undo(history, store.state.scene);
      if (!r) return;
      history = r.history;
      replace(r.scene);
    },
    redo() {
      settle();
      const r = redo(history, store.state.scene);
      if (!r) return;
      history = r.history;
      replace(r.scene);
    },
    get canUndo() {
      return history.past.length > 0;
    },
    get canRedo() {
      return history.future.length > 0;
    },
    restorePrevious() {
      const kept = storage ? earlierFrom(storage.read(PREVIOUS_KEY)) : [];
      const r = restoreTop(kept, storage ? openedLink(storage) : null, linkState(store.state));
      ui.onDisplaced(r !== null && r.kept.length > 0);
      if (!r) {
        notice.show('The earlier work could not be read.', 'error');
        return;
      }
      // The scene it replaces, if it was kept (restoreTop puts it at the bottom).
      const first = r.kept[0];
      const pushed = first && !kept.includes(first) ? first : undefined;
      const restored = r.restored;
      if (storage)
        changeStack(storage, (now) => {
          const others = now.filter(
            (k) => !sameWork(k.scene, restored.scene) && !(pushed && sameWork(k.scene, pushed.scene)),
          );
          return pushed ? [pushed, ...others].slice(0, EARLIER_LIMIT) : others;
        });
      store.dispatch({ type: 'setScene', scene: r.restored.scene });
      const more = r.kept.length > 0 ? ` ${r.kept.length} more kept (Restore again to see them).` : '';
      notice.show(`Your earlier work is back. Undo returns to the link’s scene.${more}`);
    },
    dismissPrevious() {
      // Only what this tab offered goes: an entry another tab adds meanwhile is that tab's work.
      const offered = storage ? earlierFrom(storage.read(PREVIOUS_KEY)) : [];
      if (storage) changeStack(storage, (now) => now.filter((k) => !offered.some((o) => sameWork(o.scene, k.scene))));
      ui.onDisplaced(false);
    },
    flush,
    dispose() {
      flush();
      unsubscribe();
      window.removeEventListener('hashchange', readAddress);
      window.removeEventListener('pagehide', flush);
      window.removeEventListener('storage', onStorage);
    },
  };
}
