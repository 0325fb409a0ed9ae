/**
 * The equal-t and equal-distance dots in Copy TikZ (the same dots as Save SVG, dotsFigure.ts); a
 * file of its own so the TikZ writer's chunk, not every page, carries it. Pure.
 */
import type { DisplayList } from '../display/display';
import { figureDots } from './dotsFigure';
import { num } from './figureText';

/**
 * The dots as TikZ commands: `X`, `Y` map world to cm, `cm` a CSS px size to a TikZ length,
 * `color` a hex colour to its \definecolor'd name.
 */
export function dotsTikz(
  list: DisplayList,
  X: (wx: number) => number,
  Y: (wy: number) => number,
  cm: (px: number) => string,
  color: (hex: string) => string,
): string[] {
  return figureDots(list).flatMap((d) => {
    const at = `(${num(X(d.x), 5)},${num(Y(d.y), 5)})`;
    return [
      `\\fill[white] ${at} circle[radius=${cm(d.r + d.ring)}];`,
      `\\fill[${color(d.color)}] ${at} circle[radius=${cm(d.r)}]; % dot, equal ${d.set === 't' ? 't' : 'arc length'}`,
    ];
  });
}
