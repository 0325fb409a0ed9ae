/**
 * The canvas view as a standalone SVG, from the same display list the renderers draw (one source
 * of truth), mirroring the Canvas 2D renderer (src/canvas2d): the grid (minor, major, axes), each
 * curve (every segment of the spline) as exact cubic Bézier path segments of one path
 * (src/math/bezier.ts, through the basis matrices),
 * widths in CSS px with round caps, dashes along t for an exercise's target, the marks (handles
 * as outlined circles, arrows with heads, weights, halos) and the texts as <text>.
 * Coordinates are CSS px of the view, y down (the View's world → CSS map flips y); path
 * coordinates are written at full precision so they read back as the exact control points.
 * Every text goes through escapeXml. Pure: returns a string.
 */
import { bezierFromBasis, bezierPiece } from '../../math/bezier';
import { type View, visibleWorld, worldToCss } from '../../math/space';
import type { DisplayCurve, DisplayList } from '../display/display';
import { CANVAS_COLOR, GRID_COLORS } from '../display/palette';
import {
  CURVE_DASH_ON,
  createMarkShape,
  curveEndInto,
  GRID_LINE_WIDTH,
  gridLineKind,
  MAX_GRID_LINES,
  markShapeAt,
} from '../display/shapes';
import { dotsSvg } from './dotsFigure';
import { escapeXml, type FigureText, hexColor, num } from './figureText';
import { overlaysSvg } from './overlayFigures';

/** A figure's title and description (plain text; escaped here). */
export interface FigureMeta {
  readonly title: string;
  readonly desc?: string;
}

/** World → CSS px (y down) for one view. */
const cssMap = (view: View) => {
  const x = (wx: number) => view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit;
  const y = (wy: number) => view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit;
  return { x, y };
};

/** The grid's lines as SVG, minor first so majors and axes paint over them (the darker wins). */
export function gridSvg(list: DisplayList, view: View): string {
  const vis = visibleWorld(view);
  const step = list.grid.step;
  const colors = GRID_COLORS[list.grid.strong ? 'strong' : 'normal'];
  const x0 = Math.ceil(vis.xMin / step);
  const x1 = Math.floor(vis.xMax / step);
  const y0 = Math.ceil(vis.yMin / step);
  const y1 = Math.floor(vis.yMax / step);
  if (x1 - x0 + 1 + (y1 - y0 + 1) > MAX_GRID_LINES) return '';
  const { x, y } = cssMap(view);
  const W = num(view.cssWidth);
  const H = num(view.cssHeight);
  const kinds: string[][] = [[], [], []];
  for (let k = x0; k <= x1; k++) {
    const kind = gridLineKind(k);
    const px = num(x(k * step), 3);
    kinds[kind]?.push(`M${px} 0V${H}`);
  }
  for (let k = y0; k <= y1; k++) {
    const kind = gridLineKind(k);
    const py = num(y(k * step), 3);
    kinds[kind]?.push(`M0 ${py}H${W}`);
  }
  const names = ['minor', 'major', 'axis'];
  return kinds
    .map((d, i) =>
      d.length
        ? `<path class="grid-${names[i]}" d="${d.join('')}" fill="none" stroke="${colors[i]}" stroke-width="${GRID_LINE_WIDTH[i]}"/>`
        : '',
    )
    .join('\n');
}

/**
 * One curve as SVG: one path, `M` then one exact `C` per segment (`Z` when closed), round caps and
 * joins — or, dashed, one `M…C` piece per dash of every segment with half-disc caps at the chain's
 * two ends. Control points in CSS px.
 */
