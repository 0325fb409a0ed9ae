/**
 * The dots' and Play's link keys (docs/links.md): `dots=1` draws the equal-t and equal-distance
 * dots, `dotsN=` their count (2 … 64), `play=arc` plays at constant speed along the curve. Each is
 * written only when it is not the default, so links without them stay as they were. The readers
 * are link.ts's READERS entries for these keys; errors are sentences naming the key and the limit.
 */
import { quote } from '../core/format';
import type { Parsed } from '../core/parsed';
import { DOTS_DEFAULT, DOTS_MAX, DOTS_MIN, type DotsOptions, type PlayBy } from '../derivatives/dotsOptions';

type Reader<T> = (value: string, key: string) => Parsed<T>;
const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });

/** `dots` = "0" | "1". */
export const readDotsOn: Reader<boolean> = (value, key) =>
  value === '1'
    ? { ok: true, value: true }
    : value === '0'
      ? { ok: true, value: false }
      : fail(`${key} must be 0 or 1, not ${quote(value)}.`);

/** `dotsN` = digits, DOTS_MIN … DOTS_MAX ("016" reads as 16; "16.0", "+16", "1e1" do not). */
export const readDotsCount: Reader<number> = (value, key) => {
  if (!/^[0-9]{1,6}$/.test(value))
    return fail(`${key} must be a whole number of dots, ${DOTS_MIN} … ${DOTS_MAX}, not ${quote(value)}.`);
  const n = Number(value);
  return n >= DOTS_MIN && n <= DOTS_MAX
    ? { ok: true, value: n }
    : fail(`${key}: ${n} is outside ${DOTS_MIN} … ${DOTS_MAX}.`);
};

/** `play` = "t" | "arc". */
export const readPlayBy: Reader<PlayBy> = (value, key) =>
  value === 't' || value === 'arc' ? { ok: true, value } : fail(`${key} must be one of t, arc, not ${quote(value)}.`);

/** The keys for `dots` and `playBy` (none for the defaults). */
export function writeDotsKeys(dots: DotsOptions | undefined, playBy: PlayBy | undefined): string[] {
  const parts: string[] = [];
  if (dots?.on) parts.push('dots=1');
  if (dots && dots.count !== DOTS_DEFAULT) parts.push(`dotsN=${dots.count}`);
  if (playBy === 'arc') parts.push('play=arc');
  return parts;
}

/** The options the read keys give (absent keys: off, the default count). */
export const dotsOfKeys = (on: boolean | undefined, count: number | undefined): DotsOptions =>
  Object.freeze({ on: on ?? false, count: count ?? DOTS_DEFAULT });
