/**
 * The WebGL2 renderer: draws a display list (src/model/display/display.ts) — grid, curves, marks. Owns its
 * GL resources and rebuilds nothing per frame; per draw it uploads uniforms, the curve segments
 * that changed (per display slot, segmentBuffer.ts) and the marks that changed. The canvas keeps
 * its last frame (preserveDrawingBuffer), so when the view, the grid and every curve's basis and
 * style are the last frame's, only the pixels that changed are drawn again (damage.ts): the old
 * and new places of the segments that are other objects (a knot drag under a local rule changes
 * four) and of the marks that moved (Play moves the point at u), grid, segments and marks that
 * reach into that rectangle drawn scissored to it, in the usual order. A change that moves more
 * than half the canvas, or a new tessellation, draws everything; a new list's first whole picture
 * of a long curve or many marks may come over several frames (`marksPerFrame`): the curve in
 * slices of segments, then the dots and overlays, then the marks. With the comb on and no dots,
 * the last curve's paint is done in the comb's paint pass (combLayers.ts), one pass over the
 * damage instead of two; the pixels are the two passes' (within one 8-bit rounding). Sizes arrive in CSS px and
 * become device px here (× view.dpr). Restorable: a new renderer on a restored context draws its
 * first list whole.
 */
import { type Geometry, HERMITE_MATRIX, type Mat4 } from '../../math/hermite';
import { type View, visibleWorld, worldToClipParams } from '../../math/space';
import type { DisplayList, Rgba } from '../../model/display/display';
import { MARK_FIELD } from '../../model/display/displayMarks';
import type { Renderer } from '../renderer';
import { createDeferredPaint } from './coverageMask';
import { createCurveRenderer } from './curveRenderer';
import { addMark, clearRect, createRect, markOverlaps, runsWhere, scissorBox } from './damage';
import { createDotsRenderer } from './dotsRenderer';
import { createGridRenderer } from './gridRenderer';
import { createMarksRenderer, MARK_FLOATS, MARK_VERTICES } from './marksRenderer';
import { must } from './must';
import { createOverlayRenderer } from './overlayRenderer';
import { createSegmentBuffer } from './segmentBuffer';
import { WARM_SEGMENTS } from './warmUp';

/** Curve samples per segment: enough for a smooth thick curve at 4K; the bench varies it. */
export const DEFAULT_CURVE_SEGMENTS = 256;
/**
 * Marks a frame draws at most when a long list's first picture is split across frames (the app's
 * budget, app/stage.ts): 1 000 marks are 15 000 vertices, so a 1 000-knot spline's 3 003 marks take
 * three frames after the one with the grid and curves, and the 100-segment spline's ~300 marks
 * stay in one (docs/performance.md, the import section).
 */
export const MARKS_PER_FRAME = 1000;
/**
 * The share of a split frame's vertex budget (`marksPerFrame` marks' vertices, 15 000 for the
 * app) that a slice of a long curve's coverage strips may take, about: the rest is for the grid
 * and the slice's paint, and slices are made equal (a 1 000-knot spline's ~72 000 strip vertices
 * come in six of ~12 000). The lecture's one segment (~520) and a curve under the share are drawn
 * whole.
 */
const CURVE_SHARE = 0.8;
/** `curveAt` when no curve is coming in slices. */
const NOT_SLICING = Number.MAX_SAFE_INTEGER;

/**
 * What a draw can tell someone watching from outside (the browser tests attach one, see
 * tests/browser/glHelpers.ts; the app attaches none), so the renderer itself keeps no counters.
 * Called with numbers only: nothing is allocated for it.
 */
export interface GlDrawObserver {
  /** `bytes` of curve segment data (`'curve'`), mark data (`'marks'`) or dot parameters (`'dots'`) went to the GPU in the draw under way. */
  uploaded(kind: 'curve' | 'marks' | 'dots', bytes: number): void;
  /** A draw ended, having redrawn `pixels` device px: the whole buffer, the damage rectangle (`partial`), or 0. */
  drawn(pixels: number, partial: boolean): void;
}