export function curveSvg(c: DisplayCurve, view: View): string {
  const { x, y } = cssMap(view);
  const ctrl = new Float64Array(8);
  const at = (b: Float64Array, k: number) => `${num(x(b[2 * k] ?? 0))} ${num(y(b[2 * k + 1] ?? 0))}`;
  const cubic = (b: Float64Array) => `C${at(b, 1)} ${at(b, 2)} ${at(b, 3)}`;
  const color = hexColor(c.color[0], c.color[1], c.color[2]);
  const paint = `stroke="${color}" stroke-opacity="${num(c.color[3], 3)}" stroke-width="${num(c.widthCss, 3)}"`;
  if (c.dashes <= 0) {
    const d: string[] = [];
    let endX = Number.NaN;
    let endY = Number.NaN;
    for (const g of c.segments) {
      bezierFromBasis(g, c.basis, ctrl);
      // A new subpath only where a segment does not start at the previous one's end.
      if (ctrl[0] !== endX || ctrl[1] !== endY) d.push(`M${at(ctrl, 0)}`);
      d.push(cubic(ctrl));
      endX = ctrl[6] ?? 0;
      endY = ctrl[7] ?? 0;
    }
    if (c.closed && d.length) d.push('Z');
    return `<path class="curve" d="${d.join('')}" fill="none" ${paint} stroke-linecap="round" stroke-linejoin="round"/>`;
  }
  // Dashes measured along each segment's t (like the shader): flat ends, half-disc caps only at
  // the chain's start and end.
  const piece = new Float64Array(8);
  const d: string[] = [];
  for (const g of c.segments) {
    bezierFromBasis(g, c.basis, ctrl);
    for (let k = 0; k < c.dashes; k++) {
      bezierPiece(ctrl, k / c.dashes, Math.min(1, (k + CURVE_DASH_ON) / c.dashes), piece);
      d.push(`M${at(piece, 0)}${cubic(piece)}`);
    }
  }
  const r = c.widthCss / 2;
  const end = new Float64Array(4);
  const cap = (which: 'start' | 'end') => {
    if (!curveEndInto(c, which, view.cssPerUnit, ctrl, end)) return '';
    const px = x(end[0] ?? 0);
    const py = y(end[1] ?? 0);
    // CSS px are y down: the outward direction's y flips.
    const a = Math.atan2(-(end[3] ?? 0), end[2] ?? 0);
    // From a − 90° through a to a + 90°: increasing angle, SVG's sweep flag 1 (y down).
    const on = (t: number) => `${num(px + r * Math.cos(t), 3)} ${num(py + r * Math.sin(t), 3)}`;
    const R = num(r, 3);
    return `M${on(a - Math.PI / 2)}A${R} ${R} 0 0 1 ${on(a)}A${R} ${R} 0 0 1 ${on(a + Math.PI / 2)}Z`;
  };
  const fill = `fill="${color}" fill-opacity="${num(c.color[3], 3)}"`;
  const caps = c.closed ? '' : `${cap('start')}${cap('end')}`;
  return `<g class="curve curve--dashed"><path d="${d.join('')}" fill="none" ${paint} stroke-linecap="butt"/>${caps ? `<path d="${caps}" ${fill}/>` : ''}</g>`;
}

/** The marks as SVG (shaped as the Canvas 2D renderer draws them: outlined discs, capsules, arrow heads). */
export function marksSvg(list: DisplayList, view: View): string {
  const { x, y } = cssMap(view);
  const out: string[] = [];
  const shape = createMarkShape();
  for (let i = 0; i < list.markCount; i++) {
    const {
      ax,
      ay,
      ux,
      uy,
      len,
      radius: r,
      ring,
      head: h,
      headHalfWidth: hw,
      shaft,
      mark,
    } = markShapeAt(list.marks, i, x, y, 1, shape);
    const alpha = num(mark.alpha, 3);
    const color = hexColor(mark.r, mark.g, mark.b);
    const P = (s: number, t: number) => `${num(ax + ux * s - uy * t, 3)},${num(ay + uy * s + ux * t, 3)}`;
    if (shape.disc) {
      // A handle, the moving point or a halo: a disc with its white outline as the stroke.
      const outline = ring > 0 ? ` stroke="#FFFFFF" stroke-opacity="${alpha}" stroke-width="${num(ring, 3)}"` : '';
      out.push(
        `<circle class="mark mark--disc" cx="${num(ax, 3)}" cy="${num(ay, 3)}" r="${num(r + ring / 2, 3)}" fill="${color}" fill-opacity="${alpha}"${outline}/>`,
      );
      continue;
    }
    const [sx, sy] = P(shaft, 0).split(',');
    const line = (width: number, stroke: string) =>
      `<line x1="${num(ax, 3)}" y1="${num(ay, 3)}" x2="${sx}" y2="${sy}" stroke="${stroke}" stroke-width="${num(width, 3)}" stroke-linecap="round"/>`;
    const headPts = `${P(len, 0)} ${P(len - h, hw)} ${P(len - h, -hw)}`;
    const parts: string[] = [];
    if (ring > 0) {
      parts.push(line(2 * (r + ring), '#FFFFFF'));
      if (h > 0)
        parts.push(
          `<polygon points="${headPts}" fill="#FFFFFF" stroke="#FFFFFF" stroke-width="${num(2 * ring, 3)}" stroke-linejoin="miter" stroke-miterlimit="10"/>`,
        );
    }
    parts.push(line(2 * r, color));
    if (h > 0) parts.push(`<polygon points="${headPts}" fill="${color}"/>`);
    out.push(`<g class="mark mark--${h > 0 ? 'arrow' : 'capsule'}" opacity="${alpha}">${parts.join('')}</g>`);
  }
  return out.join('\n');
}

