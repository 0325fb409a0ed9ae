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
   * needs it (the GL renderer: software GL builds each pipeline at its first draw), in pieces 0,
   * 1, … so the GPU can run one before the next is sent; false when there is no piece `piece`
   * (nothing was drawn). Draws nothing that shows; optional (Canvas 2D and the stand-in have
   * nothing to warm).
   */
  warm?(piece: number): boolean;
  /**
   * Did the last draw leave part of its picture for later frames (the GL renderer splits a long
   * list's first marks: render/gl/renderer.ts)? Then the caller asks for another frame, whose
   * draw goes on with it. Optional: a renderer without it draws each picture whole.
   */
  pending?(): boolean;
  /** Draw now what the last draw left for later frames, so the canvas holds the whole picture (Save PNG, tests). */
  settle?(): void;
  dispose(): void;
}
