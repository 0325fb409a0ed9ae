/**
 * The WebGL2 renderer: draws a display list (src/model/display.ts) — grid, curves, marks. Owns its
 * GL resources and rebuilds nothing per frame; per draw it uploads uniforms, the curve segments
 * that changed (per display slot, segmentBuffer.ts) and the marks. Sizes arrive in CSS px and
 * become device px here (× view.dpr). Restorable: a new renderer on a restored context rebuilds
 * everything from the next list it draws.
 */
import { type Geometry, HERMITE_MATRIX, type Mat4 } from '../math/hermite';
import { visibleWorld, worldToClipParams } from '../math/space';
import type { Rgba, SceneRenderer } from '../model/display';
import { createCurveRenderer } from './curveRenderer';
import { createGridRenderer } from './gridRenderer';
import { createMarksRenderer, MARK_FLOATS } from './marksRenderer';

export type { SceneRenderer };

/** Curve samples per segment: enough for a smooth thick curve at 4K; the bench varies it. */
export const DEFAULT_CURVE_SEGMENTS = 256;

/** The GL renderer, with what its last draw uploaded (for the bench and tests). */
export interface GlSceneRenderer extends SceneRenderer {
  /** Bytes of curve segment data the last draw uploaded (all curves). */
  readonly curveBytes: number;
  /** Bytes of mark data the last draw uploaded. */
  readonly markBytes: number;
}

/** Create the WebGL2 renderer for a context. */
export function createSceneRenderer(gl: WebGL2RenderingContext, segments = DEFAULT_CURVE_SEGMENTS): GlSceneRenderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const marks = createMarksRenderer(gl);
  const worldToClip = new Float32Array(4);
  // The marks in device px, as marks.vert wants them (grown to the list's capacity, then reused).
  let markData = new Float32Array(0);
  let curveBytes = 0;
  // One reused parameter object for every curve draw.
  const params: {
    segments: readonly Geometry[];
    basis: Mat4;
    worldToClip: Float32Array;
    widthPx: number;
    color: Rgba;
    dashes: number;
  } = {
    segments: [],
    basis: HERMITE_MATRIX,
    worldToClip,
    widthPx: 1,
    color: [0, 0, 0, 1],
    dashes: 0,
  };
  return {
    get curveBytes() {
      return curveBytes;
    },
    get markBytes() {
      return marks.uploadedBytes;
    },
    draw(list, view) {
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      worldToClipParams(view, worldToClip);
      grid.draw(worldToClip, visibleWorld(view), view.dpr, list.grid.strong, list.grid.step);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      curveBytes = 0;
      for (let i = 0; i < list.curveCount; i++) {
        const c = list.curves[i];
        if (!c) continue;
        params.segments = c.segments;
        params.basis = c.basis;
        params.widthPx = c.widthCss * view.dpr;
        params.color = c.color;
        params.dashes = c.dashes;
        curve.draw(params, i); // slot i: each list slot keeps its own instance buffer
        curveBytes += curve.uploadedBytes;
      }
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      const n = list.markCount;
      const src = list.marks;
      if (markData.length < n * MARK_FLOATS) markData = new Float32Array(Math.max(src.length, n * MARK_FLOATS));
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
