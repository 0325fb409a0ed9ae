/**
 * The active basis as the app will hold it (docs/bases.md): a registered basis, the cardinal basis at
 * an exact s, or a matrix the user typed. Every choice carries its 16 entries exactly (as the
 * link's texts, so the state stays plain JSON — no bigint), the doubles the shader gets, the
 * names and roles of G's rows, and is invertible: a basis the scene can convert its Hermite
 * segments into. The number grammar for exact entries (typed grid and link alike):
 *
 *   exact    = decimal | [ "-" ] digits "/" digits     at most 32 characters; denominator not 0
 *   decimal  = number.ts's decimal (no "+", no ".5", no Infinity)
 *
 * A decimal is read exactly (0.1 is 1/10, not the double nearest it). Nothing here throws.
 *
 * Allocation convention: fresh frozen values every call.
 */
import { BASES, type Basis, type BasisId, basisById, cardinalBasis, type RowRole } from '../../math/basis';
import type { Mat4 } from '../../math/hermite';
import {
  RAT_ONE,
  RAT_ZERO,
  type Rational,
  type RatMat4,
  ratCommonDenominator,
  ratDecimalText,
  ratEquals,
  ratFractionText,
  ratFromDecimal,
  ratFromNumber,
  ratInvert4,
  ratMatrix,
  ratMatToNumbers,
  ratOf,
  ratTimesColumn,
  ratToNumber,
} from '../../math/rational';
import { MINUS, quote } from '../core/format';
import { type Range, rangeText, readDecimal, showNumber } from '../core/number';
import type { Parsed } from '../core/parsed';

/** The bases a link or the basis menu can name (linear is mode=linear: singular, it holds no cubic). */
export const CHOICE_IDS = ['hermite', 'bezier', 'bspline', 'catmull-rom', 'cardinal', 'monomial', 'custom'] as const;
/** A choosable basis id. */
export type ChoiceId = (typeof CHOICE_IDS)[number];

/** The active basis. */
export interface BasisChoice {
  readonly id: ChoiceId;
  readonly name: string;
  /** The cardinal parameter, exact (safe integers), cardinal only. */
  readonly s?: { readonly num: number; readonly den: number };
  /** The 16 entries of M row by row, exactly, in the `exact` grammar ("-1/2", "0.25", "3"). */
  readonly entries: readonly string[];
  /** M as doubles, row-major (the CPU maths and the shader's mat4). */
  readonly matrix: Mat4;
  /** Integer numerators over one denominator when both are safe integers (for "⅙ ·"), else null. */
  readonly numerators: readonly number[] | null;
  readonly denominator: number | null;
  readonly rows: readonly [string, string, string, string];
  readonly roles: readonly [RowRole, RowRole, RowRole, RowRole];
}

/** An exact entry's length limit: enough for 15 significant digits and an exponent, short enough to bound the bigint work. */
export const MAX_EXACT_LENGTH = 32;
/**
 * A typed matrix's entries: ±1 000. The registry's entries are at most 6; past a few hundred the
 * float32 shader loses the curve to cancellation (Σ of large terms giving a unit-sized point).
 */
export const ENTRY_RANGE: Range = { min: -1000, max: 1000 };
/**
 * The cardinal s: −1 … 2. The spline rules' tension c ∈ [−1, 1] gives s = (1 − c)/2 ∈ [0, 1];
 * the margin shows reversed tangents (s < 0) and overshooting loops (s > 1). s = 0 is refused:
 * both tangents vanish, M's first and last columns are 0, and no geometry gives every cubic.
 */
export const S_RANGE: Range = { min: -1, max: 2 };
/**
 * The smallest |s|: converting a Hermite segment into the cardinal basis scales its size by about
 * 1 + 1/|s| (P0 = P2 − p′0/s), so |s| ≥ 1/100 keeps a ±1 000 000 scene's rows within the link's ±1e9.
 */
