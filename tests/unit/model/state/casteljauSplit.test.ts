/**
 * Split at t: where the scene allows it (Hermite, manual tangents, the cubic mode) the two new
 * segments draw the original curve and the construction's two halves exactly; elsewhere it is
 * refused with a sentence, and the scene stays.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierFromBasis } from '../../../../src/math/bezier';
import { CASTELJAU_FLOATS, casteljauHalves, casteljauOfBasis } from '../../../../src/math/casteljau';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { segments, splinePoint } from '../../../../src/model/spline/spline';
import { splitAtT } from '../../../../src/model/state/casteljauSplit';
import { defaultScene, lectureScene, segmentIndex } from '../../../../src/model/state/scene';
import { withBasis } from '../../../../src/model/state/sceneBasis';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbGeometry, expectClosePoint } from '../../helpers';

const arbInnerT = fc.integer({ min: 1, max: 999 }).map((n) => n / 1000);

describe('Split at t', () => {
  it('makes two segments that sample the original curve and the two halves within 1e-9', () => {
    fc.assert(
      fc.property(arbGeometry, arbInnerT, fc.integer({ min: 0, max: 20 }), (g, t, k) => {
        const scene = lectureScene(g, t, 'hermite');
        const store = createStore(initialState(scene));
        const r = splitAtT(store.state);
        if (!r.ok) throw new Error(r.errors.join(' '));
        store.dispatch({ type: 'spline', edit: r.value });
        const split = store.state.scene.spline;
        expect(split.knots).toHaveLength(3);
        const [left, right] = segments(split);
        if (!left || !right) throw new Error('no halves');
        const c = casteljauOfBasis(g, HERMITE_MATRIX, t, new Float64Array(CASTELJAU_FLOATS));
        const l = new Float64Array(8);
        const rr = new Float64Array(8);
        casteljauHalves(c, l, rr);
        const s = k / 20;
        const scale = 1 + Math.max(...[g.p0, g.p1, g.dp0, g.dp1].flat().map(Math.abs));
        const tol = 1e-9 * scale;
        expectClosePoint(curvePoint(left, s, HERMITE_MATRIX), curvePoint(g, s * t, HERMITE_MATRIX), tol);
        expectClosePoint(curvePoint(right, s, HERMITE_MATRIX), curvePoint(g, t + s * (1 - t), HERMITE_MATRIX), tol);
        // the new segments' Bézier points are the construction's outer points
        const lb = bezierFromBasis(left, HERMITE_MATRIX);
        const rb = bezierFromBasis(right, HERMITE_MATRIX);
        for (let i = 0; i < 8; i++) {
          expect(Math.abs((lb[i] ?? 0) - (l[i] ?? 0))).toBeLessThanOrEqual(tol);
          expect(Math.abs((rb[i] ?? 0) - (rr[i] ?? 0))).toBeLessThanOrEqual(tol);
        }
        // u stays on the same point of the curve
        expectClosePoint(splinePoint(split, store.state.scene.u), curvePoint(g, t, HERMITE_MATRIX), tol);
      }),
    );
  });

  it('is one undoable scene change (the store changes the scene once)', () => {
    const store = createStore(initialState({ ...defaultScene(), u: 0.4 }));
    const before = store.state.scene;
    const r = splitAtT(store.state);
    expect(r.ok).toBe(true);
    if (r.ok) store.dispatch({ type: 'spline', edit: r.value });
    expect(store.state.scene).not.toBe(before);
    expect(segmentIndex(store.state.scene)).toBe(1);
  });

  it('refuses, saying why, in another basis, under a computed rule, in linear mode, at an end, in the lecture', () => {
    const lecture = { ...defaultScene(), u: 0.4 };
    const bez = withBasis(lecture, registeredChoice('bezier'), 'curve');
    if (!bez.ok) throw new Error('no Bézier');
    const cases: [string, ReturnType<typeof initialState>, RegExp][] = [
      ['Bézier basis', initialState(bez.value), /Switch the basis to Hermite/],
      [
        'Catmull-Rom rule',
        initialState({ ...lecture, spline: { ...lecture.spline, rule: { kind: 'catmull-rom', alpha: 0.5 } } }),
        /tangents are computed/,
      ],
      ['linear mode', initialState({ ...lecture, mode: 'linear' }), /linear mode/],
      ['t = 0', initialState({ ...lecture, u: 0 }), /end of its segment/],
      ['t = 1', initialState({ ...lecture, u: 1 }), /end of its segment/],
      ['a lecture step', { ...initialState(lecture), step: 3 }, /lecture’s steps teach one segment/],
    ];
    for (const [name, state, why] of cases) {
      const r = splitAtT(state);
      expect(r.ok, name).toBe(false);
      if (!r.ok) expect(r.errors.join(' '), name).toMatch(why);
    }
  });
});
