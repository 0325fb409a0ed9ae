/** SafeStorage: failures are reported once, with a reason, and never thrown. */
import { describe, expect, it } from 'vitest';
import { createSafeStorage } from '../../../../src/ui/session/storage';

/** An in-memory Storage whose methods a test can replace. */
function memory(): Storage {
  const m = new Map<string, string>();
  return {
    get length() {
      return m.size;
    },
    clear: () => m.clear(),
    key: (i) => [...m.keys()][i] ?? null,
    getItem: (k) => m.get(k) ?? null,
    setItem: (k, v) => void m.set(k, v),
    removeItem: (k) => void m.delete(k),
  };
}

describe('createSafeStorage', () => {
  it('reads and writes while storage works, and reports nothing', () => {
    const backing = memory();
    const s = createSafeStorage(() => backing);
    const told: string[] = [];
    s.onFailure((r) => told.push(r));
    expect(s.write('k', 'v')).toBe(true);
    expect(s.read('k')).toBe('v');
    expect(s.failure).toBeNull();
    expect(told).toEqual([]);
  });

  it('a full storage is said once, however often the autosave tries', () => {
    const backing = memory();
    backing.setItem = () => {
      throw new DOMException('full', 'QuotaExceededError');
    };
    const s = createSafeStorage(() => backing);
    const told: string[] = [];
    s.onFailure((r) => told.push(r));
    for (let i = 0; i < 20; i++) expect(s.write('k', String(i))).toBe(false);
    expect(told).toEqual(['its storage is full']);
  });

  it('absent, blocked, throwing on read, or not keeping writes: each is a failure, never a throw', () => {
    const cases: (() => Storage | null)[] = [
      () => null,
      () => {
        throw new DOMException('denied', 'SecurityError');
      },
      () => ({
        ...memory(),
        getItem: () => {
          throw new Error('broken');
        },
      }),
      () => ({ ...memory(), setItem: () => undefined }),
    ];
    for (const get of cases) {
      const s = createSafeStorage(get);
      expect(s.read('k')).toBeNull();
      expect(s.write('k', 'v')).toBe(false);
      expect(s.failure).toMatch(/storage/);
    }
  });

  it('a listener added after the failure is told at once', () => {
    const s = createSafeStorage(() => null);
    s.read('k');
    const told: string[] = [];
    s.onFailure((r) => told.push(r));
    expect(told).toEqual(['storage is turned off']);
  });

  it('writeOwn says why a value was not kept without raising the shared failure', () => {
    const backing = memory();
    backing.setItem = (k, v) => {
      if (k === 'big') throw new DOMException('full', 'QuotaExceededError');
      throw new Error(`unexpected write ${k}=${v}`);
    };
    const s = createSafeStorage(() => backing);
    const told: string[] = [];
    s.onFailure((r) => told.push(r));
    expect(s.writeOwn('big', 'x')).toBe('its storage is full');
    expect(s.failure).toBeNull();
    expect(told).toEqual([]);
    const kept = memory();
    const ok = createSafeStorage(() => kept);
    expect(ok.writeOwn('k', 'v')).toBeNull();
    expect(ok.read('k')).toBe('v');
  });
});
