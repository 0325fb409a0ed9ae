import { describe, expect, it } from 'vitest';
import { basisAt, curvePoint, type Geometry, HERMITE_MATRIX, LERP_MATRIX } from '../../../../src/math/hermite';
import { checkCapture, EXERCISE_SAMPLES, exerciseTs, formatError } from '../../../../src/model/shader/shaderCheck';

const G: Geometry = { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, 3] };

/** A capture as float32 from a basis function (what the GPU would return). */
function captureOf(basis: (t: number) => number[], g: Geometry = G) {
  const ts = exerciseTs();
  const points = new Float32Array(2 * ts.length);
  const weights = new Float32Array(4 * ts.length);
  ts.forEach((t, k) => {
    const w = basis(t);
    weights.set(w, 4 * k);
    points[2 * k] = w[0]! * g.p0[0] + w[1]! * g.p1[0] + w[2]! * g.dp0[0] + w[3]! * g.dp1[0];
    points[2 * k + 1] = w[0]! * g.p0[1] + w[1]! * g.p1[1] + w[2]! * g.dp0[1] + w[3]! * g.dp1[1];
  });
  return { ts, points, weights };
}

describe('the shader exercise’s verdict', () => {
  it('64 float32 values of t from 0 to 1, both ends included', () => {
    const ts = exerciseTs();
    expect(ts).toHaveLength(EXERCISE_SAMPLES);
    expect(ts[0]).toBe(0);
    expect(ts[63]).toBe(1);
    expect(ts[21]).toBe(Math.fround(21 / 63));
  });

  it('a correct basis in float32 is correct, with its max error', () => {
    const c = captureOf((t) => [...basisAt(t, HERMITE_MATRIX)]);
    const v = checkCapture(c, c.ts, G, HERMITE_MATRIX);
    expect(v.pass).toBe(true);
    if (!v.pass) return;
    expect(v.maxError).toBeLessThan(1e-5);
    expect(v.message).toMatch(/^max error (0|\de−\d+): correct$/);
  });

  it('a wrong basis names the t of the largest error with expected and got', () => {
    // the starter's mistake: T = (0, 0, t, 1)
    const c = captureOf((t) =>
      [...basisAt(0, HERMITE_MATRIX)].map((_, j) => t * HERMITE_MATRIX[8 + j]! + HERMITE_MATRIX[12 + j]!),
    );
    const v = checkCapture(c, c.ts, G, HERMITE_MATRIX);
    expect(v.pass).toBe(false);
    if (v.pass) return;
    expect(v.t).toBe(1);
    expect(v.wrongCount).toBe(63); // right at t = 0 only
    expect(v.expected).toEqual([...curvePoint(G, 1, HERMITE_MATRIX)]);
    expect(v.message).toBe(
      'wrong at t = 1: expected (1.50, 0.20), got (0.00, 2.80) (wrong at 63 of 64 values of t; the largest error is here)',
    );
  });

  it('wrong at one t only: names that t, with enough decimals to see the difference', () => {
    const c = captureOf((t) => {
      const w = [...basisAt(t, HERMITE_MATRIX)];
      if (Math.abs(t - 0.5) < 0.01) w[0] = w[0]! + 1e-3;
      return w;
    });
    const v = checkCapture(c, c.ts, G, HERMITE_MATRIX);
    expect(v.pass).toBe(false);
    if (v.pass) return;
    expect([Math.fround(31 / 63), Math.fround(32 / 63)]).toContain(v.t);
    expect(v.message).toMatch(/^wrong at t = 0\.(492|508): expected \(−?\d\.\d{4,}, −?\d\.\d{4,}\), got/);
  });

  it('NaN from the GPU is wrong, and says NaN', () => {
    const c = captureOf((t) => (t > 0.9 ? [Number.NaN, 0, 0, 0] : [...basisAt(t, HERMITE_MATRIX)]));
    const v = checkCapture(c, c.ts, G, HERMITE_MATRIX);
    expect(v.pass).toBe(false);
    expect(v.message).toMatch(/got \(NaN, NaN\)/);
  });

  it('a wrong basis that happens to draw the right curve for this G is still wrong (the weights are compared)', () => {
    const flat: Geometry = { p0: [1, 1], p1: [1, 1], dp0: [0, 0], dp1: [0, 0] };
    // weights summing to 1 on the point rows: any such basis draws the single point (1, 1)
    const c = captureOf((t) => [1 - t, t, 5, -5], flat);
    const v = checkCapture(c, c.ts, flat, HERMITE_MATRIX);
    expect(v.pass).toBe(false);
    expect(v.message).toMatch(/the weights should be .* yours are .*only for this G/);
  });

  it('checks against the matrix it is given (linear mode)', () => {
    const c = captureOf((t) => [...basisAt(t, LERP_MATRIX)]);
    expect(checkCapture(c, c.ts, G, LERP_MATRIX).pass).toBe(true);
    expect(checkCapture(c, c.ts, G, HERMITE_MATRIX).pass).toBe(false);
  });

  it('allows float32 rounding in proportion to the size of the numbers', () => {
    const big: Geometry = { p0: [-1e5, 2e5], p1: [3e5, -1e5], dp0: [1e5, 1e5], dp1: [-2e5, 3e5] };
    const c = captureOf((t) => [...basisAt(t, HERMITE_MATRIX)], big);
    expect(checkCapture(c, c.ts, big, HERMITE_MATRIX).pass).toBe(true);
  });

  it('formats errors as the brief writes them', () => {
    expect(formatError(3.2e-7)).toBe('3e−7');
    expect(formatError(0)).toBe('0');
  });
});
