/** The basis keys of a link: every rule of the grammar, fuzzed, and write → read = the same. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { conversionMatrix } from '../../../../src/math/basis';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { type Rational, ratOf } from '../../../../src/math/rational';
import {
  type BasisChoice,
  cardinalChoice,
  customChoice,
  REGISTERED_CHOICES,
  SINGULAR_MESSAGE,
} from '../../../../src/model/bases/basisChoice';
import type { Rows } from '../../../../src/model/bases/basisGeometry';
import { BASIS_KEYS, ROW_RANGE, readBasisKeys, rowsProblem, writeBasisKeys } from '../../../../src/model/io/basisLink';

const read = (pairs: Record<string, string>) => readBasisKeys(new Map(Object.entries(pairs)));
const errorsOf = (pairs: Record<string, string>): string[] => {
  const r = read(pairs);
  return r && !r.ok ? r.errors : [];
};
const G = '0,0;1,0;1,1;0,1';

describe('reading the basis keys', () => {
  it('says "no basis keys" for old links (they stay Hermite)', () => {
    expect(read({})).toBeNull();
    expect(read({ p0: '1,2', knots: '0,0;1,1' })).toBeNull();
  });

  it('reads each basis with its rows in its own order', () => {
    const r = read({ basis: 'bezier', g: G });
    expect(r?.ok && r.value.basis.id).toBe('bezier');
    expect(r?.ok && r.value.g).toEqual([
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ]);
    const c = read({ basis: 'cardinal', s: '1/3', g: G });
    expect(c?.ok && c.value.basis.s).toEqual({ num: 1, den: 3 });
    const d = read({ basis: 'cardinal', g: G });
    expect(d?.ok && d.value.basis.s).toEqual({ num: 1, den: 2 });
    const m = read({ basis: 'custom', M: '-1/2,3/2,-3/2,1/2,1,-5/2,2,-1/2,-1/2,0,1/2,0,0,1,0,0', g: G });
    expect(m?.ok && m.value.basis.matrix).toEqual(REGISTERED_CHOICES.find((x) => x.id === 'catmull-rom')?.matrix);
  });

  it('refuses with sentences naming the key and the limit', () => {
    expect(errorsOf({ g: G })).toEqual([
      'g needs basis=… (one of hermite, bezier, bspline, catmull-rom, cardinal, monomial, custom).',
    ]);
    expect(errorsOf({ basis: 'linear', g: G })[0]).toMatch(/^basis must be one of hermite, .*, not “linear”\.$/);
    expect(errorsOf({ basis: 'bezier' })).toEqual([
      "g is needed with basis=bezier: the segment's four rows x,y separated by “;”.",
    ]);
    expect(errorsOf({ basis: 'bezier', s: '1/2', g: G })[0]).toBe(
      's applies only to basis=cardinal, and this link has basis=bezier.',
    );
    expect(errorsOf({ basis: 'hermite', M: '1', g: G })[0]).toMatch(/^M applies only to basis=custom/);
    expect(errorsOf({ basis: 'custom', g: G })[0]).toMatch(/^M is needed with basis=custom/);
    expect(errorsOf({ basis: 'cardinal', s: '3', g: G })).toEqual(['s: 3 is outside −1 … 2.']);
    expect(errorsOf({ basis: 'cardinal', s: '0', g: G })[0]).toMatch(/^s: 0 makes both tangents zero/);
    expect(errorsOf({ basis: 'hermite', g: '0,0;1,0;1,1' })[0]).toMatch(
      /^g must be four points x,y .*\(p0, p1, p′0, p′1\), not 3\.$/,
    );
    expect(errorsOf({ basis: 'bezier', g: '0,0;1,0;1,2e9;0,1' })).toEqual(['g P2 y: 2e9 is outside ±1 000 000 000.']);
    expect(errorsOf({ basis: 'bezier', g: '0,0;1,0;1;0,1' })[0]).toMatch(/^g P2 must be two numbers/);
    expect(errorsOf({ basis: 'custom', M: '1,2,3', g: G })[0]).toMatch(/^M must be 16 numbers .*, not 3\.$/);
    expect(errorsOf({ basis: 'custom', M: '1/0,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1', g: G })[0]).toBe(
      'M row 1, column 1: 1/0 divides by 0.',
    );
  });

  it('refuses a singular M with the sentence that keeps the last good matrix', () => {
    expect(errorsOf({ basis: 'custom', M: '1,1,0,0,1,1,0,0,0,0,1,0,0,0,0,1', g: G })).toEqual([SINGULAR_MESSAGE]);
  });

  it('never throws, whatever the values (fuzz)', () => {
    const value = fc.oneof(
      fc.string({ maxLength: 60 }),
      fc.constantFrom(G, '1/3', '0', '-1/2,3/2', 'bezier', 'custom'),
    );
    fc.assert(
      fc.property(fc.dictionary(fc.constantFrom(...BASIS_KEYS, 'p0'), value), (pairs) => {
        const r = read(pairs);
        if (r && !r.ok) for (const e of r.errors) expect(e).toMatch(/\.$/);
      }),
      { numRuns: 1000 },
    );
  });
});

const coord = fc.double({ min: ROW_RANGE.min, max: ROW_RANGE.max, noNaN: true });
const rows: fc.Arbitrary<Rows> = fc.tuple(
  ...[0, 1, 2, 3].map(() => fc.tuple(coord, coord)),
) as unknown as fc.Arbitrary<Rows>;
const rational: fc.Arbitrary<Rational> = fc
  .tuple(fc.integer({ min: -30, max: 30 }), fc.integer({ min: 1, max: 12 }))
  .map(([n, d]) => ratOf(n, d) ?? { num: 0n, den: 1n });
const choice: fc.Arbitrary<BasisChoice> = fc.oneof(
  fc.constantFrom(...REGISTERED_CHOICES),
  fc
    .tuple(fc.integer({ min: -1000, max: 2000 }), fc.integer({ min: 1, max: 1000 }))
    .map(([n, d]) => cardinalChoice(ratOf(n, d * 1) ?? { num: 1n, den: 2n }))
    .filter((r) => r.ok)
    .map((r) => (r.ok ? r.value : (REGISTERED_CHOICES[0] as BasisChoice))),
  fc
    .array(rational, { minLength: 16, maxLength: 16 })
    .map(customChoice)
    .filter((r) => r.ok)
    .map((r) => (r.ok ? r.value : (REGISTERED_CHOICES[0] as BasisChoice))),
);

describe('writing the basis keys', () => {
  it('reads back to exactly the same basis and rows (property)', () => {
    fc.assert(
      fc.property(choice, rows, (basis, g) => {
        const pairs = writeBasisKeys({ basis, g });
        const values = new Map(pairs.map((p) => [p.slice(0, p.indexOf('=')), p.slice(p.indexOf('=') + 1)]));
        expect(readBasisKeys(values)).toEqual({ ok: true, value: { basis, g: g.map((p) => p.map((v) => v + 0)) } });
      }),
      { numRuns: 500 },
    );
  });

  it('writes the issue’s form', () => {
    const c = cardinalChoice({ num: 1n, den: 3n });
    if (!c.ok) throw new Error('cardinal 1/3');
    expect(
      writeBasisKeys({
        basis: c.value,
        g: [
          [0, 0],
          [1, 0],
          [1, -0],
          [0.5, 1e-7],
        ],
      }),
    ).toEqual(['basis=cardinal', 's=1/3', 'g=0,0;1,0;1,0;0.5,1e-7']);
  });
});

describe('the rows’ range', () => {
  it('holds every conversion of a ±1 000 000 Hermite segment into a registered or cardinal basis', () => {
    const norm = (m: readonly number[]): number => {
      const c = conversionMatrix(HERMITE_MATRIX, m) ?? [];
      let w = 0;
      for (let r = 0; r < 4; r++)
        w = Math.max(
          w,
          c.slice(4 * r, 4 * r + 4).reduce((s, v) => s + Math.abs(v), 0),
        );
      return w;
    };
    expect(Math.max(...REGISTERED_CHOICES.map((b) => norm(b.matrix)))).toBe(9); // monomial's B = −3p0 + 3p1 − 2p′0 − p′1
    for (const [n, d] of [
      [1, 100],
      [-1, 100],
      [-1, 1],
      [2, 1],
    ] as const) {
      const c = cardinalChoice({ num: BigInt(n), den: BigInt(d) });
      expect(c.ok && norm(c.value.matrix) * 1e6).toBeLessThanOrEqual(ROW_RANGE.max);
    }
    expect(cardinalChoice({ num: 1n, den: 101n }).ok).toBe(false);
  });

  it('rowsProblem says when converted rows leave the range', () => {
    expect(
      rowsProblem([
        [0, 0],
        [1, 1],
        [2, 2],
        [3, 3],
      ]),
    ).toBeNull();
    expect(
      rowsProblem([
        [0, 0],
        [1, 1],
        [2e9, 2],
        [3, 3],
      ]),
    ).toMatch(/last good basis is kept/);
    expect(
      rowsProblem([
        [0, 0],
        [1, 1],
        [Number.NaN, 2],
        [3, 3],
      ]),
    ).not.toBeNull();
  });
});
