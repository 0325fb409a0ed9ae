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

/**
 * Parse a number typed by a person: accepts U+2212 and "−", a leading "+", spaces, and a decimal
 * comma when there is no dot. Returns null for anything else (including NaN, ±Infinity, and
 * magnitudes over `limit`).
 */
export function parseNumber(text: string, limit = 1e6): number | null {
  if (text.length > 64) return null;
  let s = text.trim().replace(/[\u2212\u2013]/g, '-');
  if (!s.includes('.') && /^[+-]?\d+,\d+$/.test(s)) s = s.replace(',', '.');
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(s)) return null;
  const v = Number(s);
  if (!Number.isFinite(v) || Math.abs(v) > limit) return null;
  return v === 0 ? 0 : v; // no −0
}
