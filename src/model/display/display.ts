/**
 * The display list: a plain description of everything the canvas shows, in world units plus
 * CSS-pixel sizes, made from the app state. Lecture policy lives here (what a step shows, the
 * exercise's target, projector widths and scale, hover/active halos); renderers (WebGL2 in
 * src/gl, Canvas 2D in src/canvas2d) draw the list and know nothing of steps or exercises.
 *
 * Allocation convention: one list is created up front (`createDisplayList`) and refilled in place
 * by `fillDisplayList` every frame; refilling from the same state object is a no-op. Renderers
 * read it during `draw` and keep no references into it. Overflowing the preallocated marks is an
 * error, never a silent drop.
 */
import type { Geometry, Mat4 } from '../../math/hermite';
import type { View } from '../../math/space';
import { gridStep } from '../canvas/camera';
import { exerciseById, exerciseTarget } from '../exercises/exercises';
import { MAX_KNOTS, segments } from '../spline/spline';
import type { AppState } from '../state/intents';
import { basisFor, drawMatrix, otherBasis, sceneRowsGeometry } from '../state/scene';
import { writeCasteljauMarks } from './casteljauMarks';
import { MARK_FLOATS, writeMarks } from './displayMarks';
import { createDisplayDots, type DisplayDots, writeDots } from './dotsDisplay';
import { FEATURE_MARKS, writeFeatureMarks } from './featureMarks';
import { createDisplayOverlays, type DisplayOverlays, fillDisplayOverlays } from './overlays';
import { CANVAS_COLOR, rgb } from './palette';

/** Straight (not premultiplied) RGBA, 0..1. */
export type Rgba = readonly [number, number, number, number];

/** A chain of cubic segments (a spline, or one segment) stroked as one curve. */
export interface DisplayCurve {
  /**
   * The segments in order, each ending where the next starts (shared and frozen: the memoised
   * array of `segments(spline)`, never a per-frame copy; identity means "unchanged").
   */
  segments: readonly Geometry[];
  /** The last segment ends at the first one's start (no end caps; a join there instead). */
  closed: boolean;
  /** Row-major basis matrix in the lecture's [t³ t² t 1] layout. */
  basis: Mat4;
  /** Stroke width, CSS px. */
  widthCss: number;
  color: Rgba;
  /** Dashes along each segment's t (on for the first 60 % of each 1/dashes of t); 0 is solid. */
  dashes: number;
}

/**
 * Floats per mark in `DisplayList.marks`:
 *   [0..3]  a.x, a.y, b.x, b.y   world end points (a == b for a disc)
 *   [4..7]  r, g, b, a           straight colour, 0..1
 *   [8..11] radius, head, ring, inset   CSS px: half-width, arrow-head length (0 = none), white
 *                                outline width, and how far the b end is pulled back toward a.
 * The same layout as marks.vert's uniform array, except that sizes are CSS px, not device px.
 */
export { MARK_FLOATS };
/**
 * Marks a list holds by default: a handle, an in- and an out-arrow for every knot of the largest
 * spline, plus room for the lecture's extras (weights, halo, p(t), p′(t)) and the curve's features
 * (featureMarks.ts). The renderers draw any
 * count (GL from an instance buffer), so this is the only limit.
 */
export const MAX_MARKS = 3 * MAX_KNOTS + 64 + FEATURE_MARKS;
/** Curves a list can hold: the exercise's target and the curve itself. */
export const MAX_CURVES = 2;

/** Everything the canvas draws, back to front: grid, curves (in order), marks (in order). */
export interface DisplayList {
  /** `step`: world units between grid lines (every 4th major, 0 is the axis); `strong`: projector contrast. */
  readonly grid: { step: number; strong: boolean };
  /** Slots; the first `curveCount` are drawn. */
  readonly curves: readonly DisplayCurve[];
  curveCount: number;
  /** MARK_FLOATS floats per mark; the first `markCount` are drawn, in paint order. */
  readonly marks: Float64Array;
  markCount: number;
  /** The equal-t and equal-distance dots, drawn over the curves and under the marks (dotsDisplay.ts). */
  readonly dots: DisplayDots;
  /** The curvature overlays (comb, osculating circle, bounding box), over the curves, under the marks. */
  readonly overlays: DisplayOverlays;
  /** The state and view the list was last filled from (refilling from both is skipped). */
  source: AppState | null;
  sourceView: View | null;
}

/** Sizes that depend on the room: the default, or projector mode (read from the back of a hall). */
export interface DisplayStyle {
  /** Curve stroke width, CSS px. */
  readonly curveWidthCss: number;
  /** Size factor for handles and arrows. */
  readonly scale: number;
  /** High-contrast grid. */
  readonly strong: boolean;
}

