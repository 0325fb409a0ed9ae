/**
 * The bases lesson's exercises (docs/lessons.md), each checking itself from the curve: "find the
 * Bézier points of this Hermite curve" (each control point against P = M_B⁻¹ · M_H · G_H, with
 * the first one that is off named) and "type the matrix that draws this curve" (the rows G stay
 * as given; the curve your M draws against the dashed target, sampled densely). Pure. Listed after
 * the splines lesson's in exercises.ts (the same shape, without the import cycle).
 */
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../math/hermite';
import type { Vec2 } from '../../math/vec';
import { registeredChoice } from '../bases/basisChoice';
import { geometryOfRows, hermiteOfRows, type Rows, rowsInBasis } from '../bases/basisGeometry';
import { formatNumber } from '../core/format';
import type { Scene } from '../state/scene';
import { drawMatrix, otherBasis, sceneRows, sceneRowsGeometry } from '../state/scene';
import { isPlaced, type PlacedRows } from './placedRows';

/** What exercises.ts needs of one. */
interface BasesExercise {
  readonly id: 'bezier-points' | 'type-matrix';
  readonly title: string;
  readonly instructions: string;
  readonly start: Geometry;
  readonly target: Geometry;
  readonly step: number;
  /** The basis the exercise starts in (the start geometry is shown in it, the same curve). */
  readonly basis: 'bezier' | 'custom';
  check(scene: Scene, placed: PlacedRows): { pass: boolean; message: string };
}

/**
 * Why a switch to basis `id` (keeping `keep`: the curve or the numbers) is refused while exercise
 * `exercise` is open, or null. "Find the Bézier points" stays in the Bézier basis, so the rows
 * that pass are the student's own P0 … P3: typing the Hermite numbers and converting them to
 * Bézier (keeping the curve) passed with none of them. Only a switch to Bézier that keeps the
 * numbers as they are is let through (it converts nothing).
 */
export function basisSwitchRefusal(exercise: string | null, id: string, keep: 'curve' | 'numbers'): string | null {
  return exercise === 'bezier-points' && (id !== 'bezier' || keep === 'curve')
    ? 'The exercise “Find the Bézier points” stays in the Bézier basis: the points that pass must be your own P0 … P3, not converted from the Hermite numbers. Close the exercise to switch.'
    : null;
}

/** Pass tolerance, world units (as the lecture's "match" exercise). */
export const BASES_TOLERANCE = 0.05;

const BEZIER = registeredChoice('bezier');

/** The Hermite curve whose Bézier points the student finds (shown dashed). */
const HERMITE_TARGET: Geometry = { p0: [-1.6, -0.6], p1: [1.4, 0.4], dp0: [0.6, 3.6], dp1: [3, -1.8] };
/** Where the control points start: a flat curve, nowhere near. */
const FLAT: Geometry = { p0: [-1.2, 0.6], p1: [1.2, 0.6], dp0: [1.2, 0], dp1: [1.2, 0] };

/** The given rows of "type the matrix": G0 … G3, and the curve the Bézier matrix draws with them. */
const GIVEN: Rows = [
  [-1.5, -0.6],
  [-0.6, 1.1],
  [0.6, -1.1],
  [1.5, 0.6],
];
const GIVEN_TARGET: Geometry = hermiteOfRows(GIVEN, BEZIER.matrix);

const dist = (a: Vec2, b: Vec2): number => Math.hypot(a[0] - b[0], a[1] - b[1]);
const pt = (p: Vec2): string => `(${formatNumber(p[0])}, ${formatNumber(p[1])})`;

/** The largest distance between the drawn curve and a Hermite target over 201 samples of t. */
function drawnDistance(scene: Scene, target: Geometry): number {
  const g = sceneRowsGeometry(scene);
  const m = drawMatrix(scene);
  let d = 0;
  for (let k = 0; k <= 200; k++) {
    const t = k / 200;
    d = Math.max(d, dist(curvePoint(g, t, m), curvePoint(target, t, HERMITE_MATRIX)));
  }
  return d;
}

