/**
 * Maths as words a screen reader says well, built from the same matrices as the TeX
 * (lectureTex.ts), so the spoken and the typeset equation can never disagree. Pure: no DOM.
 */
import { entry, GEOMETRY_KEYS, type Mat4 } from '../../math/hermite';
import { formatNumber, MINUS } from '../core/format';
import type { SlotValue } from './lectureTex';

/** A live number in a spoken line: the same quantity and decimals as a TeX slot. */
export interface SpokenSlot {
  readonly value: SlotValue;
  readonly digits: number;
  /** Said as "plus 0.25" / "minus 0.25": a term of a sum, like the TeX's sign slot + |value|. */
  readonly signed?: boolean;
}

/** One spoken sentence: fixed words and live numbers. */
export type SpeechLine = readonly (string | SpokenSlot)[];

/** A panel's or step's equations as sentences, in reading order. */
export interface Speech {
  readonly lines: readonly SpeechLine[];
}

/** Symbols as spoken: p zero, p prime zero (the lecture's p0, p′0). */
export const POINT_WORDS = ['p zero', 'p one', 'p prime zero', 'p prime one'] as const;

/** A coordinate's symbols: x zero, x one, x prime zero, x prime one. */
export const coordWords = (axis: 0 | 1): readonly string[] => {
  const c = axis === 0 ? 'x' : 'y';
  return [`${c} zero`, `${c} one`, `${c} prime zero`, `${c} prime one`];
};

/** The TeX's number text with its U+2212 said as the word "minus" (some readers skip U+2212). */
export function spokenNumber(v: number, digits: number): string {
  const s = formatNumber(v, digits);
  return s.startsWith(MINUS) ? `minus ${s.slice(1)}` : s;
}

/** An integer matrix entry as spoken: 2, minus 2, 0. */
const spokenInt = (k: number): string => (k < 0 ? `minus ${-k}` : String(k));

/** "4 by 4: row 1: 2, minus 2, 1, 1; row 2: …" — a matrix read row by row, entries as written. */
export function spokenMatrix(m: Mat4): string {
  const rows = [0, 1, 2, 3].map(
    (r) => `row ${r + 1}: ${[0, 1, 2, 3].map((c) => spokenInt(entry(m, r, c))).join(', ')}`,
  );
  return `4 by 4: ${rows.join('; ')}`;
}

const POWER_WORDS = ['t cubed', 't squared', 't', ''];

/** A polynomial given by [t³ t² t 1] weights: "2 t cubed minus 3 t squared plus 1". */
export function spokenPolynomial(c: readonly number[]): string {
  let out = '';
  for (let i = 0; i < 4; i++) {
    const k = c[i] ?? 0;
    if (k === 0) continue;
    const mag = Math.abs(k);
    const power = POWER_WORDS[i] ?? '';
    const body = power === '' ? String(mag) : mag === 1 ? power : `${mag} ${power}`;
    out += out === '' ? (k < 0 ? `minus ${body}` : body) : k < 0 ? ` minus ${body}` : ` plus ${body}`;
  }
  return out === '' ? '0' : out;
}

/**
 * One matrix row as a combination of spoken terms: row 0 of M with x symbols is
 * "2 x zero minus 2 x one plus x prime zero plus x prime one". `term` gives the j-th part;
 * `times` joins a coefficient other than 1 to it (" " for symbols, " times " for numbers).
 */
export function spokenRow(m: Mat4, row: number, term: (j: number) => SpeechLine, times = ' '): SpeechLine {
  const out: (string | SpokenSlot)[] = [];
  for (let j = 0; j < 4; j++) {
    const k = entry(m, row, j);
    if (k === 0) continue;
    const mag = Math.abs(k);
    const lead = out.length === 0 ? (k < 0 ? 'minus ' : '') : k < 0 ? ', minus ' : ', plus ';
    out.push(`${lead}${mag === 1 ? '' : `${mag}${times}`}`, ...term(j));
  }
  return out.length === 0 ? ['0'] : out;
}

/** How many terms a matrix row has (one-term rows, like C = x′0, read in one breath). */
export const rowTerms = (m: Mat4, row: number): number => [0, 1, 2, 3].filter((j) => entry(m, row, j) !== 0).length;

/** A live number. */
export const num = (value: SlotValue, digits = 2): SpokenSlot => ({ value, digits });

/** A geometry entry's live coordinate. */
export const coord = (i: number, axis: 0 | 1): SpokenSlot =>
  num({ kind: 'entry', key: GEOMETRY_KEYS[i] ?? 'p0', axis });

/** "(minus 1.00, 0.50)": a point or vector with live coordinates. */
export const pointParts = (x: SpokenSlot, y: SpokenSlot): SpeechLine => ['(', x, ', ', y, ')'];

/** The text of a line, given each live quantity's current value. */
export function speakLine(line: SpeechLine, valueAt: (v: SlotValue) => number): string {
  let s = '';
  for (const part of line) {
    if (typeof part === 'string') {
      s += part;
      continue;
    }
    const v = valueAt(part.value);
    if (part.signed) {
      // the TeX decides the sign at 3 decimals the same way (−0.000 counts as +)
      const negative = formatNumber(v, part.digits).startsWith(MINUS);
      s += `${negative ? 'minus' : 'plus'} ${formatNumber(Math.abs(v), part.digits)}`;
    } else s += spokenNumber(v, part.digits);
  }
  return s;
}

/** Every live quantity a speech reads, as "kind/key/axis/i@digits" (tests compare it with the TeX). */
export function speechQuantities(speech: Speech): Set<string> {
  const out = new Set<string>();
  for (const line of speech.lines)
    for (const part of line) if (typeof part !== 'string') out.add(quantityKey(part.value, part.digits));
  return out;
}

/** A slot value and its decimals as one comparable key. */
export const quantityKey = (v: SlotValue, digits: number): string =>
  `${v.kind}/${'key' in v ? v.key : ''}/${'axis' in v ? v.axis : ''}/${'i' in v ? v.i : ''}/${'name' in v ? v.name : ''}@${digits}`;
