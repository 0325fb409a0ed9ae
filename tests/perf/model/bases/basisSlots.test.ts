/** The forms panel reads its four forms once per set of rows (basisSlots.ts memoises on their identity). */
import { describe, expect, it } from 'vitest';
import { REGISTERED_CHOICES } from '../../../../src/model/bases/basisChoice';
import { formValues } from '../../../../src/model/bases/basisSlots';
import { defaultScene } from '../../../../src/model/state/scene';
import { withBasis } from '../../../../src/model/state/sceneBasis';

describe('formValues, memoised', () => {
  it('is the same object for the same scene rows', () => {
    const bspline = REGISTERED_CHOICES.find((b) => b.id === 'bspline');
    if (!bspline) throw new Error('no bspline basis');
    const r = withBasis(defaultScene(), bspline, 'curve');
    if (!r.ok) throw new Error(r.errors.join(' '));
    expect(formValues(r.value)).toBe(formValues(r.value));
  });
});
