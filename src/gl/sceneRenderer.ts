/**
 * The WebGL2 renderer: draws a display list (src/model/display.ts) — grid, curves, marks. Owns its
 * GL resources and rebuilds nothing per frame; per draw it uploads uniforms only (no buffers).
 * Sizes arrive in CSS px and become device px here (× view.dpr).
 */
import type { Geometry, Mat4 } from '../math/hermite';
import { HERMITE_MATRIX } from '../math/hermite';
import { visibleWorld, worldToClipParams } from '../math/space';
import type { Rgba, SceneRenderer } from '../model/display';
import { createCurveRenderer } from './curveRenderer';
import { createGridRenderer } from './gridRenderer';
import { createMarksRenderer, MARK_FLOATS, MAX_MARKS } from './marksRenderer';

export type { SceneRenderer };

/** Curve samples per segment: enough for a smooth thick curve at 4K; the bench varies it. */
export const DEFAULT_CURVE_SEGMENTS = 256;

/** Create the WebGL2 renderer for a context. */
export function createSceneRenderer(gl: WebGL2RenderingContext, segments = DEFAULT_CURVE_SEGMENTS): SceneRenderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const marks = createMarksRenderer(gl);
  const worldToClip = new Float32Array(4);
  // The marks in device px, as marks.vert wants them (copied per frame, never reallocated).
  const markData = new Float32Array(MAX_MARKS * MARK_FLOATS);
  // One reused parameter object for every curve draw.
  const params: {
    geometry: Geometry;
    basis: Mat4;
    worldToClip: Float32Array;
    widthPx: number;
    color: Rgba;
    dashes: number;
  } = {
    geometry: { p0: [0, 0], p1: [0, 0], dp0: [0, 0], dp1: [0, 0] },
    basis: HERMITE_MATRIX,
    worldToClip,
    widthPx: 1,
    color: [0, 0, 0, 1],
    dashes: 0,
  };
  return {
    draw(list, view) {
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      worldToClipParams(view, worldToClip);
      grid.draw(worldToClip, visibleWorld(view), view.dpr, list.grid.strong, list.grid.step);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      for (let i = 0; i < list.curveCount; i++) {
        const c = list.curves[i];
        if (!c) continue;
        params.geometry = c.geometry;
        params.basis = c.basis;
        params.widthPx = c.widthCss * view.dpr;
        params.color = c.color;
        params.dashes = c.dashes;
        curve.draw(params);
      }
      const n = list.markCount;
      if (n > MAX_MARKS) throw new Error(`GL marks: the list has ${n} marks, marks.vert holds ${MAX_MARKS}`);
      const src = list.marks;
      for (let i = 0; i < n * MARK_FLOATS; i++) {
        // floats 8..11 of each mark are sizes: CSS px → device px
        const k = i % MARK_FLOATS;
        markData[i] = k >= 8 ? (src[i] ?? 0) * view.dpr : (src[i] ?? 0);
      }
      marks.draw(markData, n, worldToClip);
    },
    dispose() {
      grid.dispose();
      curve.dispose();
      marks.dispose();
    },
  };
}
