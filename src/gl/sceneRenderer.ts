/**
 * The WebGL2 renderer: draws a display list (src/model/display.ts) — grid, curves, marks. Owns its
 * GL resources and rebuilds nothing per frame; per draw it uploads uniforms, the curve segments
 * that changed (per display slot, segmentBuffer.ts) and the marks that changed. When a frame's
 * grid and curves are the last frame's (Play: only u moves), it copies them — with the marks
 * below the first that moved — from a cached layer (layerCache.ts) instead of drawing the
 * spline's vertices again, and draws only the rest of the marks. Sizes arrive in CSS px and
 * become device px here (× view.dpr). Restorable: a new renderer on a restored context rebuilds
 * everything from the next list it draws.
 */
import { type Geometry, HERMITE_MATRIX, type Mat4 } from '../math/hermite';
import { type View, visibleWorld, worldToClipParams } from '../math/space';
import type { DisplayList, Rgba, SceneRenderer } from '../model/display';
import { createCurveRenderer } from './curveRenderer';
import { createGridRenderer } from './gridRenderer';
import { createLayerCache } from './layerCache';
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
  /** Frames drawn by copying the cached layer (grid, curves, still marks) and drawing only the marks that moved. */
  readonly layerFrames: number;
}

/** Curves a frame may have and still be cached in the layer (the display list has 2). */
const MAX_BACKDROP_CURVES = 4;

/** Create the WebGL2 renderer for a context. */
export function createSceneRenderer(gl: WebGL2RenderingContext, segments = DEFAULT_CURVE_SEGMENTS): GlSceneRenderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const marks = createMarksRenderer(gl);
  const worldToClip = new Float32Array(4);
  // The marks in device px, as marks.vert wants them (grown to the list's capacity, then reused).
  let markData = new Float32Array(0);
  let curveBytes = 0;
  let markBytes = 0;
  // The cached layer (layerCache.ts): valid while the backdrop is unchanged; holds marks
  // 0 … layerMarks − 1 as they were when it was drawn.
  const layer = createLayerCache(gl);
  let layerValid = false;
  let layerMarks = 0;
  let layerFrames = 0;
  let lastMarkCount = 0;
  // Last frame's backdrop: numbers, and the curves' segments and bases by identity.
  const backdrop = new Float64Array(9 + 6 * MAX_BACKDROP_CURVES).fill(Number.NaN);
  const backdropSegments: (readonly Geometry[] | undefined)[] = [];
  const backdropBasis: (Mat4 | undefined)[] = [];
  let backdropCurves = -1;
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
  /** Grid and curves into the bound target (`target`: the layer, or null for the canvas). */
  function drawBackdrop(list: DisplayList, view: View, target: WebGLFramebuffer | null): void {
    grid.draw(worldToClip, visibleWorld(view), view.dpr, list.grid.strong, list.grid.step);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    for (let i = 0; i < list.curveCount; i++) {
      const c = list.curves[i];
      if (!c) continue;
      params.segments = c.segments;
      params.basis = c.basis;
      params.widthPx = c.widthCss * view.dpr;
      params.color = c.color;
      params.dashes = c.dashes;
      curve.draw(params, i, target); // slot i: each list slot keeps its own segment texture
      curveBytes += curve.uploadedBytes;
    }
  }

  /** Marks `first` … `count` − 1 of markData into the bound target (marks 0 … count − 1 held). */
  function drawMarks(count: number, first: number): void {
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    marks.draw(markData, count, worldToClip, first);
    markBytes += marks.uploadedBytes;
  }

  /**
   * Does this frame's backdrop (drawing buffer size, view, grid, every curve's segments, basis and
   * style) equal the last frame's? Remembers this frame's for the next call. Segments and bases
   * compare by identity (the display list shares memoised, frozen arrays).
   */
  function sameBackdrop(list: DisplayList, view: View): boolean {
    let same = list.curveCount === backdropCurves && list.curveCount <= MAX_BACKDROP_CURVES;
    let k = 0;
    const put = (v: number) => {
      if (backdrop[k] !== v) same = false;
      backdrop[k++] = v;
    };
    put(gl.drawingBufferWidth);
    put(gl.drawingBufferHeight);
    put(view.dpr);
    for (let i = 0; i < 4; i++) put(worldToClip[i] ?? 0);
    put(list.grid.step);
    put(list.grid.strong ? 1 : 0);
    for (let i = 0; i < Math.min(list.curveCount, MAX_BACKDROP_CURVES); i++) {
      const c = list.curves[i];
      if (!c) continue;
      if (backdropSegments[i] !== c.segments || backdropBasis[i] !== c.basis) same = false;
      backdropSegments[i] = c.segments;
      backdropBasis[i] = c.basis;
      put(c.widthCss);
      for (let j = 0; j < 4; j++) put(c.color[j] ?? 0);
      put(c.dashes);
    }
    backdropCurves = list.curveCount;
    return same;
  }

  return {
    get curveBytes() {
      return curveBytes;
    },
    get markBytes() {
      return markBytes;
    },
    get layerFrames() {
      return layerFrames;
    },
    draw(list, view) {
      worldToClipParams(view, worldToClip);
      // The marks in device px, and the first one that differs from last frame's.
      const n = list.markCount;
      const src = list.marks;
      if (markData.length < n * MARK_FLOATS) {
        markData = new Float32Array(Math.max(src.length, n * MARK_FLOATS)).fill(Number.NaN);
      }
      let firstChanged = Math.min(n, lastMarkCount);
      for (let i = 0; i < n * MARK_FLOATS; i++) {
        // floats 8..11 of each mark are sizes: CSS px → device px
        const k = i % MARK_FLOATS;
        const v = Math.fround(k >= 8 ? (src[i] ?? 0) * view.dpr : (src[i] ?? 0));
        if (markData[i] !== v) {
          markData[i] = v;
          const m = (i - k) / MARK_FLOATS;
          if (m < firstChanged) firstChanged = m;
        }
      }
      lastMarkCount = n;
      const same = sameBackdrop(list, view);
      curveBytes = 0;
      markBytes = 0;
      if (!same) {
        // The grid or a curve changed (a drag, a zoom): draw everything straight onto the canvas.
        layerValid = false;
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
        drawBackdrop(list, view, null);
        drawMarks(n, 0);
        return;
      }
      // Only marks moved (Play moves u): keep the grid, the curves and the marks below the first
      // that changed in the layer; copy it and draw the rest. The layer is rebuilt when a mark
      // inside it changes (u enters another segment, whose handles are coloured).
      if (!layerValid || firstChanged < layerMarks) {
        const target = layer.bind();
        drawBackdrop(list, view, target);
        layerMarks = firstChanged;
        drawMarks(layerMarks, 0); // only syncs and draws marks 0 … layerMarks − 1 into the layer
        layerValid = true;
      } else {
        layerFrames++;
      }
      layer.blitToCanvas();
      drawMarks(n, layerMarks);
    },
    dispose() {
      grid.dispose();
      curve.dispose();
      marks.dispose();
      layer.dispose();
    },
  };
}
