/**
 * The moving marks' split (render/markSplit.ts): the first change of t draws whole, the next ones
 * hand the canvas a base with the moving marks transparent and every other mark as the list has
 * it; a later mark a moving one reaches joins the layer (paint order); anything else that changes
 * draws whole. Pure: display lists made from the app's state.
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../src/math/space';
import { createDisplayList, type DisplayList, fillDisplayList, MARK_FLOATS } from '../../../src/model/display/display';
import { MARK_FIELD } from '../../../src/model/display/displayMarks';
import type { AppState } from '../../../src/model/state/intents';
import { defaultScene, WORLD_FRAME } from '../../../src/model/state/scene';
import { initialState, reduce } from '../../../src/model/state/store';
import { createMarkSplit, segmentDistance } from '../../../src/render/markSplit';

const view = fitView(WORLD_FRAME, 1000, 700, 1);
const atT = (s: AppState, u: number): AppState => reduce(s, { type: 'setU', u });
const alpha = (l: DisplayList, i: number) => l.marks[i * MARK_FLOATS + MARK_FIELD.alpha] ?? 0;

describe('the moving marks’ split', () => {
  it('draws the first change of t whole, then the base; only p(t) and p′(t) move', () => {
    const list = createDisplayList();
    const split = createMarkSplit();
    let s = atT(initialState(defaultScene()), 0.4);
    expect(split.split(fillDisplayList(list, s, view), view)).toBe(list);
    s = atT(s, 0.41);
    expect(split.split(fillDisplayList(list, s, view), view), 'one change: whole').toBe(list);
    s = atT(s, 0.42);
    const base = split.split(fillDisplayList(list, s, view), view);
    expect(base).not.toBe(list);
    expect(split.on).toBe(true);
    const moving = Array.from(split.moving.subarray(0, split.count));
    // p(t), the last mark, and the arrow p′(t) at it
    expect(moving).toContain(list.markCount - 1);
    expect(moving.length).toBe(2);
    for (let i = 0; i < list.markCount; i++) {
      if (moving.includes(i)) expect(alpha(base, i)).toBe(0);
      else
        expect(Array.from(base.marks.subarray(i * MARK_FLOATS, (i + 1) * MARK_FLOATS))).toEqual(
          Array.from(list.marks.subarray(i * MARK_FLOATS, (i + 1) * MARK_FLOATS)),
        );
    }
    expect((split.box[2] ?? 0) > (split.box[0] ?? 0)).toBe(true);
    // Another change than t's (p0 moves the curve) draws whole.
    s = reduce(s, { type: 'setEntry', key: 'p0', value: [-1.3, 0.2] });
    expect(split.split(fillDisplayList(list, s, view), view)).toBe(list);
    expect(split.on).toBe(false);
  });

  it('takes a later mark that p′(t) reaches into the layer, so it stays over it', () => {
    const list = createDisplayList();
    const split = createMarkSplit();
    let s = initialState(defaultScene());
    for (const u of [0.9, 0.91, 0.92, 0.97, 0.98, 0.99, 1]) {
      s = atT(s, u);
      split.split(fillDisplayList(list, s, view), view);
    }
    expect(split.on).toBe(true);
    // Near t = 1 p(t) sits on p1's disc and p′(t) on the arrow p′1: more than the two move layers.
    expect(split.count).toBeGreaterThan(2);
  });

  it('measures segment distances', () => {
    expect(segmentDistance(0, 0, 2, 0, 1, -1, 1, 1)).toBe(0);
    expect(segmentDistance(0, 0, 1, 0, 0, 2, 1, 2)).toBe(2);
    expect(segmentDistance(0, 0, 0, 0, 3, 4, 3, 4)).toBe(5);
  });
});
