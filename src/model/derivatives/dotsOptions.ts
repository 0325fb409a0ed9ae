/**
 * The equal-t / equal-distance dots' options and the constant-speed Play (docs/derivatives.md,
 * "Equal-t and equal-distance dots"): views of the curve, saved in the link and the autosave
 * (`dots=1`, `dotsN=`, `play=arc`, docs/links.md), never in the scene. Types and limits only, so
 * the state, the link and the renderers can name them without importing one another.
 */

/** Fewest and most dots per set (the GPU gets them as a uniform array of 2 · DOTS_MAX floats). */
export const DOTS_MIN = 2;
export const DOTS_MAX = 64;
/** The count a fresh session shows. */
export const DOTS_DEFAULT = 16;

/** Whether the two sets of dots are drawn, and how many dots each has (DOTS_MIN … DOTS_MAX). */
export interface DotsOptions {
  readonly on: boolean;
  readonly count: number;
}

/** Off, with the default count. */
export const DOTS_OFF: DotsOptions = Object.freeze({ on: false, count: DOTS_DEFAULT });

/** How Play moves the point: by equal steps of t (u), or by equal steps of arc length. */
export type PlayBy = 't' | 'arc';

/** Is `n` a count the dots take (an integer DOTS_MIN … DOTS_MAX)? */
export const dotsCountOk = (n: number): boolean => Number.isInteger(n) && n >= DOTS_MIN && n <= DOTS_MAX;

/**
 * What is wrong with a count typed as `value` (readTyped's reading of the field), or null when it
 * is one: a sentence fragment for the field's message.
 */
export function dotsCountProblem(value: number, shown: string): string | null {
  const outside = `${shown} is outside ${DOTS_MIN} … ${DOTS_MAX}`;
  if (!(Math.abs(value) <= DOTS_MAX)) return outside; // far past it (100, 1e400) before its fraction
  if (!Number.isInteger(value)) return `${shown} is not a whole number of dots`;
  return value < DOTS_MIN ? outside : null;
}

/** `options` with `on` and/or `count` changed (the same object when nothing changes or the count is refused). */
export function withDots(options: DotsOptions, on: boolean | undefined, count: number | undefined): DotsOptions {
  const nextOn = on ?? options.on;
  const nextCount = count !== undefined && dotsCountOk(count) ? count : options.count;
  if (nextOn === options.on && nextCount === options.count) return options;
  return Object.freeze({ on: nextOn, count: nextCount });
}
