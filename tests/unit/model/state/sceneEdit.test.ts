/**
 * Spline edits through the store: the lecture is the 2-knot spline, edits keep u on the same
 * point, refused edits keep the scene and say why, and the segment entries (p0, p1, p′0, p′1 of
 * the segment under u) edit the knots they come from.
 */

import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { MAX_KNOTS, splinePoint } from '../../../../src/model/spline/spline';
import {
  defaultScene,
  entryKnot,
  type Scene,
  sceneSegment,
  sceneT,
  segmentIndex,
} from '../../../../src/model/state/scene';
import { sceneEdit } from '../../../../src/model/state/sceneEdit';
import { createStore, initialState } from '../../../../src/model/state/store';
import { expectClosePoint } from '../../helpers';
import { arbManualSpline, splineFrom } from '../spline/splineArbitraries';

const sceneOf = (knots: [number, number][], u: number, rule = { kind: 'catmull-rom' as const, alpha: 0.5 }): Scene => ({
  spline: splineFrom(knots, rule),
  u,
  mode: 'hermite',
  basis: HERMITE_CHOICE,
});

describe('the lecture is the 2-knot spline', () => {
  it('the default scene is one segment whose entries are the knots’ point and tangents', () => {
    const s = defaultScene();
    expect(s.spline.knots).toHaveLength(2);
    expect(s.spline.rule.kind).toBe('manual');
    const g = sceneSegment(s);
    expect(g.p0).toEqual(s.spline.knots[0]?.p);
    expect(g.dp0).toEqual(s.spline.knots[0]?.out);
    expect(g.p1).toEqual(s.spline.knots[1]?.p);
    expect(g.dp1).toEqual(s.spline.knots[1]?.in);
    expect(sceneT(s)).toBe(s.u);
  });

  it('setEntry on the segment under u edits knot i (p0, p′0) and knot i + 1 (p1, p′1)', () => {
    const store = createStore(
      initialState(
        sceneOf(
          [
            [0, 0],
            [1, 0],
            [2, 1],
            [3, 0],
          ],
          1.5,
        ),
      ),
    );
    expect(segmentIndex(store.state.scene)).toBe(1);
    expect(entryKnot(store.state.scene, 'p0')).toBe(1);
    expect(entryKnot(store.state.scene, 'dp1')).toBe(2);
    store.dispatch({ type: 'setEntry', key: 'p1', value: [2, 2] });
    expect(store.state.scene.spline.knots[2]?.p).toEqual([2, 2]);
    store.dispatch({ type: 'setEntry', key: 'dp0', value: [0, 5] });
    // a typed tangent is a manual edit: the rule becomes manual, the other tangents are baked in
    expect(store.state.scene.spline.rule.kind).toBe('manual');
    expect(sceneSegment(store.state.scene).dp0).toEqual([0, 5]);
  });
});

