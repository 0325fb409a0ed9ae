/**
 * The embed's message reader: each well-shaped request is read, a well-shaped request with a bad
 * scene or step is refused (with the link reader's sentences), and every other value (wrong
 * type, wrong marker, extra or missing keys, bad ids, getters, arrays, class instances) is
 * ignored; a link too long is refused with its sentence. Fuzzed with fast-check.
 */
import fc from 'fast-check';
import { describe, expect, it, vi } from 'vitest';
import {
  EARLY_LIMIT,
  earlyOverflowReply,
  errorReply,
  exerciseReply,
  MAX_ID_LENGTH,
  MAX_MESSAGE_CHARS,
  messageTooLarge,
  readMessage,
  sceneReply,
} from '../../../../src/model/io/embedMessage';
import { MAX_LINK_LENGTH } from '../../../../src/model/io/link';

const RUNS = { numRuns: 2000 };
const kindOf = (data: unknown) => readMessage(data).kind;

describe('good requests', () => {
  it('reads each type, with and without an id', () => {
    expect(readMessage({ hermiteLab: 1, type: 'getScene' })).toEqual({
      kind: 'request',
      request: { type: 'getScene', id: null },
    });
    expect(readMessage({ hermiteLab: 1, type: 'getExercise', id: 'q1' })).toEqual({
      kind: 'request',
      request: { type: 'getExercise', id: 'q1' },
    });
    expect(readMessage({ hermiteLab: 1, type: 'setStep', id: 7, step: 3 })).toEqual({
      kind: 'request',
      request: { type: 'setStep', id: 7, step: 3 },
    });
    const r = readMessage({ hermiteLab: 1, type: 'setScene', link: '#p0=0,0&p1=1,1&t=0.25&step=2' });
    expect(r).toMatchObject({
      kind: 'request',
      request: {
        type: 'setScene',
        id: null,
        link: { step: 2, scene: { u: 0.25, spline: { knots: [{ p: [0, 0] }, { p: [1, 1] }] } } },
      },
    });
    expect(readMessage(Object.assign(Object.create(null), { hermiteLab: 1, type: 'getScene' })).kind).toBe('request');
  });

  it('refuses a bad scene or step with sentences naming the key, echoing the id', () => {
    expect(readMessage({ hermiteLab: 1, type: 'setScene', id: 'a', link: 't=2' })).toEqual({
      kind: 'refuse',
      id: 'a',
      errors: ['t: 2 is outside 0 … 1.'],
    });
    expect(readMessage({ hermiteLab: 1, type: 'setStep', step: 9 })).toEqual({
      kind: 'refuse',
      id: null,
      errors: ['step: 9 is outside 0 … 8.'],
    });
  });

  it('refuses a link too long (2 002 … 4 000 characters) with the link reader’s sentence, never silence', () => {
    for (const n of [MAX_LINK_LENGTH + 2, 3000, 4000]) {
      const link = `t=0.5&${'x'.repeat(n - 6)}`;
      const data = { hermiteLab: 1, type: 'setScene', id: 'x'.repeat(MAX_ID_LENGTH), link };
      expect(JSON.stringify(data).length, 'it fits in a message').toBeLessThanOrEqual(MAX_MESSAGE_CHARS);
      expect(readMessage(data)).toEqual({
        kind: 'refuse',
        id: 'x'.repeat(MAX_ID_LENGTH),
        errors: [
          `This link is ${n.toLocaleString('en').replace(',', ' ')} characters long; links of more than 2 000 characters are not read.`,
        ],
      });
    }
  });

  it('a request beyond the start-up queue is refused with an error echoing its id; anything else gets nothing', () => {
    const r = earlyOverflowReply({ hermiteLab: 1, type: 'getScene', id: 7 });
    expect(r).toMatchObject({ hermiteLab: 1, type: 'error', id: 7 });
    expect(r?.type === 'error' ? r.errors[0] : '').toContain(`${EARLY_LIMIT} messages waiting`);
    expect(earlyOverflowReply({ hermiteLab: 1, type: 'setStep', id: 'a', step: 99 })).toMatchObject({ id: 'a' });
    expect(earlyOverflowReply({ junk: 1 })).toBeNull();
    expect(earlyOverflowReply({ hermiteLab: 1, type: 'getScene', id: 'x'.repeat(MAX_MESSAGE_CHARS) })).toBeNull();
  });

  it('builds the answers', () => {
    expect(sceneReply('x', 't=0.5')).toEqual({ hermiteLab: 1, type: 'scene', id: 'x', link: 't=0.5' });
    expect(exerciseReply(null, 'loop', { pass: true, message: 'A loop.' })).toEqual({
      hermiteLab: 1,
      type: 'exercise',
      id: null,
      exercise: 'loop',
      pass: true,
      message: 'A loop.',
    });
    expect(exerciseReply(3, null, null)).toMatchObject({ pass: null, message: null, exercise: null });
    expect(errorReply(1, ['e.'])).toEqual({ hermiteLab: 1, type: 'error', id: 1, errors: ['e.'] });
  });
});

