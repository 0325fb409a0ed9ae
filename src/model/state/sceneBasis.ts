/**
 * The scene's basis (docs/bases.md): switching it and editing the segment's rows in it. The spline is
 * always stored as Hermite knots; a basis other than Hermite is a way of showing, drawing and
 * editing the lecture's one segment (two knots, open): its rows are M_b⁻¹ · M_h · G_h, and an
 * edited row comes back as G_h = M_h⁻¹ · M_b · G_b. Splines of many knots through other bases are
 * the spline rules' business (the B-spline rule), not this module's.
 *
 * Switching keeps the curve where it is (the rows are converted) or, on request, keeps the
 * numbers (the same four rows read in the new basis: the curve moves). Each function returns the
 * new scene, the same scene when nothing changes, or the sentences saying why not; the store
 * keeps the scene then and the UI shows the sentence. Nothing throws.
 *
 * Allocation convention: fresh values per call (user actions, not frames).
 */
import type { Geometry, GeometryKey } from '../../math/hermite';
import type { Vec2 } from '../../math/vec';
import { type BasisChoice, HERMITE_CHOICE, sameBasis } from '../bases/basisChoice';
import { hermiteOfRows, hermiteRows, type Rows, rowsInBasis, tidyRows } from '../bases/basisGeometry';
import { COORD_LIMIT } from '../core/limits';
import { rowsProblem } from '../io/basisLink';
import { type Scene, sceneSegment, sceneWithEntry, sceneWithGeometry } from './scene';

const HERMITE_KEYS: readonly GeometryKey[] = ['p0', 'p1', 'dp0', 'dp1'];

import type { Parsed } from '../core/parsed';

/** Switching keeps the curve (rows converted) or the numbers (rows reinterpreted). */
export type BasisKeep = 'curve' | 'numbers';

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });

/** Why the scene cannot be shown in a basis other than Hermite, or null when it can. */
export function oneSegmentProblem(scene: Scene): string | null {
  const s = scene.spline;
  if (s.knots.length === 2 && !s.closed) return null;
  return `Other bases show one segment, and this curve has ${s.closed ? 'a closed loop of ' : ''}${s.knots.length} knots; for splines through the B-spline or Catmull-Rom matrix choose that tangent rule in the Spline panel.`;
}

/** The segment's rows in basis b (Hermite: p0, p1, p′0, p′1), whatever the mode. */
export function rowsIn(g: Geometry, b: BasisChoice): Rows | null {
  if (b.id === 'hermite') return hermiteRows(g);
  const rows = rowsInBasis(g, b.matrix);
  return rows ? tidyRows(rows) : null;
}

/** The scene's segment under u in its own basis (whatever the mode: links and files). */
export const sceneBasisRows = (scene: Scene): Rows =>
  rowsIn(sceneSegment(scene), scene.basis) ?? hermiteRows(sceneSegment(scene));

const inLimits = (g: Geometry): boolean =>
  [g.p0, g.p1, g.dp0, g.dp1].every((p) => p.every((v) => Number.isFinite(v) && Math.abs(v) <= COORD_LIMIT));

const LIMIT_TEXT = 'The curve would leave the canvas’s limits (±1 000 000); the last good scene is kept.';

/** The scene in basis `next`, keeping the curve or the numbers. */
export function withBasis(scene: Scene, next: BasisChoice, keep: BasisKeep): Parsed<Scene> {
  if (sameBasis(scene.basis, next)) return { ok: true, value: scene };
  if (next.id === 'hermite' && keep === 'curve') return { ok: true, value: { ...scene, basis: HERMITE_CHOICE } };
  const problem = oneSegmentProblem(scene);
  if (problem !== null) return fail(problem);
  const g = sceneSegment(scene);
  if (keep === 'curve') {
    const rows = rowsIn(g, next);
    if (!rows) return fail('This basis cannot hold every cubic (its matrix is singular); the last good basis is kept.');
    const big = rowsProblem(rows);
    return big ? fail(big) : { ok: true, value: { ...scene, basis: next } };
  }
  const rows = sceneBasisRows(scene);
  const h = hermiteOfRows(rows, next.matrix);
  if (!inLimits(h)) return fail(LIMIT_TEXT);
  return { ok: true, value: { ...sceneWithGeometry(scene, h), basis: next } };
}

/** The scene with row `row` (0 … 3) of the segment's G in the active basis set to `value`. */
export function withBasisRow(scene: Scene, row: number, value: Vec2): Parsed<Scene> {
  if (!Number.isInteger(row) || row < 0 || row > 3) return fail(`There is no row ${row} of G (rows are 0 … 3).`);
  if (!value.every(Number.isFinite)) return fail('A row of G is two finite numbers.');
  if (scene.basis.id === 'hermite') {
    // The lecture's rows are the knots' entries: the spline's own edit (joins followed).
    const key = HERMITE_KEYS[row] ?? 'p0';
    if (!value.every((v) => Math.abs(v) <= COORD_LIMIT)) return fail(LIMIT_TEXT);
    return { ok: true, value: sceneWithEntry(scene, key, value) };
  }
  const problem = oneSegmentProblem(scene);
  if (problem !== null) return fail(problem);
  const rows = sceneBasisRows(scene);
  const old = rows[row];
  if (old && old[0] === value[0] && old[1] === value[1]) return { ok: true, value: scene };
  const next = rows.map((r, i): Vec2 => (i === row ? [value[0], value[1]] : r)) as unknown as Rows;
  const big = rowsProblem(next);
  if (big) return fail(big);
  const h = hermiteOfRows(next, scene.basis.matrix);
  if (!inLimits(h)) return fail(LIMIT_TEXT);
  // the segment stays shown in its basis: editing P1 of a Bézier curve does not make it Hermite
  return { ok: true, value: { ...sceneWithGeometry(scene, h), basis: scene.basis } };
}
