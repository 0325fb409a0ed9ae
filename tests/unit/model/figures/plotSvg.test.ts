import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { basisPolynomial, coefficients, HERMITE_MATRIX, LERP_MATRIX, polynomialAt } from '../../../../src/math/hermite';
import { plotsSvg, polynomialBezier } from '../../../../src/model/figures/plotSvg';
import { defaultScene, lectureScene, type Scene } from '../../../../src/model/state/scene';
import { arbGeometry, arbT } from '../../helpers';
import { checkXml, unescapeXml } from '../../xmlCheck';

/** A cubic Bézier (8 floats) at s. */
const bezierAt = (b: ArrayLike<number>, s: number, k: 0 | 1) => {
  const [p0, p1, p2, p3] = [b[k] ?? 0, b[2 + k] ?? 0, b[4 + k] ?? 0, b[6 + k] ?? 0];
  const u = 1 - s;
  return u * u * u * p0 + 3 * u * u * s * p1 + 3 * u * s * s * p2 + s * s * s * p3;
};

/** Control points of the single `M … C …` of a path, CSS px. */
const controls = (d: string): number[] => {
  expect(d).toMatch(/^M[-\d.e]+ [-\d.e]+C[-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+ [-\d.e]+$/);
  return d.slice(1).split(/[ C]/).map(Number);
};

describe('polynomialBezier', () => {
  it('is the graph (t, f(t)) of the cubic exactly: x = s and y = f(s) along it', () => {
    const coef = fc.double({ min: -50, max: 50, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(coef, coef, coef, coef), arbT, (c, s) => {
        const b = polynomialBezier(c);
        expect(bezierAt(b, s, 0)).toBeCloseTo(s, 12);
        expect(Math.abs(bezierAt(b, s, 1) - polynomialAt(c, s))).toBeLessThan(
          1e-9 * (1 + Math.abs(polynomialAt(c, s))),
        );
      }),
    );
  });
});

describe('plotsSvg', () => {
  const scene = defaultScene();
  it('is well-formed, with the basis functions H₀..H₃ as one exact C segment each and their legend', () => {
    const { problems, elements } = checkXml(plotsSvg(scene, 'Plots & <more>'));
    expect(problems).toEqual([]);
    expect(elements[0]?.attrs.xmlns).toBe('http://www.w3.org/2000/svg');
    const basis = elements.filter((e) => e.name === 'path' && e.attrs.class?.startsWith('basis '));
    expect(basis).toHaveLength(4);
    // The plot maps H linearly to y: H₀ (1 → 0) gives the map; every path, mapped back through it,
    // has the control points of its basis polynomial's Bézier.
    const c0 = controls(basis[0]?.attrs.d ?? '');
    const scale = (c0[7] ?? 0) - (c0[1] ?? 0); // px from H = 1 down to H = 0 (y down)
    const origin = c0[7] ?? 0; // H = 0
    for (const [i, p] of basis.entries()) {
      const c = controls(p.attrs.d ?? '');
      const b = polynomialBezier(basisPolynomial(i, HERMITE_MATRIX));
      for (let k = 0; k < 4; k++) expect(((c[2 * k + 1] ?? 0) - origin) / scale).toBeCloseTo(-(b[2 * k + 1] ?? 0), 9);
      expect(p.attrs.stroke).toBe(['#0072B2', '#BF5300', '#008060', '#A8508A'][i]);
    }
    const legend = elements.filter((e) => e.attrs.class === 'legend').map((e) => unescapeXml(e.text));
    expect(legend.slice(0, 4)).toEqual(['H₀ = 0.784', 'H₁ = 0.216', 'H₂ = 0.147', 'H₃ = −0.063']);
    expect(unescapeXml(elements.find((e) => e.name === 'title')?.text ?? '')).toBe('Plots & <more>');
  });

  it('linear mode plots 1 − t and t', () => {
    const linear: Scene = { ...scene, mode: 'linear' };
    const { elements } = checkXml(plotsSvg(linear, 'x'));
    expect(elements.filter((e) => e.attrs.class?.startsWith('basis '))).toHaveLength(2);
    const legend = elements.filter((e) => e.attrs.class === 'legend').map((e) => e.text);
    expect(legend.slice(0, 2)).toEqual(['1 − t = 0.700', 't = 0.300']);
    expect(basisPolynomial(0, LERP_MATRIX)).toEqual([0, 0, -1, 1]);
  });

  it('x(t) and y(t) are exact cubics through p0 and p1 (their end points in plot px)', () => {
    fc.assert(
      fc.property(arbGeometry, arbT, (geometry, t) => {
        const s: Scene = lectureScene(geometry, t, scene.mode);
        const { problems, elements } = checkXml(plotsSvg(s, 'x'));
        expect(problems).toEqual([]);
        for (const [axis, name] of [
          ['x', 'coord coord--x'],
          ['y', 'coord coord--y'],
        ] as const) {
          const path = elements.find((e) => e.attrs.class === name);
          const c = controls(path?.attrs.d ?? '');
          const b = polynomialBezier(coefficients(geometry, HERMITE_MATRIX)[axis]);
          const scale = ((c[7] ?? 0) - (c[1] ?? 0)) / ((b[7] ?? 0) - (b[1] ?? 0));
          if (!Number.isFinite(scale) || Math.abs((b[7] ?? 0) - (b[1] ?? 0)) < 1e-6) continue;
          const origin = (c[1] ?? 0) - scale * (b[1] ?? 0);
          for (let k = 0; k < 4; k++)
            expect(Math.abs((c[2 * k + 1] ?? 0) - (origin + scale * (b[2 * k + 1] ?? 0)))).toBeLessThan(1e-6);
          // t runs left to right at thirds
          expect((c[2] ?? 0) - (c[0] ?? 0)).toBeCloseTo((c[6] ?? 0) - (c[0] ?? 0) - ((c[4] ?? 0) - (c[0] ?? 0)), 9);
        }
      }),
      { numRuns: 40 },
    );
  });
});
