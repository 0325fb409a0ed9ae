import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arcLengthOf } from '../../../src/math/arcLength';
import { derivativeOf, speedAt } from '../../../src/math/derivative';
import {
  CUSP_TOLERANCE,
  cuspsOf,
  extremaOf,
  inflectionsOf,
  loopOf,
  segmentFeatures,
  tightBoundsInto,
} from '../../../src/math/features';
import { curvePoint, type Geometry, HERMITE_MATRIX } from '../../../src/math/hermite';
import { rootsIn } from '../../../src/math/roots';
import { arbGeometry } from '../helpers';
import { cuspAt, lectureCoefficients } from './derivativeRefs';

const H = HERMITE_MATRIX;
/** Geometry on a 1e-6 grid: the sign tests need values that do not underflow (1e-187 · 1e-137). */
const gridGeometry = arbGeometry.map((g) => {
  const r = (v: readonly [number, number]): [number, number] => [
    Math.round(v[0] * 1e6) / 1e6,
    Math.round(v[1] * 1e6) / 1e6,
  ];
  return { p0: r(g.p0), p1: r(g.p1), dp0: r(g.dp0), dp1: r(g.dp1) };
});
const coord = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });

describe('roots', () => {
  it('finds the sign changes of a quartic and skips a double root', () => {
    const out = new Float64Array(4);
    // (t − 0.2)(t − 0.5)²(t − 0.9) = t⁴ − 2.1t³ + 1.53t² − 0.455t + 0.045
    const n = rootsIn([1, -2.1, 1.53, -0.455, 0.045], 5, 0, 1, out);
    expect(n).toBe(2);
    expect(out[0]).toBeCloseTo(0.2, 9);
    expect(out[1]).toBeCloseTo(0.9, 9);
  });
});

/** t₀ and the vectors a, b of `cuspAt(t₀, a, b)`: a curve with p′(t₀) = 0. */
const ONE_CUSP = [
  coord(0.05, 0.95),
  fc.tuple(coord(-20, 20), coord(-20, 20)),
  fc.tuple(coord(-20, 20), coord(-20, 20)),
] as const;

/** Keep the cases whose p′ has its one zero at t₀ in [0, 1] and p″(t₀) well away from 0. */
function oneCuspOnly(a: readonly [number, number], b: readonly [number, number]): void {
  const na = Math.hypot(...a);
  const nb = Math.hypot(...b);
  fc.pre(nb > 0.05 * na && nb > 1e-3);
  // b ∥ a gives p′ a second zero at t₀ − |b|/|a| (a second cusp): keep it off [0, 1].
  fc.pre(Math.abs(a[0] * b[1] - a[1] * b[0]) > 0.05 * na * nb || nb > 2 * na);
}