/** The default style: a curve that reads from the back of a lecture hall. */
export const DEFAULT_STYLE: DisplayStyle = { curveWidthCss: 5, scale: 1, strong: false };
/** Projector mode: a thicker curve, bigger handles, a darker grid. */
export const PROJECTOR_STYLE: DisplayStyle = { curveWidthCss: 8, scale: 1.5, strong: true };
/** The style a state is drawn in. */
export const styleFor = (state: AppState): DisplayStyle => (state.projector ? PROJECTOR_STYLE : DEFAULT_STYLE);

const [cr, cg, cb] = rgb(CANVAS_COLOR.curve);
const CURVE_COLOR: Rgba = Object.freeze([cr, cg, cb, 1] as const);
const [tr, tg, tb] = rgb(CANVAS_COLOR.target);
/** The exercise's target is translucent so the curve reads through it when they coincide. */
const TARGET_COLOR: Rgba = Object.freeze([tr, tg, tb, 0.55] as const);
/** The target is wider than the curve, so matching it leaves a visible halo. */
const TARGET_WIDTH_FACTOR = 1.6;
const TARGET_DASHES = 24;

/** An empty list with room for `maxMarks` marks. */
export function createDisplayList(maxMarks = MAX_MARKS): DisplayList {
  const curves: DisplayCurve[] = [];
  for (let i = 0; i < MAX_CURVES; i++)
    curves.push({
      segments: NO_SEGMENTS,
      closed: false,
      basis: basisFor('hermite'),
      widthCss: 0,
      color: CURVE_COLOR,
      dashes: 0,
    });
  return {
    grid: { step: 1, strong: false },
    curves,
    curveCount: 0,
    marks: new Float64Array(maxMarks * MARK_FLOATS),
    markCount: 0,
    dots: createDisplayDots(),
    overlays: createDisplayOverlays(basisFor('hermite')),
    source: null,
    sourceView: null,
  };
}

const NO_SEGMENTS: readonly Geometry[] = Object.freeze([]);

let rowsListMemo: readonly Geometry[] = NO_SEGMENTS;
/** The one segment's rows as a list, the same list while the rows are the same object. */
function rowsList(rows: Geometry): readonly Geometry[] {
  if (rowsListMemo[0] !== rows) rowsListMemo = Object.freeze([rows]);
  return rowsListMemo;
}

function setCurve(
  c: DisplayCurve,
  segs: readonly Geometry[],
  closed: boolean,
  basis: Mat4,
  widthCss: number,
  color: Rgba,
  dashes: number,
) {
  c.segments = segs;
  c.closed = closed;
  c.basis = basis;
  c.widthCss = widthCss;
  c.color = color;
  c.dashes = dashes;
}

/**
 * Refill `list` from `state` seen through `view` (in place; a no-op when both are the objects it
 * was last filled from — the app replaces them, never mutates them).
 */
export function fillDisplayList(list: DisplayList, state: AppState, view: View): DisplayList {
  if (list.source === state && list.sourceView === view) return list;
  const style = styleFor(state);
  // The grid's spacing follows the zoom (model/camera.ts).
  list.grid.step = gridStep(view);
  list.grid.strong = style.strong;
  let n = 0;
  // The target: the exercise's whole spline (shared, memoised segments) or its one segment.
  const exercise = exerciseById(state.exercise);
  const target = exerciseTarget(exercise);
  const slot = (i: number): DisplayCurve => {
    const c = list.curves[i];
    if (!c) throw new Error(`display list: more than ${MAX_CURVES} curves`);
    return c;
  };
  if (target)
    setCurve(
      slot(n++),
      target,
      exercise?.spline?.target?.closed ?? false,
      basisFor('hermite'),
      style.curveWidthCss * TARGET_WIDTH_FACTOR,
      TARGET_COLOR,
      TARGET_DASHES,
    );
  // The whole spline; in linear mode the lerp matrix makes it the polyline through the knots. In
  // another basis the shader gets that basis's M and the segment's rows in it (the same curve).
  const { scene } = state;
  const { spline } = scene;
  const segs = otherBasis(scene) ? rowsList(sceneRowsGeometry(scene)) : segments(spline);
  setCurve(slot(n), segs, spline.closed, drawMatrix(scene), style.curveWidthCss, CURVE_COLOR, 0);
  writeDots(list.dots, state, n++, style.scale);
  list.curveCount = n;
  fillDisplayOverlays(list.overlays, state, view, segs, drawMatrix(scene), style.scale);
  // De Casteljau's construction under every other mark (casteljauMarks.ts; 0 marks when off).
  const under = writeCasteljauMarks(state, style.scale, view.cssPerUnit, list.marks);
  // The curve's features over it and under the handles (featureMarks.ts; none unless shown).
  const featured = writeFeatureMarks(state, style.scale, list.marks, under);
  list.markCount = writeMarks(state, style.scale, view.cssPerUnit, list.marks, featured, under === 0);
  list.source = state;
  list.sourceView = view;
  return list;
}
