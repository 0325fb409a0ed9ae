/**
 * The equal-t and equal-distance dots in Save SVG (and, through dotsTikz.ts, Copy TikZ; docs/derivatives.md), drawn as
 * the renderers draw them: the same curve at the same parameter values (dotsDisplay.ts), each set
 * a disc of its colour inside a white outline, the equal-t set first. Pure; returns text.
 */
import type { View } from '../../math/space';
import { vec2 } from '../../math/vec';
import type { DisplayList } from '../display/display';
import { dotPointInto } from '../display/dotsDisplay';
import { hexColor, num } from './figureText';

/** One dot of a figure: its set, its parameter, its centre in world units, radius and outline in CSS px, colour. */
export interface FigureDot {
  set: 't' | 's';
  u: number;
  x: number;
  y: number;
  r: number;
  ring: number;
  color: string;
}

/** The list's dots in paint order (none when it has none). */
export function figureDots(list: DisplayList): FigureDot[] {
  const d = list.dots;
  const c = list.curves[d.curve];
  if (!d.params || !c || d.curve >= list.curveCount || c.segments.length === 0) return [];
  const out: FigureDot[] = [];
  const p = vec2();
  for (const set of ['t', 's'] as const) {
    const us = set === 't' ? d.params.equalT : d.params.equalS;
    const rgba = set === 't' ? d.colorT : d.colorS;
    const color = hexColor(rgba[0], rgba[1], rgba[2]);
    for (let k = 0; k < d.params.count; k++) {
      const u = us[k] ?? 0;
      dotPointInto(c.segments, c.basis, u, p);
      out.push({ set, u, x: p[0], y: p[1], r: set === 't' ? d.radiusT : d.radiusS, ring: d.ring, color });
    }
  }
  return out;
}

/** The dots as an SVG group (CSS px of `view`, y down); '' when there are none. */
export function dotsSvg(list: DisplayList, view: View): string {
  const dots = figureDots(list);
  if (dots.length === 0) return '';
  const x = (wx: number) => view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit;
  const y = (wy: number) => view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit;
  const circles = dots.map(
    (d) =>
      `<circle class="dot dot--${d.set}" data-u="${num(d.u, 6)}" cx="${num(x(d.x), 3)}" cy="${num(y(d.y), 3)}" r="${num(d.r + d.ring / 2, 3)}" fill="${d.color}" stroke="#FFFFFF" stroke-width="${num(d.ring, 3)}"/>`,
  );
  return `<g class="dots" aria-label="equal-t and equal-distance dots">${circles.join('')}</g>`;
}