describe('edits', () => {
  it('inserting a knot keeps u on the same point of an unchanged manual curve', () => {
    fc.assert(
      fc.property(
        arbManualSpline,
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (spline, t, f) => {
          const n = spline.closed ? spline.knots.length : spline.knots.length - 1;
          const scene: Scene = { spline, u: f * n, mode: 'hermite', basis: HERMITE_CHOICE };
          const seg = Math.min(n - 1, Math.floor(f * n));
          const r = sceneEdit(scene, { type: 'insertKnot', segment: seg, t });
          if (spline.knots.length >= MAX_KNOTS) return expect(r.ok).toBe(false);
          expect(r.ok).toBe(true);
          if (!r.ok) return;
          const before = splinePoint(spline, scene.u);
          const after = splinePoint(r.value.spline, r.value.u);
          const size = Math.max(1, ...spline.knots.flatMap((k) => [...k.p, ...k.in, ...k.out].map(Math.abs)));
          expectClosePoint(after, before, 1e-9 * size * 10);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('delete keeps u in range; at two knots it is refused with a sentence and the scene is kept', () => {
    const s3 = sceneOf(
      [
        [0, 0],
        [1, 0],
        [2, 1],
      ],
      2,
    );
    const r = sceneEdit(s3, { type: 'deleteKnot', knot: 1 });
    expect(r.ok && r.value.spline.knots.length).toBe(2);
    expect(r.ok && r.value.u).toBe(1);
    const s2 = defaultScene();
    const refused = sceneEdit(s2, { type: 'deleteKnot', knot: 0 });
    expect(refused).toEqual({ ok: false, errors: ['Cannot delete a knot: a spline needs at least 2 knots, not 1.'] });
    const store = createStore(initialState(s2));
    store.dispatch({ type: 'spline', edit: { type: 'deleteKnot', knot: 0 } });
    expect(store.state.scene).toBe(s2);
  });

  it('add appends a knot continuing along the last chord; past 1 000 knots it is refused', () => {
    const r = sceneEdit(defaultScene(), { type: 'addKnot', at: [2, 1] });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.value.spline.knots).toHaveLength(3);
    expect(r.value.spline.knots[2]).toEqual({ p: [2, 1], in: [0.5, 0.8], out: [0.5, 0.8], join: 'C1' });
    // the old segment is unchanged
    expect(sceneSegment({ ...r.value, u: 0.3 })).toEqual(sceneSegment(defaultScene()));
    const full = sceneOf(
      Array.from({ length: MAX_KNOTS }, (_, i) => [i, 0] as [number, number]),
      0,
    );
    const refused = sceneEdit(full, { type: 'addKnot', at: [0, 1] });
    expect(refused.ok).toBe(false);
    expect(!refused.ok && refused.errors[0]).toMatch(/at most 1 000 knots; 1 001 is too many/);
    expect(sceneEdit(defaultScene(), { type: 'addKnot', at: [Number.NaN, 0] }).ok).toBe(false);
  });

  it('closing adds a segment; opening clamps u', () => {
    const s = sceneOf(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      2,
    );
    const closed = sceneEdit(s, { type: 'setClosed', closed: true });
    expect(closed.ok && closed.value.spline.closed).toBe(true);
    if (!closed.ok) return;
    const wide = { ...closed.value, u: 2.5 };
    const open = sceneEdit(wide, { type: 'setClosed', closed: false });
    expect(open.ok && open.value.u).toBe(2);
  });

  it('setJoin C1 makes in = out at the knot; setRule refuses parameters out of range', () => {
    const s = sceneOf(
      [
        [0, 0],
        [1, 0],
        [2, 1],
      ],
      0.5,
      { kind: 'catmull-rom', alpha: 0.5 },
    );
    const r = sceneEdit(s, { type: 'setJoin', knot: 1, join: 'C1' });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const k = r.value.spline.knots[1];
    expect(k?.in).toEqual(k?.out);
    expect(sceneEdit(s, { type: 'setRule', rule: { kind: 'cardinal', tension: 3 } }).ok).toBe(false);
    expect(sceneEdit(s, { type: 'setRule', rule: { kind: 'catmull-rom', alpha: Number.NaN } }).ok).toBe(false);
    const natural = sceneEdit(s, { type: 'setRule', rule: { kind: 'natural' } });
    expect(natural.ok && natural.value.spline.rule.kind).toBe('natural');
  });

  it('setKnot moves any knot’s point; the curve passes through it', () => {
    const s = sceneOf(
      [
        [0, 0],
        [1, 0],
        [2, 1],
        [3, 0],
      ],
      0,
    );
    const r = sceneEdit(s, { type: 'setKnot', knot: 2, role: 'p', value: [2, 3] });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expectClosePoint(splinePoint(r.value.spline, 2), [2, 3]);
    const g = sceneSegment({ ...r.value, u: 1.5 });
    expectClosePoint(curvePoint(g, 1, HERMITE_MATRIX), [2, 3]);
    expect(sceneEdit(s, { type: 'setKnot', knot: 9, role: 'p', value: [0, 0] }).ok).toBe(false);
  });
});

describe('the selected knot', () => {
  it('is the knot just added or inserted, and stays in range after a delete', () => {
    const store = createStore(initialState(defaultScene()));
    expect(store.state.selectedKnot).toBe(0);
    store.dispatch({ type: 'spline', edit: { type: 'addKnot', at: [2, 1] } });
    expect(store.state.selectedKnot).toBe(2);
    store.dispatch({ type: 'spline', edit: { type: 'insertKnot', segment: 0, t: 0.5 } });
    expect(store.state.selectedKnot).toBe(1);
    store.dispatch({ type: 'selectKnot', knot: 3 });
    expect(store.state.selectedKnot).toBe(3);
    store.dispatch({ type: 'spline', edit: { type: 'deleteKnot', knot: 3 } });
    expect(store.state.selectedKnot).toBe(2);
    store.dispatch({ type: 'selectKnot', knot: 7 }); // not a knot: ignored
    expect(store.state.selectedKnot).toBe(2);
  });
});
