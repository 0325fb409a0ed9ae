/**
 * Two-finger pan and zoom, pure: from where two fingers were to where they are (CSS px on the
 * canvas), the frame that keeps the world point under their midpoint under the new midpoint and
 * scales by the change in their distance, so the picture follows the fingers.
 */
import { type CssPt, cssPt, fitView, type View, type WorldFrame } from '../../math/space';
import { panBy, zoomAt } from './camera';

/** Fingers closer than this (CSS px) only pan: their distance is too small to scale by. */
export const PINCH_MIN_SPAN_CSS = 4;

/** A pair of finger positions on the canvas, in CSS px. */
export type FingerPair = readonly [CssPt, CssPt];

/** The frame after two fingers moved from `from` to `to` on `view`. */
export function pinchFrame(view: View, from: FingerPair, to: FingerPair): WorldFrame {
  const [a0, b0] = from;
  const [a1, b1] = to;
  const mid0 = cssPt((a0[0] + b0[0]) / 2, (a0[1] + b0[1]) / 2);
  const mid1 = cssPt((a1[0] + b1[0]) / 2, (a1[1] + b1[1]) / 2);
  const d0 = Math.hypot(a0[0] - b0[0], a0[1] - b0[1]);
  const d1 = Math.hypot(a1[0] - b1[0], a1[1] - b1[1]);
  const panned = fitView(panBy(view, mid1[0] - mid0[0], mid1[1] - mid0[1]), view.cssWidth, view.cssHeight, view.dpr);
  const factor = d0 >= PINCH_MIN_SPAN_CSS && d1 >= PINCH_MIN_SPAN_CSS ? d1 / d0 : 1;
  return zoomAt(panned, mid1, factor);
}
