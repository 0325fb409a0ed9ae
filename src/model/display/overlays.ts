/**
 * The curvature overlays in the display list (docs/derivatives.md, "Overlays"): what the two
 * renderers, Save SVG and TikZ draw for the comb, the osculating circle and the tight bounding
 * box, in world units plus CSS-pixel widths. The comb is described, not sampled: its segments and
 * basis are the curve's own, so the GPU evaluates every tooth in comb.vert from the same segment
 * data as the curve; `combSamplesInto` is the CPU's sampling of the same teeth (Canvas 2D, SVG,
 * TikZ). The circle and the box are a few numbers, found here once per frame.
 *
 * Allocation convention: one `DisplayOverlays` per display list, refilled in place; the box is
 * memoised per curve (its derivatives' identity), so a frame that only moves t allocates nothing.
 */
import { combToothInto, osculatingCircleInto } from '../../math/comb';
import { type Derivative, derivativeInto, pointAt } from '../../math/derivative';
import { tightBoundsInto } from '../../math/features';
import type { Geometry, Mat4 } from '../../math/hermite';
import type { View } from '../../math/space';
import { vec2, vec4 } from '../../math/vec';
import { type CurveDerivatives, sceneDerivatives } from '../derivatives/derivativeViews';
import { overlaysShown } from '../lessons/stepViews';
import type { AppState } from '../state/intents';
import { type Scene, sceneT, segmentIndex } from '../state/scene';
import { rgb } from './palette';

/** Straight RGBA, 0..1 (display.ts's Rgba; written out here, as display.ts imports this file). */
type Rgba = readonly [number, number, number, number];

/**
 * The overlays' colours, as CSS hex: none is an entry's colour (the comb a brown, the circle an
 * indigo, the box a neutral grey), each ≥ 4.5:1 on the canvas background.
 */
export const OVERLAY_COLOR = {
  comb: '#7A4A3A',
  osc: '#4B3B8F',
  bbox: '#5F5F58',
} as const;

/**
 * Samples (intervals) of t per segment for the comb, on every segment however long the spline
 * (docs/derivatives.md): the GPU draws only the segments a frame redraws (combRenderer.ts).
 */
export const COMB_SAMPLES = 128;
/**
 * The longest tooth, CSS px: near a cusp κ grows without bound, and a tooth longer than this
 * would cross the canvas. Teeth are clamped to it (keeping their direction).
 */
export const COMB_MAX_TOOTH_CSS = 120;

/** Comb samples per segment for a curve of `count` segments: COMB_SAMPLES, whatever the count. */
export const combSamplesFor = (_count: number): number => COMB_SAMPLES;

/** The comb: teeth at `samples + 1` values of t per segment, joined by the outline through their tips. */
export interface DisplayComb {
  on: boolean;
  /** The curve's segments and basis (the display list's shared array: identity means unchanged). */
  segments: readonly Geometry[];
  basis: Mat4;
  /** Intervals of t per segment (teeth at t = k / samples, k = 0 … samples). */
  samples: number;
  /** World units²: a tooth is κ · scale long. */
  scale: number;
  /** The longest tooth, world units (COMB_MAX_TOOTH_CSS in the view). */
  maxTooth: number;
  color: Rgba;
  /** Line widths, CSS px. */
  toothWidthCss: number;
  outlineWidthCss: number;
}

/** The osculating circle at the current t, and a dot at its centre. */
export interface DisplayCircle {
  on: boolean;
  /** Centre and radius, world units. */
  cx: number;
  cy: number;
  r: number;
  color: Rgba;
  /** Stroke width and the centre dot's radius, CSS px. */
  widthCss: number;
  dotCss: number;
}

/** The tight bounding box. */
export interface DisplayBox {
  on: boolean;
  /** World units. */
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  color: Rgba;
  widthCss: number;
}

/** The three overlays of a display list (each `on` or not). */
export interface DisplayOverlays {
  readonly comb: DisplayComb;
  readonly osc: DisplayCircle;
  readonly bbox: DisplayBox;
}

const rgba = (hex: string): Rgba => Object.freeze([...rgb(hex), 1] as const);
const COMB_RGBA = rgba(OVERLAY_COLOR.comb);
const OSC_RGBA = rgba(OVERLAY_COLOR.osc);
const BOX_RGBA = rgba(OVERLAY_COLOR.bbox);
/** Widths at scale 1 (projector mode multiplies them), CSS px. */
const TOOTH_WIDTH = 1;
const OUTLINE_WIDTH = 1.5;
const CIRCLE_WIDTH = 2;
const CENTRE_DOT = 3;
const BOX_WIDTH = 1.5;
const NO_SEGMENTS: readonly Geometry[] = Object.freeze([]);

/** All three overlays off. */
export function createDisplayOverlays(basis: Mat4): DisplayOverlays {
  return {
    comb: {
      on: false,
      segments: NO_SEGMENTS,
      basis,
      samples: COMB_SAMPLES,
      scale: 0,
      maxTooth: 0,
      color: COMB_RGBA,
      toothWidthCss: TOOTH_WIDTH,
      outlineWidthCss: OUTLINE_WIDTH,
    },
    osc: { on: false, cx: 0, cy: 0, r: 0, color: OSC_RGBA, widthCss: CIRCLE_WIDTH, dotCss: CENTRE_DOT },
    bbox: { on: false, x0: 0, y0: 0, x1: 0, y1: 0, color: BOX_RGBA, widthCss: BOX_WIDTH },
  };
}

