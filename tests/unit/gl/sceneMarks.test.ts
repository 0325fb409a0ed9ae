import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MARK_FLOATS, MAX_MARKS } from '../../../src/gl/marksRenderer';
import { writeMarks } from '../../../src/gl/sceneMarks';
import { curvePoint } from '../../../src/math/hermite';
import { fitView } from '../../../src/math/space';
import { defaultScene, WORLD_FRAME } from '../../../src/model/scene';
import { initialState } from '../../../src/model/store';
import { arbGeometry, arbT, expectClosePoint } from '../helpers';

const view = fitView(WORLD_FRAME, 1000, 700, 1);
const out = new Float32Array(MAX_MARKS * MARK_FLOATS);

describe('canvas marks', () => {
  it('never write NaN and fit the uniform array, for any geometry and t', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, fc.boolean(), fc.boolean(), (geometry, t, showWeights, linear) => {
        const state = {
          ...initialState({ geometry, t, mode: linear ? 'linear' : 'hermite' }),
          showWeights,
          hover: 'dp1' as const,
        };
        const n = writeMarks(state, view, { scale: 1 }, out);
        expect(n).toBeLessThanOrEqual(MAX_MARKS);
        for (let i = 0; i < n * MARK_FLOATS; i++) expect(Number.isFinite(out[i])).toBe(true);
      }),
    );
  });

  it('the weighted vectors H0·p0 + H1·p1 + H2·p′0 + H3·p′1 laid tip to tail end at p(t)', () => {
    const scene = { ...defaultScene(), t: 0.3 };
    const n = writeMarks({ ...initialState(scene), showWeights: true }, view, { scale: 1 }, out);
    expect(n).toBeGreaterThan(4);
    expectClosePoint([out[0]!, out[1]!], [0, 0], 1e-6);
    for (let i = 1; i < 4; i++) {
      const start: [number, number] = [out[i * MARK_FLOATS]!, out[i * MARK_FLOATS + 1]!];
      const prevEnd: [number, number] = [out[(i - 1) * MARK_FLOATS + 2]!, out[(i - 1) * MARK_FLOATS + 3]!];
      expectClosePoint(start, prevEnd, 1e-6);
    }
    expectClosePoint([out[3 * MARK_FLOATS + 2]!, out[3 * MARK_FLOATS + 3]!], curvePoint(scene.geometry, 0.3), 1e-5);
  });
});
