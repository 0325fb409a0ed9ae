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

describe('Close the loop into a cusp', () => {
  const e = exerciseById('close-loop');
  const at = (dp1: readonly [number, number], g: Geometry | undefined = e?.start) => {
    if (!e || !g) throw new Error('the exercise exists');
    return checkExercise(e, sceneWithGeometry(defaultScene(), { ...g, dp1 }));
  };

  it('starts from a real loop and fails there, saying it is still a loop', () => {
    if (!e) throw new Error('the exercise exists');
    const v = checkExercise(e, sceneWithGeometry(defaultScene(), e.start));
    expect(v.pass).toBe(false);
    expect(v.message).toMatch(/^Still a loop/);
    expect(cuspsOf(arcLengthOf(e.start, HERMITE_MATRIX))).toEqual([]);
  });

  it('passes exactly when the features list a cusp (the one tolerance, as Make a cusp)', () => {
    const cusp = exerciseById('cusp');
    if (!e || !cusp) throw new Error('the exercises exist');
    // from the loop, p′1's x brought back towards 6 (the cusp exactly) and past it
    for (const x of [9, 8, 7, 6.6, 6.3, 6.1, 6, 5.9, 5.7, 5, 4]) {
      const g = { ...e.start, dp1: [x, -4.5] as const };
      const listed = cuspsOf(arcLengthOf(g, HERMITE_MATRIX)).length > 0;
      expect(at(g.dp1).pass, `p′1 = (${x}, −4.5)`).toBe(listed);
      // the same verdict as Make a cusp on the same curve
      expect(checkExercise(cusp, sceneWithGeometry(defaultScene(), g)).pass).toBe(listed);
    }
    expect(at([6, -4.5]).pass).toBe(true);
    expect(at([6.3, -4.5]).pass).toBe(true); // a loop about to collapse is within the tolerance
    expect(at([9, -4.5]).pass).toBe(false);
  });

  it('changes only p′1: moving p′0 to the cusp is refused', () => {
    if (!e) throw new Error('the exercise exists');
    const v = checkExercise(e, sceneWithGeometry(defaultScene(), { ...e.start, dp0: [3, 4.5] }));
    expect(v.pass).toBe(false);
    expect(v.message).toContain('p′0 moved');
  });
});
