/**
 * The curvature overlays in Canvas 2D (docs/derivatives.md, "Overlays"), drawn like the GL
 * renderer draws them (overlayRenderer.ts): the comb's teeth and outline from the same teeth
 * (display/overlays.ts `combSegmentInto`, the CPU twin of comb.vert), square caps, kept in a layer
 * of its own between frames (comb.ts); the osculating circle and a disc at its centre; the
 * bounding box's outline. Device px, y down.
 *
 * Allocation convention: the comb's layer and buffers are the comb drawer's (comb.ts); the
 * circle and the box allocate nothing.
 */
import type { View } from '../../math/space';
import type { DisplayCircle, DisplayOverlays } from '../../model/display/overlays';
import { type CombDrawer, createCombDrawer } from './comb';
import { cssColor } from './marks';

/** World → device px (y down) for one coordinate. */
type ToPx = (w: number) => number;

/** A drawer of the overlays, keeping the comb's layer between frames. */
export interface OverlayDrawer {
  /** Draw the overlays that are on, in `view`; `unit` is device px per world unit. */
  draw(o: DisplayOverlays, x: ToPx, y: ToPx, unit: number, view: View): void;
  /** The comb's drawer (what its last draw stroked: tests). */
  readonly comb: CombDrawer;
}

/** Create the overlays' drawer for the frames of `ctx`. */
export function createOverlayDrawer(ctx: CanvasRenderingContext2D): OverlayDrawer {
  const comb = createCombDrawer(ctx);
  return { comb, draw };
  function draw(o: DisplayOverlays, x: ToPx, y: ToPx, unit: number, view: View): void {
    const dpr = view.dpr;
    const c = o.comb;
    if (c.on) comb.draw(c, view);
    else comb.skip();
    const b = o.bbox;
    if (b.on) {
      ctx.strokeStyle = cssColor(b.color[0], b.color[1], b.color[2], b.color[3]);
      ctx.lineWidth = b.widthCss * dpr;
      ctx.lineJoin = 'round';
      const left = x(b.x0);
      const top = y(b.y1);
      ctx.strokeRect(left, top, x(b.x1) - left, y(b.y0) - top);
    }
    if (o.osc.on) drawCircle(ctx, o.osc, x, y, unit, dpr);
  }
}

/** The osculating circle and the disc at its centre. */
function drawCircle(
  ctx: CanvasRenderingContext2D,
  circle: DisplayCircle,
  x: ToPx,
  y: ToPx,
  unit: number,
  dpr: number,
): void {
  ctx.strokeStyle = ctx.fillStyle = cssColor(circle.color[0], circle.color[1], circle.color[2], circle.color[3]);
  ctx.lineWidth = circle.widthCss * dpr;
  const cx = x(circle.cx);
  const cy = y(circle.cy);
  ctx.beginPath();
  ctx.arc(cx, cy, circle.r * unit, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(cx, cy, circle.dotCss * dpr, 0, 2 * Math.PI);
  ctx.fill();
}
