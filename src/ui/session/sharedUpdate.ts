/**
 * Read-modify-write of a stored value that other tabs of the same origin change too (the stack of
 * earlier work): localStorage has no transactions, and a `storage` event arrives only after the
 * other tab's write, so two tabs that each read, change and write drop each other's change.
 */
import type { SafeStorage } from './storage';

/** The one method of `navigator.locks` used here (absent in older browsers and insecure contexts). */
export interface Locks {
  request(name: string, callback: () => void): Promise<unknown>;
}

/** Tries before giving up when another writer keeps changing the value between read and write. */
const MAX_TRIES = 5;

/** The browser's lock manager, or null. */
export const browserLocks = (): Locks | null => {
  try {
    return typeof navigator !== 'undefined' && navigator.locks ? navigator.locks : null;
  } catch {
    return null;
  }
};

/** Compare-and-retry: write `change(value)` only if the value is still the one it was computed from. */
function compareAndWrite(storage: SafeStorage, key: string, change: (text: string | null) => string | null): void {
  for (let i = 0; i < MAX_TRIES; i++) {
    const before = storage.read(key);
    const next = change(before);
    if (next === before) return;
    // another writer came between the read and the write: start again from its value
    if (storage.read(key) !== before) continue;
    if (next === null) storage.remove(key);
    else storage.write(key, next);
    return;
  }
}

/**
 * Change the value under `key`. `change` maps the stored text to the new one (null: remove it)
 * and must give the same result when applied to its own result (merge, never replace), because
 * it runs twice where the Web Locks API exists: at once, so this tab reads its own change
 * straight away (the Restore button, a reload), and again holding the lock named `key`, so a
 * change another tab wrote in between is merged with this one instead of being dropped.
 */
export function updateShared(
  storage: SafeStorage,
  key: string,
  change: (text: string | null) => string | null,
  locks: Locks | null = browserLocks(),
): void {
  compareAndWrite(storage, key, change);
  if (!locks) return;
  // A refused lock (an opaque origin) leaves the change made at once: no worse than no locks.
  locks.request(key, () => compareAndWrite(storage, key, change)).catch(() => {});
}
