/**
 * Exact rationals for the basis matrices (docs/bases.md): every registered basis, the conversions
 * M_to⁻¹ · M_from between them and a matrix typed as fractions are rational, so a panel can print
 * 1/3 and −1/6 instead of 0.333… . Numerator and denominator are bigints, so inverting a typed
 * 4×4 of 9-digit fractions never overflows; the value is always reduced (gcd 1, den > 0).
 *
 * Allocation convention: every function returns fresh frozen values.
 */
import type { Mat4 } from './hermite';

/** num / den, reduced, den > 0 (0 is 0/1). */
export interface Rational {
  readonly num: bigint;
  readonly den: bigint;
}

/** A 4×4 rational matrix, row-major in the lecture's layout (like Mat4). */
export type RatMat4 = readonly Rational[];

const abs = (a: bigint): bigint => (a < 0n ? -a : a);
const gcd = (a: bigint, b: bigint): bigint => {
  let x = abs(a);
  let y = abs(b);
  while (y !== 0n) [x, y] = [y, x % y];
  return x;
};

/** The reduced rational n/d; null when d = 0. */
export function ratOf(n: bigint | number, d: bigint | number = 1n): Rational | null {
  let num = BigInt(n);
  let den = BigInt(d);
  if (den === 0n) return null;
  if (den < 0n) [num, den] = [-num, -den];
  const g = gcd(num, den);
  return Object.freeze({ num: num / (g || 1n), den: den / (g || 1n) });
}

/** An integer (or an exact n/d with d ≠ 0 known to the caller) as a rational. */
export const ratInt = (n: bigint | number): Rational => Object.freeze({ num: BigInt(n), den: 1n });

/** 0 and 1. */
export const RAT_ZERO: Rational = ratInt(0);
export const RAT_ONE: Rational = ratInt(1);

const make = (num: bigint, den: bigint): Rational => ratOf(num, den) ?? RAT_ZERO; // den ≠ 0 below

/** a + b. */
export const ratAdd = (a: Rational, b: Rational): Rational => make(a.num * b.den + b.num * a.den, a.den * b.den);
/** a − b. */
export const ratSub = (a: Rational, b: Rational): Rational => make(a.num * b.den - b.num * a.den, a.den * b.den);
/** a · b. */
export const ratMul = (a: Rational, b: Rational): Rational => make(a.num * b.num, a.den * b.den);
/** a / b; null when b = 0. */
export const ratDiv = (a: Rational, b: Rational): Rational | null => ratOf(a.num * b.den, a.den * b.num);
/** −a. */
export const ratNeg = (a: Rational): Rational => Object.freeze({ num: -a.num, den: a.den });
/** Is a = b (both reduced, so field by field)? */
export const ratEquals = (a: Rational, b: Rational): boolean => a.num === b.num && a.den === b.den;
/** Is a = 0? */
export const ratIsZero = (a: Rational): boolean => a.num === 0n;

const SAFE = BigInt(Number.MAX_SAFE_INTEGER);

/**
 * The nearest double (correctly rounded while both parts are safe integers; beyond that, via a
 * 20-significant-digit decimal, which is within an ulp or two: only long typed decimals get there).
 */
export function ratToNumber(a: Rational): number {
  if (abs(a.num) <= SAFE && a.den <= SAFE) return Number(a.num) / Number(a.den) + 0;
  if (a.num === 0n) return 0;
  const digits = (x: bigint): number => abs(x).toString().length;
  const shift = 20 - (digits(a.num) - digits(a.den)); // scale so the quotient has ~20 digits
  const q = shift >= 0 ? (a.num * 10n ** BigInt(shift)) / a.den : a.num / (a.den * 10n ** BigInt(-shift));
  return Number(`${q}e${-shift}`);
}

/**
 * The exact value of a literal in number.ts's decimal grammar ("-1.25e-3" is −1/800); null when
 * the text is not one. The caller bounds the text's length (the exponent scales a bigint power).
 */
export function ratFromDecimal(text: string): Rational | null {
  const m = /^(-?)([0-9]+)(?:\.([0-9]+))?(?:[eE]([+-]?[0-9]+))?$/.exec(text);
  if (!m) return null;
  const [, sign = '', whole = '0', frac = '', exp = '0'] = m;
  const mantissa = BigInt(whole + frac) * (sign === '-' ? -1n : 1n);
  if (mantissa === 0n) return RAT_ZERO;
  const e = Number(exp) - frac.length;
  return e >= 0 ? ratInt(mantissa * 10n ** BigInt(e)) : make(mantissa, 10n ** BigInt(-e));
}

/** The shortest decimal a double reads back from (String(v)) as an exact rational: 0.1 is 1/10. */
export function ratFromNumber(v: number): Rational | null {
  if (!Number.isFinite(v)) return null;
  return ratFromDecimal(String(v === 0 ? 0 : v).replace('e+', 'e'));
}

/**
 * The rational's exact terminating decimal (only when den = 2ᵃ5ᵇ), shortest of the plain and the
 * exponent form ("0.25", "15e-8"; whole numbers plain); null for 1/3 and the like.
 */
