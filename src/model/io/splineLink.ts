/**
 * The spline's keys in a link, in the grammar of link.ts and number.ts (docs/links.md):
 *
 *   knots      = point *( ";" point )                2 … 1 000 points, each x,y within ±1 000 000
 *   rule       = "manual" | "catmull-rom" | "cardinal" | "kb" | "natural"   (default catmull-rom)
 *   alpha      = decimal  0 … 1    (catmull-rom only; default 0.5, centripetal)
 *   tension    = decimal  ±1       (cardinal and kb; default 0)
 *   bias, continuity = decimal ±1  (kb only; default 0)
 *   in, out    = point *( ";" point )                manual only, required, one per knot
 *   joins      = join *( ";" join ), join = "C0" | "G1" | "C1"   manual only; default per knot:
 *                C1 where in = out, else C0
 *   closed     = "0" | "1"                           default 0
 *   u          = decimal  0 … segment count          default 0
 *   point      = decimal "," decimal
 *
 * Without `knots` the link is an old one: p0, p1, dp0, dp1 (defaults: the S-curve) and t are the
 * 2-knot manual spline at u = t, and the spline-only keys are refused. With `knots`, the old keys
 * are refused (which points were meant would be a guess). Every problem is a sentence naming the
 * key and the limit; nothing throws. The caller (link.ts) %-decodes the values, refuses repeated
 * keys and ignores unknown ones, then hands the known values over in one map.
 *
 * Allocation convention: fresh values every call (links are read and written rarely).
 */
import { RULE_KINDS, type TangentRule } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';
import { groupDigits, quote } from '../core/format';
import { COORD_RANGE, type Range, readDecimal, T_RANGE } from '../core/number';
import type { Parsed } from '../core/parsed';
import { type JoinKind, type Knot, MAX_KNOTS, MIN_KNOTS, type Spline, segmentCount } from '../spline/spline';
import { joinOf, splineFromGeometry } from '../spline/splineEdit';
import { DEFAULT_GEOMETRY, DEFAULT_T } from '../state/scene';

/** A spline and the parameter u on it, as a link carries them. */
export interface SplineLinkState {
  readonly spline: Spline;
  readonly u: number;
}

/** The keys this module reads (the old one-segment keys included). */
export const SPLINE_KEYS = Object.freeze([
  'knots',
  'rule',
  'alpha',
  'tension',
  'bias',
  'continuity',
  'in',
  'out',
  'joins',
  'closed',
  'u',
]);
/** The old one-segment keys, still read when `knots` is absent. */
export const LEGACY_KEYS = Object.freeze(['p0', 'p1', 'dp0', 'dp1', 't']);

/** Catmull-Rom's α when a link names the rule without it: centripetal (Yuksel et al.: no cusps or self-loops within a segment). */
export const DEFAULT_ALPHA = 0.5;
const ALPHA_RANGE: Range = { min: 0, max: 1 };
/** Tension, bias and continuity: ±1 (beyond it the tangents flip or grow without bound). */
const SHAPE_RANGE: Range = { min: -1, max: 1 };
/** Which rules each parameter key belongs to. */
const PARAMETER_RULES: Readonly<Record<string, readonly TangentRule['kind'][]>> = {
  alpha: ['catmull-rom'],
  tension: ['cardinal', 'kb'],
  bias: ['kb'],
  continuity: ['kb'],
  in: ['manual'],
  out: ['manual'],
  joins: ['manual'],
};
/** At most this many sentences about the entries of one list (a 1 000-entry mistake is one sentence's worth). */
const MAX_ENTRY_ERRORS = 5;

const fail = (error: string): Parsed<never> => ({ ok: false, errors: [error] });
const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
const about = <T>(key: string, r: Parsed<T>): Parsed<T> =>
  r.ok ? r : { ok: false, errors: r.errors.map((e) => `${key}: ${e}.`) };

/** point = decimal "," decimal, within ±1 000 000; `name` is how messages call it ("knots 3"). */
function readPoint(value: string, name: string): Parsed<Vec2> {
  const parts = value.split(',');
  const [xs, ys] = parts;
  if (parts.length !== 2 || xs === undefined || ys === undefined)
    return fail(`${name} must be two numbers x,y with one comma, like 1.5,0.25, not ${quote(value)}.`);
  const x = about(`${name} x`, readDecimal(xs, COORD_RANGE));
  const y = about(`${name} y`, readDecimal(ys, COORD_RANGE));
  if (!x.ok || !y.ok) return { ok: false, errors: [...(x.ok ? [] : x.errors), ...(y.ok ? [] : y.errors)] };
  return ok([x.value, y.value]);
}

/**
 * A ";"-separated list of 2 … 1 000 entries. The count is checked before any entry is read, so a
 * hostile list costs one split; entry errors stop after MAX_ENTRY_ERRORS.
 */
