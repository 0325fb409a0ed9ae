/** The session's way out: what the pagehide flush writes (the address and the autosave). */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { linkFor } from '../../src/model/io/link';
import { defaultScene } from '../../src/model/state/scene';
import { createStore, initialState, type Store } from '../../src/model/state/store';
import { createSession, PREVIOUS_KEY, type Session, STORAGE_KEY } from '../../src/ui/session/session';
import type { SafeStorage } from '../../src/ui/session/storage';

/** An in-memory SafeStorage that records its writes. */
function memoryStorage(initial: Record<string, string> = {}) {
  const data = new Map(Object.entries(initial));
  const writes: [string, string][] = [];
  const storage: SafeStorage = {
    read: (k) => data.get(k) ?? null,
    write: (k, v) => {
      writes.push([k, v]);
      data.set(k, v);
      return true;
    },
    remove: (k) => void data.delete(k),
    writeOwn: (k, v) => {
      data.set(k, v);
      return null;
    },
    failure: null,
    onFailure: () => {},
  };
  return { storage, writes, data };
}

const quiet = { show: () => {}, clear: () => {} };
const ui = { onHistory: () => {}, onDisplaced: () => {}, onStorageFailure: () => {} };
let session: Session | null = null;
const hashAtStart = window.location.hash;

afterEach(() => {
  session?.dispose();
  session = null;
  history.replaceState(history.state, '', hashAtStart || window.location.pathname + window.location.search);
});

const start = (store: Store, storage: SafeStorage, opened?: string) => {
  session = createSession(store, quiet, ui, storage, {}, opened);
  return session;
};
const savedLink = (store: Store) => {
  const s = store.state;
  return linkFor({ scene: s.scene, step: s.step, projector: s.projector, exercise: s.exercise });
};
const pagehide = () => window.dispatchEvent(new PageTransitionEvent('pagehide'));

describe('leaving the page (pagehide)', () => {
  it('writes nothing when the work is unchanged and already autosaved (a reload pays nothing on its way out)', () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    start(store, mem.storage);
    const before = window.location.hash;
    pagehide();
    expect(mem.writes).toEqual([]);
    expect(window.location.hash, 'the address is left alone').toBe(before);
  });

  it('keeps an edit made during a drag (not yet saved) and writes it to the autosave and the address', () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    start(store, mem.storage);
    store.dispatch({ type: 'activate', handle: 'k0' });
    store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.25, 0.5] });
    expect(mem.writes, 'not while the drag runs').toEqual([]);
    pagehide();
    expect(mem.writes).toEqual([[STORAGE_KEY, savedLink(store)]]);
    expect(mem.data.get(STORAGE_KEY)).toContain('p0=-1.25,0.5');
    expect(window.location.hash).toContain('p0=-1.25,0.5');
  });

  it('saves work the autosave does not hold yet (a link opened and left at once)', () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage();
    start(store, mem.storage);
    pagehide();
    expect(mem.writes).toEqual([[STORAGE_KEY, savedLink(store)]]);
  });
});

describe('the address while the app was starting', () => {
  it('a link that came before the session existed (Back, the address bar) is opened when it starts', () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    const opened = window.location.hash; // what boot.ts read
    history.replaceState(history.state, '', '#p0=-1,0.5&p1=1.5,0.2&dp0=1.5,3&dp1=1.5,3&step=5');
    start(store, mem.storage, opened);
    expect(store.state.step).toBe(5);
    expect(store.state.scene.spline.knots[0]?.p).toEqual([-1, 0.5]);
  });

  it('an address the app started on is not read again', () => {
    history.replaceState(history.state, '', '#step=5');
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    start(store, mem.storage, window.location.hash);
    expect(store.state.step, 'boot.ts opened it already (here: it did not)').toBe(0);
  });

  it('a refused link left in the address is replaced by the work on screen when the page goes', () => {
    history.replaceState(history.state, '', '#p0=abc&step=99');
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    start(store, mem.storage, window.location.hash);
    pagehide();
    expect(window.location.hash).toBe(`#${savedLink(store)}`);
  });
});

describe('the autosave after a click that moved nothing', () => {
  it('keeps following the work: a press and release on a handle, then step changes and a drag, are all saved', () => {
    vi.useFakeTimers();
    try {
      const store = createStore(initialState(defaultScene()));
      const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
      start(store, mem.storage);
      store.dispatch({ type: 'setStep', step: 4 });
      vi.advanceTimersByTime(300);
      expect(mem.data.get(STORAGE_KEY)).toBe(savedLink(store));
      // a click on p0 without moving: activate, then release
      store.dispatch({ type: 'activate', handle: 'k0' });
      store.dispatch({ type: 'activate', handle: null });
      vi.advanceTimersByTime(300);
      store.dispatch({ type: 'setStep', step: 6 });
      vi.advanceTimersByTime(300);
      expect(mem.data.get(STORAGE_KEY), 'the step after the click is saved').toBe(savedLink(store));
      store.dispatch({ type: 'activate', handle: 'k1' });
      store.dispatch({ type: 'setEntry', key: 'p1', value: [1.25, -0.5] });
      store.dispatch({ type: 'activate', handle: null });
      vi.advanceTimersByTime(300);
      expect(mem.data.get(STORAGE_KEY), 'the drag after it is saved').toBe(savedLink(store));
      expect(window.location.hash).toBe(`#${savedLink(store)}`);
    } finally {
      vi.useRealTimers();
    }
  });
});

