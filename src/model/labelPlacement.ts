/**
 * Where the canvas's labels go (pure; CSS px in the canvas, y down). Each label sits beside its
 * anchor — a handle or the moving point — on the first side, of eight, where it overlaps no label
 * placed before it, no other anchor's disc, no obstacle (axis numbers, the arrow note) and stays
 * inside the canvas; if every side is taken, on the side with the least overlap.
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

const trial: Box = { x: 0, y: 0, w: 0, h: 0 };
const disc: Box = { x: 0, y: 0, w: 0, h: 0 };

/**
 * Place `anchors` in order into `out` (same length), avoiding `obstacles` and each other, inside
 * a `width` × `height` canvas. Returns the total overlap area left (0 when every label is clear).
 */
export function placeLabels(
  anchors: readonly LabelAnchor[],
  obstacles: readonly Box[],
  width: number,
  height: number,
  out: Box[],
  gap = 3,
): number {
  let left = 0;
  for (let i = 0; i < anchors.length; i++) {
    const a = anchors[i];
    const box = out[i];
    if (!a || !box) continue;
    let best = Number.POSITIVE_INFINITY;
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
      if (cost < best - 1e-9) {
        best = cost;
        box.x = trial.x;
        box.y = trial.y;
        box.w = trial.w;
        box.h = trial.h;
        if (cost < 1e-6) break;
      }
    }
    left += best < 1e-6 ? 0 : best;
  }
  return left;
}
