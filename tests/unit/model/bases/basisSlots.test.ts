/** Basis slots (basisSlots.ts): the live numbers of the basis panels, the same curve in every form. */
import { describe, it } from 'vitest';
import { bezierControlPoints, curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { FORM_IDS } from '../../../../src/model/bases/basisForms';
import { activeBasisValues, formValues, rowSlot } from '../../../../src/model/bases/basisSlots';
import { defaultScene, sceneRows, sceneSegment, sceneT } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';
import { ALL, choice, inBasis } from './basisFixtures';

const bezier = choice('bezier');

describe('basis slots (the live numbers, memoised)', () => {
  it('reads the segment’s rows in the active basis, and the same curve', () => {
    const scene = inBasis(bezier);
    const state = initialState(scene);
    const read = (i: number, axis: 0 | 1) => {
      const v = rowSlot(i, axis);
      return v.kind === 'live' ? v.read(state) : Number.NaN;
    };
    const expected = bezierControlPoints(sceneSegment(scene));
    for (let i = 0; i < 4; i++) expectClosePoint([read(i, 0), read(i, 1)], expected[i] ?? [0, 0], 1e-12);
    // Σ bᵢ(t) Pᵢ is the point of the Hermite curve at t
    const b = activeBasisValues(scene);
    const rows = sceneRows(scene);
    const p: [number, number] = [0, 0];
    rows.forEach((r, i) => {
      p[0] += (b[i] ?? 0) * r[0];
      p[1] += (b[i] ?? 0) * r[1];
    });
    expectClosePoint(p, curvePoint(sceneSegment(scene), sceneT(scene), HERMITE_MATRIX), 1e-12);
  });

  it('gives the four forms of one curve, whatever the active basis', () => {
    const reference = formValues(defaultScene());
    for (const b of ALL) {
      const forms = formValues(inBasis(b));
      forms.forEach((rows, f) => {
        rows.forEach((r, i) => {
          expectClosePoint(r, reference[f]?.[i] ?? [0, 0], 1e-9);
        });
      });
    }
    const g = sceneSegment(defaultScene());
    const bez = reference[FORM_IDS.indexOf('bezier')];
    bezierControlPoints(g).forEach((p, i) => {
      expectClosePoint(bez?.[i] ?? [0, 0], p, 1e-12);
    });
  });
});
