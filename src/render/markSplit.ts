/**
 * Which marks of a display list move on their own (docs/performance.md, "Where a t-scrub update
 * goes"): while frame after frame only some marks change — scrubbing t or Play moves p(t), the
 * p′(t) arrow, the weights chain, de Casteljau's points — and the grid, the curves, the dots, the
 * overlays and every other mark stay as they are, those moving marks are drawn in a small layer
 * of their own over the canvas, and the canvas keeps a *base*: the same list with the moving
 * marks made transparent. The big canvas is then not drawn into at all on such a frame, so in
 * software compositing it is not read back either (the readback was the frame's largest part).
 *
 * The picture stays that of the list drawn whole, in its paint order: a mark the canvas keeps
 * that comes later in the list than a layer mark and reaches it (p1's disc, once p′(t) runs into
 * it near t = 1) joins the layer, so it is still drawn over it. A layer of more than
 * MAX_LAYER_MARKS marks draws whole instead; a large box does not: a layer canvas over most of the
 * canvas still costs far less than the WebGL canvas drawn and read back (de Casteljau's
 * construction alone, 832×448 device px: 5.3 instead of 9.9 ms of main thread a t update,
 * docs/performance.md). A split starts on the second consecutive frame that moves only marks, so a
 * single change of t still draws whole.
 *
 * The osculating circle moves with t too: while it is on and only it and marks move, the layer
 * holds it (drawn under the layer's marks, by the layer's owner: ui/canvas/markLayer.ts draws it
 * as an SVG ring, outside `box`) and the base has it off, and every mark the canvas keeps that its
 * ring or centre disc reaches joins the layer (the marks come after the overlays in the paint
 * order). Drawn whole instead, the canvas (the comb, the grid, the curve, read back) cost a
 * t-scrub with every capability on ~11 ms of SwiftShader a frame (docs/performance.md).
 *
 * A refused split is not tried again on the next frames: Play along a 1 000-knot spline moves
 * p(u) through hundreds of knot marks, so every try refused, and each try measured all 3 000
 * marks and checked each joining mark against every later one (~2.5 million distances; Play's
 * p95 tripled, docs/performance.md, "Play along 1 000 segments"). A try now stops as soon as the
 * layer is over MAX_LAYER_MARKS, and after a refusal the split draws whole without comparing
 * anything for RETRY_FRAMES frames, doubling with each refusal in a row up to MAX_RETRY_FRAMES.
 *
 * Pure: no DOM. Allocation convention: the base's arrays grow to the largest list seen, then
 * are reused; `split` allocates nothing.
 */
import { type View, worldToCssInto } from '../math/space';
import type { DisplayList } from '../model/display/display';
import { MARK_FIELD, MARK_FLOATS } from '../model/display/displayMarks';
import type { DisplayBox, DisplayCircle, DisplayComb } from '../model/display/overlays';
import { createMarkShape, markShapeAt } from '../model/display/shapes';

/** CSS px added around a mark's box: the anti-aliased fringe and rounding. */
const BOX_PAD_CSS = 1.5;
/**
 * The most marks the layer takes (else: draw whole). De Casteljau's construction moves 33 marks
 * with t (its levels' lines, dashes and points), p(t) and p′(t) two more.
 */
const MAX_LAYER_MARKS = 64;
/** Frames a refused split waits before it is tried again, and the most that doubles to. */
const RETRY_FRAMES = 2;
const MAX_RETRY_FRAMES = 64;
/** Floats per capsule: ax, ay, bx, by, radius. */
const CAPSULE = 5;
/** Numbers compared frame to frame besides the identities (grid, curves, dots, overlays). */
const SEEN_NUMBERS = 64;
const SEEN_REFS = 16;

