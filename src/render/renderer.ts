/**
 * The one interface of the two renderers (render/gl/renderer.ts, render/canvas2d/renderer.ts) and
 * of the first frames' SVG stand-in: draw a display list (model/display) in a view. A renderer
 * knows nothing of lessons, steps or exercises: the display list already says what to draw.
 */
import type { View } from '../math/space';
import type { DisplayList } from '../model/display/display';

/** Draws display lists on one surface; the caller sizes the surface to the view first. */
export interface Renderer {
  /** Draw `list` in `view` (the caller has sized the drawing surface to the view). */
  draw(list: DisplayList, view: View): void;
  /**
   * Set up, while the page is idle, what a later frame would otherwise set up the first time it
   * needs it (the GL renderer: software GL builds each pipeline at its first draw). Draws nothing
   * that shows; optional (Canvas 2D and the stand-in have nothing to warm).
   */
  warm?(): void;
  dispose(): void;
}
