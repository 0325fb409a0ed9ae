/**
 * The Derivatives workspace's three small plots (docs/derivatives.md), Canvas 2D on the shared
 * plot surface (plotCanvas.ts): the hodograph p′ as a curve of its own with the current vector
 * from the origin and its ends p′0, p′1 in their handles' colours (every spline segment, so the
 * jumps at C0/G1 joins show as gaps); the speed |p′| and the curvature κ over t (or u). Each has
 * a text alternative (the curve as a whole, then its value at t), rewritten when the panel's
 * throttle says so (at most twice a second while t is scrubbed; ui/kit/speechThrottle.ts).
 *
 * Allocation convention: sampling writes into one scratch vector; a frame that changes nothing
 * (same scene, same size) draws nothing; a frame that moves only t redraws with no allocation.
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
import { createSurface, type PlotStyle, type PlotSurface, readPlotStyle } from './plotCanvas';

/** Samples per segment for the plots' polylines (the maths is exact; this is only the drawing). */
const SAMPLES = 96;
const PAD = 8;

/** A derivative plot. */
export interface DerivativePlot {
  update(state: AppState): void;
  /** Rewrite the three text alternatives for `scene` (the panel throttles this; see speechThrottle.ts). */
  speak(scene: Scene): void;
}

const v = vec2();
const hodo = new Float64Array(6);

type Draw = (c: CanvasRenderingContext2D, s: PlotSurface, style: PlotStyle, scene: Scene) => void;

function createPlot(
  canvas: HTMLCanvasElement,
  text: HTMLElement,
  draw: Draw,
  say: (scene: Scene) => string,
  onResize: () => void,
) {
  let style: PlotStyle | null = null;
  const surface = createSurface(canvas, onResize);
  const memo = createMemo<[Scene, number, number]>();
  return {
    /** Write the text alternative: the whole curve's description, then the value at t (`now`). */
    speak(scene: Scene, now: string) {
      patchText(text, `${say(scene)} ${now}`);
    },
    update(state: AppState) {
      const resized = surface.sync();
      if (resized || !style) style = readPlotStyle(canvas);
      if (!memo.changed(state.scene, surface.cssWidth, surface.cssHeight) && !resized) return;
      const c = surface.ctx;
      c.setTransform(surface.dpr, 0, 0, surface.dpr, 0, 0);
      c.fillStyle = CANVAS_COLOR.background;
      c.fillRect(0, 0, surface.cssWidth, surface.cssHeight);
      if (surface.cssWidth > 2 * PAD && surface.cssHeight > 2 * PAD) draw(c, surface, style, state.scene);
      surface.present();
    },
  };
}

/** A plot of f over the parameter (every segment side by side), with the current t's line. */
function drawOverU(f: (piece: ArcLength, t: number) => number, color: string): Draw {
  return (c, s, style, scene) => {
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
    if (hi - lo < 1e-12) hi = lo + 1;
    const w = s.cssWidth - 2 * PAD;
    const h = s.cssHeight - 2 * PAD;
    const X = (u: number) => PAD + (u / Math.max(1, n)) * w;
    const Y = (y: number) => PAD + h - ((y - lo) / (hi - lo)) * h;
    c.strokeStyle = CANVAS_COLOR.axis;
    c.lineWidth = style.stroke;
    c.beginPath();
    c.moveTo(PAD, Y(0));
    c.lineTo(PAD + w, Y(0));
    c.stroke();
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
    const u = segmentIndex(scene) + sceneT(scene);
    c.strokeStyle = CANVAS_COLOR.point;
    c.lineWidth = 2 * style.stroke;
    c.beginPath();
    c.moveTo(X(u), PAD);
    c.lineTo(X(u), PAD + h);
    c.stroke();
  };
}

/** κ clamped for drawing: a near-cusp's huge |κ| would flatten the rest of the plot. */
const KAPPA_CLAMP = 20;

const drawHodograph: Draw = (c, s, style, scene) => {
  const { pieces } = sceneDerivatives(scene).arc;
  // One scale for x and y (a hodograph's angles mean something), the origin always in view.
  let r = 1e-9;
  for (const p of pieces) {
    hodographControls(p.d, hodo);
    for (let k = 0; k < 6; k++) r = Math.max(r, Math.abs(hodo[k] ?? 0));
  }
  const half = Math.min(s.cssWidth, s.cssHeight) / 2 - PAD;
  const cx = s.cssWidth / 2;
  const cy = s.cssHeight / 2;
  const k = half / r;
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
  const dot = (x: number, y: number, color: string) => {
    c.fillStyle = color;
    c.beginPath();
    c.arc(X(x), Y(y), 4 * style.stroke, 0, 2 * Math.PI);
    c.fill();
  };
  hodographControls(here.d, hodo);
  dot(hodo[0] ?? 0, hodo[1] ?? 0, ENTRY_COLOR.dp0);
  dot(hodo[4] ?? 0, hodo[5] ?? 0, ENTRY_COLOR.dp1);
  velocityAt(here.d, sceneT(scene), v);
  c.strokeStyle = CANVAS_COLOR.point;
  c.lineWidth = 2 * style.stroke;
  c.beginPath();
  c.moveTo(cx, cy);
  c.lineTo(X(v[0]), Y(v[1]));
  c.stroke();
  dot(v[0], v[1], CANVAS_COLOR.point);
};

const param = (scene: Scene) => (sceneSegmentCount(scene) > 1 ? 'u' : 't');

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
        return `Speed |p′(${param(scene)})| from ${formatNumber(lo)} to ${formatNumber(hi)}; length ${formatNumber(d.arc.length, 3)}.`;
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
        const turns = sceneDerivatives(scene).features.filter((f) => f.kind === 'inflection').length;
        return `Curvature κ(${param(scene)}), drawn within ±${KAPPA_CLAMP}; it changes sign ${turns} time${turns === 1 ? '' : 's'} (the inflections).`;
      },
      onResize,
    ),
  ];
  const [hodograph, speed, kappa] = plots;
  return {
    update(state) {
      for (const p of plots) p.update(state);
    },
    speak(scene) {
      const now = plotsNowSpeech(scene);
      hodograph?.speak(scene, now.hodograph);
      speed?.speak(scene, now.speed);
      kappa?.speak(scene, now.kappa);
    },
  };
}
