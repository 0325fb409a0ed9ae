/**
 * The canvas view as a standalone TikZ document (compiles with pdflatex), from the same display
 * list as the renderers and sceneSvg: the grid, each curve (every segment of the spline, one path)
 * as `.. controls (a) and (b) .. (c)` Bézier segments (src/math/bezier.ts), the marks shaped as the Canvas 2D renderer draws them
 * (outlined discs; arrows as a round-capped shaft plus a triangular head under a white outline),
 * and the labels in the lecture's notation ($\mathbf{p}_0$, $\mathbf{p}'_0$, $\mathbf{p}(t)$).
 * Colours are \definecolor'd from the palette. Units: centimetres, origin at the view's
 * bottom-left corner, y up (TikZ's convention); the view's width is FIGURE_WIDTH_CM and every CSS
 * px size scales with it. Coordinates have 5 decimals (TeX's dimensions hold ~1e-5 pt anyway).
 */
import { bezierFromBasis, bezierPiece } from '../../math/bezier';
import type { View } from '../../math/space';
import type { DisplayCurve, DisplayList } from '../display/display';
import { CANVAS_COLOR, ENTRY_COLOR, GRID_COLORS } from '../display/palette';
import {
  CURVE_DASH_ON,
  createMarkShape,
  curveEndInto,
  GRID_LINE_WIDTH,
  gridLineKind,
  MAX_GRID_LINES,
  markShapeAt,
} from '../display/shapes';
import { dotsTikz } from './dotsTikz';
import type { FigureMeta } from './figureSvg';
import { type FigureText, hexColor, num } from './figureText';
import { overlaysTikz } from './overlayFigures';

/** The figure's width in cm (a slide's text width is ~12 cm). */
export const FIGURE_WIDTH_CM = 12;
/** Points per cm. */
const PT_PER_CM = 72.27 / 2.54;

/** Named colours: the palette's, under names a reader of the .tex recognises. */
const NAMED: Readonly<Record<string, string>> = {
  [ENTRY_COLOR.p0.toUpperCase()]: 'colorPzero',
  [ENTRY_COLOR.p1.toUpperCase()]: 'colorPone',
  [ENTRY_COLOR.dp0.toUpperCase()]: 'colorTangentZero',
  [ENTRY_COLOR.dp1.toUpperCase()]: 'colorTangentOne',
  [CANVAS_COLOR.curve.toUpperCase()]: 'colorCurve',
  [CANVAS_COLOR.target.toUpperCase()]: 'colorTarget',
  [CANVAS_COLOR.point.toUpperCase()]: 'colorPoint',
  [CANVAS_COLOR.pointText.toUpperCase()]: 'colorPointText',
  [CANVAS_COLOR.background.toUpperCase()]: 'colorBackground',
  [CANVAS_COLOR.gridMinor.toUpperCase()]: 'colorGridMinor',
  [CANVAS_COLOR.gridMajor.toUpperCase()]: 'colorGridMajor',
  [CANVAS_COLOR.axis.toUpperCase()]: 'colorAxis',
  [CANVAS_COLOR.gridMinorStrong.toUpperCase()]: 'colorGridMinorStrong',
  [CANVAS_COLOR.gridMajorStrong.toUpperCase()]: 'colorGridMajorStrong',
  [CANVAS_COLOR.axisStrong.toUpperCase()]: 'colorAxisStrong',
  '#FFFFFF': 'white',
};

/** A line of text safe inside a TeX comment (no line breaks; nothing else matters there). */
const texComment = (s: string): string => s.replace(/[\r\n\u2028\u2029]+/g, ' ');