describe('cusps', () => {
  it('a curve built with p′(t₀) = 0 (and p″(t₀) ≠ 0) reports a cusp at t₀', () => {
    fc.assert(
      fc.property(...ONE_CUSP, (t0, a, b) => {
        oneCuspOnly(a, b);
        const found = cuspsOf(arcLengthOf(cuspAt(t0, a, b), H));
        expect(found).toHaveLength(1);
        expect(Math.abs((found[0] ?? -1) - t0)).toBeLessThan(1e-6);
      }),
      { numRuns: 300 },
    );
  });

  it('a curve built with p′(t₀) = 0 lists exactly one feature at t₀, the cusp, and no extremum that is part of it', () => {
    let checked = 0;
    fc.assert(
      fc.property(...ONE_CUSP, (t0, a, b) => {
        oneCuspOnly(a, b);
        const arc = arcLengthOf(cuspAt(t0, a, b), H);
        const features = segmentFeatures(cuspAt(t0, a, b), H, arc);
        // At t₀ (x′ = y′ = 0 there): the cusp alone.
        const near = features.filter((f) => Math.abs(f.t - t0) < 1e-3 || Math.abs((f.t2 ?? -1) - t0) < 1e-3);
        expect(near.map((f) => f.kind)).toEqual(['cusp']);
        // An extremum listed is a place of its own: between it and t₀ the point goes faster than
        // the cusp tolerance somewhere (sampled here, independently of the root finding).
        const slow = CUSP_TOLERANCE * arc.length;
        for (const f of features) {
          if (f.kind !== 'x-extremum' && f.kind !== 'y-extremum') continue;
          let fastest = 0;
          for (let k = 0; k <= 400; k++) fastest = Math.max(fastest, speedAt(arc.d, t0 + ((f.t - t0) * k) / 400));
          expect(fastest, `${f.kind} at ${f.t}`).toBeGreaterThan(slow);
          checked++;
        }
      }),
      // and always one curve with an extremum of its own (x′ = 0 again at t = 0.8): a random run
      // of 300 could miss them all (it did, in CI, once)
      { numRuns: 300, examples: [[0.3, [10, 4], [-5, 3]]] },
    );
    // The property saw extrema of their own too, not only curves whose extrema were all the cusp.
    expect(checked).toBeGreaterThan(0);
  });

  it('a near-cusp whose extrema sit a little off it (on its tiny loop) lists the cusp alone; a curve without a cusp keeps its extrema', () => {
    // The Cusp preset with p′1 a little longer: a tiny loop, the cusp (as the loop collapsing into
    // it); y′ = 0 falls near, not at, the cusp, and x′ = 0 at the loop's sides.
    const g: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6.3, -4.5] };
    const kinds = segmentFeatures(g, H).map((f) => f.kind);
    expect(kinds).toEqual(['cusp']);
    // Far from it, the extrema stay: the Cusp preset's y extrema at the tips of its arches.
    const arch: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [-6, -4.5] };
    expect(segmentFeatures(arch, H).some((f) => f.kind === 'y-extremum')).toBe(true);
  });

  it('the Cusp preset has one at t = ½, and nothing else gets in the way', () => {
    const g: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] };
    const kinds = segmentFeatures(g, H).map((f) => `${f.kind} ${f.t.toFixed(3)}`);
    expect(kinds).toContain('cusp 0.500');
    expect(kinds.filter((k) => k.startsWith('loop') || k.startsWith('inflection'))).toEqual([]);
  });

  it('a straight slow-down is no cusp (the direction does not reverse), however slow', () => {
    // p′(t) = (1 + 400(t − ½)², 0): 1/34 of the mean speed at t = ½, on a line.
    const x = (t: number) => t + (400 / 3) * (t - 0.5) ** 3;
    const g: Geometry = { p0: [x(0), 0], p1: [x(1), 0], dp0: [101, 0], dp1: [101, 0] };
    const a = arcLengthOf(g, H);
    expect(1 / a.length).toBeLessThan(CUSP_TOLERANCE);
    expect(cuspsOf(a)).toEqual([]);
  });

  it('a loop about to collapse is a cusp, not a loop', () => {
    // The Cusp preset with p′1 a little longer: a tiny loop around t ≈ ½.
    const g: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6.3, -4.5] };
    expect(loopOf(derivativeOf(g, H))).not.toBeNull();
    const kinds = segmentFeatures(g, H).map((f) => f.kind);
    expect(kinds).toContain('cusp');
    expect(kinds).not.toContain('loop');
  });
});

describe('inflections', () => {
  it('p(t) = (t, (t − t₀)³) inflects exactly at t₀', () => {
    fc.assert(
      fc.property(coord(0.02, 0.98), coord(0.1, 5), (t0, k) => {
        const g: Geometry = {
          p0: [0, -k * t0 ** 3],
          p1: [1, k * (1 - t0) ** 3],
          dp0: [1, 3 * k * t0 ** 2],
          dp1: [1, 3 * k * (1 - t0) ** 2],
        };
        const found = inflectionsOf(derivativeOf(g, H));
        expect(found).toHaveLength(1);
        expect(found[0]).toBeCloseTo(t0, 9);
      }),
    );
  });

  it('an end at rest (p′1 = 0) makes the turn touch zero at t = 1: no inflection, whatever rounding says', () => {
    // fast-check's counterexample: x′y″ − y′x″ = (t − 1)²·(q × q′); rounding split the touch in two.
    const g: Geometry = { p0: [0.342652, 0], p1: [0, 0.467089], dp0: [-0.000001, 0], dp1: [0, 0] };
    expect(inflectionsOf(derivativeOf(g, H))).toEqual([]);
  });

  it('a C-shaped arc has none; every reported one changes the turn’s sign', () => {
    const arc: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [0, 3], dp1: [0, -3] };
    expect(inflectionsOf(derivativeOf(arc, H))).toEqual([]);
    fc.assert(
      fc.property(gridGeometry, (g) => {
        const { A, B, C } = lectureCoefficients(g);
        // The reference cross product, from the lecture's coefficients and finite t-steps.
        const cross = (t: number) => {
          const v = [0, 1].map((k) => 3 * (A[k] ?? 0) * t * t + 2 * (B[k] ?? 0) * t + (C[k] ?? 0));
          const w = [0, 1].map((k) => 6 * (A[k] ?? 0) * t + 2 * (B[k] ?? 0));
          return (v[0] ?? 0) * (w[1] ?? 0) - (v[1] ?? 0) * (w[0] ?? 0);
        };
        for (const t of inflectionsOf(derivativeOf(g, H))) {
          const h = 1e-5;
          if (t - h > 0 && t + h < 1) expect(Math.sign(cross(t - h))).not.toBe(Math.sign(cross(t + h)));
        }
      }),
    );
  });
});

