/**
 * Never lose work: undo/redo (one step per drag, per typed value, per preset…), autosave to
 * localStorage, the URL hash following the scene (debounced replaceState, no history spam), and
 * links clicked from slides (hashchange). Everything read back is validated by parseLink.
 */
import { emptyHistory, type History, record, redo, undo } from '../model/history';
import { type LinkState, linkFor, linkHasState, parseLink } from '../model/link';
import type { Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import type { Notice } from './notice';

/** localStorage keys. */
export const STORAGE_KEY = 'hermite-lab/v1/work';
export const PREVIOUS_KEY = 'hermite-lab/v1/previous';

/** The session services. */
export interface Session {
  undo(): void;
  redo(): void;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** Restore the work that a link displaced (kept one click away). */
  restorePrevious(): void;
  /** Write the hash and the autosave now (tests, and before unload). */
  flush(): void;
  dispose(): void;
}

const sameWork = (a: Scene, b: Scene) =>
  a.mode === b.mode &&
  a.geometry.p0[0] === b.geometry.p0[0] &&
  a.geometry.p0[1] === b.geometry.p0[1] &&
  a.geometry.p1[0] === b.geometry.p1[0] &&
  a.geometry.p1[1] === b.geometry.p1[1] &&
  a.geometry.dp0[0] === b.geometry.dp0[0] &&
  a.geometry.dp0[1] === b.geometry.dp0[1] &&
  a.geometry.dp1[0] === b.geometry.dp1[0] &&
  a.geometry.dp1[1] === b.geometry.dp1[1];

const linkState = (s: AppState): LinkState => ({
  scene: s.scene,
  step: s.step,
  projector: s.projector,
  exercise: s.exercise,
});

function readStorage(key: string): string | null {
  try {
    return window.localStorage.getItem(key);
  } catch {
    return null; // storage disabled (private mode, file:// in some browsers)
  }
}

function writeStorage(key: string, value: string): boolean {
  try {
    window.localStorage.setItem(key, value);
    return true;
  } catch {
    return false;
  }
}

/** Apply a parsed link to the store. */
export function applyLink(store: Store, l: LinkState): void {
  store.dispatch({ type: 'load', scene: l.scene, step: l.step, projector: l.projector, exercise: l.exercise });
}

/**
 * Decide the starting state: the address's link if valid, else the autosave, else the default.
 * Returns what to start with, and the saved work a link displaced (if any).
 */
export function startingState(hash: string): { start: LinkState | null; displaced: string | null; errors: string[] } {
  const savedText = readStorage(STORAGE_KEY);
  const saved = savedText ? parseLink(savedText) : null;
  if (linkHasState(hash)) {
    const link = parseLink(hash);
    if (link.ok) {
      const displaced = saved?.ok && !sameWork(saved.value.scene, link.value.scene) ? savedText : null;
      return { start: link.value, displaced, errors: [] };
    }
    return { start: saved?.ok ? saved.value : null, displaced: null, errors: link.errors };
  }
  return { start: saved?.ok ? saved.value : null, displaced: null, errors: [] };
}

/** Start the session services on a store. */
export function createSession(
  store: Store,
  notice: Notice,
  ui: { onHistory(): void; onDisplaced(show: boolean): void },
  persist = true,
): Session {
  let history: History = emptyHistory();
  let restoring = false;
  let dragStart: Scene | null = null;
  let timer = 0;

  const push = (before: Scene) => {
    history = record(history, before);
    ui.onHistory();
  };

  const flush = () => {
    clearTimeout(timer);
    timer = 0;
    if (!persist) return;
    const link = linkFor(linkState(store.state));
    if (`#${link}` !== window.location.hash) {
      try {
        window.history.replaceState(window.history.state, '', `#${link}`);
      } catch {
        // some file:// contexts refuse; the autosave still has the work
      }
    }
    writeStorage(STORAGE_KEY, link);
  };

  const unsubscribe = store.subscribe((s, prev) => {
    const saved =
      s.scene !== prev.scene || s.step !== prev.step || s.projector !== prev.projector || s.exercise !== prev.exercise;
    if (saved && timer === 0) timer = window.setTimeout(flush, 250);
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

  const onHashChange = () => {
    const hash = window.location.hash;
    if (!linkHasState(hash)) return;
    if (hash === `#${linkFor(linkState(store.state))}`) return;
    const link = parseLink(hash);
    if (!link.ok) {
      notice.show(`That link could not be read, so nothing changed: ${link.errors.join(' ')}`, 'error');
      return;
    }
    applyLink(store, link.value); // recorded in history like any edit: undo brings the old scene back
    notice.show('Opened the scene from the link. Undo brings back what you had.');
  };
  if (persist) {
    window.addEventListener('hashchange', onHashChange);
    window.addEventListener('pagehide', flush);
  }

  return {
    undo() {
      const r = undo(history, store.state.scene);
      if (!r) return;
      history = r.history;
      replace(r.scene);
    },
    redo() {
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
      const text = readStorage(PREVIOUS_KEY);
      const prev = text ? parseLink(text) : null;
      ui.onDisplaced(false);
      if (!prev?.ok) {
        notice.show('The earlier work could not be read.', 'error');
        return;
      }
      store.dispatch({ type: 'setScene', scene: prev.value.scene });
      notice.show('Your earlier work is back. Undo returns to the link’s scene.');
    },
    flush,
    dispose() {
      flush();
      unsubscribe();
      window.removeEventListener('hashchange', onHashChange);
      window.removeEventListener('pagehide', flush);
    },
  };
}

/** Keep displaced work one click away (called before the link's scene is autosaved over it). */
export function keepDisplaced(text: string): void {
  writeStorage(PREVIOUS_KEY, text);
}
