/**
 * Change tracking by data: a memo keeps the inputs a panel last acted on and answers whether any
 * of the new ones differs, by identity (`Object.is`: state is immutable, so a new object is a
 * change and the same object is none). Panels ask it every animation frame while a handle is
 * dragged, so nothing here allocates after `createMemo`: the inputs are fixed parameters (no rest
 * array) stored in one fixed-size array.
 */

/** The most inputs one memo compares (a panel needing more splits its question into two memos). */
export const MEMO_INPUTS = 6;

/** A memo's inputs: a tuple of at most MEMO_INPUTS values. */
export type MemoInputs = [unknown?, unknown?, unknown?, unknown?, unknown?, unknown?];

/** The last inputs remembered, and questions about new ones. */
export interface Memo<T extends MemoInputs> {
  /** Whether any input differs from those remembered (always, before the first); remembers these. */
  changed(...inputs: T): boolean;
  /** The same question, remembering nothing (for a caller that may not act on the answer yet). */
  differs(...inputs: T): boolean;
  /** Remember these inputs without asking. */
  remember(...inputs: T): void;
  /** Input `i` as last remembered (undefined before the first, or after `forget`). */
  last<I extends number>(i: I): T[I] | undefined;
  /** Forget the inputs: the next question answers true. */
  forget(): void;
}

/** A memo of the inputs typed by `T` (e.g. `createMemo<[Spline, View]>()`), remembering none yet. */
export function createMemo<T extends MemoInputs>(): Memo<T> {
  const kept: unknown[] = new Array(MEMO_INPUTS).fill(undefined);
  let primed = false;
  // Positional parameters, so a call allocates nothing; unused ones are undefined on both sides.
  const differs = (a?: unknown, b?: unknown, c?: unknown, d?: unknown, e?: unknown, f?: unknown): boolean =>
    !primed ||
    !Object.is(a, kept[0]) ||
    !Object.is(b, kept[1]) ||
    !Object.is(c, kept[2]) ||
    !Object.is(d, kept[3]) ||
    !Object.is(e, kept[4]) ||
    !Object.is(f, kept[5]);
  const remember = (a?: unknown, b?: unknown, c?: unknown, d?: unknown, e?: unknown, f?: unknown): void => {
    kept[0] = a;
    kept[1] = b;
    kept[2] = c;
    kept[3] = d;
    kept[4] = e;
    kept[5] = f;
    primed = true;
  };
  return {
    differs,
    remember,
    changed(a?: unknown, b?: unknown, c?: unknown, d?: unknown, e?: unknown, f?: unknown): boolean {
      if (!differs(a, b, c, d, e, f)) return false;
      remember(a, b, c, d, e, f);
      return true;
    },
    // `remember` stored input i of a T there, so its type is T[I]
    last: <I extends number>(i: I) => (primed ? kept[i] : undefined) as T[I] | undefined,
    forget() {
      primed = false;
      // drop the references too: a forgotten scene should not be kept alive by the memo
      kept.fill(undefined);
    },
  };
}