function readList<T>(
  value: string,
  key: string,
  what: string,
  entry: (text: string, name: string) => Parsed<T>,
): Parsed<T[]> {
  const texts = value.split(';');
  if (texts.length > MAX_KNOTS)
    return fail(
      `${key}: ${groupDigits(texts.length)} ${what} is more than the ${groupDigits(MAX_KNOTS)} a spline may have.`,
    );
  if (texts.length < MIN_KNOTS)
    return fail(`${key}: a spline needs at least ${MIN_KNOTS} ${what} separated by “;”, not ${quote(value)}.`);
  const values: T[] = [];
  const errors: string[] = [];
  let bad = 0;
  texts.forEach((text, j) => {
    const r = entry(text, `${key} ${j}`);
    if (r.ok) values.push(r.value);
    else if (++bad <= MAX_ENTRY_ERRORS) errors.push(...r.errors);
  });
  if (bad > MAX_ENTRY_ERRORS)
    errors.push(`${key}: and ${groupDigits(bad - MAX_ENTRY_ERRORS)} more ${what} like these.`);
  return errors.length > 0 ? { ok: false, errors } : ok(values);
}

const readJoin = (text: string, name: string): Parsed<JoinKind> =>
  text === 'C0' || text === 'G1' || text === 'C1'
    ? ok(text)
    : fail(`${name} must be C0, G1 or C1, not ${quote(text)}.`);

/** Collects results and their errors, so every problem of a link is reported at once. */
function collector(errors: string[]) {
  return <T>(r: Parsed<T>): T | undefined => {
    if (r.ok) return r.value;
    errors.push(...r.errors);
    return undefined;
  };
}

/** Read the spline keys (and, for old links, p0 p1 dp0 dp1 t) from %-decoded values. Never throws. */
export function readSplineKeys(values: ReadonlyMap<string, string>): Parsed<SplineLinkState> {
  const knotsText = values.get('knots');
  if (knotsText === undefined) return readLegacy(values);
  const errors: string[] = [];
  const take = collector(errors);
  for (const key of LEGACY_KEYS)
    if (values.has(key))
      errors.push(`${key} cannot be given with knots (a spline's points are knots=…, its parameter u=…).`);
  const points = take(readList(knotsText, 'knots', 'knots', readPoint));
  const ruleText = values.get('rule') ?? 'catmull-rom';
  const kind = RULE_KINDS.find((r) => r === ruleText);
  if (kind === undefined) errors.push(`rule must be one of ${RULE_KINDS.join(', ')}, not ${quote(ruleText)}.`);
  const closedText = values.get('closed') ?? '0';
  if (closedText !== '0' && closedText !== '1') errors.push(`closed must be 0 or 1, not ${quote(closedText)}.`);
  const closed = closedText === '1';
  if (kind !== undefined)
    for (const [key, rules] of Object.entries(PARAMETER_RULES))
      if (values.has(key) && !rules.includes(kind))
        errors.push(`${key} applies only to rule=${rules.join(' or rule=')}, and this link has rule=${kind}.`);
  const param = (key: string, range: Range, fallback: number): number => {
    const text = values.get(key);
    return text === undefined ? fallback : (take(about(key, readDecimal(text, range))) ?? fallback);
  };
  let rule: TangentRule | undefined;
  if (kind === 'manual' || kind === 'natural' || kind === 'bspline') rule = { kind };
  else if (kind === 'catmull-rom') rule = { kind, alpha: param('alpha', ALPHA_RANGE, DEFAULT_ALPHA) };
  else if (kind === 'cardinal') rule = { kind, tension: param('tension', SHAPE_RANGE, 0) };
  else if (kind === 'kb')
    rule = {
      kind,
      tension: param('tension', SHAPE_RANGE, 0),
      bias: param('bias', SHAPE_RANGE, 0),
      continuity: param('continuity', SHAPE_RANGE, 0),
    };
  const knots = points && kind === 'manual' ? take(manualKnots(points, values)) : points?.map(computedKnot);
  if (!knots || !rule || errors.length > 0) return { ok: false, errors };
  const spline: Spline = { closed, knots, rule };
  const uText = values.get('u');
  const u = uText === undefined ? 0 : take(about('u', readDecimal(uText, { min: 0, max: segmentCount(spline) })));
  if (u === undefined) return { ok: false, errors };
  return ok({ spline, u });
}

/** Under a computed rule a knot's own tangents are unused; a link gives it zeros (joinOf: C1). */
const computedKnot = (p: Vec2): Knot => ({ p, in: [0, 0], out: [0, 0], join: 'C1' });

