import { describe, expect, it } from 'vitest';
import { arcLengthOf } from '../../../../src/math/arcLength';
import { cuspsOf } from '../../../../src/math/features';
import { type Geometry, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { checkExercise, exerciseById } from '../../../../src/model/exercises/exercises';
import { defaultScene, sceneWithGeometry } from '../../../../src/model/state/scene';

const cusp = exerciseById('cusp');

describe('Make a cusp', () => {
  it('passes exactly when the features list a cusp (one tolerance)', () => {
    if (!cusp) throw new Error('the cusp exercise exists');
    const cases: Geometry[] = [
      { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] }, // the Cusp preset
      { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6.3, -4.5] }, // a loop about to collapse
      { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [9, -4.5] }, // a real loop
      { p0: [-0.6, -0.6], p1: [0.6, -0.6], dp0: [6, 6], dp1: [6, -6] }, // the Loop preset
      // a straight slow-down to 1/34 of the mean speed: slow, but it does not turn back
      { p0: [-50 / 3, 0], p1: [1 + 50 / 3, 0], dp0: [101, 0], dp1: [101, 0] },
    ];
    const verdicts = cases.map((g) => checkExercise(cusp, sceneWithGeometry(defaultScene(), g)).pass);
    const listed = cases.map((g) => cuspsOf(arcLengthOf(g, HERMITE_MATRIX)).length > 0);
    expect(verdicts).toEqual(listed);
    expect(verdicts).toEqual([true, true, false, false, false]);
  });
});

describe('Make exactly one inflection', () => {
  it('fails on its start (a C) and passes on an S', () => {
    const e = exerciseById('one-inflection');
    if (!e) throw new Error('the exercise exists');
    const at = (g: Geometry) => checkExercise(e, sceneWithGeometry(defaultScene(), g)).pass;
    expect(at(e.start)).toBe(false);
    expect(at({ p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, 3] })).toBe(true);
    expect(at({ p0: [0, 0], p1: [1, 0], dp0: [1, 6], dp1: [1, 6] })).toBe(true);
  });
});
