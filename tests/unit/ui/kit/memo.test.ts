import fc from 'fast-check';
import { describe, expect, expectTypeOf, it } from 'vitest';
import { createMemo, MEMO_INPUTS, type MemoInputs } from '../../../../src/ui/kit/memo';

// A small pool of values, so that generated inputs often repeat an identity: shared objects (the
// same scene twice), look-alike fresh objects (equal by structure, not by identity), and the
// numbers where Object.is and === disagree (NaN, ±0).
const shared = [{ id: 'a' }, { id: 'b' }, [1, 2]];
const arbValue: fc.Arbitrary<unknown> = fc.oneof(
  fc.constantFrom<unknown>(...shared),
  fc.constantFrom<unknown>(undefined, null, 0, -0, 1, Number.NaN, '', 'lecture', true, false),
  fc.constant(null).map(() => ({ id: 'a' })),
);
const arbInputs = fc.array(arbValue, { maxLength: MEMO_INPUTS });

type Op =
  | { op: 'changed' | 'differs' | 'remember'; inputs: unknown[] }
  | { op: 'last'; index: number }
  | { op: 'forget' };
const arbOp: fc.Arbitrary<Op> = fc.oneof(
  { weight: 4, arbitrary: fc.record({ op: fc.constant('changed' as const), inputs: arbInputs }) },
  fc.record({ op: fc.constantFrom('differs' as const, 'remember' as const), inputs: arbInputs }),
  fc.record({ op: fc.constant('last' as const), index: fc.nat(MEMO_INPUTS - 1) }),
  fc.constant({ op: 'forget' as const }),
);

/** The inputs as the memo's six positional parameters (missing ones are undefined). */
const six = (xs: unknown[]): MemoInputs => [xs[0], xs[1], xs[2], xs[3], xs[4], xs[5]];

describe('a memo of inputs compared by identity', () => {
  it('answers as a list of the last inputs would, whatever the sequence of questions', () => {
    fc.assert(
      fc.property(fc.array(arbOp, { maxLength: 40 }), (ops) => {
        const memo = createMemo<MemoInputs>();
        let model: unknown[] | null = null; // the last inputs remembered, or none
        const differ = (xs: unknown[]) => model === null || six(xs).some((x, i) => !Object.is(x, model?.[i]));
        for (const o of ops) {
          if (o.op === 'changed') {
            const expected = differ(o.inputs);
            expect(memo.changed(...six(o.inputs))).toBe(expected);
            if (expected) model = six(o.inputs);
          } else if (o.op === 'differs') {
            expect(memo.differs(...six(o.inputs))).toBe(differ(o.inputs));
          } else if (o.op === 'remember') {
            memo.remember(...six(o.inputs));
            model = six(o.inputs);
          } else if (o.op === 'last') {
            expect(Object.is(memo.last(o.index), model?.[o.index])).toBe(true);
          } else {
            memo.forget();
            model = null;
          }
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('always answers the first question yes, and the same inputs again no', () => {
    fc.assert(
      fc.property(arbInputs, (xs) => {
        const memo = createMemo<MemoInputs>();
        expect(memo.differs(...six(xs))).toBe(true);
        expect(memo.changed(...six(xs))).toBe(true);
        expect(memo.changed(...six(xs))).toBe(false);
        expect(memo.differs(...six(xs))).toBe(false);
      }),
    );
  });

  it('tells one input changed, at any position, from none', () => {
    fc.assert(
      fc.property(arbInputs, fc.nat(MEMO_INPUTS - 1), (xs, i) => {
        const memo = createMemo<MemoInputs>();
        memo.changed(...six(xs));
        const ys = six(xs);
        ys[i] = { fresh: true }; // a new object is unlike anything remembered
        expect(memo.changed(...ys)).toBe(true);
        expect(memo.changed(...ys)).toBe(false);
      }),
    );
  });

  it('compares by identity: a look-alike object is a change, NaN is NaN, −0 is not 0', () => {
    const memo = createMemo<[object, number]>();
    const scene = { t: 0.5 };
    expect(memo.changed(scene, Number.NaN)).toBe(true);
    expect(memo.changed(scene, Number.NaN)).toBe(false);
    expect(memo.changed({ t: 0.5 }, Number.NaN)).toBe(true);
    const memo0 = createMemo<[number]>();
    memo0.changed(0);
    expect(memo0.changed(-0)).toBe(true);
  });

  it('asks without remembering, remembers without asking, and forgets', () => {
    const memo = createMemo<[string, number]>();
    expect(memo.last(0)).toBeUndefined();
    memo.remember('lecture', 1);
    expect(memo.differs('lecture', 2)).toBe(true);
    expect(memo.differs('lecture', 2)).toBe(true); // differs did not remember 2
    expect(memo.changed('lecture', 1)).toBe(false);
    expect(memo.last(0)).toBe('lecture');
    expect(memo.last(1)).toBe(1);
    memo.forget();
    expect(memo.last(0)).toBeUndefined();
    expect(memo.changed('lecture', 1)).toBe(true);
  });

  it('types its inputs: a missing or mistyped input does not compile', () => {
    const memo = createMemo<[string, number]>();
    // checked by tsc; never run, so no memo remembers the mistyped inputs
    const wrong = () => {
      // @ts-expect-error one input short
      memo.changed('lecture');
      // @ts-expect-error a number where a string is remembered
      memo.changed(1, 1);
    };
    expect(wrong).toBeTypeOf('function');
    expectTypeOf(memo.last(0)).toEqualTypeOf<string | undefined>();
    expectTypeOf(memo.last(1)).toEqualTypeOf<number | undefined>();
  });
});
