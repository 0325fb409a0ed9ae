/**
 * Independent references for the derivative tests, written without src/math's derivative code:
 * the lecture's A–D formulas, an adaptive Simpson integrator and curves of known speed.
 */
import type { Geometry } from '../../../src/math/hermite';

/** p(t) from the lecture's step 4: A = 2p0 − 2p1 + p′0 + p′1, B = −3p0 + 3p1 − 2p′0 − p′1, C = p′0, D = p0. */
export function lectureCoefficients(g: Geometry): { A: number[]; B: number[]; C: number[]; D: number[] } {
  const f = (k: 0 | 1) => ({
    A: 2 * g.p0[k] - 2 * g.p1[k] + g.dp0[k] + g.dp1[k],
    B: -3 * g.p0[k] + 3 * g.p1[k] - 2 * g.dp0[k] - g.dp1[k],
    C: g.dp0[k],
    D: g.p0[k],
  });
  const x = f(0);
  const y = f(1);
  return { A: [x.A, y.A], B: [x.B, y.B], C: [x.C, y.C], D: [x.D, y.D] };
}

/** The reference speed |p′(t)| from those coefficients. */
export function refSpeed(g: Geometry): (t: number) => number {
  const { A, B, C } = lectureCoefficients(g);
  return (t) =>
    Math.hypot(
      3 * (A[0] ?? 0) * t * t + 2 * (B[0] ?? 0) * t + (C[0] ?? 0),
      3 * (A[1] ?? 0) * t * t + 2 * (B[1] ?? 0) * t + (C[1] ?? 0),
    );
}

/** Adaptive Simpson (Richardson-corrected) to an absolute tolerance: slow, simple and independent. */
export function simpson(f: (t: number) => number, a: number, b: number, tol = 1e-12): number {
  const step = (
    a0: number,
    b0: number,
    fa: number,
    fm: number,
    fb: number,
    whole: number,
    eps: number,
    depth: number,
  ): number => {
    const m = 0.5 * (a0 + b0);
    const lm = 0.5 * (a0 + m);
    const rm = 0.5 * (m + b0);
    const flm = f(lm);
    const frm = f(rm);
    const left = ((m - a0) / 6) * (fa + 4 * flm + fm);
    const right = ((b0 - m) / 6) * (fm + 4 * frm + fb);
    const diff = left + right - whole;
    if (depth > 50 || Math.abs(diff) <= 15 * eps) return left + right + diff / 15;
    return step(a0, m, fa, flm, fm, left, eps / 2, depth + 1) + step(m, b0, fm, frm, fb, right, eps / 2, depth + 1);
  };
  const fa = f(a);
  const fb = f(b);
  // Start from four pieces so a symmetric integrand cannot fool the first comparison.
  let s = 0;
  for (let k = 0; k < 4; k++) {
    const a0 = a + ((b - a) * k) / 4;
    const b0 = a + ((b - a) * (k + 1)) / 4;
    const f0 = k === 0 ? fa : f(a0);
    const f1 = k === 3 ? fb : f(b0);
    const fmid = f(0.5 * (a0 + b0));
    s += step(a0, b0, f0, fmid, f1, ((b0 - a0) / 6) * (f0 + 4 * fmid + f1), tol / 4, 0);
  }
  return s;
}

/**
 * A Pythagorean-hodograph cubic (Farouki): p′ = (u² − v², 2uv) with u = u0 + u1·t, v = v0 + v1·t,
 * so |p′| = u² + v² exactly, s(t) = ∫ (u² + v²) in closed form and κ = 2(uv′ − u′v)/(u² + v²)².
 */
export function phCubic(u0: number, u1: number, v0: number, v1: number, p0: readonly [number, number]) {
  const u = (t: number) => u0 + u1 * t;
  const v = (t: number) => v0 + v1 * t;
  const dp = (t: number): [number, number] => [u(t) ** 2 - v(t) ** 2, 2 * u(t) * v(t)];
  // ∫₀ᵗ p′ by its polynomial: u² = u0² + 2u0u1 t + u1² t², etc.
  const integral = (t: number): [number, number] => [
    (u0 * u0 - v0 * v0) * t + (u0 * u1 - v0 * v1) * t * t + ((u1 * u1 - v1 * v1) * t ** 3) / 3,
    2 * (u0 * v0 * t + ((u0 * v1 + u1 * v0) * t * t) / 2 + (u1 * v1 * t ** 3) / 3),
  ];
  const end = integral(1);
  const g: Geometry = { p0, p1: [p0[0] + end[0], p0[1] + end[1]], dp0: dp(0), dp1: dp(1) };
  const speed = (t: number) => u(t) ** 2 + v(t) ** 2;
  const s = (t: number) => (u0 * u0 + v0 * v0) * t + (u0 * u1 + v0 * v1) * t * t + ((u1 * u1 + v1 * v1) * t ** 3) / 3;
  const kappa = (t: number) => (2 * (u(t) * v1 - u1 * v(t))) / speed(t) ** 2;
  return { g, speed, s, kappa };
}

/** |actual − expected| ≤ 1e-6 · max(1, |expected|): the "relative or absolute, whichever is larger". */
export const within = (actual: number, expected: number, tol = 1e-6): boolean =>
  Math.abs(actual - expected) <= tol * Math.max(1, Math.abs(expected));

/** A curve with p′(t) = (t − t0)(b + a(t − t0)): a cusp at t0. */
export function cuspAt(t0: number, a: readonly [number, number], b: readonly [number, number]): Geometry {
  const dp = (t: number): [number, number] => [
    (t - t0) * (b[0] + a[0] * (t - t0)),
    (t - t0) * (b[1] + a[1] * (t - t0)),
  ];
  // ∫₀¹ (s b + s² a) dt with s = t − t0: [s²/2 b + s³/3 a] from −t0 to 1 − t0.
  const I = (s: number, k: 0 | 1) => (s * s * b[k]) / 2 + (s * s * s * a[k]) / 3;
  const p1: [number, number] = [I(1 - t0, 0) - I(-t0, 0), I(1 - t0, 1) - I(-t0, 1)];
  return { p0: [0, 0], p1, dp0: dp(0), dp1: dp(1) };
}
