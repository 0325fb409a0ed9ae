/**
 * Where the canvas's labels go (pure; CSS px in the canvas, y down). Each label sits beside its
 * anchor — a handle or the moving point — on the first side, of eight, where it overlaps no label
 * placed before it, no other anchor's disc, no obstacle (axis numbers, the arrow note), no drawn
 * stroke (an arrow's shaft) and stays inside the canvas; if every side is taken, on the side with
 * the least overlap.
 *
 * Allocation convention: `placeLabels` writes into the `out` boxes it is given.
 */

/** A rectangle in CSS px (left, top, width, height). */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** A label to place: its anchor, the anchor's radius (the disc it must clear) and its size. */
export interface LabelAnchor {
  readonly x: number;
  readonly y: number;
  readonly r: number;
  readonly w: number;
  readonly h: number;
}

/** A drawn stroke a label should not cover (an arrow's shaft): (x0, y0) to (x1, y1), `w` px wide. */
export interface Stroke {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
  readonly w: number;
}

// The parameter interval [clipT0, clipT1] left by clipping against the edges so far (no allocation).
let clipT0 = 0;
let clipT1 = 1;

/** Clip the interval by the edge p·t ≤ q; false when nothing is left. */
function clipEdge(p: number, q: number): boolean {
  if (p === 0) return q >= 0;
  const r = q / p;
  if (p < 0) clipT0 = Math.max(clipT0, r);
  else clipT1 = Math.min(clipT1, r);
  return clipT0 <= clipT1;
}

/** Length of the segment (x0, y0)–(x1, y1) inside box `b` (Liang–Barsky clipping; 0 when outside). */
export function segmentInBox(s: Stroke, b: Box): number {
  const dx = s.x1 - s.x0;
  const dy = s.y1 - s.y0;
  clipT0 = 0;
  clipT1 = 1;
  const inside =
    clipEdge(-dx, s.x0 - b.x) &&
    clipEdge(dx, b.x + b.w - s.x0) &&
    clipEdge(-dy, s.y0 - b.y) &&
    clipEdge(dy, b.y + b.h - s.y0);
  return inside ? (clipT1 - clipT0) * Math.hypot(dx, dy) : 0;
}

// Sides in order of preference: up-right first (text reads away from the handle), then around.
const SIDES: readonly (readonly [number, number])[] = [
  [1, -1],
  [1, 1],
  [-1, -1],
  [-1, 1],
  [1, 0],
  [-1, 0],
  [0, -1],
  [0, 1],
];

/** Area of the intersection of two boxes (0 when apart). */
export function overlapArea(a: Box, b: Box): number {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

/** The box of a label of size (w, h) on side (sx, sy) of a disc of radius r at (x, y). */
function sideBox(a: LabelAnchor, sx: number, sy: number, gap: number, out: Box): Box {
  const d = a.r + gap;
  const k = sx !== 0 && sy !== 0 ? Math.SQRT1_2 : 1; // diagonal sides sit on the circle
  out.w = a.w;
  out.h = a.h;
  out.x = sx > 0 ? a.x + d * k : sx < 0 ? a.x - d * k - a.w : a.x - a.w / 2;
  out.y = sy > 0 ? a.y + d * k : sy < 0 ? a.y - d * k - a.h : a.y - a.h / 2;
  return out;
}

/** What a px² of stroke under a label costs against a px² of label, number or note (far less). */
const STROKE_WEIGHT = 1e-3;

const trial: Box = { x: 0, y: 0, w: 0, h: 0 };
// placeLabels' scratch: the indices of the strokes near the anchor being placed.
let near = new Int32Array(64);
const disc: Box = { x: 0, y: 0, w: 0, h: 0 };

/**
 * Place `anchors` in order into `out` (same length), avoiding `obstacles` and each other, inside
 * a `width` × `height` canvas, and among the sides that do, `strokes` (a stroke costs its length
 * under the label times its width). Returns the total overlap area left with the obstacles,
 * labels, discs and canvas edge (0 when every label is clear of them).
 */
export function placeLabels(
  anchors: readonly LabelAnchor[],
  obstacles: readonly Box[],
  width: number,
  height: number,
  out: Box[],
  gap = 3,
  strokes: readonly Stroke[] = [],
): number {
  let left = 0;
  if (near.length < strokes.length) near = new Int32Array(strokes.length);
  for (let i = 0; i < anchors.length; i++) {
    const a = anchors[i];
    const box = out[i];
    if (!a || !box) continue;
    // The strokes that can reach any of the anchor's eight side boxes (the rest add 0 to every
    // side): a dense spline has hundreds of arrows within NEAR_PX of a label, a few by its sides.
    const d = a.r + gap;
    const rx0 = a.x - d - a.w;
    const rx1 = a.x + d + a.w;
    const ry0 = a.y - d - a.h;
    const ry1 = a.y + d + a.h;
    let nearCount = 0;
    for (let j = 0; j < strokes.length; j++) {
      const st = strokes[j];
      if (!st) continue;
      if (Math.max(st.x0, st.x1) < rx0 || Math.min(st.x0, st.x1) > rx1) continue;
      if (Math.max(st.y0, st.y1) < ry0 || Math.min(st.y0, st.y1) > ry1) continue;
      near[nearCount++] = j;
    }
    let best = Number.POSITIVE_INFINITY;
    let hard = 0;
    for (const [sx, sy] of SIDES) {
      sideBox(a, sx, sy, gap, trial);
      let cost = 0;
      for (const o of obstacles) cost += overlapArea(trial, o);
      for (let j = 0; j < anchors.length; j++) {
        const placed = out[j];
        if (j < i && placed) cost += overlapArea(trial, placed);
        // the other anchors' discs (as squares) stay uncovered
        const o = anchors[j];
        if (j !== i && o) {
          disc.x = o.x - o.r;
          disc.y = o.y - o.r;
          disc.w = 2 * o.r;
          disc.h = 2 * o.r;
          cost += overlapArea(trial, disc);
        }
      }
      // leaving the canvas costs what it hides
      const inside = overlapArea(trial, { x: 0, y: 0, w: width, h: height });
      cost += Math.max(0, trial.w * trial.h - inside);
      // Strokes only choose among sides equally clear of the rest: a label may lie on an arrow
      // rather than on another label, an axis number or the note.
      let soft = 0;
      for (let j = 0; j < nearCount; j++) {
        const st = strokes[near[j] ?? 0];
        if (st) soft += segmentInBox(st, trial) * st.w;
      }
      const key = cost + STROKE_WEIGHT * soft;
      if (key < best - 1e-9) {
        best = key;
        hard = cost;
        box.x = trial.x;
        box.y = trial.y;
        box.w = trial.w;
        box.h = trial.h;
        if (key < 1e-6) break;
      }
    }
    left += hard < 1e-6 ? 0 : hard;
  }
  return left;
}
