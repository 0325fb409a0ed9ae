/**
 * The coordinate-functions panel (the lecture's "separate into coordinate functions" step):
 * x(t) and y(t) over t ∈ [0, 1], stacked, each with its end values (p0's and p1's colours) and its
 * end slopes x′0, x′1 (p′0's and p′1's colours), and the current t. Redrawn when the state changes.
 * A spline of n > 1 segments is plotted over the whole u ∈ [0, n] with a thin line at every join
 * (integer u); the legend, the end dots and the slopes are those of the segment under u, which the
 * title names. One segment (the lecture) is drawn exactly as before.
 */
import { decimateM4 } from '../../math/decimate';
import { curvePoint, type Geometry, type Mat4 } from '../../math/hermite';
import { vec2 } from '../../math/vec';
import { formatNumber } from '../../model/core/format';
import { CANVAS_COLOR } from '../../model/display/palette';
import { segments } from '../../model/spline/spline';
import { entryColour, segmentName } from '../../model/spline/splineText';
import type { AppState } from '../../model/state/intents';
import { basisFor, sceneSegment, sceneSegmentCount, sceneT, segmentIndex } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { patchAttr, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';
import {
  attachScrub,
  createSurface,
  drawTLine,
  fillLabel,
  type LegendItem,
  type PlotLabel,
  type PlotRect,
  type PlotStyle,
  placeLabel,
  placeLegend,
  textWidth,
  tToX,
} from './plotCanvas';
import { createPlotMarker } from './plotMarker';
import { createStrips } from './plotStrips';

// 40 chords: on a ~300 px plot the chord error of a cubic is < 0.1 px. A spline shares the
// buffer's chords among its segments (at least 2 each: 1 000 segments fit in the buffer).
const SAMPLES = 40;
const MAX_CHORDS = 2000;
const SLOPE_LEN_PX = 30;
// CSS px (per unit of the plot's stroke scale) around a strip that its line's points are taken
// from and a change marks: more than half the line's width (1.25) plus a pixel of anti-aliasing,
// as far as its ends' caps and round joins reach.
const HALO = 4;

/** The coordinate-functions plot. */
export interface CoordPlot {
  update(state: AppState): void;
  /** The labels drawn by the last update (CSS px in the canvas). */
  readonly labels: readonly PlotLabel[];
  /** The x(t) and y(t) plot rectangles laid out by the last update (CSS px in the canvas): the tests' strip heights. */
  readonly areas: readonly PlotRect[];
  readonly style: PlotStyle;
  /** How many of the canvas's strips (plotStrips.ts) the last update that drew painted. */
  readonly lastPaint: { readonly strips: number; readonly of: number };
  /** Updates so far that painted the picture (curves, axes, labels: any strip), and t markers drawn. */
  readonly paints: { readonly pictures: number; readonly markers: number };
}

const p = vec2();

/** The first index k < n with xs[k] ≥ x (n when none): xs is ascending. */
function firstAtOrAfter(xs: Float64Array, n: number, x: number): number {
  let lo = 0;
  let hi = n;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if ((xs[mid] ?? 0) < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// Reused legend entries (the texts change with the numbers; the objects do not).
const items: LegendItem[] = [0, 1, 2, 3].map(() => ({ text: '', color: '' }));
const linearItems = items.slice(0, 2);

/** Entry colours for the segment under u (knot colours in a spline; see entryColour). */
let colourSegment = 0;
let colourSpans = 1;
const colour = (key: 'p0' | 'p1' | 'dp0' | 'dp1'): string => entryColour(key, colourSegment, colourSpans);

function legendItems(g: Geometry, axis: 0 | 1, n: string, linear: boolean): LegendItem[] {
  const keys = ['p0', 'p1', 'dp0', 'dp1'] as const;
  const names = [`${n}₀`, `${n}₁`, `${n}′₀`, `${n}′₁`];
  for (let i = 0; i < 4; i++) {
    const it = items[i];
    const key = keys[i];
    if (!it || !key) continue;
    it.text = `${names[i]} = ${formatNumber(g[key][axis])}`;
    it.color = colour(key);
  }
  return linear ? linearItems : items;
}

/** How to paint: `marksInEveryStrip` paints the marks over the line in every strip (the reference the tests compare the skipping against). */
export interface CoordPlotOptions {
  readonly marksInEveryStrip?: boolean;
}

/** Create the plot on `canvas`; dragging on it scrubs t. */
export function createCoordPlot(
  canvas: HTMLCanvasElement,
  store: Store,
  invalidate: () => void = () => {},
  options: CoordPlotOptions = {},
): CoordPlot {
  const everyStrip = options.marksInEveryStrip ?? false;
  const surface = createSurface(canvas, invalidate);
  // x(u) and y(u) at the samples (kept between updates: only changed segments are sampled again)
  const xs = new Float64Array(MAX_CHORDS + 1);
  const ys = new Float64Array(MAX_CHORDS + 1);
  let outer: PlotRect = { left: 0, top: 0, width: 1, height: 1 };
  // Scrubbing: one segment keeps the shared scrub (t inside the segment under u); a spline's
  // plot spans all of u, so there x maps to u itself.
  let spans = 1;
  attachScrub(canvas, store, () => outer);
  canvas.addEventListener(
    'pointermove',
    (e) => {
      if (spans > 1 && e.buttons === 1) scrubSpline(e);
    },
    { capture: true },
  );
  canvas.addEventListener('pointerdown', (e) => spans > 1 && scrubSpline(e), { capture: true });
  const scrubSpline = (e: PointerEvent) => {
    const b = canvas.getBoundingClientRect();
    const f = Math.min(1, Math.max(0, (e.clientX - b.left - outer.left) / outer.width));
    e.stopImmediatePropagation(); // the shared scrub would clamp u to the segment under it
    if (e.type === 'pointerdown') {
      try {
        canvas.setPointerCapture(e.pointerId);
      } catch {
        // synthetic pointers cannot be captured
      }
    }
    store.dispatch({ type: 'setU', u: f * spans });
  };
  const labels: PlotLabel[] = [];
  // the surface's, read from CSS after a resize or a change of the page's classes
  let style: PlotStyle = { font: '13px sans-serif', fontPx: 13, lineH: 17, stroke: 1 };

  // What the last update sampled: `chords` chords over `spans` segments, `perSpan` each; the
  // segment under u is `seg` (one segment: 40 chords over 1 span, seg 0 — the lecture's plot).
  let chords = SAMPLES;
  let perSpan = SAMPLES;
  let seg = 0;
  // What the strips paint (plotStrips.ts), laid out once per update: per axis its rectangle, value
  // range, decimated line (CSS px) and labels; the segment under u, t and the mode.
  const axes = [0, 1].map((axis) => ({
    axis: axis as 0 | 1,
    r: { left: 0, top: 0, width: 1, height: 1 } as PlotRect,
    lo: 0,
    hi: 1,
    lineX: new Float64Array(MAX_CHORDS + 1),
    lineY: new Float64Array(MAX_CHORDS + 1),
    kept: 0,
    legendFrom: 0,
    legendTo: 0,
    name: 0,
  }));
  const labelColours: string[] = [];
  let drawnG: Geometry | null = null;
  let drawnM: Mat4 | null = null;
  let drawnT = 0;
  let drawnLinear = false;

  // Axis a's rectangle is painted in three parts, in this order: under the line (frame, zero
  // line, joins), the line, over it (slopes, end dots, t). A whole repaint draws the labels and
  // the part under the line once over the canvas (clipped to a strip they give the same pixels)
  // and the rest strip by strip, as a strip repainted alone does.
  const paintUnder = (a: (typeof axes)[number]) => {
    const c = surface.ctx;
    const { r, lo, hi } = a;
    const y = (v: number) => r.top + ((hi - v) / (hi - lo)) * r.height;
    c.lineJoin = 'round'; // a dense line turns sharply every column: miter joins would spike (and cost)
    c.strokeStyle = CANVAS_COLOR.gridMajor;
    c.lineWidth = style.stroke;
    c.strokeRect(r.left + 0.5, r.top + 0.5, r.width, r.height);
    if (lo < 0 && hi > 0) {
      c.strokeStyle = CANVAS_COLOR.axis;
      c.beginPath();
      c.moveTo(r.left, y(0));
      c.lineTo(r.left + r.width, y(0));
      c.stroke();
    }
    // the joins: a thin line at every integer u (left out when they would be under 3 px apart)
    if (spans > 1 && r.width / spans >= 3) {
      c.strokeStyle = CANVAS_COLOR.gridMajor;
      c.lineWidth = style.stroke;
      c.beginPath();
      for (let j = 1; j < spans; j++) {
        const x = Math.round(tToX(r, j / spans)) + 0.5;
        c.moveTo(x, r.top);
        c.lineTo(x, r.top + r.height);
      }
      c.stroke();
    }
  };
  /** Axis a's line through the strip x ∈ [x0, x1] (CSS px), which the context is clipped to. */
  const paintLine = (a: (typeof axes)[number], x0: number, x1: number) => {
    const c = surface.ctx;
    // its points from the last before x0 − halo to the first after x1 + halo (the ends' caps and
    // joins fall outside the strip, so it looks as the whole line)
    c.lineJoin = 'round';
    c.strokeStyle = CANVAS_COLOR.curve;
    c.lineWidth = 2.5 * style.stroke;
    const halo = HALO * style.stroke;
    const from = Math.max(0, firstAtOrAfter(a.lineX, a.kept, x0 - halo) - 1);
    const to = Math.min(a.kept - 1, firstAtOrAfter(a.lineX, a.kept, x1 + halo));
    if (to > from) {
      c.beginPath();
      c.moveTo(a.lineX[from] ?? 0, a.lineY[from] ?? 0);
      for (let k = from + 1; k <= to; k++) c.lineTo(a.lineX[k] ?? 0, a.lineY[k] ?? 0);
      c.stroke();
    }
  };
  const paintOver = (a: (typeof axes)[number]) => {
    const c = surface.ctx;
    const { r, lo, hi, axis } = a;
    const g = drawnG;
    const m = drawnM;
    if (!g || !m) return;
    const samples = axis === 0 ? xs : ys;
    const y = (v: number) => r.top + ((hi - v) / (hi - lo)) * r.height;
    c.lineJoin = 'round';
    // End slopes x′0 and x′1 as short segments of fixed pixel length.
    if (!drawnLinear) {
      const sx = r.width / spans; // px per unit u, which is per unit t
      const sy = r.height / (hi - lo);
      for (const [end, key] of [
        [0, 'dp0'],
        [1, 'dp1'],
      ] as const) {
        const slope = g[key][axis];
        const dx = sx;
        const dy = -slope * sy;
        const len = Math.hypot(dx, dy) || 1;
        const ux = (dx / len) * SLOPE_LEN_PX * style.stroke;
        const uy = (dy / len) * SLOPE_LEN_PX * style.stroke;
        const sx0 = tToX(r, (seg + end) / spans);
        const sy0 = y(samples[(seg + end) * perSpan] ?? 0);
        c.strokeStyle = colour(key);
        c.lineWidth = 3 * style.stroke;
        c.beginPath();
        c.moveTo(sx0 - (end === 1 ? ux : 0), sy0 - (end === 1 ? uy : 0));
        c.lineTo(sx0 + (end === 0 ? ux : 0), sy0 + (end === 0 ? uy : 0));
        c.stroke();
      }
    }
    for (const [end, key] of [
      [0, 'p0'],
      [1, 'p1'],
    ] as const) {
      c.fillStyle = colour(key);
      c.beginPath();
      c.arc(tToX(r, (seg + end) / spans), y(samples[(seg + end) * perSpan] ?? 0), 4 + style.stroke, 0, Math.PI * 2);
      c.fill();
    }
  };

  /**
   * Can paintOver(a) draw anything in x ∈ [x0, x1] (CSS px)? Its marks sit at the segment's two
   * ends (end slopes, end dots); a strip neither reaches is left as it is without painting them,
   * the same pixels for a fraction of the draw calls. (t's line and dots are the marker.)
   */
  const overReaches = (a: (typeof axes)[number], x0: number, x1: number): boolean => {
    if (everyStrip) return true;
    const { r } = a;
    const s = style.stroke;
    const endReach = Math.max(drawnLinear ? 0 : (SLOPE_LEN_PX + 3) * s, 4 + s) + 2;
    const near = (x: number, reach: number) => x + reach >= x0 && x - reach <= x1;
    return near(tToX(r, seg / spans), endReach) || near(tToX(r, (seg + 1) / spans), endReach);
  };

  /** Labels from..to−1 that reach into x ∈ [x0, x1] (a glyph may overhang its box by a little). */
  const paintLabels = (from: number, to: number, x0: number, x1: number) => {
    const c = surface.ctx;
    for (let i = from; i < to; i++) {
      const box = labels[i];
      if (!box || box.left - style.fontPx > x1 || box.left + box.width + style.fontPx < x0) continue;
      c.fillStyle = labelColours[i] ?? '#333';
      fillLabel(c, style, box);
    }
  };

  /** One strip, cleared and clipped: each axis's legend, rectangle and name, in that order. */
  const paintStrip = (x0: number, x1: number) => {
    for (const a of axes) {
      paintLabels(a.legendFrom, a.legendTo, x0, x1);
      paintUnder(a);
      paintLine(a, x0, x1);
      if (overReaches(a, x0, x1)) paintOver(a);
      paintLabels(a.name, a.name + 1, x0, x1);
    }
  };
  /**
   * The whole canvas, cleared: the pixels of every strip painted (paintStrip), in fewer passes.
   * One segment is never painted in part (`update` repaints all of it or none), so its line and
   * marks are stroked once over the whole canvas: clipped strip by strip they cost the raster
   * twice as much (docs/performance.md, "Why the misses remain").
   */
  const paintWhole = () => {
    const { ctx, dpr } = surface;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const all = Number.POSITIVE_INFINITY;
    for (const a of axes) {
      paintLabels(a.legendFrom, a.legendTo, -all, all);
      paintUnder(a);
      if (spans === 1) {
        paintLine(a, -all, all);
        paintOver(a);
      }
      // the parts over the line too: clipped, a small disc or line is not always drawn as unclipped
      else
        strips.each((x0, x1) => {
          paintLine(a, x0, x1);
          if (overReaches(a, x0, x1)) paintOver(a);
        });
      paintLabels(a.name, a.name + 1, -all, all);
    }
  };
  const strips = createStrips(surface);
  const marker = createPlotMarker(surface, () => surface.ctx.canvas);
  let pictures = 0;
  let marked = false;
  /** t's line and dot on each axis, on the page's canvas (plotMarker.ts); `fresh`: the page was just copied whole. */
  const drawMarker = (g: Geometry, m: Mat4, fresh: boolean) => {
    const first = axes[0];
    if (!first) return;
    const s = style.stroke;
    const x = tToX(first.r, (seg + drawnT) / spans);
    const reach = Math.max(s, 3.5 + s) + 2; // the line's half width, the dot, a pixel of anti-aliasing
    marker.begin(x - reach, first.r.top - reach, x + reach, surface.cssHeight, fresh);
    const c = marker.ctx;
    curvePoint(g, drawnT, m, p);
    for (const a of axes) {
      const { r, lo, hi, axis } = a;
      const xt = drawTLine(c, r, (seg + drawnT) / spans, s);
      c.fillStyle = CANVAS_COLOR.point;
      c.beginPath();
      c.arc(xt, r.top + ((hi - p[axis]) / (hi - lo)) * r.height, 3.5 + s, 0, Math.PI * 2);
      c.fill();
    }
    marker.end();
    marked = true;
  };
  let lastPaint = { strips: 0, of: 0 };
  const changed: number[] = [];

  // The plot's title and accessible name say which parameter and segment it shows.
  const title = canvas.closest('section')?.querySelector('.plot__title') ?? null;
  const oneTitle = title?.textContent ?? '';
  // the segment's name: a span the CSS drops where the plots row is narrow (the toolbar names it too)
  const titleText = title ? title.ownerDocument.createTextNode(oneTitle) : null;
  const titleSegment = title ? title.ownerDocument.createElement('span') : null;
  if (title && titleText && titleSegment) {
    titleSegment.className = 'plot__segment';
    title.replaceChildren(titleText, titleSegment);
  }
  const oneLabel = canvas.getAttribute('aria-label') ?? '';
  let named = '';
  const nameTheSegment = (n: number, i: number, knots: number) => {
    const key = `${n}|${i}`;
    if (key === named) return;
    named = key;
    if (n <= 1) {
      if (titleText) patchText(titleText, oneTitle);
      if (titleSegment) patchText(titleSegment, '');
      patchAttr(canvas, 'aria-label', oneLabel);
      return;
    }
    const which = segmentName(i, knots);
    if (titleText) patchText(titleText, 'Coordinate functions x(u), y(u)');
    if (titleSegment) patchText(titleSegment, ` · segment ${i}`);
    patchAttr(
      canvas,
      'aria-label',
      `Plot of x(u) and y(u) over u from 0 to ${n}, joins at whole u; ${which} with its end values and end slopes; drag to set u`,
    );
  };

  const plotted = createMemo<[AppState['scene']]>();
  let fontSet = '';
  // What xs/ys hold: segment i's samples come from sampled[i] under this basis and sampling.
  const sampled: (Geometry | undefined)[] = [];
  const sampling = createMemo<[Mat4, number, number]>(); // basis, chords a span, spans
  const segShown = createMemo<[number]>(); // the segment under u the plot was painted for
  return {
    update(state) {
      const resized = surface.sync();
      const changedScene = plotted.changed(state.scene);
      if (!resized && !changedScene) return;
      const { ctx, dpr, cssWidth: w, cssHeight: hgt } = surface;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      style = surface.style();
      if (resized) fontSet = ''; // a resized canvas's context starts over
      // Set only when it changes: assigning ctx.font makes the browser compute the document's
      // style first (a forced style recalc, ~1–4 ms a drag frame with the panels' changes pending).
      if (fontSet !== style.font) {
        ctx.font = style.font;
        fontSet = style.font;
      }
      const left = Math.ceil(textWidth('y(t)', style.font)) + 10;
      const g = sceneSegment(state.scene);
      const m = basisFor(state.scene.mode);
      const linear = state.scene.mode === 'linear';
      const t = sceneT(state.scene);
      spans = Math.max(1, sceneSegmentCount(state.scene));
      seg = segmentIndex(state.scene);
      const segMoved = segShown.changed(seg);
      colourSegment = seg;
      colourSpans = spans;
      perSpan = Math.max(2, Math.min(SAMPLES, Math.floor(MAX_CHORDS / spans)));
      chords = spans * perSpan;
      // Sampled again only where a segment is another object than last time (a knot drag under
      // a local rule changes four; Play none), unless the sampling itself changed.
      const all = segments(state.scene.spline);
      const resample = sampling.changed(m, perSpan, spans);
      if (sampled.length !== spans) sampled.length = spans;
      changed.length = 0;
      for (let i = 0; i < spans; i++) {
        const seg = all[i] ?? g;
        if (!resample && sampled[i] === seg) continue;
        sampled[i] = seg;
        changed.push(i);
        const last = i === spans - 1 ? perSpan : perSpan - 1; // the segment's end is the next one's start
        for (let k = 0; k <= last; k++) {
          curvePoint(seg, k / perSpan, m, p);
          xs[i * perSpan + k] = p[0];
          ys[i * perSpan + k] = p[1];
        }
      }
      nameTheSegment(spans, seg, state.scene.spline.knots.length);
      // Each coordinate: a legend of its end values (and end slopes) above its plot, so no label
      // sits on a curve and none overlaps another, whatever the panel's size.
      const width = Math.max(10, w - left - 6);
      outer = { left, top: 2, width, height: hgt - 4 };
      let k = 0;
      let y = 2;
      let rescaled = false;
      for (const a of axes) {
        const n = a.axis === 0 ? 'x' : 'y';
        const items = legendItems(g, a.axis, n, linear);
        a.legendFrom = k;
        const legend = placeLegend(style, labels, k, items, left, y, width);
        for (let i = 0; i < items.length; i++) labelColours[k + i] = items[i]?.color ?? '#333';
        k = legend.index;
        a.legendTo = k;
        const ph = Math.max(10, (hgt - 2 - 8) / 2 - legend.height - 2);
        const r = { left, top: y + legend.height + 1, width, height: ph };
        a.r = r;
        // the value range: all samples, padded
        const samples = a.axis === 0 ? xs : ys;
        let lo = Number.POSITIVE_INFINITY;
        let hi = Number.NEGATIVE_INFINITY;
        for (let j = 0; j <= chords; j++) {
          const v = samples[j] ?? 0;
          if (v < lo) lo = v;
          if (v > hi) hi = v;
        }
        const pad = Math.max((hi - lo) * 0.12, 0.1);
        lo -= pad;
        hi += pad;
        if (lo !== a.lo || hi !== a.hi) rescaled = true;
        a.lo = lo;
        a.hi = hi;
        // At most four points a device-pixel column (decimate.ts): a 1 000-segment spline has
        // several chords a column, which would otherwise be stroked one over another.
        const x0 = tToX(r, 0);
        a.kept = decimateM4(samples, chords + 1, x0, (tToX(r, 1) - x0) / chords, 1 / dpr, a.lineX, a.lineY);
        const ky = r.height / (hi - lo);
        const top = r.top + hi * ky;
        for (let j = 0; j < a.kept; j++) a.lineY[j] = top - (a.lineY[j] ?? 0) * ky;
        // the name in the left margin, beside the plot
        a.name = k;
        labelColours[k] = '#333';
        const name = spans > 1 ? (a.axis === 0 ? 'x(u)' : 'y(u)') : a.axis === 0 ? 'x(t)' : 'y(t)';
        k = placeLabel(style, labels, k, name, 4, r.top + (r.height - style.lineH) / 2);
        y += legend.height + 1 + ph + 8;
      }
      labels.length = k;
      labelColours.length = k;
      // Paint again only the columns that changed, when that is all that changed: the segments
      // sampled again (a knot drag: four) and the old and new t line (Play within a segment).
      // Anything else — size, sampling, the segment under u or its values, a value range — is
      // every column.
      const r = axes[0]?.r ?? outer;
      if (resized || resample || rescaled || g !== drawnG || m !== drawnM || linear !== drawnLinear || segMoved) {
        strips.markAll();
      } else if (spans === 1) {
        // one segment is painted whole or not at all (paintWhole strokes it unclipped)
        if (changed.length > 0) strips.markAll();
      } else {
        // a changed sample moves the decimated line up to two columns either side (decimate.ts)
        const reach = 2 / dpr + HALO * style.stroke;
        for (const i of changed) strips.mark(tToX(r, i / spans) - reach, tToX(r, (i + 1) / spans) + reach);
      }
      const movedT = t !== drawnT;
      drawnG = g;
      drawnM = m;
      drawnT = t;
      drawnLinear = linear;
      const painted = strips.flush(paintStrip, paintWhole);
      lastPaint = { strips: painted, of: strips.count };
      if (painted > 0) pictures++;
      // t's line and dots over the picture: again where the picture was painted (it may have
      // covered them) or t moved; a t-only move paints no strip at all
      if (painted > 0 || movedT || !marked) drawMarker(g, m, painted === strips.count);
    },
    get paints() {
      return { pictures, markers: marker.drawn };
    },
    get lastPaint() {
      return lastPaint;
    },
    labels,
    get areas() {
      return axes.map((a) => a.r);
    },
    get style() {
      return style;
    },
  };
}
