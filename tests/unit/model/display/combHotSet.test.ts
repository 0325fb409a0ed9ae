/**
 * The comb's hot set (model/display/combHotSet.ts), the rule both renderers keep their comb layers
 * by: a drag's first frame makes the segments it changed hot, its next frames are steady, a change
 * elsewhere moves the hot set (the old hot segments leave it), and more than COMB_HOT_MAX changed
 * keep none hot.
 */
import { describe, expect, it } from 'vitest';
import { COMB_HOT_MAX, createCombHotSet } from '../../../../src/model/display/combHotSet';

const mark = (dirty: Uint8Array, ...segments: number[]) => {
  for (const i of segments) dirty[i] = 1;
};
const hotOf = (hot: Uint8Array) => [...hot.keys()].filter((i) => hot[i] === 1);

describe('the comb’s hot set', () => {
  it('a drag: its first frame makes the changed segments hot, the next ones are steady', () => {
    const s = createCombHotSet();
    expect(s.ensure(100)).toBe(true);
    expect(s.ensure(80)).toBe(false);
    mark(s.dirty, 49, 50, 51, 52);
    expect(s.scan(100)).toBe(4);
    expect(s.steady).toBe(false); // nothing was hot
    s.promote(100, 4);
    s.settle(100);
    expect([s.count, hotOf(s.hot)]).toEqual([4, [49, 50, 51, 52]]);
    mark(s.dirty, 50, 51);
    expect(s.scan(100)).toBe(2);
    expect(s.steady).toBe(true);
  });

  it('a change elsewhere moves the hot set: the old hot segments that did not change leave it', () => {
    const s = createCombHotSet();
    s.ensure(100);
    mark(s.dirty, 10, 11);
    s.promote(100, s.scan(100));
    s.settle(100);
    mark(s.dirty, 11, 12);
    expect(s.scan(100)).toBe(2);
    expect(s.steady).toBe(false); // 12 was not hot
    expect([10, 11, 12].map((i) => s.leaving(i))).toEqual([true, false, false]);
    s.promote(100, 2);
    expect(hotOf(s.hot)).toEqual([11, 12]);
  });

  it(`more than ${COMB_HOT_MAX} changed keep none hot; clear and a larger comb start with none`, () => {
    const s = createCombHotSet();
    s.ensure(100);
    mark(s.dirty, ...Array.from({ length: COMB_HOT_MAX }, (_, i) => i));
    s.promote(100, s.scan(100));
    expect(s.count).toBe(COMB_HOT_MAX);
    s.settle(100);
    mark(s.dirty, ...Array.from({ length: COMB_HOT_MAX + 1 }, (_, i) => 50 + i));
    s.promote(100, s.scan(100));
    expect([s.count, hotOf(s.hot)]).toEqual([0, []]);
    mark(s.dirty, 3);
    s.promote(100, s.scan(100));
    s.clear();
    expect([s.count, hotOf(s.hot)]).toEqual([0, []]);
    mark(s.dirty, 3);
    s.promote(100, s.scan(100));
    expect(s.ensure(200)).toBe(true);
    expect([s.count, hotOf(s.hot), hotOf(s.dirty)]).toEqual([0, [], []]);
  });
});