export const S_MIN_SIZE = 1 / 100;

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });
const FRACTION = /^(-?[0-9]+)\/([0-9]+)$/;
const DECIMAL = /^-?[0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?$/;

/** Read an `exact` literal within `range`; errors are fragments without the key, like number.ts's. */
export function readExact(text: string, range: Range): Parsed<Rational> {
  if (text.length > MAX_EXACT_LENGTH)
    return fail(`${quote(text)} is longer than the ${MAX_EXACT_LENGTH} characters an entry may have`);
  const f = FRACTION.exec(text);
  if (f) {
    const r = ratOf(BigInt(f[1] ?? '0'), BigInt(f[2] ?? '0'));
    if (!r) return fail(`${showNumber(text)} divides by 0`);
    const v = ratToNumber(r);
    if (v < range.min || v > range.max) return fail(`${showNumber(text)} is outside ${rangeText(range)}`);
    return { ok: true, value: r };
  }
  // Grammar, underflow and range come from the one decimal reader, so the messages match the links'.
  const d = readDecimal(text, range);
  if (!d.ok && DECIMAL.test(text)) return d; // a decimal, but out of range or underflowing
  if (!d.ok)
    return /^-?[0-9]*\//.test(text)
      ? fail(`${quote(text)} is not a fraction like 1/3 or -1/2 (digits over digits, not 0)`)
      : fail(`${d.errors[0] ?? ''}, or a fraction like 1/3`);
  const r = ratFromDecimal(text);
  return r ? { ok: true, value: r } : fail(`${quote(text)} is not a number`);
}

/** The shortest `exact` text of a rational that reads back to it: "3", "-1/6", "0.25", "15e-8". */
export function exactText(r: Rational): string {
  const fraction = ratFractionText(r);
  const decimal = ratDecimalText(r);
  return decimal !== null && decimal.length <= fraction.length ? decimal : fraction;
}

/**
 * A rational as a person reads it, still exact: a fraction when it does not terminate (1/3), else
 * the decimal String() writes when that is exact (0.001, not 1e−3), with U+2212 for minus.
 */
export function exactDisplay(r: Rational): string {
  const plain = String(ratToNumber(r));
  const back = ratDecimalText(r) === null ? null : ratFromDecimal(plain.replace('e+', 'e'));
  return (back && ratEquals(back, r) ? plain : exactText(r)).replace(/-/g, MINUS);
}

/** A choice's M, exact. */
export function choiceExact(choice: BasisChoice): RatMat4 {
  // Entries were written by exactText, so they parse; no length limit here (a cardinal s with 15
  // digits has 34-character entries, which only a link would refuse, and links carry s, not M).
  return Object.freeze(
    choice.entries.map((t) => {
      const f = FRACTION.exec(t);
      return (f ? ratOf(BigInt(f[1] ?? '0'), BigInt(f[2] ?? '1')) : ratFromDecimal(t)) ?? RAT_ZERO;
    }),
  );
}

function fromExact(
  id: ChoiceId,
  name: string,
  m: RatMat4,
  rows: BasisChoice['rows'],
  roles: BasisChoice['roles'],
  s?: BasisChoice['s'],
): BasisChoice {
  const { numerators, denominator } = ratCommonDenominator(m);
  const safe = (x: bigint): boolean => x <= BigInt(Number.MAX_SAFE_INTEGER) && -x <= BigInt(Number.MAX_SAFE_INTEGER);
  const exactInts = safe(denominator) && numerators.every(safe);
  return Object.freeze({
    id,
    name,
    ...(s ? { s: Object.freeze({ ...s }) } : {}),
    entries: Object.freeze(m.map(exactText)),
    matrix: ratMatToNumbers(m),
    numerators: exactInts ? Object.freeze(numerators.map(Number)) : null,
    denominator: exactInts ? Number(denominator) : null,
    rows: rows,
    roles: roles,
  });
}

const registered = (b: Basis): RatMat4 => ratMatrix(b.numerators, b.denominator);

/** A registered basis (cardinal at s = ½) as a choice. */
export function registeredChoice(id: Exclude<ChoiceId, 'custom'>): BasisChoice {
  const b = basisById(id);
  return fromExact(id, b.name, registered(b), b.rows, b.roles, id === 'cardinal' ? { num: 1, den: 2 } : undefined);
}

/** The cardinal basis at an exact s, or the sentence saying why not (range, s = 0, digits). */
export function cardinalChoice(s: Rational): Parsed<BasisChoice> {
  const v = ratToNumber(s);
  if (!(v >= S_RANGE.min && v <= S_RANGE.max)) return fail(`s: ${exactDisplay(s)} is outside ${rangeText(S_RANGE)}.`);
  if (s.num === 0n)
    return fail('s: 0 makes both tangents zero, so M is singular and no geometry gives every cubic; use s ≠ 0.');
  if (Math.abs(v) < S_MIN_SIZE)
    return fail(
      `s: ${exactDisplay(s)} is too close to 0: |s| must be at least 1/100 (the tangents are s·(P2 ${MINUS} P0), so a tiny s needs huge control points).`,
    );
  // cardinalBasis multiplies s's parts by 3: keep them exact doubles.
  const limit = BigInt(Number.MAX_SAFE_INTEGER) / 4n;
  if (s.den > limit || s.num > limit || -s.num > limit || exactText(s).length > MAX_EXACT_LENGTH)
    return fail(`s: ${exactDisplay(s)} has more digits than an exact matrix can hold; use at most 15.`);
  const b = cardinalBasis(Number(s.num), Number(s.den));
  const name = `Cardinal (s = ${ratFractionText(s).replace(/-/g, MINUS)})`;
  return { ok: true, value: fromExact('cardinal', name, registered(b), b.rows, b.roles, sParts(s)) };
}
const sParts = (s: Rational) => ({ num: Number(s.num), den: Number(s.den) });

/** The row names of a typed matrix: G0 … G3 (the lecture writes G for the geometry column). */
export const CUSTOM_ROWS: BasisChoice['rows'] = Object.freeze(['G0', 'G1', 'G2', 'G3'] as const);

/**
 * The point/vector roles M itself implies: r = M⁻¹ · [0 0 0 1]ᵀ is the geometry whose curve is the
 * constant 1, so M is affine with point rows where r = 1 and vector rows where r = 0 (and with no
 * roles at all when r is anything else: then every row is called a point). Null when singular.
 */
export function impliedRoles(m: RatMat4): { roles: BasisChoice['roles']; affine: boolean } | null {
  const inv = ratInvert4(m);
  if (!inv) return null;
  const r = ratTimesColumn(inv, [RAT_ZERO, RAT_ZERO, RAT_ZERO, RAT_ONE]);
  const affine = r.every((x) => ratEquals(x, RAT_ONE) || ratEquals(x, RAT_ZERO));
  const role = (i: number): RowRole => (affine && r[i] && ratEquals(r[i], RAT_ZERO) ? 'vector' : 'point');
  return { roles: Object.freeze([role(0), role(1), role(2), role(3)] as const), affine };
}

/** The sentence for a singular matrix (the UI keeps the last good one). */
export const SINGULAR_MESSAGE =
  'M is singular: its rows are dependent, so no geometry gives every cubic; the last good matrix is kept.';

/** A typed matrix as a choice: 16 exact entries within ±1 000 and invertible, or the sentences saying why not. */
export function customChoice(entries: readonly Rational[]): Parsed<BasisChoice> {
  if (entries.length !== 16) return fail(`M needs 16 entries, row by row; this one has ${entries.length}.`);
  const errors: string[] = [];
  entries.forEach((r, i) => {
    const v = ratToNumber(r);
    const where = `M row ${Math.floor(i / 4) + 1}, column ${(i % 4) + 1}`;
    if (!(v >= ENTRY_RANGE.min && v <= ENTRY_RANGE.max))
      errors.push(`${where}: ${showNumber(exactText(r))} is outside ${rangeText(ENTRY_RANGE)}.`);
    else if (exactText(r).length > MAX_EXACT_LENGTH)
      errors.push(`${where}: ${showNumber(exactText(r))} needs more than ${MAX_EXACT_LENGTH} characters.`);
  });
  if (errors.length > 0) return { ok: false, errors };
  const m = Object.freeze([...entries]);
  const implied = impliedRoles(m);
  const inv = implied ? ratMatToNumbers(ratInvert4(m) ?? []) : null;
  if (!implied || !inv) return fail(SINGULAR_MESSAGE);
  if (!inv.every(Number.isFinite))
    return fail(
      'M is too close to singular: its inverse overflows, so the geometry cannot be converted; the last good matrix is kept.',
    );
  return { ok: true, value: fromExact('custom', 'Custom matrix', m, CUSTOM_ROWS, implied.roles) };
}

/** A typed matrix of doubles (a grid of numbers): refuses NaN and ±Infinity, then customChoice. */
export function customChoiceFromNumbers(m: Mat4): Parsed<BasisChoice> {
  const bad = m.findIndex((v) => !Number.isFinite(v));
  if (m.length === 16 && bad >= 0)
    return fail(
      `M row ${Math.floor(bad / 4) + 1}, column ${(bad % 4) + 1} is not a finite number; the last good matrix is kept.`,
    );
  // The shortest decimal that reads back to the double (0.1 → 1/10): what the person typed.
  return customChoice(m.map((v) => ratFromNumber(v) ?? RAT_ZERO));
}

/** Every registered basis a menu offers, as choices (Hermite first; linear is a mode, not listed). */
export const REGISTERED_CHOICES: readonly BasisChoice[] = Object.freeze(
  BASES.filter((b): b is Basis & { id: Exclude<BasisId, 'linear'> } => b.id !== 'linear').map((b) =>
    registeredChoice(b.id),
  ),
);

/** The lecture's Hermite basis as a choice (the default of every scene; the first of REGISTERED_CHOICES). */
export const HERMITE_CHOICE: BasisChoice = REGISTERED_CHOICES[0] ?? registeredChoice('hermite');

/** The same basis: the same id and exactly the same entries (a typed matrix equal to Hermite's is still custom). */
export const sameBasis = (a: BasisChoice, b: BasisChoice): boolean =>
  a === b || (a.id === b.id && a.entries.length === b.entries.length && a.entries.every((e, i) => e === b.entries[i]));
