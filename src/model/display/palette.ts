/**
 * One colour per geometry entry, used identically on the canvas, in the plots and in the matrix
 * rows. Okabe–Ito hues (colour-blind safe), deepened where needed so that each also reads as
 * text: every entry colour has ≥ 4.5:1 contrast on white and on the canvas background (WCAG AA).
 * Okabe–Ito's yellow and sky blue are left out (too light on white).
 */
import type { GeometryKey } from '../../math/hermite';

/** sRGB colours as CSS hex strings. */
export const ENTRY_COLOR: Readonly<Record<GeometryKey, string>> = {
  p0: '#0072B2', // blue
  p1: '#BF5300', // vermillion (Okabe–Ito #D55E00, deepened: 4.6:1)
  dp0: '#008060', // bluish green (#009E73, deepened: 4.8:1)
  dp1: '#A8508A', // reddish purple (#CC79A7, deepened: 4.9:1)
};

/** Colours of non-entry things on the canvas. */
export const CANVAS_COLOR = {
  background: '#FBFBF8',
  gridMinor: '#E6E6E1',
  gridMajor: '#CFCFC8',
  axis: '#8A8A82',
  // projector mode: washed-out projectors lose light greys, so the grid is darker
  gridMinorStrong: '#D2D2CB',
  gridMajorStrong: '#A9A9A0',
  axisStrong: '#4A4A44',
  curve: '#1F2430',
  point: '#E69F00', // the moving point p(t): Okabe–Ito orange
  pointText: '#8A5A00', // p(t) as text: the orange deepened to 5.6:1 on the canvas background
  // knots outside the segment under u: a neutral dark grey (no hue, so never mistaken for an
  // entry's colour by any colour vision; 6.9:1 on the background, clear of the 3:1 for graphics)
  knot: '#55554F',
  // an exercise's dashed target curve: neutral grey, so it is never mistaken for an entry's colour
  target: '#7C7C7C',
  // the dots at equal steps of t and at equal arc length (dotsDisplay.ts): Okabe–Ito sky blue and
  // yellow deepened to 3.4:1 and 3.3:1 on the background (graphics need 3:1), outlined in white
  dotEqualT: '#2C8FCB',
  dotEqualS: '#9A8C00',
} as const;

/** A CSS hex colour as linear-free [r, g, b] in 0..1 (the canvas is sRGB, no conversion). */
export function rgb(hex: string): [number, number, number] {
  const n = Number.parseInt(hex.slice(1), 16);
  return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

/** The grid's colours for its minor lines, major lines (every fourth) and axes; `strong` in projector mode. */
export const GRID_COLORS = {
  normal: [CANVAS_COLOR.gridMinor, CANVAS_COLOR.gridMajor, CANVAS_COLOR.axis],
  strong: [CANVAS_COLOR.gridMinorStrong, CANVAS_COLOR.gridMajorStrong, CANVAS_COLOR.axisStrong],
} as const;
