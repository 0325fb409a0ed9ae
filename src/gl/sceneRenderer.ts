/**
 * Everything on the canvas, drawn from a Scene and a View. Reads state only; owns its GL
 * resources and rebuilds nothing per frame. Per draw it uploads uniforms only (no buffers).
 */
import { HERMITE_MATRIX } from '../math/hermite';
import { type View, visibleWorld, worldToClipParams } from '../math/space';
import { CANVAS_COLOR, rgb } from '../model/palette';
import type { Scene } from '../model/scene';
import { createCurveRenderer } from './curveRenderer';
import { createGridRenderer } from './gridRenderer';

/** Drawing options that are not part of the scene. */
export interface DrawStyle {
  /** Curve stroke width, CSS pixels. */
  readonly curveWidthCss: number;
}

/** The default style: a curve that reads from the back of a lecture hall. */
export const DEFAULT_STYLE: DrawStyle = { curveWidthCss: 5 };

/** Draws the whole canvas. */
export interface SceneRenderer {
  draw(scene: Scene, view: View, style?: DrawStyle): void;
  dispose(): void;
}

/** Curve samples per segment: enough for a smooth thick curve at 4K; the bench varies it. */
export const DEFAULT_CURVE_SEGMENTS = 256;

/** Create the canvas renderer for a context. */
export function createSceneRenderer(gl: WebGL2RenderingContext, segments = DEFAULT_CURVE_SEGMENTS): SceneRenderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const worldToClip = new Float32Array(4);
  const [cr, cg, cb] = rgb(CANVAS_COLOR.curve);
  const curveColor = [cr, cg, cb, 1] as const;
  return {
    draw(scene, view, style = DEFAULT_STYLE) {
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      worldToClipParams(view, worldToClip);
      grid.draw(worldToClip, visibleWorld(view), view.dpr);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      curve.draw({
        geometry: scene.geometry,
        basis: HERMITE_MATRIX,
        worldToClip,
        widthPx: style.curveWidthCss * view.dpr,
        color: curveColor,
      });
    },
    dispose() {
      grid.dispose();
      curve.dispose();
    },
  };
}
