/**
 * The student's curve from the shader exercise, dashed over the canvas on a canvas of its own
 * (index.html's #shader-overlay, stacked over the GL canvas, no pointer events): the renderers are
 * never touched. The points are G · w for the weights w the student's basis() gave at 64 values of
 * t (captured once per check), so dragging a handle redraws it without running the shader again.
 * Redrawn only when the weights, G, the view or the style changed; hidden when there is nothing.
 *
 * Allocation convention: one scratch point; nothing allocated per frame.
 */
import type { Geometry } from '../../math/hermite';
import { type View, worldToCssInto } from '../../math/space';
import { CANVAS_COLOR } from '../../model/display/palette';
import { createMemo } from '../kit/memo';

/** The overlay. */
export interface ExerciseOverlay {
  /** Draw the curve for `weights` (4 per t) and `g`, or hide the overlay when `weights` is null. */
  draw(weights: Float32Array | null, g: Geometry, view: View, projector: boolean): void;
  /** Redraw at the next `draw` even if nothing it is given changed. */
  invalidate(): void;
  dispose(): void;
}

/** Create the overlay on `canvas`. */
export function createExerciseOverlay(canvas: HTMLCanvasElement): ExerciseOverlay {
  const ctx = canvas.getContext('2d');
  const q: [number, number] = [0, 0];
  const drawn = createMemo<[Float32Array | null, Geometry, View, boolean]>();
  return {
    draw(weights, g, view, projector) {
      if (!drawn.changed(weights, g, view, projector)) return;
      if (!weights || !ctx) {
        if (!canvas.hidden) canvas.hidden = true;
        return;
      }
      if (canvas.hidden) canvas.hidden = false;
      // sized from the view (the GL canvas's box, measured once per frame by the app), not from layout
      const w = Math.max(1, Math.round(view.cssWidth * view.dpr));
      const hgt = Math.max(1, Math.round(view.cssHeight * view.dpr));
      if (canvas.width !== w) canvas.width = w;
      if (canvas.height !== hgt) canvas.height = hgt;
      ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
      ctx.clearRect(0, 0, view.cssWidth, view.cssHeight);
      ctx.beginPath();
      for (let k = 0; 4 * k + 3 < weights.length; k++) {
        const w0 = weights[4 * k] ?? 0;
        const w1 = weights[4 * k + 1] ?? 0;
        const w2 = weights[4 * k + 2] ?? 0;
        const w3 = weights[4 * k + 3] ?? 0;
        const x = w0 * g.p0[0] + w1 * g.p1[0] + w2 * g.dp0[0] + w3 * g.dp1[0];
        const y = w0 * g.p0[1] + w1 * g.p1[1] + w2 * g.dp0[1] + w3 * g.dp1[1];
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        worldToCssInto(view, x, y, q);
        // far outside the view a canvas path only costs: clamp to a generous box around it
        const cx = Math.max(-1e4, Math.min(1e4, q[0]));
        const cy = Math.max(-1e4, Math.min(1e4, q[1]));
        if (k === 0) ctx.moveTo(cx, cy);
        else ctx.lineTo(cx, cy);
      }
      const width = projector ? 6 : 3;
      ctx.lineJoin = 'round';
      ctx.lineCap = 'butt';
      // a light halo first, so the dashes read over the dark reference curve
      ctx.setLineDash([]);
      ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
      ctx.lineWidth = width + 3;
      ctx.setLineDash([4 * width, 2.5 * width]);
      ctx.stroke();
      ctx.strokeStyle = CANVAS_COLOR.point;
      ctx.lineWidth = width;
      ctx.stroke();
    },
    invalidate() {
      drawn.forget();
    },
    dispose() {
      canvas.hidden = true;
    },
  };
}
