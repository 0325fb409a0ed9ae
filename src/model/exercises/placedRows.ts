/**
 * The rows of G the student placed themselves (dragged, nudged or typed: a `setBasisRow`) while an
 * exercise is open, so "Find the Bézier points" passes only on the student's own P0 … P3 and never
 * on rows a basis conversion produced (a Hermite step and back, a link, an import, undo of a
 * converted scene). Per row, every value placed since the exercise opened (bounded), so Undo and
 * Redo of the student's own edits keep them theirs. Pure; values in world units.
 */
import type { Vec2 } from '../../math/vec';

/** Per row of G (0 … 3), the values placed there, newest last. */
export type PlacedRows = readonly (readonly Vec2[])[];

/** Nothing placed (an exercise just opened, or none open). */
export const NO_PLACED: PlacedRows = [];

/** Values kept per row: a long drag places one per frame; Undo reaches back a few drags. */
const PER_ROW = 512;

/** `placed` with `value` placed in row `row`. */
export function withPlaced(placed: PlacedRows, row: number, value: Vec2): PlacedRows {
  const next = [...placed];
  while (next.length <= row) next.push([]);
  const had = next[row] ?? [];
  next[row] = [...(had.length >= PER_ROW ? had.slice(1) : had), [value[0], value[1]]];
  return next;
}

// Another row's edit goes through the Hermite geometry and back, so a row the student placed can
// come back an ulp or so away: "the same value" is within a billionth of its size.
/** Are two values of a row the same (within a billionth)? */
export const sameRow = (a: Vec2, b: Vec2): boolean =>
  Math.abs(a[0] - b[0]) <= 1e-9 * Math.max(1, Math.abs(b[0])) &&
  Math.abs(a[1] - b[1]) <= 1e-9 * Math.max(1, Math.abs(b[1]));

/** Was `value` placed in row `row` by the student? */
export const isPlaced = (placed: PlacedRows, row: number, value: Vec2): boolean =>
  (placed[row] ?? []).some((v) => sameRow(v, value));
