/**
 * The two plots as one standalone SVG, with the panels' conventions (ui/basisPlot.ts,
 * ui/coordPlot.ts): the basis functions H₀..H₃ (or 1 − t and t) over t ∈ [0, 1] in their entries'
 * colours with a legend of their values at t, and x(t), y(t) stacked with their end points,
 * end slopes and the current t. Every function of t drawn is a cubic polynomial, so each is an
 * exact cubic Bézier: the graph (t, f(t)) with f = [t³ t² t 1]·c is a curve in the monomial basis
 * (the identity matrix) with geometry rows (0, c₀), (0, c₁), (1, c₂), (0, c₃), converted by
 * src/math/bezier.ts like every curve. CSS px, y down. Pure: returns a string.
 */
import { bezierFromBasis } from '../../math/bezier';
import { basisAt, basisPolynomial, coefficients, GEOMETRY_KEYS, type Mat4, polynomialAt } from '../../math/hermite';
import type { Vec4 } from '../../math/vec';
import { formatNumber } from '../core/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../display/palette';
import { basisFor, entriesFor, type Scene, sceneSegment, sceneT } from '../state/scene';
import { escapeXml, num } from './figureText';

/** The monomial basis: [t³ t² t 1] · I · G. */
// biome-ignore format: keep the 4×4 layout
const MONOMIAL: Mat4 = Object.freeze([
  1, 0, 0, 0,
  0, 1, 0, 0,
  0, 0, 1, 0,
  0, 0, 0, 1,
]);

const BASIS_LABELS = ['H₀', 'H₁', 'H₂', 'H₃'];
const LERP_LABELS = ['1 − t', 't'];
const FONT = `font-family="system-ui, 'DejaVu Sans', Arial, sans-serif" font-size="13"`;
const SLOPE_LEN_PX = 30;

/** A plot's rectangle in CSS px and its y range. */
interface Frame {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
  readonly lo: number;
  readonly hi: number;
}

const fx = (f: Frame, t: number) => f.left + t * f.width;
const fy = (f: Frame, v: number) => f.top + ((f.hi - v) / (f.hi - f.lo)) * f.height;

/** The control points (t, value) of the graph of the cubic with [t³ t² t 1] weights `c`. */
export function polynomialBezier(c: Vec4, out: Float64Array = new Float64Array(8)): Float64Array {
  return bezierFromBasis({ p0: [0, c[0]], p1: [0, c[1]], dp0: [1, c[2]], dp1: [0, c[3]] }, MONOMIAL, out);
}

/** The graph of a cubic as one SVG path (`M … C …`) in frame `f`. */
function graph(f: Frame, c: Vec4, color: string, width: number, cls: string): string {
  const b = polynomialBezier(c);
  const P = (i: number) => `${num(fx(f, b[2 * i] ?? 0))} ${num(fy(f, b[2 * i + 1] ?? 0))}`;
  return `<path class="${cls}" d="M${P(0)}C${P(1)} ${P(2)} ${P(3)}" fill="none" stroke="${color}" stroke-width="${width}" stroke-linecap="round"/>`;
}

const text = (x: number, y: number, s: string, fill = '#333', anchor = 'start', cls = 'plot-text') =>
  `<text class="${cls}" x="${num(x, 2)}" y="${num(y, 2)}" ${FONT} fill="${fill}" text-anchor="${anchor}">${escapeXml(s)}</text>`;
const line = (x1: number, y1: number, x2: number, y2: number, stroke: string, w = 1) =>
  `<line x1="${num(x1, 2)}" y1="${num(y1, 2)}" x2="${num(x2, 2)}" y2="${num(y2, 2)}" stroke="${stroke}" stroke-width="${w}"/>`;
const dot = (x: number, y: number, r: number, fill: string) =>
  `<circle cx="${num(x, 2)}" cy="${num(y, 2)}" r="${r}" fill="${fill}" stroke="#FFFFFF" stroke-width="1.5"/>`;

/** The basis plot at (x, y), `w` × `h` CSS px. */
export function basisPlotSvg(scene: Scene, x: number, y: number, w: number, h: number): string {
  const m = basisFor(scene.mode);
  const n = entriesFor(scene.mode).length;
  const names = scene.mode === 'linear' ? LERP_LABELS : BASIS_LABELS;
  const f: Frame = { left: x + 34, top: y + 44, width: w - 48, height: h - 74, lo: -0.25, hi: 1.1 };
  const out: string[] = [
    `<g class="basis-plot">`,
    `<rect x="${x}" y="${y}" width="${w}" height="${h}" fill="#FFFFFF"/>`,
  ];
  for (const v of [0, 0.5, 1]) out.push(line(f.left, fy(f, v), f.left + f.width, fy(f, v), CANVAS_COLOR.gridMajor));
  out.push(line(f.left, f.top, f.left, f.top + f.height, CANVAS_COLOR.axis));
  for (const v of [0, 1]) out.push(text(f.left - 5, fy(f, v) + 4, String(v), '#333', 'end'));
  for (const t of [0, 0.5, 1]) out.push(text(fx(f, t), f.top + f.height + 16, String(t), '#333', 'middle'));
  out.push(text(fx(f, 0.75), f.top + f.height + 16, 't', '#333', 'middle'));
  for (let i = 0; i < n; i++)
    out.push(graph(f, basisPolynomial(i, m), ENTRY_COLOR[GEOMETRY_KEYS[i] ?? 'p0'], 3, `basis basis--${i}`));
  const xt = fx(f, sceneT(scene));
  out.push(line(xt, f.top, xt, f.top + f.height, CANVAS_COLOR.point, 2));
  const values = basisAt(sceneT(scene), m);
  for (let i = 0; i < n; i++) {
    const color = ENTRY_COLOR[GEOMETRY_KEYS[i] ?? 'p0'];
    const v = values[i] ?? 0;
    out.push(dot(xt, fy(f, v), 5, color));
    const label = `${names[i]} = ${formatNumber(v, 3)}`;
    out.push(text(x + 8 + (i % 2) * (w / 2), y + 16 + Math.floor(i / 2) * 17, label, color, 'start', 'legend'));
  }
  out.push('</g>');
  return out.join('\n');
}

