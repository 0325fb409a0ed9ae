import { describe, expect, it } from 'vitest';
import { curvePoint } from '../../../../src/math/hermite';
import { casteljauItems } from '../../../../src/model/bases/casteljauText';
import { formatPoint } from '../../../../src/model/core/format';
import { drawMatrix, lectureScene, sceneRowsGeometry, sceneT } from '../../../../src/model/state/scene';

describe('the construction as a list', () => {
  const scene = lectureScene({ p0: [-1, 0], p1: [1, 0], dp0: [0, 3], dp1: [0, -3] }, 0.5, 'hermite');
  it('reads one item per level, in reading order, each point (x, y) with two decimals', () => {
    const items = casteljauItems(scene);
    expect(items).toHaveLength(4);
    // Hermite → Bézier: P1 = p0 + p′0/3, P2 = p1 − p′1/3 (CURVES.md)
    expect(items[0]).toBe(
      'Control points (Bézier): P0 (−1.00, 0.00), P1 (−1.00, 1.00), P2 (1.00, 1.00), P3 (1.00, 0.00)',
    );
    expect(items[1]).toBe(
      'Level 1, lerps at t = 0.50 of neighbouring control points: Q0 (−1.00, 0.50), Q1 (0.00, 1.00), Q2 (1.00, 0.50)',
    );
    expect(items[2]).toBe(
      'Level 2, lerps at t = 0.50 of level 1 (R0 to R1 is the tangent at p(t): R1 − R0 = p′(t)/3): R0 (−0.50, 0.75), R1 (0.50, 0.75)',
    );
    const p = curvePoint(sceneRowsGeometry(scene), sceneT(scene), drawMatrix(scene));
    expect(items[3]).toBe(`Level 3, the lerp at t = 0.50 of level 2, on the curve: p(t) = ${formatPoint(p)}`);
    expect(items[3]).toContain('(0.00, 0.75)');
  });
});
