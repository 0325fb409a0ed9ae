/**
 * Everything on the canvas, drawn from the app state and a View. Reads state only; owns its GL
 * resources and rebuilds nothing per frame. Per draw it uploads uniforms only (no buffers).
 */
import { type View, visibleWorld, worldToClipParams } from '../math/space';
import { gridStep } from '../model/camera';
import { exerciseById } from '../model/exercises';
import { CANVAS_COLOR, rgb } from '../model/palette';
import { basisFor } from '../model/scene';
import type { AppState } from '../model/store';
import { createCurveRenderer } from './curveRenderer';
import { createGridRenderer } from './gridRenderer';
import { createMarksRenderer, MARK_FLOATS, MAX_MARKS } from './marksRenderer';
import { writeMarks } from './sceneMarks';

/** Drawing options that are not part of the scene. */
export interface DrawStyle {
  /** Curve stroke width, CSS pixels. */
  readonly curveWidthCss: number;
  /** Size factor for handles and arrows (projector mode enlarges). */
  readonly scale: number;
  /** High-contrast grid (projector mode). */
  readonly strong?: boolean;
}

/** The default style: a curve that reads from the back of a lecture hall. */
export const DEFAULT_STYLE: DrawStyle = { curveWidthCss: 5, scale: 1 };

/** Curve samples per segment: enough for a smooth thick curve at 4K; the bench varies it. */
export const DEFAULT_CURVE_SEGMENTS = 256;

/** Draws the whole canvas. */
export interface SceneRenderer {
  draw(state: AppState, view: View, style?: DrawStyle): void;
  dispose(): void;
}

/** Create the canvas renderer for a context. */
export function createSceneRenderer(gl: WebGL2RenderingContext, segments = DEFAULT_CURVE_SEGMENTS): SceneRenderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const marks = createMarksRenderer(gl);
  const worldToClip = new Float32Array(4);
  const markData = new Float32Array(MAX_MARKS * MARK_FLOATS);
  const [cr, cg, cb] = rgb(CANVAS_COLOR.curve);
  const curveColor = [cr, cg, cb, 1] as const;
  const targetColor = [...rgb(CANVAS_COLOR.target), 0.55] as const;
  return {
    draw(state, view, style = DEFAULT_STYLE) {
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      worldToClipParams(view, worldToClip);
      grid.draw(worldToClip, visibleWorld(view), view.dpr, style.strong, gridStep(view));
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      const target = exerciseById(state.exercise)?.target;
      if (target) {
        curve.draw({
          geometry: target,
          basis: basisFor('hermite'),
          worldToClip,
          widthPx: style.curveWidthCss * 1.6 * view.dpr,
          color: targetColor,
          dashes: 24,
        });
      }
      curve.draw({
        geometry: state.scene.geometry,
        basis: basisFor(state.scene.mode),
        worldToClip,
        widthPx: style.curveWidthCss * view.dpr,
        color: curveColor,
      });
      const count = writeMarks(state, view, style, markData);
      marks.draw(markData, count, worldToClip);
    },
    dispose() {
      grid.dispose();
      curve.dispose();
      marks.dispose();
    },
  };
}
