/**
 * The basis keys in a link (docs/links.md), in the grammar of link.ts, number.ts and basisChoice.ts:
 *
 *   basis = "hermite" | "bezier" | "bspline" | "catmull-rom" | "cardinal" | "monomial" | "custom"
 *   g     = point ";" point ";" point ";" point      required with basis: the segment's four rows
 *           in that basis's own order (Hermite p0, p1, p′0, p′1; Bézier, B-spline, Catmull-Rom,
 *           cardinal P0 … P3; monomial A, B, C, D; custom G0 … G3), each x,y within ±1 000 000 000
 *   s     = exact   −1 … 2, |s| ≥ 1/100             cardinal only; default 1/2 (Catmull-Rom)
 *   M     = exact 15*( "," exact )                  custom only, required: M's 16 entries row by row,
 *           each within ±1 000; M must be invertible
 *   point = decimal "," decimal
 *   exact = decimal | [ "-" ] digits "/" digits     at most 32 characters; denominator not 0
 *
 * Without any of these keys the link is an old one and stays Hermite: not this module's business
 * (readBasisKeys returns null). g's range is wider than the knots' ±1 000 000 because the rows of
 * other bases are combinations of points and tangents: Hermite → monomial multiplies sizes by up
 * to 9 and Hermite → cardinal by 1 + 1/|s| ≤ 101 (tested), so ±1e9 holds every conversion of a
 * valid scene into a registered basis; a typed M can need more (rowsProblem says so). Every problem is a sentence
 * naming the key and the limit; nothing throws. The caller (link.ts) %-decodes the values and
 * hands them over in one map, as for splineLink.ts.
 *
 * Allocation convention: fresh values every call (links are read and written rarely).
 */
import { ratOf } from '../../math/rational';
import type { Vec2 } from '../../math/vec';
import {
  type BasisChoice,
  CHOICE_IDS,
  type ChoiceId,
  cardinalChoice,
  customChoice,
  ENTRY_RANGE,
  exactText,
  readExact,
  registeredChoice,
  S_RANGE,
} from '../bases/basisChoice';
import type { Rows } from '../bases/basisGeometry';
import { quote } from '../core/format';
import { type Range, readDecimal } from '../core/number';
import type { Parsed } from '../core/parsed';
import { linkNumber } from './splineLink';

/** One segment in some basis, as a link carries it. */
export interface BasisLink {
  readonly basis: BasisChoice;
  readonly g: Rows;
}

/** The keys this module reads. */
export const BASIS_KEYS = Object.freeze(['basis', 'g', 's', 'M']);

/** The rows' coordinates: ±1 000 000 000 (see the header: conversions of ±1e6 scenes fit). */
export const ROW_RANGE: Range = { min: -1e9, max: 1e9 };

/** The sentence when converted rows leave ROW_RANGE (a nearly singular typed M), else null: the UI then keeps the old basis. */
export function rowsProblem(g: Rows): string | null {
  const big = g.some((p) => !p.every((v) => Number.isFinite(v) && v >= ROW_RANGE.min && v <= ROW_RANGE.max));
  return big
    ? 'In this basis the segment’s rows would lie beyond ±1 000 000 000 (its matrix is nearly singular); the last good basis is kept.'
    : null;
}

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });
const about = <T>(key: string, r: Parsed<T>): Parsed<T> =>
  r.ok ? r : { ok: false, errors: r.errors.map((e) => `${key}: ${e}.`) };

/** The four rows of g=, each x,y within ROW_RANGE; `names` says how messages call them. */
function readRows(value: string, names: readonly string[]): Parsed<Rows> {
  const texts = value.split(';');
  if (texts.length !== 4)
    return fail(
      `g must be four points x,y separated by “;” (${names.join(', ')}), not ${texts.length > 99 ? 'that many' : texts.length}.`,
    );
  const errors: string[] = [];
  const rows = texts.map((text, i): Vec2 => {
    const name = `g ${names[i] ?? i}`;
    const parts = text.split(',');
    const [xs, ys] = parts;
    if (parts.length !== 2 || xs === undefined || ys === undefined) {
      errors.push(`${name} must be two numbers x,y with one comma, like 1.5,0.25, not ${quote(text)}.`);
      return [0, 0];
    }
    const x = about(`${name} x`, readDecimal(xs, ROW_RANGE));
    const y = about(`${name} y`, readDecimal(ys, ROW_RANGE));
    if (!x.ok) errors.push(...x.errors);
    if (!y.ok) errors.push(...y.errors);
    return [x.ok ? x.value : 0, y.ok ? y.value : 0];
  });
  const [a, b, c, d] = rows;
  if (errors.length > 0 || !a || !b || !c || !d) return { ok: false, errors };
  return { ok: true, value: [a, b, c, d] };
}

