/**
 * Partial redraws: which device pixels of the canvas a frame changes. The canvas keeps its last
 * frame (preserveDrawingBuffer), so when only a few segments or marks moved — a knot drag under a
 * local tangent rule, the moving point during Play — the renderer redraws just the rectangle
 * that holds their old and new places: grid, every curve segment and every mark that reaches
 * into it, in the usual order, scissored to it. What lands inside is what a whole frame would
 * draw there (the browser test compares them pixel for pixel); outside nothing changed.
 *
 * Rectangles are device px, bottom-up (GL window coordinates, as gl.scissor takes them), held as
 * [x0, y0, x1, y1] in a Float64Array; an empty one has x0 > x1. Pure functions, no allocation.
 */
import { MARK_FIELD as F } from '../../model/display/displayMarks';

/** A device-px rectangle [x0, y0, x1, y1]; empty when x0 > x1. */
export type DamageRect = Float64Array;

/** A new, empty rectangle. */
export const createRect = (): DamageRect => clearRect(new Float64Array(4));

/** Make `r` empty; returns it. */
export function clearRect(r: DamageRect): DamageRect {
  r[0] = Number.POSITIVE_INFINITY;
  r[1] = Number.POSITIVE_INFINITY;
  r[2] = Number.NEGATIVE_INFINITY;
  r[3] = Number.NEGATIVE_INFINITY;
  return r;
}

/** Is `r` empty? */
export const isEmpty = (r: DamageRect): boolean => !((r[0] ?? 0) <= (r[2] ?? 0) && (r[1] ?? 0) <= (r[3] ?? 0));

/**
 * Grow `r` to hold the box x0…x1 × y0…y1. A box with a non-finite side makes `r` infinite (the
 * caller then redraws everything), so NaN never shrinks the damage.
 */
export function addBox(r: DamageRect, x0: number, y0: number, x1: number, y1: number): void {
  if (!(Number.isFinite(x0) && Number.isFinite(y0) && Number.isFinite(x1) && Number.isFinite(y1))) {
    r[0] = Number.NEGATIVE_INFINITY;
    r[1] = Number.NEGATIVE_INFINITY;
    r[2] = Number.POSITIVE_INFINITY;
    r[3] = Number.POSITIVE_INFINITY;
    return;
  }
  r[0] = Math.min(r[0] ?? 0, x0, x1);
  r[1] = Math.min(r[1] ?? 0, y0, y1);
  r[2] = Math.max(r[2] ?? 0, x0, x1);
  r[3] = Math.max(r[3] ?? 0, y0, y1);
}

/** `a` ∩ `b` into `out` (empty when they do not meet); `out` may be either. */
export function intersectInto(a: DamageRect, b: DamageRect, out: DamageRect): DamageRect {
  const x0 = Math.max(a[0] ?? 0, b[0] ?? 0);
  const y0 = Math.max(a[1] ?? 0, b[1] ?? 0);
  const x1 = Math.min(a[2] ?? 0, b[2] ?? 0);
  const y1 = Math.min(a[3] ?? 0, b[3] ?? 0);
  if (isEmpty(a) || isEmpty(b) || x1 < x0 || y1 < y0) return clearRect(out);
  out[0] = x0;
  out[1] = y0;
  out[2] = x1;
  out[3] = y1;
  return out;
}

/** Does the box x0…x1 × y0…y1 (x0 ≤ x1, y0 ≤ y1) overlap `r`? */
export const overlaps = (r: DamageRect, x0: number, y0: number, x1: number, y1: number): boolean =>
  x1 >= (r[0] ?? 0) && x0 <= (r[2] ?? 0) && y1 >= (r[1] ?? 0) && y0 <= (r[3] ?? 0);

/**
 * Round `r` outward to whole pixels, padded by `pad`, clipped to a w × h buffer, into `box` as
 * [x, y, width, height] (gl.scissor's arguments); returns the box's area in pixels (0: nothing).
 */
export function scissorBox(r: DamageRect, pad: number, w: number, h: number, box: Int32Array): number {
  if (isEmpty(r)) {
    box.fill(0);
    return 0;
  }
  const x0 = Math.max(0, Math.floor((r[0] ?? 0) - pad));
  const y0 = Math.max(0, Math.floor((r[1] ?? 0) - pad));
  const x1 = Math.min(w, Math.ceil((r[2] ?? 0) + pad));
  const y1 = Math.min(h, Math.ceil((r[3] ?? 0) + pad));
  box[0] = x0;
  box[1] = y0;
  box[2] = Math.max(0, x1 - x0);
  box[3] = Math.max(0, y1 - y0);
  return (box[2] ?? 0) * (box[3] ?? 0);
}

