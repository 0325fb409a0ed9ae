/**
 * The Canvas 2D renderer: draws the same display list as the WebGL2 renderer, from the same maths
 * — the fallback when WebGL2 is missing, fails or is lost (and `renderer=2d` in the link). Each
 * segment of a curve is converted to a cubic Bézier through the basis matrices
 * (src/math/bezier.ts) and the whole chain is one path of `bezierCurveTo`s, stroked once; the grid, widths, caps, dashes and marks follow the shaders.
 * World → device px (y down) is the View's affine map, under which Bézier curves stay Bézier.
 */
import { bezierFromBasis, bezierPiece } from '../../math/bezier';
import { type View, visibleWorld } from '../../math/space';
import type { DisplayCurve, DisplayList } from '../../model/display/display';
import { CANVAS_COLOR } from '../../model/display/palette';
import { curveEndInto } from '../../model/display/shapes';
import type { Renderer } from '../renderer';
import { drawDots } from './dots';
import { cssColor, drawMarks } from './marks';
import { createOverlayDrawer } from './overlays';

const GRID_COLORS = {
  normal: [CANVAS_COLOR.gridMinor, CANVAS_COLOR.gridMajor, CANVAS_COLOR.axis],
  strong: [CANVAS_COLOR.gridMinorStrong, CANVAS_COLOR.gridMajorStrong, CANVAS_COLOR.axisStrong],
} as const;
/** Grid half-widths in CSS px for minor, major and axis lines (as grid.vert). */
const GRID_HALF_WIDTH = [0.5, 0.75, 1] as const;
/** Dash length as a fraction of each 1/dashes of t (curve.frag keeps fract(t·dashes) ≤ 0.6). */
const DASH_ON = 0.6;

/** Create the Canvas 2D renderer on a 2D context (its canvas sized by the caller). */
export function createCanvas2dRenderer(ctx: CanvasRenderingContext2D): Renderer {
  let view: View | null = null;
  const x = (wx: number) => (view ? (view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit) * view.dpr : 0);
  const y = (wy: number) => (view ? (view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit) * view.dpr : 0);
  const ctrl = new Float64Array(8);
  const piece = new Float64Array(8);
  // The curvature overlays (overlays.ts): over the curves, under the marks.
  const overlays = createOverlayDrawer(ctx);

  const grid = (list: DisplayList, v: View) => {
    const w = ctx.canvas.width;
    const h = ctx.canvas.height;
    const visible = visibleWorld(v);
    const step = list.grid.step;
    const colors = GRID_COLORS[list.grid.strong ? 'strong' : 'normal'];
    const x0 = Math.ceil(visible.xMin / step);
    const x1 = Math.floor(visible.xMax / step);
    const y0 = Math.ceil(visible.yMin / step);
    const y1 = Math.floor(visible.yMax / step);
    if (x1 - x0 + 1 + (y1 - y0 + 1) > 4096) return;
    // Where lines cross the darker wins whatever the order (grid.frag blends with MIN).
    ctx.globalCompositeOperation = 'darken';
    for (let pass = 0; pass < 2; pass++) {
      const [k0, k1] = pass === 0 ? [x0, x1] : [y0, y1];
      for (let k = k0; k <= k1; k++) {
        const ki = Math.round(Math.abs(k));
        const kind = ki === 0 ? 2 : ki % 4 === 0 ? 1 : 0;
        const hw = GRID_HALF_WIDTH[kind] * v.dpr;
        ctx.fillStyle = colors[kind];
        if (pass === 0) ctx.fillRect(x(k * step) - hw, 0, 2 * hw, h);
        else ctx.fillRect(0, y(k * step) - hw, w, 2 * hw);
      }
    }
    ctx.globalCompositeOperation = 'source-over';
  };

  const bezierTo = (c: Float64Array, move: boolean) => {
    if (move) ctx.moveTo(x(c[0] ?? 0), y(c[1] ?? 0));
    ctx.bezierCurveTo(x(c[2] ?? 0), y(c[3] ?? 0), x(c[4] ?? 0), y(c[5] ?? 0), x(c[6] ?? 0), y(c[7] ?? 0));
  };

  const end = new Float64Array(4);
  /** A half-disc cap of radius `r` (device px) at one end of the chain, facing away from it. */
  const chainCap = (c: DisplayCurve, which: 'start' | 'end', r: number, v: View) => {
    if (!curveEndInto(c, which, v.cssPerUnit * v.dpr, ctrl, end)) return;
    // Device px are y down: the outward direction's y flips.
    const a = Math.atan2(-(end[3] ?? 0), end[2] ?? 0);
    ctx.beginPath();
    ctx.arc(x(end[0] ?? 0), y(end[1] ?? 0), r, a - Math.PI / 2, a + Math.PI / 2);
    ctx.closePath();
    ctx.fill();
  };

  const curve = (c: DisplayCurve, v: View) => {
    const width = c.widthCss * v.dpr;
    ctx.lineWidth = width;
    ctx.strokeStyle = ctx.fillStyle = cssColor(c.color[0], c.color[1], c.color[2], c.color[3]);
    ctx.beginPath();
    if (c.dashes <= 0) {
      // Every segment in one path, stroked once: joins are round and overlaps count once (as the
      // GL coverage mask), the spline's two ends get round caps.
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
      let endX = Number.NaN;
      let endY = Number.NaN;
      for (const g of c.segments) {
        bezierFromBasis(g, c.basis, ctrl);
        bezierTo(ctrl, ctrl[0] !== endX || ctrl[1] !== endY);
        endX = ctrl[6] ?? 0;
        endY = ctrl[7] ?? 0;
      }
      if (c.closed) ctx.closePath();
      ctx.stroke();
      return;
    }
    // Dashes measured along each segment's t, like the shader; flat dash ends, round caps only
    // at the chain's two ends.
    ctx.lineCap = 'butt';
    for (const g of c.segments) {
      bezierFromBasis(g, c.basis, ctrl);
      for (let k = 0; k < c.dashes; k++) {
        bezierPiece(ctrl, k / c.dashes, Math.min(1, (k + DASH_ON) / c.dashes), piece);
        bezierTo(piece, true);
      }
    }
    ctx.stroke();
    if (c.closed) return;
    chainCap(c, 'start', width / 2, v);
    chainCap(c, 'end', width / 2, v);
  };

  return {
    draw(list, v) {
      view = v;
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.globalAlpha = 1;
      ctx.globalCompositeOperation = 'source-over';
      ctx.fillStyle = CANVAS_COLOR.background;
      ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
      grid(list, v);
      for (let i = 0; i < list.curveCount; i++) {
        const c = list.curves[i];
        if (c) curve(c, v);
      }
      drawDots(ctx, list, x, y, v.dpr); // over the curves, under the marks (dots.ts)
      overlays.draw(list.overlays, x, y, v.cssPerUnit * v.dpr, v);
      drawMarks(ctx, list.marks, list.markCount, x, y, v.dpr);
    },
    dispose() {
      view = null;
    },
  };
}
