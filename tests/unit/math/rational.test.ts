/** Exact rationals: reduction, decimals read and written exactly, and exact 4×4 inversion. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BASES } from '../../../src/math/basis';
import { HERMITE_MATRIX, hermiteConditions } from '../../../src/math/hermite';
import {
  RAT_ONE,
  RAT_ZERO,
  ratCommonDenominator,
  ratDecimalText,
  ratEquals,
  ratFromDecimal,
  ratFromNumber,
  ratInvert4,
  ratMatMul,
  ratMatrix,
  ratOf,
  ratToNumber,
} from '../../../src/math/rational';

const identity = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => (r === c ? RAT_ONE : RAT_ZERO)));

describe('rationals', () => {
  it('are reduced with a positive denominator; a zero denominator is no rational', () => {
    expect(ratOf(6, -4)).toEqual({ num: -3n, den: 2n });
    expect(ratOf(0, 5)).toEqual({ num: 0n, den: 1n });
    expect(ratOf(1, 0)).toBeNull();
  });

  it('read decimals exactly: 0.1 is 1/10, −1.25e−3 is −1/800', () => {
    expect(ratFromDecimal('0.1')).toEqual({ num: 1n, den: 10n });
    expect(ratFromDecimal('-1.25e-3')).toEqual({ num: -1n, den: 800n });
    expect(ratFromDecimal('15e2')).toEqual({ num: 1500n, den: 1n });
    expect(ratFromDecimal('0x1')).toBeNull();
    expect(ratFromNumber(Number.NaN)).toBeNull();
  });

  it('a double goes to its shortest decimal and back to the same double (property)', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 }), (v) => {
        const r = ratFromNumber(v);
        expect(r).not.toBeNull();
        if (r) expect(ratToNumber(r)).toBe(v + 0);
      }),
      { numRuns: 500 },
    );
  });

  it('write terminating decimals shortest and exactly (property: text → rational → same rational)', () => {
    expect(ratDecimalText({ num: 1n, den: 4n })).toBe('0.25');
    expect(ratDecimalText({ num: -3n, den: 20000000n })).toBe('-15e-8');
    expect(ratDecimalText({ num: 1500n, den: 1n })).toBe('1500');
    expect(ratDecimalText({ num: 1n, den: 3n })).toBeNull();
    fc.assert(
      fc.property(fc.bigInt({ min: -(10n ** 12n), max: 10n ** 12n }), fc.nat(30), fc.nat(30), (n, a, b) => {
        const r = ratOf(n, 2n ** BigInt(a) * 5n ** BigInt(b));
        if (!r) return;
        const text = ratDecimalText(r);
        expect(text).not.toBeNull();
        expect(ratFromDecimal(text ?? '')).toEqual(r);
      }),
    );
  });

  it('invert the Hermite matrix exactly to the lecture’s conditions matrix', () => {
    const inv = ratInvert4(ratMatrix(HERMITE_MATRIX, 1));
    expect(inv?.map(ratToNumber)).toEqual([...hermiteConditions()]);
  });

  it('invert every registered invertible basis exactly: M · M⁻¹ = I; linear is singular', () => {
    for (const b of BASES) {
      const m = ratMatrix(b.numerators, b.denominator);
      const inv = ratInvert4(m);
      if (b.id === 'linear') expect(inv).toBeNull();
      else expect(inv && ratMatMul(m, inv).every((x, i) => ratEquals(x, identity[i] ?? RAT_ZERO)), b.id).toBe(true);
    }
  });

  it('invert random integer matrices exactly or call them singular (property)', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -3, max: 3 }), { minLength: 16, maxLength: 16 }), (ns) => {
        const m = ratMatrix(ns, 1);
        const inv = ratInvert4(m);
        if (inv) expect(ratMatMul(inv, m).every((x, i) => ratEquals(x, identity[i] ?? RAT_ZERO))).toBe(true);
        else {
          // singular: some non-zero combination of the columns vanishes; the float inverse agrees
          const det = Math.abs(determinant(ns));
          expect(det).toBe(0);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('find the common denominator (the ⅙ of the B-spline)', () => {
    const b = BASES.find((x) => x.id === 'bspline');
    const m = ratMatrix(b?.numerators ?? [], b?.denominator ?? 1);
    const c = ratCommonDenominator(m);
    expect(c.denominator).toBe(6n);
    expect(c.numerators.map(Number)).toEqual(b?.numerators);
  });
});

/** Laplace expansion, integers only: exact. */
function determinant(m: readonly number[], n = 4): number {
  if (n === 1) return m[0] ?? 0;
  let d = 0;
  for (let c = 0; c < n; c++) {
    const minor: number[] = [];
    for (let r = 1; r < n; r++) for (let k = 0; k < n; k++) if (k !== c) minor.push(m[r * n + k] ?? 0);
    d += (c % 2 === 0 ? 1 : -1) * (m[c] ?? 0) * determinant(minor, n - 1);
  }
  return d;
}