/** Curves whose style the renderer compares frame to frame (the display list has 2). */
const MAX_COMPARED_CURVES = 4;
/** A partial redraw covering more than this share of the canvas draws everything instead. */
const MAX_PARTIAL_SHARE = 0.5;
/** Mark runs of a partial redraw closer than this are drawn as one (damage.ts runsWhere). */
const MARK_RUN_GAP = 32;
/** Device px added around the damage (rounding, and the 1 px anti-aliased fringe). */
const DAMAGE_PAD_PX = 2;

/**
 * Create the WebGL2 renderer for a context (`observer`: told what each draw uploaded and redrew).
 * `marksPerFrame` > 0: a whole redraw of a new list with more marks than that (a long spline just
 * imported) draws the grid, curves and overlays in its frame and the marks over the next frames,
 * that many a frame, the last frame's picture equal to one whole draw (`pending`, `settle`); 0
 * draws every frame whole.
 */
export function createGlRenderer(
  gl: WebGL2RenderingContext,
  segments = DEFAULT_CURVE_SEGMENTS,
  observer: GlDrawObserver | null = null,
  marksPerFrame = 0,
): Renderer {
  const grid = createGridRenderer(gl);
  const curve = createCurveRenderer(gl, segments);
  const marks = createMarksRenderer(gl);
  const dots = createDotsRenderer(gl);
  // The curvature overlays (overlayRenderer.ts): over the curves, under the marks.
  const overlays = createOverlayRenderer(gl);
  // A curve's paint left to the comb's paint pass (drawScene): painted there, under the comb.
  const deferred = createDeferredPaint();
  const worldToClip = new Float32Array(4);
  // The marks in device px, as marks.vert wants them (grown to the list's capacity, then reused):
  // what the canvas shows after the last draw.
  let markData = new Float32Array(0);
  let drawn = false; // has a whole frame been drawn on this canvas yet?
  let lastMarkCount = 0;
  // The marks the canvas holds, [0, marksShown) of markData: fewer than lastMarkCount while a
  // whole redraw's marks are still being drawn over the next frames (drawMarkSlice). A partial
  // redraw meanwhile redraws only the marks already shown inside its damage; the later slices
  // draw the rest over it, in order, so no mark is drawn twice over a pixel or missed.
  let marksShown = 0;
  const sliceRun = new Int32Array(2);
  // A long curve's first picture in slices of segments (curveRenderer.ts drawSlice), drawn from
  // the last draw's list and view: the curves before slot `curveAt` are whole on the canvas, its
  // first `segShown` segments are, the curves after it are not yet; the dots and overlays come
  // when every curve is whole (`overShown`), the marks after them (marksShown stays 0 until then).
  // A partial redraw meanwhile draws only what is shown, so every pixel ends as one whole draw.
  let curveAt = NOT_SLICING;
  let segShown = 0;
  let overShown = true;
  const curveBudget = CURVE_SHARE * marksPerFrame * MARK_VERTICES;
  let lastList: DisplayList | null = null;
  let lastView: View | null = null;
  // The marks that changed since the marks renderer last copied them ([lo, hi), accumulated over
  // frames that drew nothing), so it copies only those.
  const changedMarks: [number, number] = [0, 0];
  let pendingLo = 0;
  let pendingHi = Number.POSITIVE_INFINITY; // everything, until a first draw
  // Last frame's view, grid and curve styles and bases (not segments: curve.damage tracks those).
  const seen = new Float64Array(9 + 6 * MAX_COMPARED_CURVES).fill(Number.NaN);
  const seenBasis: (Mat4 | undefined)[] = [];
  let seenCurves = -1;
  // The damage rectangle, its scissor box, as a clip rectangle, and the runs of marks inside it.
  const damage = createRect();
  const scissor = new Int32Array(4);
  const clip = createRect();
  let markRuns = new Int32Array(0);
  // syncMarks' scratch: the held marks it rewrites, and which marks differ from the shifted held ones.
  let held = new Float32Array(0);
  let shiftedDiffers = new Uint8Array(0);
  const markHits = (i: number): boolean =>
    markOverlaps(clip, markData, i, MARK_FLOATS, worldToClip, gl.drawingBufferWidth, gl.drawingBufferHeight);
  // One reused parameter object per curve slot.
  const params: {
    segments: readonly Geometry[];
    basis: Mat4;
    worldToClip: Float32Array;
    widthPx: number;
    color: Rgba;
    dashes: number;
  }[] = [];
  const paramsFor = (list: DisplayList, i: number, view: View) => {
    let p = params[i];
    if (!p) {
      p = { segments: [], basis: HERMITE_MATRIX, worldToClip, widthPx: 1, color: [0, 0, 0, 1], dashes: 0 };
      params[i] = p;
    }
    const c = list.curves[i];
    if (c) {
      p.segments = c.segments;
      p.basis = c.basis;
      p.widthPx = c.widthCss * view.dpr;
      p.color = c.color;
      p.dashes = c.dashes;
    }
    return p;
  };

  /**
   * Grid, curves (clipped to `clipRect` when given) and marks (all when `runList` is null, else
   * its first `runs` runs; the textures get every changed mark either way) into the canvas.
   */
  function drawScene(
    list: DisplayList,
    view: View,
    clipRect: Float64Array | null,
    runList: Int32Array | null,
    runs: number,
  ): void {
    grid.draw(worldToClip, visibleWorld(view), view.dpr, list.grid.strong, list.grid.step);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    // The last curve's paint goes with the comb's (one pass over the damage instead of two,
    // combLayers.ts) when nothing is drawn between them: the comb on, no dots.
    deferred.pending = false;
    let fuseAt = -1;
    if (overShown && list.overlays.comb.on && !dots.draws(list))
      for (let i = 0; i < list.curveCount; i++) if (list.curves[i]) fuseAt = i;
    for (let i = 0; i < list.curveCount; i++) {
      // While a curve comes in slices: the curves before it, and its segments shown so far.
      if (!list.curves[i] || i > curveAt || (i === curveAt && segShown === 0)) continue;
      const p = paramsFor(list, i, view);
      // slot i: its own segment texture
      const bytes =
        i < curveAt
          ? curve.draw(p, i, null, clipRect, i === fuseAt ? deferred : null)
          : curve.drawSlice(p, i, 0, segShown, clipRect);
      observer?.uploaded('curve', bytes);
      if (clipRect) setScissor(); // the curve's paint pass scissors to its own box, then turns it off
    }
    if (overShown) drawOver(list, view, clipRect);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    changedMarks[0] = pendingLo;
    changedMarks[1] = Math.min(pendingHi, list.markCount);
    const bytes = marks.draw(markData, list.markCount, worldToClip, runList, runs, changedMarks);
    pendingLo = Number.POSITIVE_INFINITY;
    pendingHi = 0;
    observer?.uploaded('marks', bytes);
  }

  /** The dots over their curve, from its segment texture (dotsRenderer.ts), and the overlays: over the curves, under the marks. */
  function drawOver(list: DisplayList, view: View, clipRect: Float64Array | null): void {
    const dotBytes = dots.draw(list, view, worldToClip, curve.geometryTexture(list.dots.curve));
    observer?.uploaded('dots', dotBytes);
    const combBytes = overlays.draw(list.overlays, worldToClip, view.dpr, clipRect, deferred.pending ? deferred : null);
    if (combBytes > 0) observer?.uploaded('curve', combBytes);
  }

  /** Does a curve of `list` queue more strip vertices than a slice may (so its first picture is sliced)? */
  function longCurve(list: DisplayList, view: View): boolean {
    for (let i = 0; i < list.curveCount; i++) {
      const c = list.curves[i];
      if (c && curve.segmentVertices(paramsFor(list, i, view), i) * c.segments.length > curveBudget) return true;
    }
    return false;
  }

  /**
   * Where a slice of a sliced picture draws: the canvas's own framebuffer, all of it (no scissor),
   * premultiplied colour blended over what the earlier slices left there.
   */
  function sliceTarget(): void {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.disable(gl.SCISSOR_TEST);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  }

  /**
   * The next part of a sliced picture's curves, over the whole canvas, within curveBudget: the
   * next slice of the curve at `curveAt`, and the curves after it (whole when under the budget,
   * else their first slice); once every curve is whole, the dots and overlays.
   */
  function drawCurveSlice(list: DisplayList, view: View): void {
    sliceTarget();
    let budget = curveBudget;
    while (curveAt < list.curveCount) {
      const c = list.curves[curveAt];
      const p = c ? paramsFor(list, curveAt, view) : null;
      const per = p ? curve.segmentVertices(p, curveAt) : 0;
      const n = c ? c.segments.length : 0;
      if (!p || (segShown === 0 && per * n <= budget)) {
        const bytes = p ? curve.draw(p, curveAt) : 0; // (drawn whether or not anyone observes)
        observer?.uploaded('curve', bytes);
        budget -= per * n;
        curveAt++;
        continue;
      }
      // Slices of equal size, as few as the budget allows (1 000 segments: six of 167).
      const left = n - segShown;
      const size = Math.ceil(left / Math.ceil((left * per) / curveBudget));
      if (size * per > budget && budget < curveBudget) break; // after a whole curve: the next frame
      const end = Math.min(n, segShown + size);
      const bytes = curve.drawSlice(p, curveAt, segShown, end, null);
      observer?.uploaded('curve', bytes);
      budget -= (end - segShown) * per;
      segShown = end;
      if (segShown < n) break;
      curveAt++;
      segShown = 0;
    }
    if (curveAt < list.curveCount) return;
    curveAt = NOT_SLICING;
    segShown = 0;
    if (!overShown) drawOver(list, view, null);
    overShown = true;
  }

  /** The next part of a split picture: the curves' while any is left, else a slice of the marks. */
  function drawSlice(list: DisplayList, view: View): void {
    if (curveAt !== NOT_SLICING || !overShown) drawCurveSlice(list, view);
    else drawMarkSlice(marksPerFrame);
  }

  /** Draw the next `count` marks not yet shown (of the last draw's markData and view) over the whole canvas. */
  function drawMarkSlice(count: number): void {
    const n = lastMarkCount;
    if (marksShown >= n) return;
    const end = Math.min(n, marksShown + count);
    sliceTarget();
    sliceRun[0] = marksShown;
    sliceRun[1] = end;
    changedMarks[0] = pendingLo;
    changedMarks[1] = Math.min(pendingHi, n);
    const bytes = marks.draw(markData, n, worldToClip, sliceRun, 1, changedMarks);
    pendingLo = Number.POSITIVE_INFINITY;
    pendingHi = 0;
    observer?.uploaded('marks', bytes);
    marksShown = end;
  }

  const setScissor = () => {
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(scissor[0] ?? 0, scissor[1] ?? 0, scissor[2] ?? 0, scissor[3] ?? 0);
  };

  /**
   * Are this frame's drawing buffer size, view, grid and every curve's basis and style the last
   * frame's? Remembers this frame's for the next call. Bases compare by identity.
   */
  function sameView(list: DisplayList, view: View): boolean {
    let same = list.curveCount === seenCurves && list.curveCount <= MAX_COMPARED_CURVES;
    let k = 0;
    const put = (v: number) => {
      if (seen[k] !== v) same = false;
      seen[k++] = v;
    };
    put(gl.drawingBufferWidth);
    put(gl.drawingBufferHeight);
    put(view.dpr);
    for (let i = 0; i < 4; i++) put(worldToClip[i] ?? 0);
    put(list.grid.step);
    put(list.grid.strong ? 1 : 0);
    for (let i = 0; i < Math.min(list.curveCount, MAX_COMPARED_CURVES); i++) {
      const c = list.curves[i];
      if (!c) continue;
      if (seenBasis[i] !== c.basis) same = false;
      seenBasis[i] = c.basis;
      put(c.widthCss);
      for (let j = 0; j < 4; j++) put(c.color[j] ?? 0);
      put(c.dashes);
    }
    seenCurves = list.curveCount;
    return same;
  }

  /** Mark `m` of the list, field `k`, as markData holds it: float32, sizes in device px. */
  const deviceValue = (src: Float64Array, m: number, k: number, dpr: number): number => {
    const v = src[m * MARK_FLOATS + k] ?? 0;
    // the last four fields (radius … inset) are sizes: CSS px → device px
    return Math.fround(k >= MARK_FIELD.radius ? v * dpr : v);
  };
  /** Is the list's mark `m` the mark markData holds at `held`? */
  const sameMark = (src: Float64Array, m: number, held: number, dpr: number): boolean => {
    const o = held * MARK_FLOATS;
    for (let k = 0; k < MARK_FLOATS; k++) if (markData[o + k] !== deviceValue(src, m, k, dpr)) return false;
    return true;
  };
  const copyMark = (src: Float64Array, m: number, dpr: number): void => {
    for (let k = 0; k < MARK_FLOATS; k++) markData[m * MARK_FLOATS + k] = deviceValue(src, m, k, dpr);
  };
  /** Damage (when `partial`) the held mark `held` and the list's mark `m`, which replaces it at `m`. */
  const replaceMark = (
    src: Float64Array,
    m: number,
    held: number,
    dpr: number,
    partial: boolean,
    W: number,
    H: number,
  ) => {
    if (partial) addMark(damage, markData, held, MARK_FLOATS, worldToClip, W, H);
    copyMark(src, m, dpr);
    if (partial) addMark(damage, markData, m, MARK_FLOATS, worldToClip, W, H);
  };
  const pending = (lo: number, hi: number) => {
    if (lo < pendingLo) pendingLo = lo;
    if (hi > pendingHi) pendingHi = hi;
  };

  /**
   * Bring markData (what the canvas shows) up to the list's marks, each that changed damaging its
   * old and its new place when `partial`. A frame with another number of marks (a hover halo that
   * comes or goes, drawn under a long spline's thousand knot discs) is matched as one run of marks
   * inserted or removed, where that leaves the fewest marks unmatched: the marks before it against
   * the held ones at the same index, the marks after it against the held ones as many places
   * earlier or later. So a mark that comes or goes damages its own place, not every mark after it
   * (which made the hover of a 1 000-knot spline's handle redraw the whole canvas). Matched marks
   * keep their order among themselves, so every pixel outside the damage is as it was.
   */
  function syncMarks(list: DisplayList, view: View, partial: boolean, W: number, H: number): void {
    const n = list.markCount;
    const src = list.marks;
    const dpr = view.dpr;
    const last = lastMarkCount;
    lastMarkCount = n;
    if (markData.length < Math.max(n, last) * MARK_FLOATS) {
      const grown = new Float32Array(Math.max(src.length, n * MARK_FLOATS)).fill(Number.NaN);
      grown.set(markData.subarray(0, Math.min(markData.length, grown.length)));
      markData = grown;
    }
    const shift = n - last;
    if (shift === 0 || !partial) {
      for (let m = 0; m < Math.max(n, last); m++) {
        if (m >= n) {
          // a mark that went: its old place, then forget it
          if (partial) addMark(damage, markData, m, MARK_FLOATS, worldToClip, W, H);
          markData.fill(Number.NaN, m * MARK_FLOATS, (m + 1) * MARK_FLOATS);
          continue;
        }
        if (sameMark(src, m, m, dpr)) continue;
        replaceMark(src, m, m, dpr, partial, W, H);
        pending(m, m + 1);
      }
      return;
    }
    // The first mark that differs; the held marks from there on, kept aside while markData is rewritten.
    let f = 0;
    while (f < Math.min(n, last) && sameMark(src, f, f, dpr)) f++;
    if (held.length < (last - f) * MARK_FLOATS) held = new Float32Array(markData.length);
    held.set(markData.subarray(f * MARK_FLOATS, last * MARK_FLOATS));
    const sameHeld = (m: number, j: number): boolean => {
      const o = (j - f) * MARK_FLOATS;
      for (let k = 0; k < MARK_FLOATS; k++) if (held[o + k] !== deviceValue(src, m, k, dpr)) return false;
      return true;
    };
    const heldPlace = (j: number) => addMark(damage, held, j - f, MARK_FLOATS, worldToClip, W, H);
    const newPlace = (m: number) => {
      copyMark(src, m, dpr);
      addMark(damage, markData, m, MARK_FLOATS, worldToClip, W, H);
    };
    // Where the marks came or went: the place i that leaves the fewest marks unmatched, marks
    // before i matched with the held mark at the same index, marks from i + shift⁺ on with the
    // held mark `shift` places away.
    const after = Math.max(shift, 0);
    if (shiftedDiffers.length < n) shiftedDiffers = new Uint8Array(markData.length / MARK_FLOATS);
    let cost = 0;
    for (let m = f + after; m < n; m++) {
      const d = sameHeld(m, m - shift) ? 0 : 1;
      shiftedDiffers[m] = d;
      cost += d;
    }
    let best = cost;
    let at = f;
    for (let i = f; i < Math.min(n, last); i++) {
      cost += (sameHeld(i, i) ? 0 : 1) - (shiftedDiffers[i + after] ?? 0);
      if (cost < best) {
        best = cost;
        at = i + 1;
      }
    }
    for (let m = f; m < at; m++) {
      if (sameHeld(m, m)) continue;
      heldPlace(m);
      newPlace(m);
    }
    if (shift > 0) for (let m = at; m < at + shift; m++) newPlace(m);
    else for (let j = at; j < at - shift; j++) heldPlace(j);
    // The shown marks after `at` moved `shift` places; those that came or went are in the damage.
    if (marksShown > at) marksShown = Math.max(at, marksShown + shift);
    for (let m = at + after; m < n; m++) {
      if (shiftedDiffers[m]) {
        heldPlace(m - shift);
        newPlace(m);
      } else copyMark(src, m, dpr);
    }
    markData.fill(Number.NaN, n * MARK_FLOATS, Math.max(n, last) * MARK_FLOATS);
    pending(f, n);
  }

  return {
    draw(list, view) {
      lastList = list;
      lastView = view;
      worldToClipParams(view, worldToClip);
      const W = gl.drawingBufferWidth;
      const H = gl.drawingBufferHeight;
      // Dots that changed draw the frame whole (dotsRenderer.ts: their old places are not known).
      const dotsChanged = dots.changed(list);
      let partial = sameView(list, view) && !dotsChanged && drawn;
      // A list with another number of marks than the canvas shows (a spline imported): its first
      // whole redraw may be split (marksPerFrame).
      const newMarks = !drawn || list.markCount !== lastMarkCount;
      clearRect(damage);
      // The comb's changed segments damage their old and new places; any other overlay that
      // moved (a new t moves the circle) draws the frame whole.
      if (!overlays.damage(list.overlays, worldToClip, view.dpr, damage)) partial = false;
      // Each curve: the old and new places of its changed segments (or it must be drawn whole).
      // Curves first: a frame drawn whole needs no mark's damage measured.
      for (let i = 0; i < list.curveCount && partial; i++) {
        if (list.curves[i] && !curve.damage(paramsFor(list, i, view), i, damage)) partial = false;
      }
      syncMarks(list, view, partial, W, H);
      const area = partial ? scissorBox(damage, DAMAGE_PAD_PX, W, H, scissor) : W * H;
      if (partial && area === 0) {
        drawSlice(list, view);
        observer?.drawn(0, false); // nothing on the canvas changed (but curves or marks still to come)
        return;
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.viewport(0, 0, W, H);
      if (!partial || area > MAX_PARTIAL_SHARE * W * H) {
        // Split only a new list's first picture: a whole redraw of the same marks (a zoom, a
        // pan) draws them all, so a gesture never shows the marks half drawn.
        const split = marksPerFrame > 0 && newMarks;
        curveAt = NOT_SLICING;
        segShown = 0;
        overShown = true;
        if (split && longCurve(list, view)) {
          // The grid whole (the last picture goes at once), then the curves' first slice over it.
          curveAt = 0;
          overShown = false;
          marksShown = 0;
          grid.draw(worldToClip, visibleWorld(view), view.dpr, list.grid.strong, list.grid.step);
          drawCurveSlice(list, view);
        } else {
          marksShown = split && list.markCount > marksPerFrame ? 0 : list.markCount;
          drawScene(list, view, null, marksShown === 0 ? sliceRun : null, 0);
        }
        drawn = true;
        observer?.drawn(W * H, false);
        return;
      }
      clip[0] = scissor[0] ?? 0;
      clip[1] = scissor[1] ?? 0;
      clip[2] = (scissor[0] ?? 0) + (scissor[2] ?? 0);
      clip[3] = (scissor[1] ?? 0) + (scissor[3] ?? 0);
      if (markRuns.length < 2 * list.markCount) markRuns = new Int32Array(2 * list.markCount);
      // Only the marks already shown: the slices to come draw the others over the whole canvas.
      const runs = runsWhere(Math.min(marksShown, list.markCount), markHits, markRuns, MARK_RUN_GAP);
      setScissor();
      drawScene(list, view, clip, markRuns, runs);
      gl.disable(gl.SCISSOR_TEST);
      drawSlice(list, view);
      observer?.drawn(area, true);
    },
    pending() {
      return curveAt !== NOT_SLICING || !overShown || marksShown < lastMarkCount;
    },
    settle() {
      // While curves are still to come: the last draw's list and view drawn whole at once (one
      // coverage pass per curve, no slice's paint or copy), as that draw would have drawn them.
      if ((curveAt !== NOT_SLICING || !overShown) && lastList && lastView) {
        curveAt = NOT_SLICING;
        segShown = 0;
        overShown = true;
        marksShown = lastMarkCount;
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
        gl.disable(gl.SCISSOR_TEST);
        drawScene(lastList, lastView, null, null, 0);
        return;
      }
      drawMarkSlice(lastMarkCount);
    },
    warm(piece) {
      // Pieces, so the GPU runs one at a time (app/stage.ts): the curve's pipelines (the direct
      // pass, coverage, both paint passes, the slice), the marks' texture path, the dots and the
      // overlay shapes, the comb's layers — every pipeline a frame draws but the grid's, which
      // every first frame draws (tests/browser/glWarm.test.ts).
      if (piece < 0 || piece > 3) return false;
      // Into a framebuffer of the canvas's kind (its colour format — RGB when opaque, where ANGLE
      // masks the alpha writes — and a stencil), 2 × 2 px: the canvas is not touched, so the
      // compositor does not wait for these first draws either. Two px wide so that a scissored
      // clear of one pixel is a partial one: ANGLE draws a partial clear with a pipeline of its
      // own (the first partial redraw's clear, a step change's, waited ~35 ms for it).
      const opaque = gl.getContextAttributes()?.alpha === false;
      const fb = must(gl.createFramebuffer(), 'could not create a framebuffer');
      const colour = must(gl.createRenderbuffer(), 'could not create a renderbuffer');
      const stencil = must(gl.createRenderbuffer(), 'could not create a renderbuffer');
      gl.bindRenderbuffer(gl.RENDERBUFFER, colour);
      gl.renderbufferStorage(gl.RENDERBUFFER, opaque ? gl.RGB8 : gl.RGBA8, 2, 2);
      gl.bindRenderbuffer(gl.RENDERBUFFER, stencil);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH24_STENCIL8, 2, 2);
      gl.bindRenderbuffer(gl.RENDERBUFFER, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, colour);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, stencil);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
      if (piece === 0) {
        // a partial redraw's clear (drawScene under a scissor), then the curve's pipelines
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(0, 0, 1, 1);
        gl.clearColor(0, 0, 0, 0);
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.disable(gl.SCISSOR_TEST);
        curve.warm(fb);
      } else if (piece === 1) {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(0, 0, 1, 1);
        marks.warm();
        gl.disable(gl.SCISSOR_TEST);
      } else if (piece === 2) {
        const geometry = createSegmentBuffer(gl, WARM_SEGMENTS.length);
        // (on the curve's geometry unit, which every curve and dots draw binds again)
        gl.activeTexture(gl.TEXTURE1);
        geometry.sync(WARM_SEGMENTS);
        gl.activeTexture(gl.TEXTURE0);
        dots.warm(geometry.texture);
        overlays.warm(fb, false);
        geometry.dispose();
      } else overlays.warm(fb, true);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(fb);
      gl.deleteRenderbuffer(colour);
      gl.deleteRenderbuffer(stencil);
      return true;
    },
    dispose() {
      grid.dispose();
      curve.dispose();
      marks.dispose();
      dots.dispose();
      overlays.dispose();
    },
  };
}
