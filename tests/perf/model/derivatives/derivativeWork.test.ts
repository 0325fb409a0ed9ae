/**
 * The Derivatives workspace's computations run only for what is shown, once per change of their
 * inputs (docs/performance.md, "Only what is on screen"): a drag frame with the workspace hidden
 * and the dots and overlays off computes no arc length, feature, dot or overlay; with them shown,
 * each runs once per new curve, and on a long spline only for the segments the drag changed.
 * Counted by wrapping the maths the model calls (the display list as a frame fills it); no timings.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { arcLengthOf } from '../../../../src/math/arcLength';
import { osculatingCircleInto } from '../../../../src/math/comb';
import { segmentFeatures, tightBoundsInto } from '../../../../src/math/features';
import { fitView } from '../../../../src/math/space';
import { equalLengthFill } from '../../../../src/math/splineArc';
import { withOverlays } from '../../../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { initialState, reduce } from '../../../../src/model/state/store';

vi.mock('../../../../src/math/arcLength', async (original) => {
  const m = await original<typeof import('../../../../src/math/arcLength')>();
  return { ...m, arcLengthOf: vi.fn(m.arcLengthOf) };
});
vi.mock('../../../../src/math/features', async (original) => {
  const m = await original<typeof import('../../../../src/math/features')>();
  return { ...m, segmentFeatures: vi.fn(m.segmentFeatures), tightBoundsInto: vi.fn(m.tightBoundsInto) };
});
vi.mock('../../../../src/math/splineArc', async (original) => {
  const m = await original<typeof import('../../../../src/math/splineArc')>();
  return { ...m, equalLengthFill: vi.fn(m.equalLengthFill) };
});
vi.mock('../../../../src/math/comb', async (original) => {
  const m = await original<typeof import('../../../../src/math/comb')>();
  return { ...m, osculatingCircleInto: vi.fn(m.osculatingCircleInto) };
});

const view = fitView(WORLD_FRAME, 1000, 700, 1);
const spies = { arcLengthOf, segmentFeatures, tightBoundsInto, equalLengthFill, osculatingCircleInto };

/** Calls of each wrapped computation while `run` fills display lists. */
function calls(run: () => void): Record<keyof typeof spies, number> {
  for (const f of Object.values(spies)) vi.mocked(f).mockClear();
  run();
  return {
    arcLengthOf: vi.mocked(arcLengthOf).mock.calls.length,
    segmentFeatures: vi.mocked(segmentFeatures).mock.calls.length,
    tightBoundsInto: vi.mocked(tightBoundsInto).mock.calls.length,
    equalLengthFill: vi.mocked(equalLengthFill).mock.calls.length,
    osculatingCircleInto: vi.mocked(osculatingCircleInto).mock.calls.length,
  };
}

afterEach(() => {
  for (const f of Object.values(spies)) vi.mocked(f).mockClear();
});

/** `frames` frames of a drag of p0 (a new curve each), each filling the list as the app's frame does. */
function dragP0(start: AppState, frames: number): AppState {
  const list = createDisplayList();
  let s = start;
  for (let i = 1; i <= frames; i++) {
    s = reduce(s, { type: 'setEntry', key: 'p0', value: [-1.5 + 0.03 * i, -0.2 + 0.02 * i] });
    fillDisplayList(list, s, view);
  }
  return s;
}

const lecture = () => initialState(defaultScene());
const none = { arcLengthOf: 0, segmentFeatures: 0, tightBoundsInto: 0, equalLengthFill: 0, osculatingCircleInto: 0 };

describe('derivative views: no work for what is not shown', () => {
  it('Hermite workspace, dots and overlays off: a drag computes no arc length, feature, dot or overlay', () => {
    expect(calls(() => dragP0(lecture(), 10))).toEqual(none);
  });

  it('overlays and dots left on in Explore are not drawn in a lecture step, so a drag there computes none of them', () => {
    let s = reduce(lecture(), { type: 'setDots', on: true, count: 64 });
    s = { ...s, overlays: withOverlays(s.overlays, { comb: true, osc: true, bbox: true }) };
    s = reduce(s, { type: 'setStep', step: 1 });
    expect(s.step).toBe(1);
    expect(calls(() => dragP0(s, 10))).toEqual(none);
  });
});

describe('derivative views: what is shown, once per change', () => {
  it('the dots (on, workspace hidden: they are on the canvas): one fill a new curve, none when only t moves', () => {
    const s = reduce(lecture(), { type: 'setDots', on: true, count: 64 });
    const dragged = calls(() => dragP0(s, 10));
    expect(dragged.equalLengthFill).toBe(10);
    expect(dragged.arcLengthOf).toBe(10); // the one segment, once a curve
    expect(dragged.segmentFeatures).toBe(10);
    const list = createDisplayList();
    fillDisplayList(list, s, view);
    const scrubbed = calls(() => {
      for (let k = 1; k <= 10; k++) fillDisplayList(list, reduce(s, { type: 'setU', u: k / 10 }), view);
    });
    expect(scrubbed).toEqual(none);
  });

  it('the osculating circle follows t, the box only the curve', () => {
    const s = { ...lecture(), overlays: withOverlays(lecture().overlays, { osc: true, bbox: true }) };
    const list = createDisplayList();
    fillDisplayList(list, s, view);
    const scrubbed = calls(() => {
      for (let k = 1; k <= 10; k++) fillDisplayList(list, reduce(s, { type: 'setU', u: k / 10 }), view);
    });
    expect(scrubbed).toEqual({ ...none, osculatingCircleInto: 10 });
    const dragged = calls(() => dragP0(s, 10));
    expect(dragged.osculatingCircleInto).toBe(10);
    expect(dragged.tightBoundsInto).toBe(10);
    expect(dragged.arcLengthOf).toBe(10);
  });

  it('a 40-segment spline, Derivatives shown: a knot drag recomputes the segments it changed, not all 40', () => {
    const knots = Array.from({ length: 41 }, (_, i) => ({
      p: [-2 + i / 10, 0.6 * Math.sin(i * 0.9)] as const,
      in: [0, 0] as const,
      out: [0, 0] as const,
      join: 'C1' as const,
    }));
    const base = reduce(lecture(), { type: 'setWorkspace', workspace: 'derivatives' });
    let s: AppState = {
      ...base,
      scene: { ...base.scene, spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 }, knots }, u: 0.5 },
    };
    const list = createDisplayList();
    fillDisplayList(list, s, view);
    const frames = 5;
    const dragged = calls(() => {
      for (let i = 1; i <= frames; i++) {
        s = reduce(s, { type: 'spline', edit: { type: 'setKnot', knot: 20, role: 'p', value: [0, 0.1 * i] } });
        fillDisplayList(list, s, view);
      }
    });
    // Catmull-Rom: a knot moves its two segments and its neighbours' tangents, four segments
    expect(dragged.arcLengthOf).toBeGreaterThan(0);
    expect(dragged.arcLengthOf).toBeLessThanOrEqual(4 * frames);
    expect(dragged.segmentFeatures).toBe(dragged.arcLengthOf);
  });
});