/** The manual knots: in= and out= required, one per knot; joins= optional. */
function manualKnots(points: readonly Vec2[], values: ReadonlyMap<string, string>): Parsed<Knot[]> {
  const errors: string[] = [];
  const take = collector(errors);
  const list = <T>(key: string, what: string, entry: (text: string, name: string) => Parsed<T>): T[] | undefined => {
    const text = values.get(key);
    if (text === undefined) {
      errors.push(`${key} is needed with rule=manual: one ${what.replace(/s$/, '')} x,y per knot, separated by “;”.`);
      return undefined;
    }
    const r = take(readList(text, key, what, entry));
    if (r && r.length !== points.length) {
      errors.push(`${key}: ${r.length} ${what} for ${points.length} knots; give one per knot.`);
      return undefined;
    }
    return r;
  };
  const ins = list('in', 'tangents', readPoint);
  const outs = list('out', 'tangents', readPoint);
  const joins = values.has('joins') ? list('joins', 'joins', readJoin) : undefined;
  if (!ins || !outs || errors.length > 0) return { ok: false, errors };
  return ok(
    points.map((p, j): Knot => {
      const inT = ins[j] ?? [0, 0];
      const outT = outs[j] ?? [0, 0];
      return { p, in: inT, out: outT, join: joins?.[j] ?? defaultJoin(inT, outT) };
    }),
  );
}

/** The join a link means when it gives none: C1 where in = out exactly, else C0 (no guessing at G1). */
const defaultJoin = (inT: Vec2, outT: Vec2): JoinKind => (joinOf(inT, outT) === 'C1' ? 'C1' : 'C0');

/** An old link: p0 p1 dp0 dp1 t as the 2-knot manual spline. */
function readLegacy(values: ReadonlyMap<string, string>): Parsed<SplineLinkState> {
  const errors: string[] = [];
  const take = collector(errors);
  for (const key of SPLINE_KEYS)
    if (values.has(key))
      errors.push(`${key} needs knots=… (without knots the link is the lecture's one segment p0, p1, dp0, dp1).`);
  const point = (key: 'p0' | 'p1' | 'dp0' | 'dp1'): Vec2 => {
    const text = values.get(key);
    return text === undefined ? DEFAULT_GEOMETRY[key] : (take(readPoint(text, key)) ?? DEFAULT_GEOMETRY[key]);
  };
  const geometry = { p0: point('p0'), p1: point('p1'), dp0: point('dp0'), dp1: point('dp1') };
  const tText = values.get('t');
  const u = tText === undefined ? DEFAULT_T : take(about('t', readDecimal(tText, T_RANGE)));
  if (u === undefined || errors.length > 0) return { ok: false, errors };
  return ok({ spline: splineFromGeometry(geometry), u });
}

/** Exact shortest decimal (String round-trips every double; −0 becomes 0; always the grammar within ±1e6). */
/** A number as links write it: the shortest decimal that reads back to the same double (−0 is 0). */
export const linkNumber = (v: number): string => String(v === 0 ? 0 : v).replace('e+', 'e');
const num = linkNumber;
const pointText = (p: Vec2): string => `${num(p[0])},${num(p[1])}`;

/** Is this spline exactly what an old link means (so it can still be written as one)? */
function isLegacyShape(s: Spline): boolean {
  if (s.closed || s.rule.kind !== 'manual' || s.knots.length !== 2) return false;
  return s.knots.every((k) => k.join === 'C1' && k.in[0] === k.out[0] && k.in[1] === k.out[1]);
}

/**
 * The link pairs ("key=value") for a spline at u, exact (values are not rounded) and read back
 * to the same spline by readSplineKeys; the lecture's one segment is written the old way.
 */
export function writeSplineKeys(s: Spline, u: number): string[] {
  const [a, b] = s.knots;
  if (a && b && isLegacyShape(s))
    return [
      `p0=${pointText(a.p)}`,
      `p1=${pointText(b.p)}`,
      `dp0=${pointText(a.out)}`,
      `dp1=${pointText(b.in)}`,
      `t=${num(u)}`,
    ];
  const parts = [`knots=${s.knots.map((k) => pointText(k.p)).join(';')}`, `rule=${s.rule.kind}`];
  const r = s.rule;
  if (r.kind === 'catmull-rom') parts.push(`alpha=${num(r.alpha)}`);
  if (r.kind === 'cardinal') parts.push(`tension=${num(r.tension)}`);
  if (r.kind === 'kb')
    parts.push(`tension=${num(r.tension)}`, `bias=${num(r.bias)}`, `continuity=${num(r.continuity)}`);
  if (r.kind === 'manual') {
    parts.push(`in=${s.knots.map((k) => pointText(k.in)).join(';')}`);
    parts.push(`out=${s.knots.map((k) => pointText(k.out)).join(';')}`);
    if (s.knots.some((k) => k.join !== defaultJoin(k.in, k.out)))
      parts.push(`joins=${s.knots.map((k) => k.join).join(';')}`);
  }
  if (s.closed) parts.push('closed=1');
  parts.push(`u=${num(u)}`);
  return parts;
}