export function ratDecimalText(a: Rational): string | null {
  let d = a.den;
  let twos = 0;
  let fives = 0;
  while (d % 2n === 0n) [d, twos] = [d / 2n, twos + 1];
  while (d % 5n === 0n) [d, fives] = [d / 5n, fives + 1];
  if (d !== 1n) return null;
  const k = Math.max(twos, fives); // a = m / 10^k
  let m = a.num * 2n ** BigInt(k - twos) * 5n ** BigInt(k - fives);
  let e = -k;
  while (m !== 0n && m % 10n === 0n) [m, e] = [m / 10n, e + 1];
  const sign = m < 0n ? '-' : '';
  const digits = abs(m).toString();
  const plain =
    e >= 0
      ? `${sign}${digits}${'0'.repeat(e)}`
      : digits.length > -e
        ? `${sign}${digits.slice(0, e)}.${digits.slice(e)}`
        : `${sign}0.${'0'.repeat(-e - digits.length)}${digits}`;
  const scientific = `${sign}${digits}e${e}`;
  // Whole numbers stay plain up to 21 characters (as String() writes them): 5000, not 5e3.
  return (e >= 0 && plain.length <= 21) || plain.length <= scientific.length ? plain : scientific;
}

/** "n/d" or "n" with ASCII "-" (the link grammar's form; display code swaps in U+2212). */
export const ratFractionText = (a: Rational): string => (a.den === 1n ? `${a.num}` : `${a.num}/${a.den}`);

/** A matrix of integer numerators over one denominator (the registry's form) as rationals. */
export function ratMatrix(numerators: readonly number[], denominator: number): RatMat4 {
  return Object.freeze(numerators.map((n) => ratOf(n, denominator) ?? RAT_ZERO));
}

const at = (m: RatMat4, r: number, c: number): Rational => m[r * 4 + c] ?? RAT_ZERO;

/** a · b for row-major 4×4 rational matrices. */
export function ratMatMul(a: RatMat4, b: RatMat4): RatMat4 {
  const out: Rational[] = [];
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) {
      let s = RAT_ZERO;
      for (let k = 0; k < 4; k++) s = ratAdd(s, ratMul(at(a, r, k), at(b, k, c)));
      out.push(s);
    }
  return Object.freeze(out);
}

/** The exact inverse by Gauss–Jordan (any non-zero pivot is exact); null when singular. */
export function ratInvert4(m: RatMat4): RatMat4 | null {
  const a: Rational[][] = [0, 1, 2, 3].map((r) =>
    [0, 1, 2, 3, 4, 5, 6, 7].map((c) => (c < 4 ? at(m, r, c) : c - 4 === r ? RAT_ONE : RAT_ZERO)),
  );
  for (let col = 0; col < 4; col++) {
    const pivot = a.findIndex((row, r) => r >= col && !ratIsZero(row[col] ?? RAT_ZERO));
    const p = a[pivot];
    if (pivot < 0 || !p) return null;
    [a[col], a[pivot]] = [p, a[col] ?? p];
    const pv = p[col] ?? RAT_ONE;
    for (let c = 0; c < 8; c++) p[c] = ratDiv(p[c] ?? RAT_ZERO, pv) ?? RAT_ZERO;
    for (let r = 0; r < 4; r++) {
      const row = a[r];
      const f = row?.[col] ?? RAT_ZERO;
      if (r === col || !row || ratIsZero(f)) continue;
      for (let c = 0; c < 8; c++) row[c] = ratSub(row[c] ?? RAT_ZERO, ratMul(f, p[c] ?? RAT_ZERO));
    }
  }
  return Object.freeze(a.flatMap((row) => row.slice(4)));
}

/** The transpose. */
export const ratTranspose = (m: RatMat4): RatMat4 => Object.freeze(m.map((_, i) => at(m, i % 4, Math.floor(i / 4))));

/** The matrix as doubles (for the CPU maths and the shader's mat4). */
export const ratMatToNumbers = (m: RatMat4): Mat4 => Object.freeze(m.map(ratToNumber));

/** The smallest common denominator and the integer numerators over it (so ⅙ can go outside M). */
export function ratCommonDenominator(m: readonly Rational[]): { numerators: bigint[]; denominator: bigint } {
  const denominator = m.reduce((l, x) => (l / gcd(l, x.den)) * x.den, 1n);
  return { numerators: m.map((x) => (x.num * denominator) / x.den), denominator };
}

/** row · M for a rational row 4-vector (the weights of G's rows in p(0), p′(1), …). */
export function ratRowTimes(row: readonly Rational[], m: RatMat4): Rational[] {
  return [0, 1, 2, 3].map((c) => row.reduce((s, x, k) => ratAdd(s, ratMul(x, at(m, k, c))), RAT_ZERO));
}

/** M · column for a rational column 4-vector. */
export function ratTimesColumn(m: RatMat4, col: readonly Rational[]): Rational[] {
  return [0, 1, 2, 3].map((r) => col.reduce((s, x, k) => ratAdd(s, ratMul(at(m, r, k), x)), RAT_ZERO));
}
