/**
 * The moving marks' layer in Canvas 2D (render/markSplit.ts): some marks of a display list, in
 * their paint order, drawn by the Canvas 2D renderer's own mark painter (marks.ts) into a small
 * canvas whose top left corner is the big canvas's device pixel (`ox`, `oy`). Both renderers so
 * draw the same marks from the same display list.
 *
 * Allocation convention: the picked marks go through one scratch array per painter, grown only
 * when more marks move than ever before.
 */
import type { View } from '../../math/space';
import type { DisplayList } from '../../model/display/display';
import { MARK_FLOATS } from '../../model/display/displayMarks';
import { drawMarks } from './marks';

/** A painter of picked marks into one 2D context. */
export function createMovingMarksPainter(ctx: CanvasRenderingContext2D) {
  let picked = new Float64Array(0);
  let view: View | null = null;
  let ox = 0;
  let oy = 0;
  // World → device px of the layer (y down): the Canvas 2D renderer's map, less the layer's corner.
  const x = (wx: number) => (view ? (view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit) * view.dpr - ox : 0);
  const y = (wy: number) => (view ? (view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit) * view.dpr - oy : 0);
  /**
   * Clear the layer and draw marks `indices[0 … count)` of `list` in `v`, the layer's corner at
   * device px (`left`, `top`).
   */
  return function paint(
    list: DisplayList,
    indices: Int32Array,
    count: number,
    v: View,
    left: number,
    top: number,
  ): void {
    if (picked.length < count * MARK_FLOATS) picked = new Float64Array(count * MARK_FLOATS);
    for (let j = 0; j < count; j++) {
      const m = indices[j] ?? 0;
      for (let k = 0; k < MARK_FLOATS; k++) picked[j * MARK_FLOATS + k] = list.marks[m * MARK_FLOATS + k] ?? 0;
    }
    view = v;
    ox = left;
    oy = top;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1;
    ctx.globalCompositeOperation = 'source-over';
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    drawMarks(ctx, picked, count, x, y, v.dpr);
  };
}
