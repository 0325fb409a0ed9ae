/**
 * What keeps a drag frame cheap in spline.ts: segments are memoised per spline object, and a knot
 * move patches the old spline's segments instead of deriving them all again (their values are
 * checked in tests/unit/model/spline).
 */
import { describe, expect, it } from 'vitest';
import { segments } from '../../../../src/model/spline/spline';
import { withKnotMoved } from '../../../../src/model/spline/splineEdit';
import { splineFrom } from '../../../unit/model/spline/splineArbitraries';

describe('segments, memoised', () => {
  it('are derived once per spline object and shared (a drag frame without a change costs nothing)', () => {
    const s = splineFrom(
      [
        [0, 0],
        [1, 1],
        [2, 0],
      ],
      { kind: 'natural' },
    );
    expect(segments(s)).toBe(segments(s));
    expect(Object.isFrozen(segments(s))).toBe(true);
    expect(segments({ ...s })).not.toBe(segments(s));
    expect(segments({ ...s })).toEqual(segments(s));
  });

  it('reuses the untouched segments of a 1 000-knot spline (the same objects) and rebuilds only the four around the knot', () => {
    const pts = Array.from({ length: 1000 }, (_, i): [number, number] => [i / 100, Math.sin(i)]);
    const s = splineFrom(pts, { kind: 'catmull-rom', alpha: 0.5 });
    const before = segments(s);
    const moved = withKnotMoved(s, 500, [5, 2]);
    const after = segments(moved);
    const changed = after.map((g, i) => (g === before[i] ? -1 : i)).filter((i) => i >= 0);
    expect(changed).toEqual([498, 499, 500, 501]);
  });
});
