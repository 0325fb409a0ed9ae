/**
 * The canvas's texts for exported figures (SVG, TikZ): the labels p0, p1, p′0, p′1 and p(t) beside
 * their handles and the axis numbers, as ui/canvasLabels.ts places them on screen — but pure, with
 * text widths estimated from the font size instead of measured (a figure has no DOM). Positions
 * are CSS px in the canvas, y down, top-left corner of each text box.
 */
import type { GeometryKey } from '../../math/hermite';
import { type View, visibleWorld, worldToCss } from '../../math/space';
import { gridStep } from '../canvas/camera';
import { LABEL_IDS, type LabelId, labelAnchor, labelShown } from '../canvas/labelAnchors';
import { type Box, type LabelAnchor, placeLabels } from '../canvas/labelPlacement';
import { formatNumber, MINUS } from '../core/format';
import { featureFigureAnchors } from '../derivatives/featureLabels';
import { casteljauFigureAnchors } from '../display/casteljauLabels';
import { styleFor } from '../display/display';
import { CANVAS_COLOR, ENTRY_COLOR } from '../display/palette';
import type { AppState } from '../state/intents';

/** One positioned text of a figure. */
export interface FigureText {
  /** What it names: a handle, the moving point, or an axis number. */
  readonly kind: GeometryKey | 'pt' | 'axis' | 'casteljau' | 'feature';
  /** Plain Unicode text (p₀, p′₁, p(t), −1). */
  readonly text: string;
  /** The same in LaTeX (math mode included), in the lecture's notation. */
  readonly tex: string;
  /** Top-left corner and estimated size, CSS px in the canvas (y down). */
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
  /** Font size, CSS px. */
  readonly size: number;
  /** CSS hex colour. */
  readonly color: string;
}

const LABEL_TEXT: Readonly<Record<LabelId, string>> = { p0: 'p₀', p1: 'p₁', dp0: 'p′₀', dp1: 'p′₁', pt: 'p(t)' };
const LABEL_TEX: Readonly<Record<LabelId, string>> = {
  p0: '$\\mathbf{p}_0$',
  p1: '$\\mathbf{p}_1$',
  dp0: "$\\mathbf{p}'_0$",
  dp1: "$\\mathbf{p}'_1$",
  pt: '$\\mathbf{p}(t)$',
};
/** Handle disc radii in CSS px at scale 1 (displayMarks.ts). */
const MAX_TICKS = 24;
/** Average advance of a character as a fraction of the font size (a serif/sans estimate). */
const CHAR_EM = 0.6;

/** The number as TeX: U+2212 becomes TeX's minus. */
const numberTex = (s: string): string => `$${s.replace(MINUS, '-')}$`;