/** The bases lesson's exercises. */
export const BASES_EXERCISES: readonly BasesExercise[] = [
  {
    id: 'bezier-points',
    title: 'Find the Bézier points of this Hermite curve',
    instructions: `The dashed curve is the Hermite curve p0 = ${pt(HERMITE_TARGET.p0)}, p1 = ${pt(HERMITE_TARGET.p1)}, p′0 = ${pt(HERMITE_TARGET.dp0)}, p′1 = ${pt(HERMITE_TARGET.dp1)}. Drag (or type) the Bézier points P0 … P3 so your curve is the same curve (each point within ${BASES_TOLERANCE}).`,
    start: FLAT,
    target: HERMITE_TARGET,
    step: 17,
    basis: 'bezier',
    check(scene, placed) {
      if (scene.basis.id !== 'bezier' || !otherBasis(scene))
        return { pass: false, message: 'Show the curve in the Bézier basis: the exercise is about P0 … P3.' };
      const want = rowsInBasis(HERMITE_TARGET, BEZIER.matrix);
      const have = sceneRows(scene);
      if (!want) return { pass: false, message: 'The Bézier matrix is singular: cannot happen.' };
      for (let i = 0; i < 4; i++) {
        const w = want[i] as Vec2;
        const h = have[i] as Vec2;
        if (dist(w, h) > BASES_TOLERANCE)
          return {
            pass: false,
            message: `Not yet: P${i} is ${pt(h)}, ${formatNumber(dist(w, h))} away from where it must be. Hint: ${
              i === 0 ? 'P0 = p0' : i === 1 ? 'P1 = p0 + p′0/3' : i === 2 ? 'P2 = p1 − p′1/3' : 'P3 = p1'
            }.`,
          };
      }
      // Right, but are they the student's? Rows a conversion produced (the Hermite numbers typed
      // in a Hermite step, then this step again) were placed by no one.
      const unplaced = have.findIndex((h, i) => !isPlaced(placed, i, h));
      if (unplaced >= 0)
        return {
          pass: false,
          message: `P${unplaced} is right, but it was converted from another basis, not placed by you: drag or type each of P0 … P3 in the Bézier basis.`,
        };
      return { pass: true, message: 'Found: P0 = p0, P1 = p0 + p′0/3, P2 = p1 − p′1/3, P3 = p1 — the same curve.' };
    },
  },
  {
    id: 'type-matrix',
    title: 'Type the matrix that draws this curve',
    instructions: `The rows G0 … G3 are given and stay put (choose “Keep: the numbers”). Type a 4×4 matrix M so that [t³ t² t 1] · M · G draws the dashed curve (within ${BASES_TOLERANCE}). Hint: the dashed curve starts at G0 and ends at G3.`,
    start: geometryOfRows(GIVEN),
    target: GIVEN_TARGET,
    // custom-matrix; a step inserted before it moves this number (a unit test checks the id)
    step: 21,
    basis: 'custom',
    check(scene) {
      if (!otherBasis(scene))
        return { pass: false, message: 'Type your matrix in the grid: the rows G0 … G3 stay as given.' };
      const rows = sceneRows(scene);
      const moved = rows.findIndex((r, i) => dist(r, GIVEN[i] as Vec2) > 1e-6);
      if (moved >= 0)
        return {
          pass: false,
          message: `G${moved} moved to ${pt(rows[moved] as Vec2)}: the rows must stay as given — choose “Keep: the numbers” and type M again.`,
        };
      const d = drawnDistance(scene, GIVEN_TARGET);
      return d <= BASES_TOLERANCE
        ? { pass: true, message: `Drawn: your M puts the curve within ${formatNumber(d, 3)} of the dashed one.` }
        : { pass: false, message: `Not yet: your curve is up to ${formatNumber(d)} away from the dashed one.` };
    },
  },
];
