/**
 * The curvature overlays in Save SVG and Copy TikZ (docs/derivatives.md, "Overlays"), from the
 * same display list and the same CPU teeth (display/overlays.ts `combSamplesInto`) the Canvas 2D
 * renderer draws: the comb's teeth and outline (square caps), the osculating circle with its
 * centre dot, the bounding box. Pure: strings.
 */
import type { View } from '../../math/space';
import { COMB_SAMPLE_FLOATS, combSamplesInto, type DisplayOverlays } from '../display/overlays';
import { hexColor, num } from './figureText';

/** The overlays that are on, as SVG (CSS px of the view, y down); '' when none is. */
export function overlaysSvg(o: DisplayOverlays, view: View): string {
  const x = (wx: number) => num(view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit, 3);
  const y = (wy: number) => num(view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit, 3);
  const out: string[] = [];
  const c = o.comb;
  if (c.on) {
    const s = combSamplesInto(c, new Float64Array(0));
    const per = c.samples + 1;
    const teeth: string[] = [];
    const outline: string[] = [];
    for (let i = 0; i < per * c.segments.length; i++) {
      const f = i * COMB_SAMPLE_FLOATS;
      const tip = `${x(s[f + 2] ?? 0)} ${y(s[f + 3] ?? 0)}`;
      teeth.push(`M${x(s[f] ?? 0)} ${y(s[f + 1] ?? 0)}L${tip}`);
      outline.push(`${i % per === 0 ? 'M' : 'L'}${tip}`);
    }
    const color = hexColor(c.color[0], c.color[1], c.color[2]);
    out.push(
      `<g class="overlay overlay--comb" fill="none" stroke="${color}" stroke-linecap="square">`,
      `<path class="comb-teeth" d="${teeth.join('')}" stroke-width="${num(c.toothWidthCss, 3)}"/>`,
      `<path class="comb-outline" d="${outline.join('')}" stroke-width="${num(c.outlineWidthCss, 3)}"/>`,
      '</g>',
    );
  }
  const b = o.bbox;
  if (b.on) {
    const color = hexColor(b.color[0], b.color[1], b.color[2]);
    const w = num((b.x1 - b.x0) * view.cssPerUnit, 3);
    const h = num((b.y1 - b.y0) * view.cssPerUnit, 3);
    out.push(
      `<rect class="overlay overlay--bbox" x="${x(b.x0)}" y="${y(b.y1)}" width="${w}" height="${h}" fill="none" stroke="${color}" stroke-width="${num(b.widthCss, 3)}"/>`,
    );
  }
  const k = o.osc;
  if (k.on) {
    const color = hexColor(k.color[0], k.color[1], k.color[2]);
    out.push(
      `<g class="overlay overlay--osculating">`,
      `<circle cx="${x(k.cx)}" cy="${y(k.cy)}" r="${num(k.r * view.cssPerUnit, 3)}" fill="none" stroke="${color}" stroke-width="${num(k.widthCss, 3)}"/>`,
      `<circle cx="${x(k.cx)}" cy="${y(k.cy)}" r="${num(k.dotCss, 3)}" fill="${color}"/>`,
      '</g>',
    );
  }
  return out.join('\n');
}

/** How sceneTikz writes things: a world point, a CSS-px length, a world length (cm), a colour's name. */
export interface TikzWriters {
  readonly pt: (wx: number, wy: number) => string;
  readonly cm: (px: number) => string;
  readonly worldCm: (w: number) => string;
  readonly color: (hex: string) => string;
}

/** The overlays that are on, as TikZ commands (one per line, none when none is on). */
export function overlaysTikz(o: DisplayOverlays, w: TikzWriters): string[] {
  const out: string[] = [];
  const c = o.comb;
  if (c.on) {
    const s = combSamplesInto(c, new Float64Array(0));
    const per = c.samples + 1;
    const col = w.color(hexColor(c.color[0], c.color[1], c.color[2]));
    for (let seg = 0; seg < c.segments.length; seg++) {
      const teeth: string[] = [];
      const outline: string[] = [];
      for (let k = 0; k < per; k++) {
        const f = (seg * per + k) * COMB_SAMPLE_FLOATS;
        const tip = w.pt(s[f + 2] ?? 0, s[f + 3] ?? 0);
        teeth.push(`${w.pt(s[f] ?? 0, s[f + 1] ?? 0)} -- ${tip}`);
        outline.push(tip);
      }
      out.push(`\\draw[${col}, line width=${w.cm(c.toothWidthCss)}, line cap=rect] ${teeth.join(' ')};`);
      out.push(`\\draw[${col}, line width=${w.cm(c.outlineWidthCss)}, line cap=rect] ${outline.join(' -- ')};`);
    }
  }
  const b = o.bbox;
  if (b.on) {
    const col = w.color(hexColor(b.color[0], b.color[1], b.color[2]));
    out.push(`\\draw[${col}, line width=${w.cm(b.widthCss)}] ${w.pt(b.x0, b.y0)} rectangle ${w.pt(b.x1, b.y1)};`);
  }
  const k = o.osc;
  if (k.on) {
    const col = w.color(hexColor(k.color[0], k.color[1], k.color[2]));
    out.push(`\\draw[${col}, line width=${w.cm(k.widthCss)}] ${w.pt(k.cx, k.cy)} circle[radius=${w.worldCm(k.r)}];`);
    out.push(`\\fill[${col}] ${w.pt(k.cx, k.cy)} circle[radius=${w.cm(k.dotCss)}];`);
  }
  return out;
}