describe('loops', () => {
  it('a mirror-symmetric loop crosses at t = ½ ± √((a/2 − 3w)/(2a − 4w))', () => {
    fc.assert(
      fc.property(coord(0.3, 1), coord(0, 1), coord(1, 6), (w, f, b) => {
        const a = 6 * w + 2 + f * 4;
        const g: Geometry = { p0: [-w, 0], p1: [w, 0], dp0: [a, b], dp1: [a, -b] };
        const r = Math.sqrt((a / 2 - 3 * w) / (2 * a - 4 * w));
        const loop = loopOf(derivativeOf(g, H));
        expect(loop?.[0]).toBeCloseTo(0.5 - r, 9);
        expect(loop?.[1]).toBeCloseTo(0.5 + r, 9);
        const p = curvePoint(g, loop?.[0] ?? 0, H);
        const q = curvePoint(g, loop?.[1] ?? 0, H);
        expect(Math.hypot(p[0] - q[0], p[1] - q[1])).toBeLessThan(1e-9);
        expect(segmentFeatures(g, H).filter((x) => x.kind === 'loop')).toHaveLength(1);
      }),
    );
  });

  it('the Loop preset has one; the S-curve and a line have none', () => {
    expect(loopOf(derivativeOf({ p0: [-0.6, -0.6], p1: [0.6, -0.6], dp0: [6, 6], dp1: [6, -6] }, H))).not.toBeNull();
    expect(loopOf(derivativeOf({ p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, 3] }, H))).toBeNull();
    expect(loopOf(derivativeOf({ p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [3, 1], dp1: [3, 1] }, H))).toBeNull();
  });
});

describe('extrema and the tight box', () => {
  it('hold every sampled point, and touch it (the box is tight)', () => {
    fc.assert(
      fc.property(arbGeometry, (g) => {
        const box = tightBoundsInto(derivativeOf(g, H), new Float64Array(4));
        let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
        for (let k = 0; k <= 2000; k++) {
          const p = curvePoint(g, k / 2000, H);
          x0 = Math.min(x0, p[0]);
          y0 = Math.min(y0, p[1]);
          x1 = Math.max(x1, p[0]);
          y1 = Math.max(y1, p[1]);
        }
        const tol = 1e-9 * (1 + Math.abs(x1 - x0) + Math.abs(y1 - y0));
        expect(box[0]).toBeLessThanOrEqual(x0 + tol);
        expect(box[1]).toBeLessThanOrEqual(y0 + tol);
        expect(box[2]).toBeGreaterThanOrEqual(x1 - tol);
        expect(box[3]).toBeGreaterThanOrEqual(y1 - tol);
        // Tight: the 2001 samples come within a sample's reach of each side.
        const reach = 1e-3 * (Math.abs(x1 - x0) + Math.abs(y1 - y0)) + 1e-9;
        expect(x0 - (box[0] ?? 0)).toBeLessThan(reach);
        expect((box[3] ?? 0) - y1).toBeLessThan(reach);
      }),
    );
  });

  it('x′ = 0 at the x extrema', () => {
    const g: Geometry = { p0: [-1, 0], p1: [1, 0], dp0: [4, 4], dp1: [-4, 4] };
    const xs = extremaOf(derivativeOf(g, H), 0);
    expect(xs.length).toBeGreaterThan(0);
    const { A, B, C } = lectureCoefficients(g);
    for (const t of xs) expect(3 * (A[0] ?? 0) * t * t + 2 * (B[0] ?? 0) * t + (C[0] ?? 0)).toBeCloseTo(0, 9);
  });
});