/** One coordinate function (axis 0: x(t), 1: y(t)) in frame box (x, y, w, h). */
function coordOne(scene: Scene, axis: 0 | 1, x: number, y: number, w: number, h: number): string {
  const g = sceneSegment(scene);
  const m = basisFor(scene.mode);
  const c = coefficients(g, m)[axis === 0 ? 'x' : 'y'];
  // The range: the polynomial's extremes on [0, 1] (sampled, as the panel) plus 12 % padding.
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (let k = 0; k <= 40; k++) {
    const v = polynomialAt(c, k / 40);
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  const pad = Math.max((hi - lo) * 0.12, 0.1);
  const f: Frame = { left: x + 40, top: y + 4, width: w - 52, height: h - 8, lo: lo - pad, hi: hi + pad };
  const name = axis === 0 ? 'x' : 'y';
  const out: string[] = [
    `<rect x="${num(f.left, 2)}" y="${num(f.top, 2)}" width="${num(f.width, 2)}" height="${num(f.height, 2)}" fill="none" stroke="${CANVAS_COLOR.gridMajor}"/>`,
  ];
  if (f.lo < 0 && f.hi > 0) out.push(line(f.left, fy(f, 0), f.left + f.width, fy(f, 0), CANVAS_COLOR.axis));
  out.push(graph(f, c, CANVAS_COLOR.curve, 2.5, `coord coord--${name}`));
  if (scene.mode === 'hermite')
    for (const [end, key] of [
      [0, 'dp0'],
      [1, 'dp1'],
    ] as const) {
      const dx = f.width;
      const dy = (-g[key][axis] * f.height) / (f.hi - f.lo);
      const len = Math.hypot(dx, dy) || 1;
      const ux = (dx / len) * SLOPE_LEN_PX;
      const uy = (dy / len) * SLOPE_LEN_PX;
      const x0 = fx(f, end);
      const y0 = fy(f, polynomialAt(c, end));
      const [ax, ay, bx, by] = end === 0 ? [x0, y0, x0 + ux, y0 + uy] : [x0 - ux, y0 - uy, x0, y0];
      out.push(line(ax, ay, bx, by, ENTRY_COLOR[key], 3));
    }
  out.push(dot(fx(f, 0), fy(f, polynomialAt(c, 0)), 5, ENTRY_COLOR.p0));
  out.push(dot(fx(f, 1), fy(f, polynomialAt(c, 1)), 5, ENTRY_COLOR.p1));
  const xt = fx(f, sceneT(scene));
  out.push(line(xt, f.top, xt, f.top + f.height, CANVAS_COLOR.point, 2));
  out.push(dot(xt, fy(f, polynomialAt(c, sceneT(scene))), 4.5, CANVAS_COLOR.point));
  out.push(text(x + 4, f.top + f.height / 2 + 4, `${name}(t)`));
  // The legend: end values and slopes, in their entries' colours.
  const keys = entriesFor(scene.mode);
  const names = [`${name}₀`, `${name}₁`, `${name}′₀`, `${name}′₁`];
  keys.forEach((key, i) => {
    const s = `${names[i]} = ${formatNumber(g[key][axis])}`;
    out.push(text(f.left + 6 + i * ((f.width - 12) / 4), f.top + 14, s, ENTRY_COLOR[key], 'start', 'legend'));
  });
  return out.join('\n');
}

/** The coordinate-functions plot (x(t) over y(t)) at (x, y), `w` × `h` CSS px. */
export function coordPlotSvg(scene: Scene, x: number, y: number, w: number, h: number): string {
  const half = (h - 20) / 2;
  return [
    `<g class="coord-plot">`,
    `<rect x="${x}" y="${y}" width="${w}" height="${h}" fill="#FFFFFF"/>`,
    coordOne(scene, 0, x, y, w, half),
    coordOne(scene, 1, x, y + half, w, half),
    text(x + 40 + (w - 52) / 2, y + h - 4, 't', '#333', 'middle'),
    '</g>',
  ].join('\n');
}

/** Both plots side by side as a standalone SVG document (each `w` × `h` CSS px). */
export function plotsSvg(scene: Scene, title: string, w = 360, h = 240): string {
  const W = 2 * w + 16;
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="${W}" height="${h}" viewBox="0 0 ${W} ${h}">`,
    `<title>${escapeXml(title)}</title>`,
    `<rect width="${W}" height="${h}" fill="#FFFFFF"/>`,
    basisPlotSvg(scene, 0, 0, w, h),
    coordPlotSvg(scene, w + 16, 0, w, h),
    '</svg>',
    '',
  ].join('\n');
}