/** M=: 16 exact entries, comma-separated; the count is checked before any entry is read. */
function readMatrix(value: string): Parsed<BasisChoice> {
  const texts = value.split(',');
  if (texts.length !== 16)
    return fail(
      `M must be 16 numbers or fractions row by row, separated by “,”, not ${texts.length > 99 ? 'that many' : texts.length}.`,
    );
  const errors: string[] = [];
  const entries = texts.map((t, i) => {
    const r = about(`M row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}`, readExact(t, ENTRY_RANGE));
    if (!r.ok) errors.push(...r.errors);
    return r.ok ? r.value : null;
  });
  const exact = entries.filter((e) => e !== null);
  if (errors.length > 0 || exact.length !== 16) return { ok: false, errors: errors.slice(0, 5) };
  return customChoice(exact);
}

/**
 * Read the basis keys from %-decoded values: null when there are none (an old link: Hermite),
 * else the basis and the segment's rows in it, or every problem at once. Never throws.
 */
export function readBasisKeys(values: ReadonlyMap<string, string>): Parsed<BasisLink> | null {
  if (!BASIS_KEYS.some((k) => values.has(k))) return null;
  const idText = values.get('basis');
  if (idText === undefined)
    return fail(
      `${BASIS_KEYS.filter((k) => values.has(k)).join(', ')} needs basis=… (one of ${CHOICE_IDS.join(', ')}).`,
    );
  const errors: string[] = [];
  const chosen = readBasisChoice(values);
  if (!chosen.ok) errors.push(...chosen.errors);
  const basis = chosen.ok ? chosen.value : null;
  const id = basis?.id ?? CHOICE_IDS.find((x) => x === idText) ?? 'hermite';
  const gText = values.get('g');
  if (gText === undefined) errors.push(`g is needed with basis=${id}: the segment's four rows x,y separated by “;”.`);
  const g = gText === undefined ? null : readRows(gText, basis?.rows ?? ['G0', 'G1', 'G2', 'G3']);
  if (g && !g.ok) errors.push(...g.errors);
  if (errors.length > 0 || !basis || !g || !g.ok) return { ok: false, errors };
  return { ok: true, value: { basis, g: g.value } };
}

/**
 * The basis alone from basis, s and M (a scene file's "basis" object uses the same keys and
 * sentences as a link). Without `basis`: Hermite.
 */
export function readBasisChoice(values: ReadonlyMap<string, string>): Parsed<BasisChoice> {
  const idText = values.get('basis') ?? 'hermite';
  const id = CHOICE_IDS.find((x) => x === idText);
  if (id === undefined) return fail(`basis must be one of ${CHOICE_IDS.join(', ')}, not ${quote(idText)}.`);
  const errors: string[] = [];
  if (values.has('s') && id !== 'cardinal')
    errors.push(`s applies only to basis=cardinal, and this link has basis=${id}.`);
  if (values.has('M') && id !== 'custom')
    errors.push(`M applies only to basis=custom (a matrix you type), and this link has basis=${id}.`);
  const basis = choiceFor(id, values, errors);
  return basis && errors.length === 0 ? { ok: true, value: basis } : { ok: false, errors };
}

/** The link pairs for the basis alone (basis, and s or M), as readBasisChoice reads them. */
export function writeBasisChoice(b: BasisChoice): string[] {
  const parts = [`basis=${b.id}`];
  const s = b.s ? ratOf(b.s.num, b.s.den) : null;
  if (b.id === 'cardinal' && s) parts.push(`s=${exactText(s)}`);
  if (b.id === 'custom') parts.push(`M=${b.entries.join(',')}`);
  return parts;
}

function choiceFor(id: ChoiceId, values: ReadonlyMap<string, string>, errors: string[]): BasisChoice | null {
  const take = (r: Parsed<BasisChoice>): BasisChoice | null => {
    if (r.ok) return r.value;
    errors.push(...r.errors);
    return null;
  };
  if (id === 'custom') {
    const m = values.get('M');
    if (m === undefined) {
      errors.push(
        'M is needed with basis=custom: its 16 entries row by row, like M=2,-2,1,1,-3,3,-2,-1,0,0,1,0,1,0,0,0.',
      );
      return null;
    }
    return take(readMatrix(m));
  }
  if (id === 'cardinal') {
    const text = values.get('s');
    if (text === undefined) return registeredChoice('cardinal');
    const s = about('s', readExact(text, S_RANGE));
    if (s.ok) return take(cardinalChoice(s.value));
    errors.push(...s.errors);
    return null;
  }
  return registeredChoice(id);
}

const num = linkNumber;

/** The link pairs ("key=value") for one segment in a basis, read back to the same by readBasisKeys. */
export function writeBasisKeys(link: BasisLink): string[] {
  const parts = writeBasisChoice(link.basis);
  parts.push(`g=${link.g.map((p) => `${num(p[0])},${num(p[1])}`).join(';')}`);
  return parts;
}
