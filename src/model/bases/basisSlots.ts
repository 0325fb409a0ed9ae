/**
 * The live numbers of the basis panels (docs/bases.md) as TeX/speech slot values: the segment's
 * rows of G in the active basis, the active basis functions at t, and the four forms' rows. Each
 * reader is memoised on the scene (or its rows) and the basis, so the slots of one frame share one
 * computation and a frame that changes neither computes nothing.
 *
 * Allocation convention: fresh values only when the scene or the basis changed; the readers
 * return numbers.
 */
import { basisAt } from '../../math/hermite';
import { ratMatToNumbers } from '../../math/rational';
import { vec4 } from '../../math/vec';
import type { SlotValue } from '../lessons/lectureTex';
import { type Scene, sceneRows, sceneT } from '../state/scene';
import type { BasisChoice } from './basisChoice';
import { curveForms, FORM_IDS, type FormId } from './basisForms';
import { type Rows, rowsTimes } from './basisGeometry';

/** Row i of G in the active basis, one coordinate (world units). */
export const rowSlot = (i: number, axis: 0 | 1): SlotValue => ({
  kind: 'live',
  name: `row${i}.${axis}`,
  read: (state) => sceneRows(state.scene)[i]?.[axis] ?? 0,
});

let valuesFor: { scene: Scene; values: ReturnType<typeof vec4> } | null = null;

/** The active basis's four functions at the scene's local t (the matrix the scene's rows go with). */
export function activeBasisValues(scene: Scene): readonly number[] {
  if (valuesFor?.scene === scene) return valuesFor.values;
  const values = basisAt(sceneT(scene), scene.basis.matrix, vec4());
  valuesFor = { scene, values };
  return values;
}

/** bⱼ(t) of the active basis. */
export const basisValueSlot = (j: number): SlotValue => ({
  kind: 'live',
  name: `b${j}`,
  read: (state) => activeBasisValues(state.scene)[j] ?? 0,
});

// The conversions are exact (bigint) work: once per basis, then doubles per frame.
let conversionsFor: { basis: BasisChoice; matrices: ReturnType<typeof ratMatToNumbers>[] } | null = null;
let formsFor: { rows: Rows; basis: BasisChoice; values: Rows[] } | null = null;

/** The segment's rows in each of the four forms (FORM_IDS order), from its rows in the active basis. */
export function formValues(scene: Scene): readonly Rows[] {
  const rows = sceneRows(scene);
  const basis = scene.basis;
  if (formsFor && formsFor.rows === rows && formsFor.basis === basis) return formsFor.values;
  if (conversionsFor?.basis !== basis)
    conversionsFor = { basis, matrices: curveForms(rows, basis).map((f) => ratMatToNumbers(f.conversion)) };
  const values = conversionsFor.matrices.map((c) => rowsTimes(c, rows));
  formsFor = { rows, basis, values };
  return values;
}

/** Row i of the segment in form `form`, one coordinate. */
export const formSlot = (form: FormId, i: number, axis: 0 | 1): SlotValue => ({
  kind: 'live',
  name: `${form}${i}.${axis}`,
  read: (state) => formValues(state.scene)[FORM_IDS.indexOf(form)]?.[i]?.[axis] ?? 0,
});