/** The texts as SVG <text> (labels on a translucent plate, as on screen). */
export function textsSvg(texts: readonly FigureText[]): string {
  return texts
    .map((t) => {
      const label = t.kind !== 'axis';
      const plate = label
        ? `<rect x="${num(t.x, 2)}" y="${num(t.y, 2)}" width="${num(t.w, 2)}" height="${num(t.h, 2)}" rx="3" fill="${CANVAS_COLOR.background}" fill-opacity="0.8"/>`
        : '';
      const font = label
        ? `font-family="KaTeX_Main, Georgia, 'Times New Roman', serif" font-weight="700"`
        : `font-family="system-ui, 'DejaVu Sans', Arial, sans-serif"`;
      // Baseline ~0.8 em below the top of a 1.2-line box.
      const base = t.y + (t.h - t.size) / 2 + t.size * 0.8;
      return `${plate}<text class="${label ? 'label' : 'axis-number'}" data-kind="${t.kind}" x="${num(t.x + 2, 2)}" y="${num(base, 2)}" font-size="${num(t.size, 2)}" ${font} fill="${t.color}">${escapeXml(t.text)}</text>`;
    })
    .join('\n');
}

/** The whole canvas view as an `<svg>` element's markup (CSS px; width/height/viewBox set). */
export function sceneSvgElement(list: DisplayList, view: View, texts: readonly FigureText[], meta: FigureMeta): string {
  const W = num(view.cssWidth, 2);
  const H = num(view.cssHeight, 2);
  const curves: string[] = [];
  for (let i = 0; i < list.curveCount; i++) {
    const c = list.curves[i];
    if (c) curves.push(curveSvg(c, view));
  }
  const overlays = overlaysSvg(list.overlays, view);
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}">`,
    `<title>${escapeXml(meta.title)}</title>`,
    meta.desc ? `<desc>${escapeXml(meta.desc)}</desc>` : '',
    `<rect width="${W}" height="${H}" fill="${CANVAS_COLOR.background}"/>`,
    `<g class="grid">${gridSvg(list, view)}</g>`,
    `<g class="curves">${curves.join('\n')}</g>`,
    dotsSvg(list, view), // over the curves, under the marks, as on the canvas
    // The curvature overlays (overlayFigures.ts): over the curves, under the marks.
    overlays ? `<g class="overlays">${overlays}</g>` : '',
    `<g class="marks">${marksSvg(list, view)}</g>`,
    `<g class="texts">${textsSvg(texts)}</g>`,
    '</svg>',
  ]
    .filter((s) => s !== '')
    .join('\n');
}

/** The whole canvas view as a standalone SVG document (Save SVG). */
export const sceneSvg = (list: DisplayList, view: View, texts: readonly FigureText[], meta: FigureMeta): string =>
  `<?xml version="1.0" encoding="UTF-8"?>\n${sceneSvgElement(list, view, texts, meta)}\n`;

/** Where a world point lands in the SVG (CSS px, y down) — for tests and callers. */
export const svgPoint = (view: View, p: readonly [number, number]): readonly [number, number] => worldToCss(view, p);
