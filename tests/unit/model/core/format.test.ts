import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatNumber, formatPoint, MINUS } from '../../../../src/model/core/format';
import { parseNumber, readTyped, typedLiteral } from '../../../../src/model/core/number';

describe('formatNumber', () => {
  it('uses U+2212, fixed decimals, and never shows −0.00, NaN or Infinity', () => {
    expect(formatNumber(-1.5)).toBe(`${MINUS}1.50`);
    expect(formatNumber(-0.001)).toBe('0.00');
    expect(formatNumber(Number.NaN)).toBe('—');
    expect(formatNumber(Number.POSITIVE_INFINITY)).toBe('—');
    expect(formatPoint([0.5, -2])).toBe(`(0.50, ${MINUS}2.00)`);
  });
});

describe('parseNumber', () => {
  it('accepts what people type', () => {
    expect(parseNumber(' -1.25 ')).toBe(-1.25);
    expect(parseNumber(`${MINUS}3`)).toBe(-3);
    expect(parseNumber('+.5')).toBe(0.5);
    expect(parseNumber('2,5')).toBe(2.5);
    expect(parseNumber('1e3')).toBe(1000);
    expect(parseNumber('-0')).toBe(0);
    expect(parseNumber('5.')).toBe(5);
    expect(parseNumber('-.5')).toBe(-0.5);
  });

  it('goes through the link grammar, so a typed value that underflows or overflows is refused with the limit', () => {
    expect(parseNumber('1e-400')).toBeNull(); // not silently 0
    expect(readTyped('1e-400')).toEqual({
      ok: false,
      errors: [`1e${MINUS}400 is too close to 0 to be stored (the smallest is about 5e${MINUS}324); write 0`],
    });
    expect(readTyped(`${MINUS}2e6`)).toEqual({ ok: false, errors: [`${MINUS}2e6 is outside ±1 000 000`] });
    expect(readTyped('1e400')).toEqual({ ok: false, errors: ['1e400 is outside ±1 000 000'] });
    expect(readTyped('0x10')).toEqual({ ok: false, errors: ['“0x10” is not a number'] });
  });

  it('takes fractions as the Type-M grid does: 1/3, −1/2, +3/4, 2 / 8; refuses 1/0 and out-of-range ones', () => {
    expect(parseNumber('1/3')).toBe(1 / 3);
    expect(parseNumber(`${MINUS}1/2`)).toBe(-0.5);
    expect(parseNumber('-1/2')).toBe(-0.5);
    expect(parseNumber('+3/4')).toBe(0.75);
    expect(parseNumber(' 2 / 8 ')).toBe(0.25);
    expect(parseNumber('-0/5')).toBe(0);
    expect(Object.is(parseNumber('-0/5'), -0)).toBe(false);
    expect(readTyped('1/0')).toEqual({ ok: false, errors: ['1/0 divides by 0'] });
    expect(readTyped('3000000/2')).toEqual({ ok: false, errors: ['3000000/2 is outside ±1 000 000'] });
    expect(readTyped('3/2', 1)).toEqual({ ok: false, errors: ['3/2 is outside ±1'] });
    for (const bad of ['1/', '/2', '1/2/3', '1.5/2', '1/-2', '1//2']) expect(parseNumber(bad), bad).toBeNull();
  });

  it('rejects non-numbers, NaN, Infinity, huge values and long strings', () => {
    for (const bad of [
      '',
      'abc',
      'NaN',
      'Infinity',
      '-Infinity',
      '1e7',
      '1.2.3',
      '<script>',
      '0x10',
      '1 2',
      '9'.repeat(80),
    ]) {
      expect(parseNumber(bad), bad).toBeNull();
    }
  });

  it('never throws and only returns finite numbers within the limit (10 000 strings)', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 100 }), (s) => {
        const v = parseNumber(s);
        expect(v === null || (Number.isFinite(v) && Math.abs(v) <= 1e6)).toBe(true);
      }),
      { numRuns: 10_000 },
    );
  });

  it('round-trips what formatNumber shows', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e5, max: 1e5, noNaN: true }), (x) => {
        const shown = formatNumber(x, 2);
        expect(parseNumber(shown)).toBeCloseTo(Number(x.toFixed(2)), 9);
      }),
    );
  });
});

describe('typedLiteral', () => {
  it('writes what a person types as the grammar does', () => {
    expect(typedLiteral(' \u22122 ')).toBe('-2');
    expect(typedLiteral('\u20130.5')).toBe('-0.5');
    expect(typedLiteral('2,5')).toBe('2.5');
    expect(typedLiteral('1,000.5')).toBe('1,000.5'); // a comma beside a dot is not a decimal comma
    expect(typedLiteral('+.5')).toBe('0.5');
    expect(typedLiteral('5.')).toBe('5');
    expect(typedLiteral('-1/2')).toBe('-1/2');
  });
});
