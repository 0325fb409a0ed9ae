/**
 * The equal-t and equal-distance dots in Canvas 2D, as dots.frag draws them: each set's discs in
 * its colour inside a white outline, the equal-t set first. The points are the same curve at the
 * same parameter values the GPU gets (model/display/dotsDisplay.ts). Device px, y down.
 *
 * Allocation convention: one scratch point; the colour strings are cached (marks.ts).
 */
import { vec2 } from '../../math/vec';
import type { DisplayList } from '../../model/display/display';
import { dotPointInto } from '../../model/display/dotsDisplay';
import { cssColor } from './marks';

const TAU = Math.PI * 2;
const p = vec2();

/** Draw `list`'s dots with `x`, `y` mapping world → device px and sizes scaled by `dpr`. */
export function drawDots(
  ctx: CanvasRenderingContext2D,
  list: DisplayList,
  x: (wx: number) => number,
  y: (wy: number) => number,
  dpr: number,
): void {
  const d = list.dots;
  const c = list.curves[d.curve];
  if (!d.params || !c || d.curve >= list.curveCount || c.segments.length === 0) return;
  for (let set = 0; set < 2; set++) {
    const us = set === 0 ? d.params.equalT : d.params.equalS;
    const r = (set === 0 ? d.radiusT : d.radiusS) * dpr;
    const ring = d.ring * dpr;
    const color = set === 0 ? d.colorT : d.colorS;
    const fill = cssColor(color[0], color[1], color[2], color[3]);
    const white = cssColor(1, 1, 1, color[3]);
    for (let k = 0; k < d.params.count; k++) {
      dotPointInto(c.segments, c.basis, us[k] ?? 0, p);
      const px = x(p[0]);
      const py = y(p[1]);
      ctx.fillStyle = white;
      ctx.beginPath();
      ctx.arc(px, py, r + ring, 0, TAU);
      ctx.fill();
      ctx.fillStyle = fill;
      ctx.beginPath();
      ctx.arc(px, py, r, 0, TAU);
      ctx.fill();
    }
  }
}