/** This frame's split, as `split` decided it. */
export interface MarkSplit {
  /**
   * Decide this frame: the list the canvas renderer draws — `list` itself (drawn whole; no layer),
   * or the base (the moving marks transparent) while the layer shows the moving marks.
   */
  split(list: DisplayList, view: View): DisplayList;
  /** Is the layer on (the last split returned the base)? */
  readonly on: boolean;
  /** The moving marks' indices in the list (the first `count`), in paint order. */
  readonly moving: Int32Array;
  readonly count: number;
  /**
   * The moving marks' box in CSS px of the canvas: x0, y0, x1, y1 (empty when x1 ≤ x0); the
   * circle's ring, when `circle`, is not in it.
   */
  readonly box: Float64Array;
  /**
   * Does the layer hold the list's osculating circle (it moves with t; the base has it off)? Its
   * owner then draws the list's circle under the layer's marks.
   */
  readonly circle: boolean;
  /** The next split draws whole and starts over (an export, a new renderer, a pause). */
  reset(): void;
  /** Splits tried that compared the list's marks with the canvas's (tests count them). */
  readonly tries: number;
}

/** Create a split (one per canvas). */
export function createMarkSplit(): MarkSplit {
  let base: DisplayList | null = null;
  let baseMarks = new Float64Array(0);
  let of: DisplayList | null = null; // the list `base` shares its parts with
  // Each mark as the canvas holds it, as a capsule (CSS px: ax ay bx by radius), for the overlap test.
  let capsules = new Float64Array(0);
  let moving = new Int32Array(0);
  let isMoving = new Uint8Array(0);
  let count = 0;
  let on = false;
  let streak = 0; // consecutive frames that moved only marks
  let heldCount = -1; // marks the canvas holds (−1: unknown, draw whole)
  let refused = 0; // refusals in a row (too many marks)
  let wait = 0; // frames left before a refused split is tried again
  let tries = 0;
  // The circle as the canvas holds it (cx, cy, r; NaN: not on the canvas), whether the layer has
  // it, and the base's overlays: the list's, with the circle off while the layer has it.
  const circleHeld = new Float64Array(3).fill(Number.NaN);
  let circle = false;
  const circleOff: DisplayCircle = {
    on: false,
    cx: 0,
    cy: 0,
    r: 0,
    color: [0, 0, 0, 0],
    widthCss: 0,
    dotCss: 0,
  };
  let baseOverlays: { comb: DisplayComb; osc: DisplayCircle; bbox: DisplayBox } | null = null;
  const box = new Float64Array(4);
  const mine = new Float64Array(CAPSULE);
  const seen = new Float64Array(SEEN_NUMBERS).fill(Number.NaN);
  const seenRefs: unknown[] = new Array(SEEN_REFS).fill(null);
  let seenView: View | null = null;
  const shape = createMarkShape();
  const pt: [number, number] = [0, 0];
  let view: View | null = null;
  const toX = (wx: number) => {
    if (!view) return 0;
    worldToCssInto(view, wx, 0, pt);
    return pt[0];
  };
  const toY = (wy: number) => {
    if (!view) return 0;
    worldToCssInto(view, 0, wy, pt);
    return pt[1];
  };

  /** Are the list's grid, curves, dots and overlays, and the view, the last call's? Remembers these. */
  function sameParts(list: DisplayList, v: View): boolean {
    let same = v === seenView;
    seenView = v;
    let k = 0;
    let r = 0;
    const num = (x: number) => {
      if (seen[k] !== x) same = false;
      seen[k++] = x;
    };
    const ref = (x: unknown) => {
      if (seenRefs[r] !== x) same = false;
      seenRefs[r++] = x;
    };
    num(list.grid.step);
    num(list.grid.strong ? 1 : 0);
    num(list.curveCount);
    for (let i = 0; i < Math.min(list.curveCount, 2); i++) {
      const c = list.curves[i];
      ref(c?.segments);
      ref(c?.basis);
      ref(c?.color);
      num(c?.widthCss ?? 0);
      num(c?.dashes ?? 0);
      num(c?.closed ? 1 : 0);
    }
    if (list.curveCount > 2) same = false;
    const d = list.dots;
    ref(d.params);
    ref(d.colorT);
    ref(d.colorS);
    num(d.curve);
    num(d.radiusT);
    num(d.radiusS);
    num(d.ring);
    const { comb, osc, bbox } = list.overlays;
    num(comb.on ? 1 : 0);
    ref(comb.segments);
    ref(comb.basis);
    ref(comb.color);
    num(comb.samples);
    num(comb.scale);
    num(comb.maxTooth);
    num(comb.toothWidthCss);
    num(comb.outlineWidthCss);
    ref(bbox.color);
    num(bbox.on ? 1 : 0);
    num(bbox.x0);
    num(bbox.y0);
    num(bbox.x1);
    num(bbox.y1);
    num(bbox.widthCss);
    ref(osc.color);
    // (its centre and radius move with t, and near an inflection it goes and comes back, hidden
    // where κ ≈ 0: split() follows all three, as it does the marks)
    num(osc.widthCss);
    num(osc.dotCss);
    return same;
  }

  /**
   * Mark `i` of `marks` as a capsule in CSS px into `out` at `o`: its shaft's ends a, b and the
   * radius around them that holds every pixel it paints (−1 for a transparent mark).
   */
  function capsuleOf(marks: Float64Array, i: number, out: Float64Array, o: number): void {
    if ((marks[i * MARK_FLOATS + MARK_FIELD.alpha] ?? 0) <= 0) {
      out[o + 4] = -1;
      return;
    }
    const s = markShapeAt(marks, i, toX, toY, 1, shape);
    out[o] = s.ax;
    out[o + 1] = s.ay;
    out[o + 2] = s.ax + s.ux * s.len;
    out[o + 3] = s.ay + s.uy * s.len;
    out[o + 4] = Math.max(s.radius, s.head > 0 ? s.headHalfWidth : 0) + s.ring + BOX_PAD_CSS;
  }

  const sameMark = (list: DisplayList, i: number): boolean => {
    const o = i * MARK_FLOATS;
    for (let k = 0; k < MARK_FLOATS; k++) if (list.marks[o + k] !== baseMarks[o + k]) return false;
    return true;
  };

  /** Draw whole from here on: the canvas will hold `list` as it is. */
  const whole = (list: DisplayList): DisplayList => {
    on = false;
    count = 0;
    const n = list.markCount;
    grow(list);
    for (let k = 0; k < n * MARK_FLOATS; k++) baseMarks[k] = list.marks[k] ?? 0; // (no subarray view per frame)
    isMoving.fill(0, 0, n);
    heldCount = n;
    circle = false;
    holdCircle(list);
    return list;
  };

  /** The canvas holds `list`'s circle where it is now (or none). */
  const holdCircle = (list: DisplayList) => {
    const o = list.overlays.osc;
    circleHeld[0] = o.on ? o.cx : Number.NaN;
    circleHeld[1] = o.on ? o.cy : Number.NaN;
    circleHeld[2] = o.on ? o.r : Number.NaN;
  };
  /** Does the circle differ from the canvas's: moved, shown, or gone where the canvas has one? */
  const circleMoved = (list: DisplayList): boolean => {
    const o = list.overlays.osc;
    if (!o.on) return !Number.isNaN(circleHeld[0]);
    return o.cx !== circleHeld[0] || o.cy !== circleHeld[1] || o.r !== circleHeld[2];
  };

  const grow = (list: DisplayList) => {
    const n = list.markCount;
    if (baseMarks.length < list.marks.length) {
      baseMarks = new Float64Array(list.marks.length);
      capsules = new Float64Array((list.marks.length / MARK_FLOATS) * CAPSULE);
      moving = new Int32Array(list.marks.length / MARK_FLOATS);
      isMoving = new Uint8Array(list.marks.length / MARK_FLOATS);
    }
    if (base === null || of !== list || base.marks !== baseMarks) {
      of = list;
      baseOverlays = { comb: list.overlays.comb, osc: list.overlays.osc, bbox: list.overlays.bbox };
      base = {
        grid: list.grid,
        curves: list.curves,
        curveCount: list.curveCount,
        marks: baseMarks,
        markCount: n,
        dots: list.dots,
        overlays: baseOverlays,
        source: null,
        sourceView: null,
      };
    }
  };

  /**
   * Mark (isMoving = 2) every mark the canvas keeps that the circle's ring or centre disc reaches;
   * returns how many joined. In CSS px, as the capsules.
   */
  function circleJoins(list: DisplayList, n: number): number {
    const o = list.overlays.osc;
    if (!o.on) return 0; // hidden (κ ≈ 0): no ring to be over
    const cx = toX(o.cx);
    const cy = toY(o.cy);
    const r = o.r * (view?.cssPerUnit ?? 0);
    const half = o.widthCss / 2 + BOX_PAD_CSS;
    const dot = o.dotCss + BOX_PAD_CSS;
    let joined = 0;
    for (let i = 0; i < n; i++) {
      const k = CAPSULE * i;
      const ri = capsules[k + 4] ?? -1;
      if (isMoving[i] || ri < 0) continue;
      const ax = capsules[k] ?? 0;
      const ay = capsules[k + 1] ?? 0;
      const bx = capsules[k + 2] ?? 0;
      const by = capsules[k + 3] ?? 0;
      const near = pointSegment(cx, cy, ax, ay, bx, by) - ri;
      const far = Math.max(Math.hypot(ax - cx, ay - cy), Math.hypot(bx - cx, by - cy)) + ri;
      if (near <= dot || (near <= r + half && far >= r - half)) {
        isMoving[i] = 2;
        joined++;
      }
    }
    return joined;
  }

  return {
    split(list, v) {
      view = v;
      const n = list.markCount;
      const same = sameParts(list, v);
      if (!same) refused = wait = 0; // another scene: its marks may well fit the layer
      if (!same || n !== heldCount || of !== list) {
        streak = 0;
        return whole(list);
      }
      if (wait > 0) {
        // Drawn whole as the list is; the canvas's copy is stale, so the next try starts whole.
        if (--wait === 0) heldCount = -1;
        circle = false;
        holdCircle(list);
        return list;
      }
      tries++;
      // The moving marks: those moving already, and those that differ from what the canvas holds
      // (marked 2 until the split is taken).
      let c = 0;
      let fresh = false;
      for (let i = 0; i < n; i++) {
        if (isMoving[i]) moving[c++] = i;
        else if (!sameMark(list, i)) {
          isMoving[i] = 2;
          moving[c++] = i;
          fresh = true;
        }
      }
      const withCircle = circle || circleMoved(list);
      if (withCircle && !circle) fresh = true;
      if (!fresh && !on) {
        streak = 0; // nothing moved: the canvas holds the list already
        return list;
      }
      streak++;
      if (streak < 2 && !on) return whole(list);
      // The capsules of the marks the canvas keeps (they change only when the base does).
      if (fresh) for (let i = 0; i < n; i++) if (!isMoving[i]) capsuleOf(baseMarks, i, capsules, CAPSULE * i);
      let layered = 0; // marks in the layer so far: the moving ones and those that joined
      // The marks the circle's ring or centre disc reaches join the layer (they paint over it).
      if (withCircle) layered += circleJoins(list, n);
      // A later mark the canvas keeps that a layer mark reaches joins the layer too, so the layer's
      // marks are over it as in the list's paint order (see the top). In index order, so a mark
      // that joins is itself checked against the marks after it.
      box[0] = box[1] = Number.POSITIVE_INFINITY;
      box[2] = box[3] = Number.NEGATIVE_INFINITY;
      c = 0;
      layered = 0;
      for (let i = 0; i < n; i++) if (isMoving[i]) layered++;
      for (let m = 0; m < n && layered <= MAX_LAYER_MARKS; m++) {
        if (!isMoving[m]) continue;
        moving[c++] = m;
        capsuleOf(list.marks, m, mine, 0);
        const r = mine[4] ?? -1;
        if (r < 0) continue;
        const ax = mine[0] ?? 0;
        const ay = mine[1] ?? 0;
        const bx = mine[2] ?? 0;
        const by = mine[3] ?? 0;
        for (let i = m + 1; i < n; i++) {
          const o = CAPSULE * i;
          const ri = capsules[o + 4] ?? -1;
          if (isMoving[i] || ri < 0) continue;
          const cx = capsules[o] ?? 0;
          const cy = capsules[o + 1] ?? 0;
          if (segmentDistance(ax, ay, bx, by, cx, cy, capsules[o + 2] ?? 0, capsules[o + 3] ?? 0) < r + ri) {
            isMoving[i] = 2;
            if (++layered > MAX_LAYER_MARKS) break;
          }
        }
        box[0] = Math.min(box[0] ?? 0, ax - r, bx - r);
        box[1] = Math.min(box[1] ?? 0, ay - r, by - r);
        box[2] = Math.max(box[2] ?? 0, ax + r, bx + r);
        box[3] = Math.max(box[3] ?? 0, ay + r, by + r);
      }
      // A layer of many marks is no cheaper than drawing whole (Play along 1 000 knots, above).
      if (layered > MAX_LAYER_MARKS) {
        streak = 0;
        wait = Math.min(MAX_RETRY_FRAMES, RETRY_FRAMES * 2 ** refused);
        refused = Math.min(refused + 1, 16);
        return whole(list);
      }
      const b = base;
      if (!b || !baseOverlays) return whole(list);
      const o = list.overlays;
      baseOverlays.comb = o.comb;
      baseOverlays.bbox = o.bbox;
      baseOverlays.osc = withCircle ? circleOff : o.osc;
      if (withCircle) {
        // The layer's owner draws the ring (the list's circle) under the layer's marks; `box`
        // stays the marks' own (markLayer.ts: the ring is not pixels of the layer).
        circle = true;
        circleHeld.fill(Number.NaN); // the base has none
      }
      // The base: the newly moving marks become transparent where the canvas drew them.
      for (let j = 0; j < c; j++) {
        const m = moving[j] ?? 0;
        if (isMoving[m] !== 2) continue;
        isMoving[m] = 1;
        for (let k = m * MARK_FLOATS; k < (m + 1) * MARK_FLOATS; k++) baseMarks[k] = list.marks[k] ?? 0;
        baseMarks[m * MARK_FLOATS + MARK_FIELD.alpha] = 0;
      }
      count = c;
      on = true;
      refused = 0;
      b.curveCount = list.curveCount;
      b.markCount = n;
      return b;
    },
    get on() {
      return on;
    },
    get moving() {
      return moving;
    },
    get count() {
      return count;
    },
    box,
    get circle() {
      return circle;
    },
    get tries() {
      return tries;
    },
    reset() {
      refused = wait = 0;
      on = false;
      circle = false;
      circleHeld.fill(Number.NaN);
      count = 0;
      streak = 0;
      heldCount = -1;
      seenView = null;
    },
  };
}

/** Distance from (px, py) to the segment a–b. */
function pointSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/** Which side of the line p→q the point r lies on (the sign), times twice the triangle's area. */
const side = (px: number, py: number, qx: number, qy: number, rx: number, ry: number): number =>
  (qx - px) * (ry - py) - (qy - py) * (rx - px);

/** The shortest distance between the segments a–b and c–d (0 when they cross). */
export function segmentDistance(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  cx: number,
  cy: number,
  dx: number,
  dy: number,
): number {
  const d1 = side(ax, ay, bx, by, cx, cy);
  const d2 = side(ax, ay, bx, by, dx, dy);
  const d3 = side(cx, cy, dx, dy, ax, ay);
  const d4 = side(cx, cy, dx, dy, bx, by);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return Math.min(
    pointSegment(ax, ay, cx, cy, dx, dy),
    pointSegment(bx, by, cx, cy, dx, dy),
    pointSegment(cx, cy, ax, ay, bx, by),
    pointSegment(dx, dy, ax, ay, bx, by),
  );
}