describe('everything else is ignored', () => {
  it('the near misses', () => {
    const good = { hermiteLab: 1, type: 'setStep', step: 2 };
    const bad: unknown[] = [
      null,
      undefined,
      1,
      'getScene',
      '{"hermiteLab":1,"type":"getScene"}',
      [good],
      { ...good, hermiteLab: '1' },
      { ...good, hermiteLab: true },
      { ...good, hermiteLab: 2 },
      { type: 'getScene' },
      { hermiteLab: 1 },
      { hermiteLab: 1, type: 'GetScene' },
      { hermiteLab: 1, type: 'toString' },
      { hermiteLab: 1, type: '__proto__' },
      { hermiteLab: 1, type: 'scene' }, // an answer, not a request
      { ...good, step: '2' },
      { ...good, step: 2.5 },
      { ...good, step: Number.NaN },
      { hermiteLab: 1, type: 'setStep' },
      { ...good, extra: 1 },
      { hermiteLab: 1, type: 'getScene', step: 1 },
      { hermiteLab: 1, type: 'getScene', link: '' },
      { hermiteLab: 1, type: 'setScene', link: 5 },
      { hermiteLab: 1, type: 'setScene' },
      { ...good, id: null },
      { ...good, id: 1.5 },
      { ...good, id: 2 ** 60 },
      { ...good, id: 'x'.repeat(MAX_ID_LENGTH + 1) },
      { ...good, id: {} },
      { ...good, [Symbol('s')]: 1 },
      Object.defineProperty({ hermiteLab: 1, type: 'getScene' }, 'id', { get: () => 'side effect', enumerable: true }),
      new (class {
        hermiteLab = 1;
        type = 'getScene';
      })(),
      new Date(),
      new Map([['hermiteLab', 1]]),
    ];
    for (const data of bad) expect(kindOf(data), String(JSON.stringify(data))).toBe('ignore');
  });

  it('objects built from near-miss keys and values are read exactly when the README says (fuzzed)', () => {
    const key = fc.oneof(fc.constantFrom('hermiteLab', 'type', 'id', 'step', 'link'), fc.string({ maxLength: 6 }));
    const value = fc.oneof(
      fc.constantFrom<unknown>(1, 2, 0, '1', true, null, 3, -1, 8, 9, 2.5, 'a', ''),
      fc.constantFrom<unknown>('setScene', 'setStep', 'getScene', 'getExercise', 'scene', 'SetStep'),
      fc.constantFrom<unknown>('t=0.5', 'step=2', 't=2', '#p0=0,0'),
      fc.anything(),
    );
    const types = ['setScene', 'setStep', 'getScene', 'getExercise'];
    // docs/embedding.md's rule, written independently of the reader.
    const shaped = (m: Record<string, unknown>): boolean => {
      if (m.hermiteLab !== 1 || typeof m.type !== 'string' || !types.includes(m.type)) return false;
      const extra = m.type === 'setScene' ? ['link'] : m.type === 'setStep' ? ['step'] : [];
      const allowed = ['hermiteLab', 'type', 'id', ...extra];
      if (Object.keys(m).some((k) => !allowed.includes(k)) || extra.some((k) => !(k in m))) return false;
      const id = m.id;
      if ('id' in m && !(typeof id === 'string' ? id.length <= 64 : Number.isSafeInteger(id))) return false;
      if (m.type === 'setStep') return Number.isInteger(m.step);
      if (m.type === 'setScene') return typeof m.link === 'string' && m.link.length <= 2001;
      return true;
    };
    fc.assert(
      fc.property(fc.dictionary(key, value, { maxKeys: 5 }), (m) => {
        expect(kindOf(m) !== 'ignore', JSON.stringify(m)).toBe(shaped(m));
      }),
      RUNS,
    );
  });

  it('a good request with one key added, removed or retyped is ignored (fuzzed)', () => {
    const goods = fc.constantFrom<Record<string, unknown>>(
      { hermiteLab: 1, type: 'getScene', id: 'a' },
      { hermiteLab: 1, type: 'getExercise', id: 1 },
      { hermiteLab: 1, type: 'setStep', id: 'b', step: 4 },
      { hermiteLab: 1, type: 'setScene', id: 2, link: 't=0.5' },
    );
    const junk = fc.oneof(fc.string(), fc.double(), fc.boolean(), fc.constant(null), fc.object(), fc.array(fc.nat()));
    const extraKey = fc
      .string({ maxLength: 8 })
      .filter((k) => !['hermiteLab', 'type', 'id', 'step', 'link'].includes(k));
    const mutated = fc.oneof(
      fc.tuple(goods, extraKey, junk).map(([g, k, v]) => ({ ...g, [k]: v })),
      fc.tuple(goods, fc.constantFrom('hermiteLab', 'type', 'step', 'link')).map(([g, k]) => {
        const out = { ...g };
        delete out[k];
        return Object.keys(out).length === Object.keys(g).length ? { ...out, hermiteLab: 0 } : out;
      }),
      fc
        .tuple(goods, fc.constantFrom('hermiteLab', 'type', 'id', 'step', 'link'), junk)
        // (an id may be either a string or a number: retyping it between those is still an id)
        .filter(
          ([g, k, v]) =>
            k in g && typeof v !== typeof g[k] && !(k === 'id' && (typeof v === 'number' || typeof v === 'string')),
        )
        .map(([g, k, v]) => ({ ...g, [k]: v })),
    );
    fc.assert(
      fc.property(mutated, (m) => {
        expect(kindOf(m), JSON.stringify(m)).toBe('ignore');
      }),
      RUNS,
    );
  });
});