const circle = new Float64Array(3);

/**
 * Refill `out` from `state` in `view`: the comb over the drawn curve (`segs` in `basis`, the
 * display list's own), the circle at the scene's t, the box round the whole curve. `scale` is
 * the display style's size factor (projector mode).
 */
export function fillDisplayOverlays(
  out: DisplayOverlays,
  state: AppState,
  view: View,
  segs: readonly Geometry[],
  basis: Mat4,
  scale: number,
): DisplayOverlays {
  const o = overlaysShown(state);
  const { comb, osc, bbox } = out;
  comb.on = o.comb && segs.length > 0;
  comb.segments = segs;
  comb.basis = basis;
  comb.samples = combSamplesFor(segs.length);
  comb.scale = o.combScale;
  comb.maxTooth = COMB_MAX_TOOTH_CSS / view.cssPerUnit;
  comb.toothWidthCss = TOOTH_WIDTH * scale;
  comb.outlineWidthCss = OUTLINE_WIDTH * scale;
  osc.on = o.osc && circleAt(state.scene, circle);
  osc.cx = circle[0] ?? 0;
  osc.cy = circle[1] ?? 0;
  osc.r = circle[2] ?? 0;
  osc.widthCss = CIRCLE_WIDTH * scale;
  osc.dotCss = CENTRE_DOT * scale;
  bbox.on = o.bbox;
  if (o.bbox) {
    const b = curveBounds(sceneDerivatives(state.scene));
    bbox.x0 = b[0] ?? 0;
    bbox.y0 = b[1] ?? 0;
    bbox.x1 = b[2] ?? 0;
    bbox.y1 = b[3] ?? 0;
  }
  bbox.widthCss = BOX_WIDTH * scale;
  return out;
}

/** The osculating circle at the scene's t (u on a spline) into `into`; false where it is hidden. */
function circleAt(scene: Scene, into: Float64Array): boolean {
  const piece = sceneDerivatives(scene).arc.pieces[segmentIndex(scene)];
  // "κ ≈ 0" is measured against the segment's own length (osculatingCircleInto).
  return piece !== undefined && osculatingCircleInto(piece.d, sceneT(scene), piece.length, into);
}

const bounds = new WeakMap<CurveDerivatives, Float64Array>();
const one = new Float64Array(4);
/** The union of every segment's tight box [x0, y0, x1, y1] (memoised per curve). */
function curveBounds(d: CurveDerivatives): Float64Array {
  const hit = bounds.get(d);
  if (hit) return hit;
  const b = new Float64Array([Infinity, Infinity, -Infinity, -Infinity]);
  for (const piece of d.arc.pieces) {
    tightBoundsInto(piece.d, one);
    b[0] = Math.min(b[0] ?? 0, one[0] ?? 0);
    b[1] = Math.min(b[1] ?? 0, one[1] ?? 0);
    b[2] = Math.max(b[2] ?? 0, one[2] ?? 0);
    b[3] = Math.max(b[3] ?? 0, one[3] ?? 0);
  }
  bounds.set(d, b);
  return b;
}

/** Floats per comb sample in `combSamplesInto`'s output: base x, y, tip x, y (world). */
export const COMB_SAMPLE_FLOATS = 4;

const sampleD: Derivative = { x: vec4(), y: vec4() };
const p = vec2();
const tooth = vec2();
/**
 * The comb's teeth on the CPU, as comb.vert computes them: for segment i and k = 0 … samples,
 * at float offset COMB_SAMPLE_FLOATS · (i · (samples + 1) + k), p(k / samples) and the tooth's tip.
 * Grows `out` only when it is too short (returns the array used).
 */
export function combSamplesInto(c: DisplayComb, out: Float64Array): Float64Array {
  const per = c.samples + 1;
  const need = COMB_SAMPLE_FLOATS * per * c.segments.length;
  const buf = out.length >= need ? out : new Float64Array(need);
  for (let i = 0; i < c.segments.length; i++) combSegmentInto(c, i, buf, COMB_SAMPLE_FLOATS * per * i);
  return buf;
}

/**
 * Segment `i`'s teeth alone, as `combSamplesInto` lays them out, from float offset `at` of `out`
 * (which must hold COMB_SAMPLE_FLOATS · (samples + 1) floats from there): what a renderer that
 * redraws only the segments that changed samples (render/canvas2d/comb.ts).
 */
export function combSegmentInto(c: DisplayComb, i: number, out: Float64Array, at = 0): void {
  const g = c.segments[i];
  if (!g) return;
  derivativeInto(g, c.basis, sampleD);
  let o = at;
  for (let k = 0; k <= c.samples; k++) {
    const t = k / c.samples;
    pointAt(sampleD, t, p);
    combToothInto(sampleD, t, c.scale, c.maxTooth, tooth);
    out[o++] = p[0];
    out[o++] = p[1];
    out[o++] = p[0] + tooth[0];
    out[o++] = p[1] + tooth[1];
  }
}
