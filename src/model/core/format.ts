/**
 * Numbers as the panels show them: fixed decimals (nothing jitters), a true minus sign U+2212,
 * never "NaN" or "Infinity" on screen, and no "−0.00".
 */

/** The minus sign used on screen. */
export const MINUS = '\u2212';

/** `x` with `digits` decimals and U+2212 for negatives; "—" for a non-finite value. */
export function formatNumber(x: number, digits = 2): string {
  if (!Number.isFinite(x)) return '—';
  const s = Math.abs(x).toFixed(digits);
  const isZero = Number(s) === 0;
  return x < 0 && !isZero ? `${MINUS}${s}` : s;
}

/** A point as "(x, y)". */
export const formatPoint = (p: readonly [number, number], digits = 2): string =>
  `(${formatNumber(p[0], digits)}, ${formatNumber(p[1], digits)})`;

/** Show at most 40 characters of untrusted text inside a message (it is only ever textContent). */
export const quote = (s: string): string => `“${s.length > 40 ? `${s.slice(0, 40)}…` : s}”`;

/** An integer in groups of three, as docs/links.md writes limits: 1000000 → "1 000 000". */
export const groupDigits = (n: number): string => String(Math.trunc(n)).replace(/\B(?=(\d{3})+(?!\d))/g, ' ');
