/** The exact-entry grammar and the basis choices: registered, cardinal(s), typed. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { basisById, cardinalBasis } from '../../../../src/math/basis';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { ratInvert4, ratMatrix, ratOf } from '../../../../src/math/rational';
import {
  cardinalChoice,
  choiceExact,
  customChoice,
  customChoiceFromNumbers,
  ENTRY_RANGE,
  exactText,
  impliedRoles,
  REGISTERED_CHOICES,
  readExact,
  registeredChoice,
  SINGULAR_MESSAGE,
} from '../../../../src/model/bases/basisChoice';

const WIDE = { min: -Infinity, max: Infinity };

describe('exact entries', () => {
  it('read decimals and fractions exactly', () => {
    expect(readExact('-1/2', ENTRY_RANGE)).toEqual({ ok: true, value: { num: -1n, den: 2n } });
    expect(readExact('4/6', ENTRY_RANGE)).toEqual({ ok: true, value: { num: 2n, den: 3n } });
    expect(readExact('0.1', ENTRY_RANGE)).toEqual({ ok: true, value: { num: 1n, den: 10n } });
    expect(readExact('3', ENTRY_RANGE)).toEqual({ ok: true, value: { num: 3n, den: 1n } });
  });

  it('refuse what the grammar does not allow, with a sentence', () => {
    for (const bad of ['1/0', '+1', '.5', '1/-2', '1/2/3', '1 /2', '½', '', '0x1', 'Infinity', '1e-400'])
      expect(readExact(bad, ENTRY_RANGE).ok, bad).toBe(false);
    const r = readExact('1/0', ENTRY_RANGE);
    expect(!r.ok && r.errors[0]).toMatch(/divides by 0/);
    const far = readExact('2001/2', ENTRY_RANGE);
    expect(!far.ok && far.errors[0]).toBe('2001/2 is outside ±1 000');
    expect(readExact('1'.repeat(33), WIDE).ok).toBe(false);
  });

  it('never throw, whatever the text (fuzz)', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 40 }), (s) => void readExact(s, ENTRY_RANGE)),
      { numRuns: 2000 },
    );
    const alphabet = fc.constantFrom(...'0123456789-/.eE+'.split(''));
    fc.assert(
      fc.property(fc.array(alphabet, { maxLength: 32 }), (cs) => void readExact(cs.join(''), ENTRY_RANGE)),
      { numRuns: 2000 },
    );
  });

  it('write the shortest text that reads back exactly, never longer than what was read or 21 digits (property)', () => {
    const digits = (n: number) => fc.stringMatching(new RegExp(`^[0-9]{1,${n}}$`));
    const decimal = fc
      .tuple(fc.boolean(), digits(8), fc.option(digits(8)), fc.option(fc.integer({ min: -30, max: 30 })))
      .map(([neg, w, f, e]) => `${neg ? '-' : ''}${w}${f === null ? '' : `.${f}`}${e === null ? '' : `e${e}`}`);
    const fraction = fc.tuple(fc.boolean(), digits(12), digits(12)).map(([neg, n, d]) => `${neg ? '-' : ''}${n}/${d}`);
    fc.assert(
      fc.property(fc.oneof(decimal, fraction), (text) => {
        const r = readExact(text, WIDE);
        if (!r.ok) return;
        const written = exactText(r.value);
        expect(written.length).toBeLessThanOrEqual(Math.max(text.length, 21));
        expect(readExact(written, WIDE)).toEqual(r);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('basis choices', () => {
  it('registered choices carry the registry’s exact matrix, rows and roles', () => {
    for (const c of REGISTERED_CHOICES) {
      const b = basisById(c.id === 'custom' ? 'hermite' : c.id);
      expect(c.matrix, c.id).toEqual(b.matrix);
      expect(c.numerators, c.id).toEqual(b.numerators);
      expect(c.rows).toEqual(b.rows);
      expect(choiceExact(c)).toEqual(ratMatrix(b.numerators, b.denominator));
    }
    expect(REGISTERED_CHOICES.map((c) => c.id)).not.toContain('linear');
    expect(JSON.parse(JSON.stringify(registeredChoice('bspline')))).toEqual(registeredChoice('bspline'));
  });

  it('cardinal: s = 1/2 is Catmull-Rom; s = 0 and s out of −1 … 2 are refused', () => {
    const half = cardinalChoice({ num: 1n, den: 2n });
    expect(half.ok && half.value.matrix).toEqual(basisById('catmull-rom').matrix);
    const third = cardinalChoice({ num: 1n, den: 3n });
    expect(third.ok && third.value.matrix).toEqual(cardinalBasis(1, 3).matrix);
    expect(third.ok && third.value.name).toBe('Cardinal (s = 1/3)');
    // 15-digit parts: entries such as −1876543210987650/999999999999997 are 33 characters long
    const [n, d] = [123456789012344, 999999999999997];
    const fine = cardinalChoice({ num: BigInt(n), den: BigInt(d) });
    expect(fine.ok && Math.max(...fine.value.entries.map((e) => e.length))).toBeGreaterThan(32);
    expect(fine.ok && choiceExact(fine.value)).toEqual(ratMatrix(cardinalBasis(n, d).numerators, d));
    const zero = cardinalChoice({ num: 0n, den: 1n });
    expect(!zero.ok && zero.errors[0]).toMatch(/singular/);
    const far = cardinalChoice({ num: 5n, den: 2n });
    expect(!far.ok && far.errors[0]).toBe('s: 2.5 is outside −1 … 2.');
  });

  it('the cardinal M is singular exactly at s = 0; choices need |s| ≥ 1/100 (property)', () => {
    fc.assert(
      fc.property(fc.integer({ min: -1000, max: 2000 }), (k) => {
        const b = cardinalBasis(k, 1000);
        expect(ratInvert4(ratMatrix(b.numerators, b.denominator)) === null).toBe(k === 0);
        const s = ratOf(k, 1000);
        expect(s && cardinalChoice(s).ok).toBe(Math.abs(k) >= 10);
      }),
    );
    const tiny = cardinalChoice({ num: 1n, den: 1000n });
    expect(!tiny.ok && tiny.errors[0]).toMatch(/^s: 0\.001 is too close to 0: \|s\| must be at least 1\/100/);
  });

  it('a singular typed matrix is refused with the sentence, the registry’s Hermite accepted', () => {
    const singular = customChoice(ratMatrix(basisById('linear').numerators, 1));
    expect(singular).toEqual({ ok: false, errors: [SINGULAR_MESSAGE] });
    const h = customChoice(ratMatrix(HERMITE_MATRIX, 1));
    expect(h.ok && h.value.roles).toEqual(['point', 'point', 'vector', 'vector']);
    expect(h.ok && h.value.rows).toEqual(['G0', 'G1', 'G2', 'G3']);
  });

  it('a non-finite or out-of-range typed number is refused, naming the entry', () => {
    const m = [...HERMITE_MATRIX];
    m[5] = Number.NaN;
    const r = customChoiceFromNumbers(m);
    expect(!r.ok && r.errors[0]).toMatch(/^M row 2, column 2 is not a finite number/);
    m[5] = 5000;
    const far = customChoiceFromNumbers(m);
    expect(!far.ok && far.errors[0]).toBe('M row 2, column 2: 5000 is outside ±1 000.');
    m[5] = 0.1;
    const ok = customChoiceFromNumbers(m);
    expect(ok.ok && ok.value.entries[5]).toBe('0.1');
  });

  it('roles implied by M: r = M⁻¹·[0 0 0 1]ᵀ (Hermite p p v v, monomial v v v p, B-spline all points)', () => {
    const roles = (id: 'hermite' | 'monomial' | 'bspline') => {
      const b = basisById(id);
      return impliedRoles(ratMatrix(b.numerators, b.denominator));
    };
    expect(roles('hermite')).toEqual({ roles: ['point', 'point', 'vector', 'vector'], affine: true });
    expect(roles('monomial')).toEqual({ roles: basisById('monomial').roles, affine: true });
    expect(roles('bspline')?.roles).toEqual(['point', 'point', 'point', 'point']);
    const doubled = ratMatrix(
      HERMITE_MATRIX.map((v, i) => (i % 4 === 0 ? 2 * v : v)),
      1,
    );
    expect(impliedRoles(doubled)?.affine).toBe(false);
  });
});
