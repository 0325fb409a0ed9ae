/**
 * What the GL renderer's warm-up draws (renderer.ts `warm`, app/stage.ts): a few pixels' worth of
 * each pipeline a frame can use, at world = clip, so that software GL builds them before a frame
 * needs them. Colours are transparent and the target is a 1 px framebuffer of the canvas's kind.
 */
import type { Geometry } from '../../math/hermite';

/** World → clip for the warm-up: world = clip. */
export const WARM_CLIP = new Float32Array([1, 1, 0, 0]);

/** Two short segments through device px (0, 0) when world = clip (WARM_CLIP). */
export const WARM_SEGMENTS: readonly Geometry[] = [
  { p0: [-1, -1], p1: [-0.99, -0.99], dp0: [0.01, 0.01], dp1: [0.01, 0.01] },
  { p0: [-0.99, -0.99], p1: [-1, -0.98], dp0: [0.01, 0.01], dp1: [-0.01, 0.01] },
];
