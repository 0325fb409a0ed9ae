/**
 * The overlays keep a frame cheap (model/display/overlays.ts): the comb shares the curve's
 * memoised segments (so the GPU re-uploads nothing when only t moves), and the box is memoised
 * per curve, so moving t refills numbers only.
 */
import { describe, expect, it } from 'vitest';
import { fitView } from '../../../../src/math/space';
import { NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';

const view = fitView(WORLD_FRAME, 1000, 700, 1);

describe('display list overlays, shared', () => {
  it('moving t keeps the comb’s segments and the list’s overlay records; only the circle’s numbers change', () => {
    const base = initialState(defaultScene());
    const state = { ...base, overlays: withOverlays(NO_OVERLAYS, { comb: true, osc: true, bbox: true }) };
    const list = fillDisplayList(createDisplayList(), state, view);
    const { comb, osc, bbox } = list.overlays;
    const segs = comb.segments;
    const box = [bbox.x0, bbox.y0, bbox.x1, bbox.y1];
    const r = osc.r;
    fillDisplayList(list, { ...state, scene: { ...state.scene, u: 0.8 } }, view);
    expect(list.overlays.comb).toBe(comb);
    expect(list.overlays.osc).toBe(osc);
    expect(list.overlays.comb.segments).toBe(segs);
    expect([bbox.x0, bbox.y0, bbox.x1, bbox.y1]).toEqual(box);
    expect(osc.r).not.toBe(r);
  });
});
