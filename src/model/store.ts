/**
 * The store: the only place state changes. UI and renderers read `state` and send intents;
 * listeners are told after every change (and only when something changed).
 */
import type { GeometryKey } from '../math/hermite';
import { type Mode, type Scene, withEntry } from './scene';

/** Something the user (or a test) wants to happen. */
export type Intent =
  | { readonly type: 'setEntry'; readonly key: GeometryKey; readonly value: readonly [number, number] }
  | { readonly type: 'setT'; readonly t: number }
  | { readonly type: 'setMode'; readonly mode: Mode }
  | { readonly type: 'setScene'; readonly scene: Scene };

/** A listener gets the new and the previous state. */
export type Listener = (state: Scene, previous: Scene) => void;

/** A minimal intent store. */
export interface Store {
  readonly state: Scene;
  dispatch(intent: Intent): void;
  subscribe(listener: Listener): () => void;
}

const finite = (v: readonly [number, number]): boolean => Number.isFinite(v[0]) && Number.isFinite(v[1]);
const clamp01 = (t: number): number => Math.min(1, Math.max(0, t));

/** Apply an intent; returns the same object when the intent changes nothing or is invalid. */
export function reduce(s: Scene, intent: Intent): Scene {
  switch (intent.type) {
    case 'setEntry': {
      const old = s.geometry[intent.key];
      if (!finite(intent.value) || (old[0] === intent.value[0] && old[1] === intent.value[1])) return s;
      return { ...s, geometry: withEntry(s.geometry, intent.key, intent.value) };
    }
    case 'setT': {
      if (!Number.isFinite(intent.t)) return s;
      const t = clamp01(intent.t);
      return t === s.t ? s : { ...s, t };
    }
    case 'setMode':
      return intent.mode === s.mode ? s : { ...s, mode: intent.mode };
    case 'setScene':
      return intent.scene;
  }
}

/** Create a store holding `initial`. */
export function createStore(initial: Scene): Store {
  let state = initial;
  const listeners = new Set<Listener>();
  return {
    get state() {
      return state;
    },
    dispatch(intent) {
      const previous = state;
      const next = reduce(state, intent);
      if (next === previous) return;
      state = next;
      for (const l of listeners) l(state, previous);
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
