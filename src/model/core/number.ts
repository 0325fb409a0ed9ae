/**
 * The one number grammar of Hermite Lab (docs/links.md), and the range checks links, scene
 * files and typed values share:
 *
 *   decimal = [ "-" ] digits [ "." digits ] [ ( "e" | "E" ) [ "+" | "-" ] digits ]
 *   integer = digits
 *   digits  = one or more of 0 1 2 3 4 5 6 7 8 9
 *
 * So no "+" in front, no bare or trailing ".", no hex/binary/octal, no "_", no spaces, no
 * Infinity/NaN. A literal is the nearest double; one whose digits are not all zero but which
 * rounds to 0 (1e-400) is refused rather than silently becoming 0, and one beyond the caller's
 * range (including overflow to ±Infinity) is refused with the range in the message.
 * Typed values (the Geometry table) are friendlier: `readTyped` tidies what people type
 * (U+2212, "+", spaces, a decimal comma, ".5", "5.", fractions) into this grammar and reads it with the
 * same function. Nothing here throws.
 */
import { groupDigits, MINUS, quote } from './format';
import { COORD_LIMIT } from './limits';
import type { Parsed } from './parsed';

const DECIMAL = /^-?[0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?$/;
const INTEGER = /^[0-9]+$/;

/** An inclusive range a value must lie in. */
export interface Range {
  readonly min: number;
  readonly max: number;
}

/** Coordinates of points and tangents. */
export const COORD_RANGE: Range = { min: -COORD_LIMIT, max: COORD_LIMIT };
/** The curve parameter t. */
export const T_RANGE: Range = { min: 0, max: 1 };

/** How a message writes a range: "±1 000 000" when symmetric, else "0 … 1" (U+2212 for minus). */
export const rangeText = (r: Range): string =>
  r.min === -r.max ? `±${groupDigits(r.max)}` : `${showNumber(String(r.min))} … ${showNumber(String(r.max))}`;

/** A valid literal as a message shows it: U+2212 for its minus signs, at most 40 characters. */
export const showNumber = (literal: string): string =>
  (literal.length > 40 ? `${literal.slice(0, 40)}…` : literal).replace(/-/g, MINUS);

/** What the grammar wants, for messages (the "-" is what is typed, so it stays ASCII). */
export const DECIMAL_HINT = 'a decimal number like 1.5, 0.25 or 2e3, with “-” in front for negatives';

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });

/** A value inside `range`, or the sentence saying it is outside (`shown` is how it was written). */
export function inRange(v: number, shown: string, range: Range): Parsed<number> {
  if (Number.isNaN(v) || v < range.min || v > range.max)
    return fail(`${showNumber(shown)} is outside ${rangeText(range)}`);
  return { ok: true, value: v === 0 ? 0 : v }; // no −0
}

/**
 * Read a `decimal` literal within `range`. Errors are sentence fragments without the key
 * (the caller says which key): “0x1” is not a decimal number…, 2000000 is outside ±1 000 000.
 */
export function readDecimal(text: string, range: Range): Parsed<number> {
  if (!DECIMAL.test(text)) return fail(`${quote(text)} is not ${DECIMAL_HINT}`);
  const v = Number(text);
  // Only the mantissa's digits decide whether the literal means zero (0e-999 is fine).
  if (v === 0 && /[1-9]/.test(text.replace(/[eE].*$/, '')))
    return fail(`${showNumber(text)} is too close to 0 to be stored (the smallest is about 5e${MINUS}324); write 0`);
  return inRange(v, text, range);
}

/** Read an `integer` literal (digits only) within `range`. */
export function readInteger(text: string, range: Range): Parsed<number> {
  if (!INTEGER.test(text))
    return fail(`${quote(text)} is not a whole number from ${range.min} to ${range.max} (digits only)`);
  return inRange(Number(text), text, range);
}

/**
 * What a person typed, as the grammar writes it: U+2212 or "–" for minus, a leading "+",
 * surrounding spaces, ".5", "5.", a decimal comma when there is no dot. Every field that reads a
 * typed number goes through it (readTyped; the Type-M grid and the s field before readExact), so
 * all of them forgive the same things.
 */
export function typedLiteral(text: string): string {
  let s = text.trim().replace(/[\u2212\u2013]/g, '-');
  if (!s.includes('.') && /^[+-]?\d+,\d+$/.test(s)) s = s.replace(',', '.');
  return s
    .replace(/^\+/, '')
    .replace(/^(-?)\./, '$10.')
    .replace(/^(-?\d+)\.(?=$|[eE])/, '$1');
}

/**
 * A number typed by a person, within ±`limit`: what `typedLiteral` forgives, and a fraction like
 * 1/3 or −1/2; then the grammar.
 */
export function readTyped(text: string, limit: number = COORD_LIMIT): Parsed<number> {
  if (text.length > 64) return fail(`${quote(text)} is longer than 64 characters`);
  const s = typedLiteral(text);
  const range = { min: -limit, max: limit };
  // A fraction, as the Type-M grid takes it (src/model/bases/basisChoice.ts readExact): digits
  // over digits, read as the nearest double of the quotient.
  const f = /^(-?)([0-9]+)\s*\/\s*([0-9]+)$/.exec(s);
  if (f) {
    const d = Number(f[3]);
    if (d === 0) return fail(`${showNumber(s)} divides by 0`);
    const v = Number(f[2]) / d;
    return inRange(f[1] === '-' ? -v : v, s, range);
  }
  if (!DECIMAL.test(s)) return fail(`${quote(text)} is not a number`);
  return readDecimal(s, range);
}

/** `readTyped` as a value or null (the Geometry table's old contract). */
export function parseNumber(text: string, limit: number = COORD_LIMIT): number | null {
  const r = readTyped(text, limit);
  return r.ok ? r.value : null;
}
