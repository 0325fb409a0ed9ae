/**
 * Where each segment's curvature comb can reach (docs/derivatives.md, "Overlays"), so that a
 * frame draws only the comb segments that reach into the rectangle it redraws (damage.ts): Play
 * redraws round the moving point, a knot drag round the segments that changed. Every segment has
 * 128 teeth however long the spline, so drawing every segment's comb each frame would cost
 * software GL ~1.5 million vertices at 1 000 segments.
 *
 * A segment's comb is straight pieces between its teeth's bases and tips (comb.vert), so it lies
 * within the box of those points (world units, math/comb.ts's teeth at the same t = k / samples),
 * grown by the strokes' half-width and caps (the caller's `reachPx`, device px). A box round the
 * curve grown by the longest tooth (120 px) instead made a 4-segment drag's damage twice as wide
 * in a dense comb. Boxes are kept per segment by identity (segments are immutable): a drag frame
 * recomputes the ones that changed, a Play frame none; a new segment object with its old numbers
 * counts as unchanged. Another scale, longest tooth or sample count recomputes them all (the
 * layer is then drawn whole anyway).
 *
 * Allocation convention: the box array grows (doubling) with the most segments seen, never per frame.
 */
import { combToothInto } from '../../math/comb';
import { type Derivative, derivativeInto, pointAt } from '../../math/derivative';
import type { Geometry, Mat4 } from '../../math/hermite';
import { vec2, vec4 } from '../../math/vec';
import type { DisplayComb } from '../../model/display/overlays';
import { addBox, type DamageRect, overlaps, worldBoxPx } from './damage';

/** The per-segment reach of one comb. */
export interface CombBoxes {
  /**
   * Bring the boxes up to comb `c`'s segments. With `damage`, grow it by the old and the new
   * reach (device px on a w × h buffer through `m`, `reachPx` beyond the teeth) of every segment
   * that changed, and set `dirty[i]` = 1 for each (`dirty` holds at least the segments). False
   * when the segments are all new (another count, basis, scale, longest tooth or sample count,
   * or the first call): the caller then draws the frame whole.
   */
  sync(
    c: DisplayComb,
    damage: DamageRect | null,
    m: ArrayLike<number>,
    w: number,
    h: number,
    reachPx: number,
    dirty: Uint8Array,
  ): boolean;
  /** Does segment `i`'s comb (last `sync`) reach into `clip` (device px, as `sync`)? */
  hits(i: number, clip: DamageRect, m: ArrayLike<number>, w: number, h: number, reachPx: number): boolean;
  /** Grow `r` by segment `i`'s comb's reach (last `sync`; device px, as `sync`). */
  add(r: DamageRect, i: number, m: ArrayLike<number>, w: number, h: number, reachPx: number): void;
}

/** Create an empty set of comb boxes. */
export function createCombBoxes(): CombBoxes {
  let boxes = new Float64Array(0); // [x0, y0, x1, y1] per segment, world units, with the tooth
  let held: (Geometry | undefined)[] = [];
  let last: readonly Geometry[] | null = null;
  let lastBasis: Mat4 | null = null;
  let lastScale = Number.NaN;
  let lastTooth = Number.NaN;
  let lastSamples = -1;
  const d: Derivative = { x: vec4(), y: vec4() };
  const p = vec2();
  const tooth = vec2();

  /** Segment i's comb's box (its teeth's bases and tips, world units) into `boxes`. */
  const measure = (i: number, g: Geometry, basis: Mat4, c: DisplayComb) => {
    derivativeInto(g, basis, d);
    let x0 = Number.POSITIVE_INFINITY;
    let y0 = Number.POSITIVE_INFINITY;
    let x1 = Number.NEGATIVE_INFINITY;
    let y1 = Number.NEGATIVE_INFINITY;
    for (let k = 0; k <= c.samples; k++) {
      // t as comb.vert computes it, float(k) / float(S)
      const t = k / c.samples;
      pointAt(d, t, p);
      combToothInto(d, t, c.scale, c.maxTooth, tooth);
      const tx = p[0] + tooth[0];
      const ty = p[1] + tooth[1];
      x0 = Math.min(x0, p[0], tx);
      y0 = Math.min(y0, p[1], ty);
      x1 = Math.max(x1, p[0], tx);
      y1 = Math.max(y1, p[1], ty);
    }
    boxes[4 * i] = x0;
    boxes[4 * i + 1] = y0;
    boxes[4 * i + 2] = x1;
    boxes[4 * i + 3] = y1;
  };

  const px = new Float64Array(4);
  const addPx = (r: DamageRect, i: number, m: ArrayLike<number>, w: number, h: number, reachPx: number) => {
    const b = worldBoxPx(boxes, 4 * i, m, w, h, reachPx, px);
    addBox(r, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
  };

  return {
    sync(c, damage, m, w, h, reachPx, dirty) {
      const segs = c.segments;
      const basis = c.basis;
      const same = c.scale === lastScale && c.maxTooth === lastTooth && c.samples === lastSamples;
      if (segs === last && basis === lastBasis && same) return true;
      const n = segs.length;
      const fresh = last === null || basis !== lastBasis || n !== last.length || !same;
      if (boxes.length < 4 * n) {
        let size = Math.max(4, boxes.length);
        while (size < 4 * n) size *= 2;
        boxes = new Float64Array(size);
        held = new Array(n);
      }
      if (fresh) held.fill(undefined);
      for (let i = 0; i < n; i++) {
        const g = segs[i];
        if (!g || held[i] === g) continue;
        const was = held[i];
        if (!fresh && was && sameGeometry(was, g)) {
          // A new object with the same numbers (a local rule's patch rebuilds i − 2 … i + 1,
          // model/spline/spline.ts; under the manual rule only two of them move): the same comb.
          held[i] = g;
          continue;
        }
        if (!fresh) dirty[i] = 1;
        if (damage && !fresh) addPx(damage, i, m, w, h, reachPx);
        held[i] = g;
        measure(i, g, basis, c);
        if (damage && !fresh) addPx(damage, i, m, w, h, reachPx);
      }
      last = segs;
      lastBasis = basis;
      lastScale = c.scale;
      lastTooth = c.maxTooth;
      lastSamples = c.samples;
      return !fresh;
    },
    hits(i, clip, m, w, h, reachPx) {
      const b = worldBoxPx(boxes, 4 * i, m, w, h, reachPx, px);
      return overlaps(clip, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
    },
    add: addPx,
  };
}

/** Do `a` and `b` hold the same numbers (so the same comb)? */
const sameGeometry = (a: Geometry, b: Geometry): boolean =>
  a.p0[0] === b.p0[0] &&
  a.p0[1] === b.p0[1] &&
  a.p1[0] === b.p1[0] &&
  a.p1[1] === b.p1[1] &&
  a.dp0[0] === b.dp0[0] &&
  a.dp0[1] === b.dp0[1] &&
  a.dp1[0] === b.dp1[0] &&
  a.dp1[1] === b.dp1[1];
