/**
 * The curvature overlays in Canvas 2D (docs/derivatives.md, "Overlays"), drawn like the GL
 * renderer draws them (overlayRenderer.ts): the comb's teeth and outline from the same teeth
 * (display/overlays.ts `combSamplesInto`, the CPU twin of comb.vert), square caps; the osculating
 * circle and a disc at its centre; the bounding box's outline. Device px, y down.
 *
 * Allocation convention: the teeth go through one buffer per renderer, grown only when a comb has
 * more samples than ever before.
 */
import { COMB_SAMPLE_FLOATS, combSamplesInto, type DisplayOverlays } from '../../model/display/overlays';
import { cssColor } from './marks';

/** World → device px (y down) for one coordinate. */
type ToPx = (w: number) => number;

/** A drawer of the overlays, keeping its teeth buffer between frames. */
export function createOverlayDrawer(ctx: CanvasRenderingContext2D) {
  let teeth: Float64Array = new Float64Array(0);
  /** Draw the overlays that are on; `unit` is device px per world unit. */
  return function drawOverlays(o: DisplayOverlays, x: ToPx, y: ToPx, unit: number, dpr: number): void {
    const c = o.comb;
    if (c.on) {
      teeth = combSamplesInto(c, teeth);
      const per = c.samples + 1;
      const n = c.segments.length;
      ctx.strokeStyle = cssColor(c.color[0], c.color[1], c.color[2], c.color[3]);
      ctx.lineCap = 'square';
      ctx.lineJoin = 'miter';
      ctx.lineWidth = c.toothWidthCss * dpr;
      ctx.beginPath();
      for (let i = 0; i < n * per; i++) {
        const f = i * COMB_SAMPLE_FLOATS;
        ctx.moveTo(x(teeth[f] ?? 0), y(teeth[f + 1] ?? 0));
        ctx.lineTo(x(teeth[f + 2] ?? 0), y(teeth[f + 3] ?? 0));
      }
      ctx.stroke();
      ctx.lineWidth = c.outlineWidthCss * dpr;
      ctx.beginPath();
      for (let s = 0; s < n; s++)
        for (let k = 0; k < per; k++) {
          const f = (s * per + k) * COMB_SAMPLE_FLOATS;
          if (k === 0) ctx.moveTo(x(teeth[f + 2] ?? 0), y(teeth[f + 3] ?? 0));
          else ctx.lineTo(x(teeth[f + 2] ?? 0), y(teeth[f + 3] ?? 0));
        }
      ctx.stroke();
    }
    const b = o.bbox;
    if (b.on) {
      ctx.strokeStyle = cssColor(b.color[0], b.color[1], b.color[2], b.color[3]);
      ctx.lineWidth = b.widthCss * dpr;
      ctx.lineJoin = 'round';
      const left = x(b.x0);
      const top = y(b.y1);
      ctx.strokeRect(left, top, x(b.x1) - left, y(b.y0) - top);
    }
    const circle = o.osc;
    if (circle.on) {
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
  };
}
