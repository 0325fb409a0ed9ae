/**
 * The moving marks' split (render/markSplit.ts): the first change of t draws whole, the next ones
 * hand the canvas a base with the moving marks transparent and every other mark as the list has
 * it; a later mark a moving one reaches joins the layer (paint order); anything else that changes
 * draws whole. Pure: display lists made from the app's state.
 */
import { describe, expect, it } from 'vitest';
import { fitView, worldToCss } from '../../../src/math/space';
import { HERMITE_CHOICE } from '../../../src/model/bases/basisChoice';
import { NO_OVERLAYS, withOverlays } from '../../../src/model/derivatives/overlays';
import { createDisplayList, type DisplayList, fillDisplayList, MARK_FLOATS } from '../../../src/model/display/display';
import { MARK_FIELD } from '../../../src/model/display/displayMarks';
import { splineOf } from '../../../src/model/spline/spline';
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

  it('with the osculating circle on: the circle moves with t in the layer, the base has it off, and the marks its ring reaches join', () => {
    const list = createDisplayList();
    const split = createMarkSplit();
    let s: AppState = { ...initialState(defaultScene()), overlays: withOverlays(NO_OVERLAYS, { osc: true }) };
    for (const u of [0.3, 0.31, 0.32]) {
      s = atT(s, u);
      split.split(fillDisplayList(list, s, view), view);
    }
    s = atT(s, 0.33);
    const base = split.split(fillDisplayList(list, s, view), view);
    expect(list.overlays.osc.on, 'the list has its circle').toBe(true);
    expect(base, 'the base').not.toBe(list);
    expect(split.circle).toBe(true);
    expect(base.overlays.osc.on, 'the base has no circle').toBe(false);
    expect(base.overlays.comb, 'the rest of the overlays are the list’s').toBe(list.overlays.comb);
    // The box is the layer's marks' (their owner draws the ring apart, ui/canvas/markLayer.ts):
    // p(t) is in it, and it is smaller than the ring's box on the canvas.
    const [cx, cy] = worldToCss(view, [list.overlays.osc.cx, list.overlays.osc.cy]);
    const r = list.overlays.osc.r * view.cssPerUnit;
    const [px, py] = worldToCss(view, [
      list.marks[(list.markCount - 2) * MARK_FLOATS + MARK_FIELD.ax] ?? 0,
      list.marks[(list.markCount - 2) * MARK_FLOATS + MARK_FIELD.ay] ?? 0,
    ]);
    expect(split.box[0]).toBeLessThan(px);
    expect(split.box[2]).toBeGreaterThan(px);
    expect(split.box[1]).toBeLessThan(py);
    expect(split.box[3]).toBeGreaterThan(py);
    const area = (x0: number, y0: number, x1: number, y1: number) => Math.max(0, x1 - x0) * Math.max(0, y1 - y0);
    const ringBox = area(
      Math.max(0, cx - r),
      Math.max(0, cy - r),
      Math.min(view.cssWidth, cx + r),
      Math.min(view.cssHeight, cy + r),
    );
    expect(area(split.box[0] ?? 0, split.box[1] ?? 0, split.box[2] ?? 0, split.box[3] ?? 0)).toBeLessThan(ringBox);
    // Over a sweep of t: every mark the canvas keeps is clear of the ring and its centre disc
    // (its capsule, CSS px), and some frames take a mark the ring reaches into the layer.
    let joined = 0;
    for (let k = 0; k <= 60; k++) {
      s = atT(s, 0.34 + 0.01 * k);
      split.split(fillDisplayList(list, s, view), view);
      if (!split.on || !split.circle) continue;
      const o = list.overlays.osc;
      const [ox, oy] = worldToCss(view, [o.cx, o.cy]);
      const R = o.r * view.cssPerUnit;
      const layer = new Set(split.moving.subarray(0, split.count));
      for (let i = 0; i < list.markCount; i++) {
        const f = (j: number) => list.marks[i * MARK_FLOATS + j] ?? 0;
        if (f(MARK_FIELD.alpha) <= 0) continue;
        const [ax, ay] = worldToCss(view, [f(MARK_FIELD.ax), f(MARK_FIELD.ay)]);
        const [bx, by] = worldToCss(view, [f(MARK_FIELD.bx), f(MARK_FIELD.by)]);
        const rad = f(MARK_FIELD.radius) + f(MARK_FIELD.ring);
        const near = segmentDistance(ox, oy, ox, oy, ax, ay, bx, by) - rad;
        const far = Math.max(Math.hypot(ax - ox, ay - oy), Math.hypot(bx - ox, by - oy)) + rad;
        const reached = near <= o.dotCss || (near <= R + o.widthCss / 2 && far >= R - o.widthCss / 2);
        if (!reached) continue;
        expect(
          layer.has(i),
          `t = ${(0.34 + 0.01 * k).toFixed(2)}: mark ${i}, which the circle reaches, is in the layer`,
        ).toBe(true);
        if (i < list.markCount - 2) joined++; // not p(t) or p′(t), which move anyway
      }
    }
    expect(joined, 'marks the ring reached joined the layer').toBeGreaterThan(0);
    // t rests, another change: whole again, the circle back on the canvas
    s = reduce(s, { type: 'setEntry', key: 'p0', value: [-1.3, 0.2] });
    expect(split.split(fillDisplayList(list, s, view), view)).toBe(list);
    expect(split.circle).toBe(false);
  });

  it('Play along 1 000 knots: the refused split is tried again rarely, not every frame', () => {
    // The bench's Play scene (scripts/bench-spline.mjs splineScene): p(u) runs through the knots'
    // marks, so the layer would take hundreds of them and every try is refused.
    const knots = Array.from({ length: 1000 }, (_, i) => ({
      p: [-2 + (4 * i) / 999, 0.4 * Math.sin(i * 0.9)] as [number, number],
      in: [0, 0] as [number, number],
      out: [0, 0] as [number, number],
      join: 'C1' as const,
    }));
    const made = splineOf(knots, { kind: 'catmull-rom', alpha: 0.5 }, false);
    if (!made.ok) throw new Error(made.errors.join(' '));
    const wide = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, 1300, 760, 1);
    let s = initialState({ spline: made.value, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    const list = createDisplayList();
    const split = createMarkSplit();
    const frames = 120;
    for (let f = 0; f < frames; f++) {
      s = atT(s, 0.5 + 0.05 * f);
      expect(split.split(fillDisplayList(list, s, wide), wide), `frame ${f}`).toBe(list);
    }
    expect(split.on).toBe(false);
    // Refusals in a row wait 2, 4, 8 … 64 frames: about one try in twenty frames, not one a frame.
    expect(split.tries).toBeLessThanOrEqual(frames / 10);
    // Another scene is tried at once: the lecture's two knots split from their third frame.
    let lecture = atT(initialState(defaultScene()), 0.4);
    for (const u of [0.4, 0.41, 0.42]) {
      lecture = atT(lecture, u);
      split.split(fillDisplayList(list, lecture, view), view);
    }
    expect(split.on).toBe(true);
  });

  it('measures segment distances', () => {
    expect(segmentDistance(0, 0, 2, 0, 1, -1, 1, 1)).toBe(0);
    expect(segmentDistance(0, 0, 1, 0, 0, 2, 1, 2)).toBe(2);
    expect(segmentDistance(0, 0, 0, 0, 3, 4, 3, 4)).toBe(5);
  });
});