describe('the autosave while t is scrubbed (no drag state)', () => {
  it('is written once the changes pause, not every 250 ms of them; a scrub that never pauses still every 2 s', () => {
    vi.useFakeTimers();
    try {
      const store = createStore(initialState(defaultScene()));
      const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
      start(store, mem.storage);
      /** Frames of a scrub, 50 ms apart; how many times the autosave was written meanwhile. */
      const scrub = (frames: number, from: number) => {
        let last = mem.data.get(STORAGE_KEY);
        let writes = 0;
        for (let i = 0; i < frames; i++) {
          store.dispatch({ type: 'setU', u: from + i / 1000 });
          vi.advanceTimersByTime(50);
          const now = mem.data.get(STORAGE_KEY);
          if (now !== last) writes++;
          last = now;
        }
        return writes;
      };
      expect(scrub(20, 0.1), 'nothing written during a 1 s scrub').toBe(0);
      vi.advanceTimersByTime(300);
      expect(mem.data.get(STORAGE_KEY), 'written once it paused').toBe(savedLink(store));
      const long = scrub(100, 0.5); // 5 s without a pause
      expect(long).toBeGreaterThanOrEqual(2);
      expect(long).toBeLessThanOrEqual(3);
    } finally {
      vi.useRealTimers();
    }
  });
});

describe('the autosave timer while t is scrubbed', () => {
  it('is armed once per pause and waits out the rest, not re-armed per frame; the last value lands', () => {
    vi.useFakeTimers();
    try {
      const store = createStore(initialState(defaultScene()));
      const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
      start(store, mem.storage);
      const timers = vi.spyOn(window, 'setTimeout');
      // one second of a scrub at 60 frames a second
      for (let i = 0; i < 60; i++) {
        store.dispatch({ type: 'setU', u: 0.2 + i / 100 });
        vi.advanceTimersByTime(16);
      }
      // one timer, and one more each time it fired before the changes paused (every ~250 ms)
      expect(timers.mock.calls.length).toBeLessThanOrEqual(6);
      expect(mem.data.get(STORAGE_KEY), 'nothing written mid-scrub').not.toBe(savedLink(store));
      vi.advanceTimersByTime(260);
      expect(mem.data.get(STORAGE_KEY), 'the last value, once it paused').toBe(savedLink(store));
      timers.mockRestore();
    } finally {
      vi.useRealTimers();
    }
  });
});

describe('two tabs (the storage event)', () => {
  const other = '#p0=0,0&p1=1,0&dp0=0,1&dp1=0,1&t=0.5&mode=hermite'.slice(1); // another tab's work
  /** Another tab of the same origin writes `value` under `key` (its storage event reaches this tab). */
  const otherTabWrites = (data: Map<string, string>, key: string, value: string) => {
    const oldValue = data.get(key) ?? null;
    data.set(key, value);
    window.dispatchEvent(new StorageEvent('storage', { key, oldValue, newValue: value }));
  };

  it('keeps this tab’s work when another tab saves over it, says so, and keeps theirs before saving over it', async () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    const said: string[] = [];
    const offered: boolean[] = [];
    session = createSession(
      store,
      { show: (t: string) => void said.push(t), clear: () => {} },
      { ...ui, onDisplaced: (show) => void offered.push(show) },
      mem.storage,
    );
    store.dispatch({ type: 'setEntry', key: 'dp1', value: [1, -2.5] }); // A's edit
    session.flush();
    const a1 = savedLink(store);
    expect(mem.data.get(STORAGE_KEY)).toBe(a1);
    otherTabWrites(mem.data, STORAGE_KEY, other); // B's save
    expect(mem.data.get(PREVIOUS_KEY), 'A’s work is on the stack').toBe(a1);
    expect(said.at(-1)).toContain('Another tab saved its work over this tab’s');
    expect(said.at(-1)).toContain('Restore my earlier work');
    expect(offered.at(-1)).toBe(true);
    expect(savedLink(store), 'the screen stays as it was').toBe(a1);
    store.dispatch({ type: 'setEntry', key: 'p0', value: [-1.5, 0] }); // A edits again
    session.flush();
    expect(mem.data.get(STORAGE_KEY)).toBe(savedLink(store));
    expect(mem.data.get(PREVIOUS_KEY)?.split('\n'), 'B’s work is kept too').toEqual([a1, other]);
    expect(said.at(-1)).toContain('saved over work another tab had saved');
    // the lock's second pass finds both already there
    await navigator.locks.request(PREVIOUS_KEY, () => {});
    expect(mem.data.get(PREVIOUS_KEY)?.split('\n')).toEqual([a1, other]);
  });

  it('says nothing and keeps nothing when this tab’s screen holds no work (the untouched default) or the same work', () => {
    const store = createStore(initialState(defaultScene()));
    const mem = memoryStorage({ [STORAGE_KEY]: savedLink(store) });
    const said: string[] = [];
    session = createSession(store, { show: (t: string) => void said.push(t), clear: () => {} }, ui, mem.storage);
    otherTabWrites(mem.data, STORAGE_KEY, other);
    expect(mem.data.has(PREVIOUS_KEY)).toBe(false);
    expect(said).toEqual([]);
  });
});