describe('shape before size', () => {
  it('an own "__proto__" key is an extra key, not a way past the key check', () => {
    const data = JSON.parse('{"hermiteLab":1,"type":"getScene","__proto__":{"x":1}}');
    expect(kindOf(data)).toBe('ignore');
    const viaDefine = { hermiteLab: 1, type: 'setStep', step: 2 };
    Object.defineProperty(viaDefine, '__proto__', { value: null, enumerable: true });
    expect(kindOf(viaDefine)).toBe('ignore');
  });

  it('a 50 MB message is too large without being stringified', () => {
    const spy = vi.spyOn(JSON, 'stringify');
    try {
      const huge = { hermiteLab: 1, type: 'setScene', link: 'x'.repeat(50_000_000) };
      expect(messageTooLarge(huge)).toBe(true);
      expect(messageTooLarge({ hermiteLab: 1, type: 'getScene', nested: { a: 1 } })).toBe(true);
      expect(messageTooLarge(Object.fromEntries(Array.from({ length: 100 }, (_, i) => [`k${i}`, i])))).toBe(true);
      expect(spy).not.toHaveBeenCalled();
    } finally {
      spy.mockRestore();
    }
  });

  it('every request of ours is small enough, and a link at the limit still is', () => {
    expect(messageTooLarge({ hermiteLab: 1, type: 'getScene', id: 'q'.repeat(MAX_ID_LENGTH) })).toBe(false);
    expect(messageTooLarge({ hermiteLab: 1, type: 'setStep', id: 3, step: 2 })).toBe(false);
    const link = `#${'a'.repeat(MAX_LINK_LENGTH)}`;
    expect(messageTooLarge({ hermiteLab: 1, type: 'setScene', id: 'x', link })).toBe(false);
    expect(messageTooLarge({ hermiteLab: 1, type: 'setScene', link: 'x'.repeat(MAX_MESSAGE_CHARS) })).toBe(true);
  });
});
