/**
 * Code that loads when it is first needed, the way KaTeX does (texPanel.ts): a panel's module is
 * its own chunk (an `import()` the bundler splits off), asked for the first time the panel is on
 * screen (docs/performance.md, "Loaded when opened"). The state a panel shows lives in the model,
 * so nothing is lost while its chunk is on its way: the panel is built when it lands and its
 * first update catches up with whatever the state is then.
 *
 * A module that has arrived once is kept for the page's life, so an app mounted later (tests
 * mount several) builds that panel at once, as if it had never been split.
 */
import { h } from './dom';

/** One module loaded on demand, at most once per page. */
export interface LazyModule<M> {
  /** The module once it has arrived, else null. */
  readonly value: M | null;
  /** Start loading it (once); resolves with the module. */
  load(): Promise<M>;
}

/** Wrap `importer` (an `() => import('…')`) so it runs at most once and remembers its module. */
export function lazyModule<M>(importer: () => Promise<M>): LazyModule<M> {
  let value: M | null = null;
  let pending: Promise<M> | null = null;
  return {
    get value() {
      return value;
    },
    load() {
      pending ??= importer().then(
        (m) => {
          value = m;
          return m;
        },
        (e: unknown) => {
          pending = null; // a later showing tries again (the network may be back)
          throw e;
        },
      );
      return pending;
    },
  };
}

/** A panel built from a lazy module. */
export interface LazyPanel<P> {
  /** The panel once built, else null. */
  readonly panel: P | null;
  /**
   * The panel is on screen: build it if its module is here, else start loading it and say
   * "Loading…" in `section` until it is. Returns the panel, or null while it loads.
   */
  want(): P | null;
}

/**
 * A panel in `section` built by `build` from `chunk`'s module (at once if the module is here
 * already, else on the first `want`); `invalidate` asks for a frame once it is built (its first
 * update draws it).
 */
export function lazyPanel<M, P>(
  chunk: LazyModule<M>,
  section: HTMLElement,
  build: (m: M) => P,
  invalidate: () => void,
): LazyPanel<P> {
  let panel: P | null = null;
  let note: HTMLElement | null = null;
  // While the code is on its way the panel's static controls do nothing, so they take no input
  // (a field typed into then would lose its text to the panel's own when it is built).
  const waiting: HTMLElement[] = [];
  // "Loading…" goes in the frame that first updates the panel (the caller updates what `want`
  // returns at once), so the static markup's placeholder numbers never show as if they were live.
  const shown = (p: P): P => {
    note?.remove();
    note = null;
    for (const el of waiting) el.inert = false;
    waiting.length = 0;
    return p;
  };
  const make = (m: M): P => {
    panel ??= build(m);
    return panel;
  };
  // under the panel's title, where its first content will be
  const say = (text: string) => {
    note ??= h('p', { class: 'hint panel__loading', role: 'status' });
    note.textContent = text;
    if (!note.isConnected) section.insertBefore(note, section.firstElementChild?.nextSibling ?? null);
  };
  // asked for once: a chunk that failed (offline after an update) is not fetched again every frame
  let asked = false;
  // here already (an app mounted after another loaded it): built now, as if it were not split
  if (chunk.value) make(chunk.value);
  return {
    get panel() {
      return panel;
    },
    want() {
      if (panel) return note ? shown(panel) : panel;
      if (chunk.value) return shown(make(chunk.value));
      if (!asked) {
        asked = true;
        for (const el of section.children)
          if (el instanceof HTMLElement && el !== section.firstElementChild && !el.inert) {
            el.inert = true;
            waiting.push(el);
          }
        say('Loading…');
        chunk.load().then(
          (m) => {
            // an app disposed (its page replaced) while the chunk was on its way builds nothing
            if (!section.isConnected) return;
            make(m);
            invalidate();
          },
          (e: unknown) => {
            say(
              `This panel could not be loaded (${e instanceof Error ? e.message : String(e)}). Reload the page to try again.`,
            );
          },
        );
      }
      return null;
    },
  };
}
