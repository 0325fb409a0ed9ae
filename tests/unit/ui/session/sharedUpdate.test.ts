/** The earlier-work stack's read-modify-write: another tab's change made meanwhile is merged, never dropped. */
import { describe, expect, it } from 'vitest';
import { type Locks, updateShared } from '../../../../src/ui/session/sharedUpdate';
import type { SafeStorage } from '../../../../src/ui/session/storage';

/** In-memory storage; `onRead` runs after each read (another tab writing at that moment). */
function memory(onRead: (data: Map<string, string>, reads: number) => void = () => {}) {
  const data = new Map<string, string>();
  let reads = 0;
  const storage: SafeStorage = {
    read: (k) => {
      const v = data.get(k) ?? null;
      onRead(data, ++reads);
      return v;
    },
    write: (k, v) => {
      data.set(k, v);
      return true;
    },
    writeOwn: (k, v) => {
      data.set(k, v);
      return null;
    },
    remove: (k) => void data.delete(k),
    failure: null,
    onFailure: () => {},
  };
  return { storage, data };
}

/** Add `entry` as a line, once (a merge: applying it to its own result changes nothing). */
const add =
  (entry: string) =>
  (text: string | null): string => {
    const lines = text ? text.split('\n') : [];
    return lines.includes(entry) ? lines.join('\n') : [...lines, entry].join('\n');
  };

describe('updateShared', () => {
  it('without locks: a write by another tab between the read and the write is read again, not overwritten', () => {
    const m = memory((data, reads) => {
      if (reads === 1) data.set('stack', 'theirs'); // the other tab wrote just after this tab read
    });
    updateShared(m.storage, 'stack', add('mine'), null);
    expect(m.data.get('stack')).toBe('theirs\nmine');
  });

  it('with locks: the change is made at once, and again holding the lock, so a racing write is merged', async () => {
    const m = memory();
    let held: (() => void) | null = null;
    const names: string[] = [];
    const locks: Locks = {
      request: (name, callback) => {
        names.push(name);
        held = callback;
        return Promise.resolve();
      },
    };
    updateShared(m.storage, 'stack', add('mine'), locks);
    expect(m.data.get('stack'), 'at once').toBe('mine');
    // another tab read the stack before this write and now writes its own version over it
    m.data.set('stack', 'theirs');
    expect(held).not.toBeNull();
    (held as (() => void) | null)?.();
    expect(m.data.get('stack')).toBe('theirs\nmine');
    expect(names).toEqual(['stack']);
  });

  it('a refused lock keeps the change made at once', async () => {
    const m = memory();
    const locks: Locks = { request: () => Promise.reject(new DOMException('no', 'SecurityError')) };
    updateShared(m.storage, 'stack', add('mine'), locks);
    await Promise.resolve();
    expect(m.data.get('stack')).toBe('mine');
  });
});
