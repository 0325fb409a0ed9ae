/**
 * The Derivatives workspace's three small plots (docs/derivatives.md), Canvas 2D on the shared
 * plot surface (plotCanvas.ts): the hodograph p′ as a curve of its own with the current vector
 * from the origin and its ends p′0, p′1 in their handles' colours (every spline segment, so the
 * jumps at C0/G1 joins show as gaps); the speed |p′| and the curvature κ over t (or u). Each has
 * a text alternative (the curve as a whole, then its value at t), rewritten when the panel's
 * throttle says so (at most twice a second while t is scrubbed; ui/kit/speechThrottle.ts).
 *
 * Allocation convention: sampling writes into one scratch vector; a frame that changes nothing
 * (same scene, same size) draws nothing; a frame that moves only t draws the marker alone
 * (plotMarker.ts), with no allocation.
 */

import type { ArcLength } from '../../math/arcLength';
import { curvatureAt, hodographControls, speedAt, velocityAt } from '../../math/derivative';
import { vec2 } from '../../math/vec';
import { formatNumber, formatPoint } from '../../model/core/format';
import { plotsNowSpeech } from '../../model/derivatives/derivativeSpeech';
import { sceneDerivatives } from '../../model/derivatives/derivativeViews';
import { CANVAS_COLOR, ENTRY_COLOR } from '../../model/display/palette';
import type { AppState } from '../../model/state/intents';
import { type Scene, sceneSegmentCount, sceneT, segmentIndex } from '../../model/state/scene';
import { patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';

import { createSurface, drawLabel, type PlotLabel, type PlotStyle, type PlotSurface, textWidth } from './plotCanvas';

import { createPlotMarker } from './plotMarker';

/** Samples per segment for the plots' polylines (the maths is exact; this is only the drawing). */
const SAMPLES = 96;
const PAD = 8;

/** Which of the three plots are on screen (a lesson step shows some; docs/derivatives.md). */
export type PlotsShown = Readonly<Record<'hodograph' | 'speed' | 'kappa', boolean>>;

const ALL_PLOTS: PlotsShown = Object.freeze({ hodograph: true, speed: true, kappa: true });

/** A derivative plot. */
export interface DerivativePlot {
  /** Draw the plots `shown` for `state`; one not shown draws nothing and catches up when it is. */
  update(state: AppState, shown?: PlotsShown): void;
  /** Per plot (hodograph, speed, κ): draws so far of its picture and of its t marker. */
  readonly paints: readonly { readonly pictures: number; readonly markers: number }[];
  /** Rewrite the text alternatives of the plots `shown` for `scene` (the panel throttles this; see speechThrottle.ts). */
  speak(scene: Scene, shown?: PlotsShown): void;
}

const v = vec2();
const hodo = new Float64Array(6);

/**
 * How a plot draws: its picture (axes, curves, fixed dots: what t does not move) on the backing,
 * and its marker at t on the page's canvas (plotMarker.ts), after `begin` with the marker's box.
 */
interface Draw {
  picture(c: CanvasRenderingContext2D, s: PlotSurface, style: PlotStyle, scene: Scene): void;
  marker(
    c: CanvasRenderingContext2D,
    s: PlotSurface,
    style: PlotStyle,
    scene: Scene,
    begin: (x0: number, y0: number, x1: number, y1: number) => void,
  ): void;
}

function createPlot(
  canvas: HTMLCanvasElement,
  text: HTMLElement,
  draw: Draw,
  say: (scene: Scene) => string,
  onResize: () => void,
) {
  // built with the Derivatives panel, in the frame that first shows it: sized by its observer
  const surface = createSurface(canvas, onResize, false);
  const marker = createPlotMarker(surface, () => surface.ctx.canvas);
  // the picture: the curve (its spline and matrix), the segment under u (the hodograph's dots), the size
  const pictured = createMemo<[Scene['spline'], Scene['mode'], number, number, number]>();
  const shown = createMemo<[Scene]>();
  let pictures = 0;
  return {
    /** Write the text alternative: the whole curve's description, then the value at t (`now`). */
    speak(scene: Scene, now: string) {
      patchText(text, `${say(scene)} ${now}`);
    },
    update(state: AppState) {
      const resized = surface.sync();
      const scene = state.scene;
      const big = surface.cssWidth > 2 * PAD && surface.cssHeight > 2 * PAD;
      const whole =
        pictured.changed(scene.spline, scene.mode, segmentIndex(scene), surface.cssWidth, surface.cssHeight) || resized;
      if (!shown.changed(scene) && !whole) return;
      if (whole) {
        const c = surface.ctx;
        c.setTransform(surface.dpr, 0, 0, surface.dpr, 0, 0);
        c.fillStyle = CANVAS_COLOR.background;
        c.fillRect(0, 0, surface.cssWidth, surface.cssHeight);
        if (big) draw.picture(c, surface, surface.style(), scene);
        surface.present();
        pictures++;
      }
      // t alone moves only the marker: the picture under its last box is put back
      let begun = false;
      if (big)
        draw.marker(marker.ctx, surface, surface.style(), scene, (x0, y0, x1, y1) => {
          marker.begin(x0, y0, x1, y1, whole);
          begun = true;
        });
      if (begun) marker.end();
    },
    get paints() {
      return { pictures, markers: marker.drawn };
    },
  };
}

/**
 * A "nice" axis end at or beyond |v| (1, 2, 2.5 or 5 × 10ᵏ), so the number printed at the axis's
 * end reads at a glance (the basis plot prints 0 and 1); 0 for 0.
 */
export function niceEnd(v: number): number {
  const a = Math.abs(v);
  if (!(a > 1e-12) || !Number.isFinite(a)) return 0;
  const p = 10 ** Math.floor(Math.log10(a));
  const m = [1, 2, 2.5, 5, 10].find((k) => k * p >= a * (1 - 1e-9)) ?? 10;
  return Math.sign(v) * m * p;
}

/** The y axis of a plot of values from `lo` ≤ 0 to `hi` ≥ 0: its nice ends (niceEnd), never empty. */
export function plotRange(lo: number, hi: number): [number, number] {
  const a = niceEnd(Math.min(0, lo));
  const b = niceEnd(Math.max(0, hi));
  return a === b ? [a, a + 1] : [a, b];
}

/** An axis number as printed: up to 2 decimals, trailing zeros dropped, U+2212 for minus. */
export const axisNumber = (v: number): string => `${v < 0 ? '\u2212' : ''}${Number(Math.abs(v).toFixed(2))}`;

/** The parameter's numbers under a plot over u ∈ [0, n]: 0, ½, 1 for one segment, else whole u (at most ~6). */
function paramTicks(n: number): number[] {
  if (n <= 1) return [0, 0.5, 1];
  const step = Math.max(1, Math.ceil(n / 6));
  const out: number[] = [];
  for (let u = 0; u <= n; u += step) out.push(u);
  if (out[out.length - 1] !== n) out.push(n);
  return out;
}

const labelBoxes: PlotLabel[] = [];

/**
 * A plot of f over the parameter (every segment side by side), with the current t's line, and axis
 * numbers as the basis plot has them: the value axis's nice ends (and 0) at the left, the
 * parameter's under the plot with its name (t, or u on a spline).
 */
function drawOverU(f: (piece: ArcLength, t: number) => number, color: string): Draw {
  // the picture's plot rectangle and mapping u → x (CSS px), kept for the marker
  let span = 1;
  let rect = { left: PAD, top: PAD, width: 1, height: 1 };
  return {
    picture(c, s, style, scene) {
      const { pieces } = sceneDerivatives(scene).arc;
      const n = pieces.length;
      let lo = 0;
      let hi = 0;
      for (const p of pieces)
        for (let k = 0; k <= SAMPLES; k++) {
          const y = f(p, k / SAMPLES);
          if (Number.isFinite(y)) {
            lo = Math.min(lo, y);
            hi = Math.max(hi, y);
          }
        }
      [lo, hi] = plotRange(lo, hi);
      c.font = style.font;
      const values = lo < 0 ? [lo, 0, hi] : [0, hi];
      const axisW = Math.max(...values.map((y) => textWidth(axisNumber(y), style.font))) + 6;
      span = Math.max(1, n);
      // the last number under the plot is centred on its end: half of it must fit on the right
      const right = textWidth(axisNumber(span), style.font) / 2 + 2;
      const top = Math.ceil(style.lineH / 2);
      rect = {
        left: axisW,
        top,
        width: Math.max(1, s.cssWidth - axisW - right),
        height: Math.max(1, s.cssHeight - top - style.lineH - 2),
      };
      const r = rect;
      const X = (u: number) => r.left + (u / span) * r.width;
      const Y = (y: number) => r.top + r.height - ((y - lo) / (hi - lo)) * r.height;
      c.strokeStyle = CANVAS_COLOR.axis;
      c.lineWidth = style.stroke;
      c.beginPath();
      c.moveTo(r.left, Math.round(Y(0)) + 0.5);
      c.lineTo(r.left + r.width, Math.round(Y(0)) + 0.5);
      c.moveTo(Math.round(r.left) + 0.5, r.top);
      c.lineTo(Math.round(r.left) + 0.5, r.top + r.height);
      c.stroke();
      c.fillStyle = '#333';
      let k = 0;
      for (const y of values)
        k = drawLabel(c, style, labelBoxes, k, axisNumber(y), r.left - 4, Y(y) - style.lineH / 2, 'right');
      const below = r.top + r.height + 2;
      const ticks = paramTicks(span);
      for (const u of ticks) k = drawLabel(c, style, labelBoxes, k, axisNumber(u), X(u), below, 'center');
      // the parameter's name between the last two numbers, as the basis plot's "t"
      const a = ticks[ticks.length - 2] ?? 0;
      k = drawLabel(c, style, labelBoxes, k, param(scene), X((a + span) / 2), below, 'center');
      c.strokeStyle = color;
      c.lineWidth = 2 * style.stroke;
      pieces.forEach((p, i) => {
        c.beginPath();
        let pen = false;
        for (let k = 0; k <= SAMPLES; k++) {
          const y = f(p, k / SAMPLES);
          // κ is undefined at a cusp: the line breaks there instead of spiking to infinity
          if (!Number.isFinite(y)) {
            pen = false;
            continue;
          }
          const x = X(i + k / SAMPLES);
          const yy = Y(Math.max(lo, Math.min(hi, y)));
          if (pen) c.lineTo(x, yy);
          else c.moveTo(x, yy);
          pen = true;
        }
        c.stroke();
      });
    },
    marker(c, _s, style, scene, begin) {
      const r = rect;
      const x = r.left + ((segmentIndex(scene) + sceneT(scene)) / span) * r.width;
      const reach = style.stroke + 2; // half the line's width and a pixel of anti-aliasing
      begin(x - reach, r.top - 2, x + reach, r.top + r.height + 2);
      c.strokeStyle = CANVAS_COLOR.point;
      c.lineWidth = 2 * style.stroke;
      c.beginPath();
      c.moveTo(x, r.top);
      c.lineTo(x, r.top + r.height);
      c.stroke();
    },
  };
}

/** κ clamped for drawing: a near-cusp's huge |κ| would flatten the rest of the plot. */
const KAPPA_CLAMP = 20;

/**
 * Where the hodograph's origin goes and its scale, CSS px: one scale for x and y (its angles mean
 * something), fitted to the box of its control points and the origin (the box holds the curve: a
 * quadratic lies in the hull of its control points), centred in the plot — not the origin in the
 * middle, which left an S-curve's hodograph a third of the plot. `box` is [xMin, xMax, yMin, yMax].
 */
export function hodographFit(
  box: readonly [number, number, number, number],
  width: number,
  height: number,
  pad: number,
): { cx: number; cy: number; k: number } {
  const x0 = Math.min(0, box[0]);
  const x1 = Math.max(0, box[1]);
  const y0 = Math.min(0, box[2]);
  const y1 = Math.max(0, box[3]);
  const w = Math.max(1, width - 2 * pad);
  const h = Math.max(1, height - 2 * pad);
  const k = Math.min(w / Math.max(x1 - x0, 1e-9), h / Math.max(y1 - y0, 1e-9));
  return { cx: pad + (w - (x1 - x0) * k) / 2 - x0 * k, cy: pad + (h - (y1 - y0) * k) / 2 + y1 * k, k };
}

const hodoBox: [number, number, number, number] = [0, 0, 0, 0];

/** The hodograph's placement on surface `s` (hodographFit over every segment's control points). */
function hodographScale(s: PlotSurface, scene: Scene) {
  const { pieces } = sceneDerivatives(scene).arc;
  hodoBox[0] = 0;
  hodoBox[1] = 0;
  hodoBox[2] = 0;
  hodoBox[3] = 0;
  for (const p of pieces) {
    hodographControls(p.d, hodo);
    for (let k = 0; k < 6; k += 2) {
      const x = hodo[k] ?? 0;
      const y = hodo[k + 1] ?? 0;
      hodoBox[0] = Math.min(hodoBox[0], x);
      hodoBox[1] = Math.max(hodoBox[1], x);
      hodoBox[2] = Math.min(hodoBox[2], y);
      hodoBox[3] = Math.max(hodoBox[3], y);
    }
  }
  return { pieces, ...hodographFit(hodoBox, s.cssWidth, s.cssHeight, PAD) };
}

const drawHodograph: Draw = {
  picture(c, s, style, scene) {
    const { pieces, cx, cy, k } = hodographScale(s, scene);
    const X = (x: number) => cx + x * k;
    const Y = (y: number) => cy - y * k;
    c.strokeStyle = CANVAS_COLOR.axis;
    c.lineWidth = style.stroke;
    c.beginPath();
    c.moveTo(PAD, cy);
    c.lineTo(s.cssWidth - PAD, cy);
    c.moveTo(cx, PAD);
    c.lineTo(cx, s.cssHeight - PAD);
    c.stroke();
    // Each segment's hodograph on its own: a spline's C0/G1 joins are where one ends and the next
    // does not begin (a gap); at a C1 join they meet.
    c.strokeStyle = CANVAS_COLOR.curve;
    c.lineWidth = 2 * style.stroke;
    for (const p of pieces) {
      c.beginPath();
      for (let j = 0; j <= SAMPLES; j++) {
        velocityAt(p.d, j / SAMPLES, v);
        if (j === 0) c.moveTo(X(v[0]), Y(v[1]));
        else c.lineTo(X(v[0]), Y(v[1]));
      }
      c.stroke();
    }
    const here = pieces[segmentIndex(scene)];
    if (!here) return;
    hodographControls(here.d, hodo);
    hodographDot(c, style, X(hodo[0] ?? 0), Y(hodo[1] ?? 0), ENTRY_COLOR.dp0);
    hodographDot(c, style, X(hodo[4] ?? 0), Y(hodo[5] ?? 0), ENTRY_COLOR.dp1);
  },
  // the current vector p′ from the origin, and its tip
  marker(c, s, style, scene, begin) {
    const { pieces, cx, cy, k } = hodographScale(s, scene);
    const here = pieces[segmentIndex(scene)];
    if (!here) return;
    velocityAt(here.d, sceneT(scene), v);
    const x = cx + v[0] * k;
    const y = cy - v[1] * k;
    const reach = 4 * style.stroke + 2; // the tip's radius (wider than the line) and a pixel of anti-aliasing
    begin(Math.min(cx, x) - reach, Math.min(cy, y) - reach, Math.max(cx, x) + reach, Math.max(cy, y) + reach);
    c.strokeStyle = CANVAS_COLOR.point;
    c.lineWidth = 2 * style.stroke;
    c.beginPath();
    c.moveTo(cx, cy);
    c.lineTo(x, y);
    c.stroke();
    hodographDot(c, style, x, y, CANVAS_COLOR.point);
  },
};

function hodographDot(c: CanvasRenderingContext2D, style: PlotStyle, x: number, y: number, color: string): void {
  c.fillStyle = color;
  c.beginPath();
  c.arc(x, y, 4 * style.stroke, 0, 2 * Math.PI);
  c.fill();
}

const param = (scene: Scene) => (sceneSegmentCount(scene) > 1 ? 'u' : 't');

/** The parameter's span under the plots, spoken: "t from 0 to 1", "u from 0 to 4". */
const axisSpan = (scene: Scene) => `${param(scene)} from 0 to ${Math.max(1, sceneSegmentCount(scene))}`;

/** Build the three plots on their canvases, each with its text alternative; `onResize` when one is resized. */
export function createDerivativePlots(
  hosts: Readonly<Record<'hodograph' | 'speed' | 'kappa', { canvas: HTMLCanvasElement; text: HTMLElement }>>,
  onResize: () => void = () => {},
): DerivativePlot {
  const plots = [
    createPlot(
      hosts.hodograph.canvas,
      hosts.hodograph.text,
      drawHodograph,
      (scene) => {
        const { pieces } = sceneDerivatives(scene).arc;
        return pieces
          .map((p, i) => {
            hodographControls(p.d, hodo);
            const name = pieces.length > 1 ? `Segment ${i}: ` : '';
            return `${name}the hodograph p′ is a parabola from p′0 = ${formatPoint([hodo[0] ?? 0, hodo[1] ?? 0])} to p′1 = ${formatPoint([hodo[4] ?? 0, hodo[5] ?? 0])}, its middle Bézier point ${formatPoint([hodo[2] ?? 0, hodo[3] ?? 0])}.`;
          })
          .join(' ');
      },
      onResize,
    ),
    createPlot(
      hosts.speed.canvas,
      hosts.speed.text,
      drawOverU((p, t) => speedAt(p.d, t), ENTRY_COLOR.p0),
      (scene) => {
        const d = sceneDerivatives(scene);
        let lo = Number.POSITIVE_INFINITY;
        let hi = 0;
        for (const p of d.arc.pieces)
          for (let k = 0; k <= SAMPLES; k++) {
            const sp = speedAt(p.d, k / SAMPLES);
            lo = Math.min(lo, sp);
            hi = Math.max(hi, sp);
          }
        const [, top] = plotRange(0, hi);
        return `Speed |p′(${param(scene)})| over ${axisSpan(scene)}, on an axis from 0 to ${axisNumber(top)}: from ${formatNumber(lo)} to ${formatNumber(hi)}; length ${formatNumber(d.arc.length, 3)}.`;
      },
      onResize,
    ),
    createPlot(
      hosts.kappa.canvas,
      hosts.kappa.text,
      drawOverU((p, t) => {
        const k = curvatureAt(p.d, t);
        return Number.isFinite(k) ? Math.max(-KAPPA_CLAMP, Math.min(KAPPA_CLAMP, k)) : k;
      }, ENTRY_COLOR.dp1),
      (scene) => {
        const d = sceneDerivatives(scene);
        const turns = d.features.filter((f) => f.kind === 'inflection').length;
        let lo = 0;
        let hi = 0;
        for (const p of d.arc.pieces)
          for (let k = 0; k <= SAMPLES; k++) {
            const c = curvatureAt(p.d, k / SAMPLES);
            if (!Number.isFinite(c)) continue;
            lo = Math.min(lo, Math.max(-KAPPA_CLAMP, c));
            hi = Math.max(hi, Math.min(KAPPA_CLAMP, c));
          }
        const [a, b] = plotRange(lo, hi);
        return `Curvature κ(${param(scene)}) over ${axisSpan(scene)}, on an axis from ${axisNumber(a)} to ${axisNumber(b)} (drawn within ±${KAPPA_CLAMP}); it changes sign ${turns} time${turns === 1 ? '' : 's'} (the inflections).`;
      },
      onResize,
    ),
  ];
  const [hodograph, speed, kappa] = plots;
  return {
    update(state, shown = ALL_PLOTS) {
      if (shown.hodograph) hodograph?.update(state);
      if (shown.speed) speed?.update(state);
      if (shown.kappa) kappa?.update(state);
    },
    get paints() {
      return plots.map((p) => p.paints);
    },
    speak(scene, shown = ALL_PLOTS) {
      const now = plotsNowSpeech(scene);
      if (shown.hodograph) hodograph?.speak(scene, now.hodograph);
      if (shown.speed) speed?.speak(scene, now.speed);
      if (shown.kappa) kappa?.speak(scene, now.kappa);
    },
  };
}
