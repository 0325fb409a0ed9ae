/** Undo/redo of scenes: a pure, bounded stack. One entry per completed edit (a drag, a typed value). */
import type { Scene } from './scene';

/** Past and future scenes (most recent last in `past`, next first in `future`). */
export interface History {
  readonly past: readonly Scene[];
  readonly future: readonly Scene[];
}

/** Entries kept. */
export const HISTORY_LIMIT = 200;

/** An empty history. */
export const emptyHistory = (): History => ({ past: [], future: [] });

/** Record that the scene was `before` until an edit made it something else. */
export function record(h: History, before: Scene): History {
  const past = [...h.past, before];
  return { past: past.length > HISTORY_LIMIT ? past.slice(past.length - HISTORY_LIMIT) : past, future: [] };
}

/** Step back from `current`; null when there is nothing to undo. */
export function undo(h: History, current: Scene): { history: History; scene: Scene } | null {
  const prev = h.past[h.past.length - 1];
  if (!prev) return null;
  return { history: { past: h.past.slice(0, -1), future: [current, ...h.future] }, scene: prev };
}

/** Step forward from `current`; null when there is nothing to redo. */
export function redo(h: History, current: Scene): { history: History; scene: Scene } | null {
  const next = h.future[0];
  if (!next) return null;
  return { history: { past: [...h.past, current], future: h.future.slice(1) }, scene: next };
}