/** The canvas view as a standalone TikZ document. */
export function sceneTikz(list: DisplayList, view: View, texts: readonly FigureText[], meta: FigureMeta): string {
  const k = FIGURE_WIDTH_CM / view.cssWidth; // cm per CSS px
  const W = view.cssWidth;
  const H = view.cssHeight;
  // World → cm (origin bottom-left, y up), CSS px → cm.
  const X = (wx: number) => (W / 2 + (wx - view.centerX) * view.cssPerUnit) * k;
  const Y = (wy: number) => (H / 2 + (wy - view.centerY) * view.cssPerUnit) * k;
  const c = (x: number) => num(x, 5);
  const pt = (wx: number, wy: number) => `(${c(X(wx))},${c(Y(wy))})`;
  const cm = (px: number) => `${num(px * k, 5)}cm`;
  const colors = new Map<string, string>();
  const color = (hex: string): string => {
    const h = hex.toUpperCase();
    let name = colors.get(h);
    if (!name) {
      name = NAMED[h] ?? `color${h.slice(1)}`;
      colors.set(h, name);
    }
    return name;
  };
  const body: string[] = [];
  const w = c(W * k);
  const hgt = c(H * k);
  body.push(`\\clip (0,0) rectangle (${w},${hgt});`);
  body.push(`\\fill[${color(CANVAS_COLOR.background)}] (0,0) rectangle (${w},${hgt});`);

  // Grid: minor, major, axes (in that order, so the darker paints last).
  const step = list.grid.step;
  const strong = list.grid.strong;
  const gridColors = GRID_COLORS[strong ? 'strong' : 'normal'];
  const halfW = W / 2 / view.cssPerUnit;
  const halfH = H / 2 / view.cssPerUnit;
  const x0 = Math.ceil((view.centerX - halfW) / step);
  const x1 = Math.floor((view.centerX + halfW) / step);
  const y0 = Math.ceil((view.centerY - halfH) / step);
  const y1 = Math.floor((view.centerY + halfH) / step);
  if (x1 - x0 + y1 - y0 + 2 <= MAX_GRID_LINES) {
    const lines: string[][] = [[], [], []];
    for (let i = x0; i <= x1; i++) lines[gridLineKind(i)]?.push(`(${c(X(i * step))},0) -- (${c(X(i * step))},${hgt})`);
    for (let i = y0; i <= y1; i++) lines[gridLineKind(i)]?.push(`(0,${c(Y(i * step))}) -- (${w},${c(Y(i * step))})`);
    lines.forEach((l, i) => {
      const col = gridColors[i] ?? CANVAS_COLOR.axis;
      if (l.length) body.push(`\\draw[${color(col)}, line width=${cm(GRID_LINE_WIDTH[i] ?? 1)}] ${l.join(' ')};`);
    });
  }

  // Curves: one path per curve, `.. controls (a) and (b) ..` per segment (`-- cycle` when closed).
  const controls = (b: Float64Array) =>
    ` .. controls ${pt(b[2] ?? 0, b[3] ?? 0)} and ${pt(b[4] ?? 0, b[5] ?? 0)} .. ${pt(b[6] ?? 0, b[7] ?? 0)}`;
  const end = new Float64Array(4);
  const curve = (cv: DisplayCurve) => {
    const ctrl = new Float64Array(8);
    const col = color(hexColor(cv.color[0], cv.color[1], cv.color[2]));
    const op = num(cv.color[3], 3);
    const style = `${col}, line width=${cm(cv.widthCss)}, opacity=${op}`;
    if (cv.dashes <= 0) {
      const path: string[] = [];
      let endX = Number.NaN;
      let endY = Number.NaN;
      for (const g of cv.segments) {
        bezierFromBasis(g, cv.basis, ctrl);
        // A new subpath only where a segment does not start at the previous one's end.
        if (ctrl[0] !== endX || ctrl[1] !== endY)
          path.push(`${path.length ? ' ' : ''}${pt(ctrl[0] ?? 0, ctrl[1] ?? 0)}`);
        path.push(controls(ctrl));
        endX = ctrl[6] ?? 0;
        endY = ctrl[7] ?? 0;
      }
      if (!path.length) return;
      if (cv.closed) path.push(' -- cycle');
      body.push(`\\draw[${style}, line cap=round, line join=round] ${path.join('')};`);
      return;
    }
    const piece = new Float64Array(8);
    const pieces: string[] = [];
    for (const g of cv.segments) {
      bezierFromBasis(g, cv.basis, ctrl);
      for (let i = 0; i < cv.dashes; i++) {
        bezierPiece(ctrl, i / cv.dashes, Math.min(1, (i + CURVE_DASH_ON) / cv.dashes), piece);
        pieces.push(`${pt(piece[0] ?? 0, piece[1] ?? 0)}${controls(piece)}`);
      }
    }
    if (!pieces.length) return;
    body.push(`\\draw[${style}, line cap=butt] ${pieces.join(' ')};`);
    if (cv.closed) return;
    // Half-disc caps at the chain's two ends, facing away from the curve (as the Canvas 2D renderer).
    for (const which of ['start', 'end'] as const) {
      if (!curveEndInto(cv, which, view.cssPerUnit, ctrl, end)) continue;
      const px = end[0] ?? 0;
      const py = end[1] ?? 0;
      // TikZ is y up, as the world is: the direction needs no flip.
      const a = (Math.atan2(end[3] ?? 0, end[2] ?? 0) * 180) / Math.PI;
      const r = (cv.widthCss / 2) * k;
      const sx = X(px) + r * Math.cos(((a - 90) * Math.PI) / 180);
      const sy = Y(py) + r * Math.sin(((a - 90) * Math.PI) / 180);
      body.push(
        `\\fill[${col}, opacity=${op}] (${c(sx)},${c(sy)}) arc[start angle=${num(a - 90, 3)}, end angle=${num(a + 90, 3)}, radius=${num(r, 5)}cm] -- cycle;`,
      );
    }
  };
  for (let i = 0; i < list.curveCount; i++) {
    const cv = list.curves[i];
    if (cv) curve(cv);
  }
  // The curvature overlays (overlayFigures.ts): over the curves, under the marks.
  body.push(
    ...overlaysTikz(list.overlays, { pt, cm, worldCm: (wl) => `${num(wl * view.cssPerUnit * k, 5)}cm`, color }),
  );

  // The equal-t and equal-distance dots over the curves, under the marks (dotsFigure.ts).
  body.push(...dotsTikz(list, X, Y, cm, color));

  // Marks, in paint order, shaped in CSS px (y up, as TikZ) and written in cm.
  const cssX = (wx: number) => W / 2 + (wx - view.centerX) * view.cssPerUnit;
  const cssY = (wy: number) => H / 2 + (wy - view.centerY) * view.cssPerUnit;
  const shape = createMarkShape();
  for (let i = 0; i < list.markCount; i++) {
    const {
      ux,
      uy,
      len,
      radius: r,
      ring,
      head: hd,
      headHalfWidth: hw,
      shaft,
      mark,
    } = markShapeAt(list.marks, i, cssX, cssY, 1, shape);
    const ax = shape.ax * k;
    const ay = shape.ay * k;
    const op = num(mark.alpha, 3);
    const col = color(hexColor(mark.r, mark.g, mark.b));
    // A point s px along the mark and t px across it (left of the direction, y up).
    const P = (s: number, t: number) => `(${c(ax + (ux * s - uy * t) * k)},${c(ay + (uy * s + ux * t) * k)})`;
    const a = `(${c(ax)},${c(ay)})`;
    if (shape.disc) {
      if (ring > 0) body.push(`\\fill[white, opacity=${op}] ${a} circle[radius=${cm(r + ring)}];`);
      body.push(`\\fill[${col}, opacity=${op}] ${a} circle[radius=${cm(r)}];`);
      continue;
    }
    const head = `${P(len, 0)} -- ${P(len - hd, hw)} -- ${P(len - hd, -hw)} -- cycle`;
    const parts: string[] = [];
    if (ring > 0) {
      parts.push(`\\draw[white, line width=${cm(2 * (r + ring))}, line cap=round] ${a} -- ${P(shaft, 0)};`);
      if (hd > 0) parts.push(`\\filldraw[white, line width=${cm(2 * ring)}, line join=miter] ${head};`);
    }
    parts.push(`\\draw[${col}, line width=${cm(2 * r)}, line cap=round] ${a} -- ${P(shaft, 0)};`);
    if (hd > 0) parts.push(`\\fill[${col}] ${head};`);
    body.push(`\\begin{scope}[transparency group, opacity=${op}]`, ...parts, '\\end{scope}');
  }

  // Texts: top-left anchored, at the screen's font sizes scaled with the figure.
  for (const t of texts) {
    const size = t.size * k * PT_PER_CM;
    const font = `\\fontsize{${num(size, 2)}}{${num(size * 1.2, 2)}}\\selectfont${t.kind === 'axis' ? '' : '\\bfseries'}`;
    const at = `(${c((t.x + 2) * k)},${c((H - t.y) * k)})`;
    const plate = t.kind === 'axis' ? '' : `, fill=${color(CANVAS_COLOR.background)}, fill opacity=0.8, text opacity=1`;
    body.push(
      `\\node[anchor=north west, inner sep=0.5pt, text=${color(t.color)}${plate}, font=${font}] at ${at} {${t.tex}};`,
    );
  }

  const defs = [...colors].map(([hex, name]) =>
    name === 'white' ? '' : `\\definecolor{${name}}{HTML}{${hex.slice(1)}}`,
  );
  return [
    `% ${texComment(meta.title)}`,
    meta.desc ? `% ${texComment(meta.desc)}` : '',
    '% Made by Hermite Lab; compiles with pdflatex.',
    // fix-cm: Computer Modern at any size (the labels scale with the figure).
    '\\RequirePackage{fix-cm}',
    '\\documentclass[tikz,border=0pt]{standalone}',
    '\\usepackage{amsmath}',
    ...defs,
    '\\begin{document}',
    '\\begin{tikzpicture}',
    ...body,
    '\\end{tikzpicture}',
    '\\end{document}',
    '',
  ]
    .filter((s) => s !== '')
    .join('\n');
}
