/**
 * The comb's hot set, the one rule both renderers keep their comb layers by (render/gl/
 * combRenderer.ts, render/canvas2d/comb.ts; docs/performance.md, "The comb during a drag"): the
 * few segments a drag is changing are kept out of the `rest` layer and drawn over a copy of it,
 * so a drag frame draws only them. A frame whose changed segments are all hot already is
 * `steady` (the drag's next frame: `rest` is right as it is); any other change makes the changed
 * segments the hot set — none when more than COMB_HOT_MAX changed (a natural spline's knot moves
 * every segment; the layer is then redrawn round them as one).
 *
 * Allocation convention: the per-segment arrays grow with the most segments seen (`ensure`),
 * never per frame; `scan` and `promote` allocate nothing.
 */

/** The most segments a change may move for them to be kept apart as the hot set (a knot under a local rule moves 1 to 4). */
export const COMB_HOT_MAX = 16;

/** A comb's hot set and the segments changed since its layers were last brought up to date. */
export interface CombHotSet {
  /** Per segment, 1: changed since the layers were brought up to date (combBoxes.ts sets it). Replaced by `ensure`. */
  readonly dirty: Uint8Array;
  /** Per segment, 1: hot (in the `all` layer, not in `rest`). Replaced by `ensure`. */
  readonly hot: Uint8Array;
  /** How many segments are hot. */
  readonly count: number;
  /** Room for `n` segments; true when the arrays were made anew (nothing dirty, none hot). */
  ensure(n: number): boolean;
  /** None hot (the layers are drawn whole). */
  clear(): void;
  /** Count the first `n` segments' changes; returns how many, and sets `steady` (all of them hot already, some hot). */
  scan(n: number): number;
  /** The last scan's: every changed segment was hot already (and the set was not empty). */
  readonly steady: boolean;
  /** Does hot segment `i` leave the hot set at the next `promote` (hot, not changed)? Its old place goes back into `rest`. */
  leaving(i: number): boolean;
  /** The `changed` segments (scan's count) become the hot set, or none when more than COMB_HOT_MAX. */
  promote(n: number, changed: number): void;
  /** The first `n` segments are up to date again. */
  settle(n: number): void;
}

/** An empty hot set. */
export function createCombHotSet(): CombHotSet {
  let dirty = new Uint8Array(0);
  let hot = new Uint8Array(0);
  let count = 0;
  let steady = false;
  return {
    get dirty() {
      return dirty;
    },
    get hot() {
      return hot;
    },
    get count() {
      return count;
    },
    get steady() {
      return steady;
    },
    ensure(n) {
      if (dirty.length >= n) return false;
      dirty = new Uint8Array(n);
      hot = new Uint8Array(n);
      count = 0;
      return true;
    },
    clear() {
      hot.fill(0);
      count = 0;
    },
    scan(n) {
      let changed = 0;
      steady = count > 0;
      for (let i = 0; i < n; i++) {
        if (dirty[i] !== 1) continue;
        changed++;
        if (hot[i] !== 1) steady = false;
      }
      return changed;
    },
    leaving: (i) => hot[i] === 1 && dirty[i] !== 1,
    promote(n, changed) {
      const keep = changed <= COMB_HOT_MAX;
      count = keep ? changed : 0;
      for (let i = 0; i < n; i++) hot[i] = keep ? (dirty[i] ?? 0) : 0;
    },
    settle(n) {
      dirty.fill(0, 0, n);
    },
  };
}
