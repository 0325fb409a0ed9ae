/**
 * localStorage that never throws and says, once, when it is not keeping the user's work: storage
 * absent or blocked, getItem throwing, QuotaExceededError, or a write that does not read back.
 */

/** Storage with failures reported instead of thrown. */
export interface SafeStorage {
  /** The stored value, or null (also when storage fails). */
  read(key: string): string | null;
  /** Store a value; false when it was not kept. */
  write(key: string, value: string): boolean;
  remove(key: string): void;
  /**
   * Store a value whose failure its own panel reports: null when kept, else the reason. It does
   * not set `failure`, so it never raises the "work is not being saved" warning about the scene.
   */
  writeOwn(key: string, value: string): string | null;
  /** Why storage is failing (for the user), or null while it works. */
  readonly failure: string | null;
  /** Be told once when storage first fails (at once if it already has). */
  onFailure(listener: (reason: string) => void): void;
}

const reasonFor = (e: unknown, doing: string): string => {
  const name = e instanceof Error || e instanceof DOMException ? e.name : '';
  if (name === 'QuotaExceededError') return 'its storage is full';
  if (name === 'SecurityError') return 'storage is blocked here';
  return `storage refused to ${doing}${name ? ` (${name})` : ''}`;
};

/** Wrap the storage that `get` returns (a function: merely touching `window.localStorage` can throw). */
export function createSafeStorage(get: () => Storage | null | undefined): SafeStorage {
  let failure: string | null = null;
  const listeners: ((reason: string) => void)[] = [];
  const fail = (reason: string) => {
    if (failure !== null) return; // say it once
    failure = reason;
    for (const l of listeners) l(reason);
  };
  const storage = (): Storage | null => {
    try {
      const s = get();
      if (s) return s;
      fail('storage is turned off');
    } catch (e) {
      fail(reasonFor(e, 'open'));
    }
    return null;
  };
  return {
    read(key) {
      try {
        return storage()?.getItem(key) ?? null;
      } catch (e) {
        fail(reasonFor(e, 'read'));
        return null;
      }
    },
    write(key, value) {
      const s = storage();
      if (!s) return false;
      try {
        s.setItem(key, value);
        // A write that silently does nothing (some privacy modes, shims) loses work just the same.
        if (s.getItem(key) === value) return true;
        fail('storage does not keep what is written');
      } catch (e) {
        fail(reasonFor(e, 'save'));
      }
      return false;
    },
    writeOwn(key, value) {
      try {
        const s = get();
        if (!s) return 'storage is turned off';
        s.setItem(key, value);
        return s.getItem(key) === value ? null : 'storage does not keep what is written';
      } catch (e) {
        return reasonFor(e, 'save');
      }
    },
    remove(key) {
      try {
        storage()?.removeItem(key);
      } catch (e) {
        fail(reasonFor(e, 'save'));
      }
    },
    get failure() {
      return failure;
    },
    onFailure(listener) {
      listeners.push(listener);
      if (failure !== null) listener(failure);
    },
  };
}