/** The figure's texts for `state` seen through `view`: axis numbers first, then the labels. */
export function figureTexts(state: AppState, view: View): FigureText[] {
  const W = view.cssWidth;
  const H = view.cssHeight;
  const scale = styleFor(state).scale; // the marks' scale (display.ts): labels keep their distance from the discs
  const tickSize = 12.8 * scale;
  const tickH = Math.ceil(tickSize * 1.25);
  const labelSize = 16.8 * scale;
  const width = (s: string, size: number) => s.length * size * CHAR_EM + 4;
  const out: FigureText[] = [];
  const obstacles: Box[] = [];

  // Axis numbers at the major grid lines, along the bottom and the left edge.
  const major = 4 * gridStep(view);
  const digits = Math.max(0, -Math.floor(Math.log10(major) + 1e-9));
  const vis = visibleWorld(view);
  const yColumn = width(formatNumber(-88, digits), tickSize) + 4;
  const axis = (text: string, x: number, y: number) => {
    const w = width(text, tickSize);
    out.push({ kind: 'axis', text, tex: numberTex(text), x, y, w, h: tickH, size: tickSize, color: '#4A4A44' });
    obstacles.push({ x, y, w, h: tickH });
  };
  let n = 0;
  for (let i = Math.ceil(vis.xMin / major); i * major <= vis.xMax && n < MAX_TICKS; i++) {
    const text = formatNumber(i * major, digits);
    const w = width(text, tickSize);
    const x = worldToCss(view, [i * major, 0])[0] - w / 2;
    if (x < yColumn || x + w > W - 2) continue;
    axis(text, x, H - tickH - 2);
    n++;
  }
  n = 0;
  for (let i = Math.ceil(vis.yMin / major); i * major <= vis.yMax && n < MAX_TICKS; i++) {
    const text = formatNumber(i * major, digits);
    const y = worldToCss(view, [0, i * major])[1] - tickH / 2;
    if (y < 2 || y + tickH > H - tickH - 4) continue;
    axis(text, 4, y);
    n++;
  }

  // Labels beside their handles, in the order the screen places them.
  const anchors: LabelAnchor[] = [];
  const shown: { id: LabelId; text: string }[] = [];
  for (const id of LABEL_IDS) {
    if (!labelShown(state, id, view, scale)) continue;
    const a = labelAnchor(state, view, id, scale);
    const text = a.arrow ? `${LABEL_TEXT[id]} ${a.arrow}` : LABEL_TEXT[id];
    const h = Math.ceil(labelSize * 1.2);
    anchors.push({ x: a.x, y: a.y, r: a.r, w: width(text, labelSize), h });
    shown.push({ id, text });
  }
  // de Casteljau's level points, placed with the others as on screen (casteljauLabels.ts)
  const castFrom = anchors.length;
  const cast = casteljauFigureAnchors(state, view, scale, (t) => width(t, labelSize), Math.ceil(labelSize * 1.2));
  for (const c of cast) anchors.push(c.anchor);
  // the curve's features, named beside their marks as on screen (derivatives/featureLabels.ts)
  const featureFrom = anchors.length;
  const feats = featureFigureAnchors(state, view, scale, (t) => width(t, labelSize), Math.ceil(labelSize * 1.2));
  for (const f of feats) anchors.push(f.anchor);
  const boxes: Box[] = anchors.map(() => ({ x: 0, y: 0, w: 0, h: 0 }));
  placeLabels(anchors, obstacles, W, H, boxes);
  shown.forEach(({ id, text }, i) => {
    const b = boxes[i] ?? { x: 0, y: 0, w: 0, h: 0 };
    const color = id === 'pt' ? CANVAS_COLOR.pointText : ENTRY_COLOR[id];
    out.push({ kind: id, text, tex: LABEL_TEX[id], x: b.x, y: b.y, w: b.w, h: b.h, size: labelSize, color });
  });
  cast.forEach(({ text, tex, color }, i) => {
    const b = boxes[castFrom + i] ?? { x: 0, y: 0, w: 0, h: 0 };
    out.push({ kind: 'casteljau', text, tex, x: b.x, y: b.y, w: b.w, h: b.h, size: labelSize, color });
  });
  feats.forEach(({ text, tex }, i) => {
    const b = boxes[featureFrom + i] ?? { x: 0, y: 0, w: 0, h: 0 };
    out.push({
      kind: 'feature',
      text,
      tex,
      x: b.x,
      y: b.y,
      w: b.w,
      h: b.h,
      size: labelSize,
      color: CANVAS_COLOR.curve,
    });
  });
  return out;
}

/** `s` safe as XML text and attribute content. */
export const escapeXml = (s: string): string =>
  s.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' })[c] ?? c);

/**
 * A number for a figure file: with `decimals`, rounded and without trailing zeros; without, the
 * shortest text that reads back as the same double (geometry stays exact). Never "-0".
 */
export function num(x: number, decimals?: number): string {
  const s = decimals === undefined ? String(x) : x.toFixed(decimals).replace(/\.0+$|(\.\d*?)0+$/, '$1');
  return s === '-0' ? '0' : s;
}

/** Straight RGB 0..1 as a CSS hex colour. */
export const hexColor = (r: number, g: number, b: number): string =>
  `#${[r, g, b]
    .map((v) =>
      Math.round(Math.min(1, Math.max(0, v)) * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`.toUpperCase();