/** World → device px (bottom-up) for clip = world · m.xy + m.zw on a w × h buffer. */
export const pxX = (x: number, m: ArrayLike<number>, w: number): number =>
  ((x * (m[0] ?? 0) + (m[2] ?? 0)) * 0.5 + 0.5) * w;
export const pxY = (y: number, m: ArrayLike<number>, h: number): number =>
  ((y * (m[1] ?? 0) + (m[3] ?? 0)) * 0.5 + 0.5) * h;

/**
 * The world box [x0, y0, x1, y1] at `boxes[o … o + 3]` in device px (bottom-up) on a w × h buffer
 * through `m`, grown by `pad` px on every side, into `out` as [x0, y0, x1, y1], ordered (a view
 * may flip an axis); returns `out`. The one segment box the curve and the comb both test.
 */
export function worldBoxPx(
  boxes: ArrayLike<number>,
  o: number,
  m: ArrayLike<number>,
  w: number,
  h: number,
  pad: number,
  out: Float64Array,
): Float64Array {
  const ax = pxX(boxes[o] ?? 0, m, w);
  const bx = pxX(boxes[o + 2] ?? 0, m, w);
  const ay = pxY(boxes[o + 1] ?? 0, m, h);
  const by = pxY(boxes[o + 3] ?? 0, m, h);
  out[0] = Math.min(ax, bx) - pad;
  out[1] = Math.min(ay, by) - pad;
  out[2] = Math.max(ax, bx) + pad;
  out[3] = Math.max(ay, by) + pad;
  return out;
}

const markBox = new Float64Array(4);

/**
 * Mark `i` of `data` (the marks layout of display.ts: ends a.xy b.xy in world units, colour,
 * then radius, head, ring, inset in device px), drawn on a w × h buffer through `m`: the device
 * px box of the quad marks.vert gives it (its ends, out by radius + ring + 0.6 · head + 1.5 px),
 * as [x0, y0, x1, y1] in a shared array (read it before the next call).
 */
function markBoxOf(
  data: ArrayLike<number>,
  i: number,
  stride: number,
  m: ArrayLike<number>,
  w: number,
  h: number,
): Float64Array {
  const o = i * stride;
  const reach = (data[o + F.radius] ?? 0) + (data[o + F.ring] ?? 0) + Math.max((data[o + F.head] ?? 0) * 0.6, 0) + 1.5;
  const ax = pxX(data[o + F.ax] ?? 0, m, w);
  const ay = pxY(data[o + F.ay] ?? 0, m, h);
  const bx = pxX(data[o + F.bx] ?? 0, m, w);
  const by = pxY(data[o + F.by] ?? 0, m, h);
  markBox[0] = Math.min(ax, bx) - reach;
  markBox[1] = Math.min(ay, by) - reach;
  markBox[2] = Math.max(ax, bx) + reach;
  markBox[3] = Math.max(ay, by) + reach;
  return markBox;
}

/** Grow `r` by mark `i` of `data` (see markBoxOf). */
export function addMark(
  r: DamageRect,
  data: ArrayLike<number>,
  i: number,
  stride: number,
  m: ArrayLike<number>,
  w: number,
  h: number,
): void {
  const b = markBoxOf(data, i, stride, m, w, h);
  addBox(r, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
}

/** Does mark `i` of `data` (see markBoxOf) reach into `r`? NaN ends overlap nothing. */
export function markOverlaps(
  r: DamageRect,
  data: ArrayLike<number>,
  i: number,
  stride: number,
  m: ArrayLike<number>,
  w: number,
  h: number,
): boolean {
  const b = markBoxOf(data, i, stride, m, w, h);
  return overlaps(r, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0, b[3] ?? 0);
}

/**
 * Runs of items for which `hit(i)` holds, i in 0 … n − 1, written as pairs [first, end) into
 * `out` (which must hold 2n entries); returns how many runs. Runs at most `gap` items apart are
 * merged (the items between are drawn too, scissored away: software GL charges more per draw
 * call than for a few extra vertices).
 */
export function runsWhere(n: number, hit: (i: number) => boolean, out: Int32Array, gap = 0): number {
  let runs = 0;
  for (let i = 0; i < n; i++) {
    if (!hit(i)) continue;
    const last = runs - 1;
    if (last >= 0 && i - (out[2 * last + 1] ?? 0) <= gap) out[2 * last + 1] = i + 1;
    else {
      out[2 * runs] = i;
      out[2 * runs + 1] = i + 1;
      runs++;
    }
  }
  return runs;
}
