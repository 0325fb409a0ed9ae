/**
 * A tangent rule as a formula with the selected knot's live numbers (the spline panel): TeX with
 * slots `\htmlId{sp-…}` (typeset once per rule, knot or shape of the formula — see `formulaKey`),
 * the same equations as spoken sentences, and where books differ. The numbers are read from
 * `knotNumbers`, so they are the tangents the curve is drawn with. Notation: pᵢ the knot, p′ᵢ⁻ the
 * tangent that ends segment i − 1 (the knot's "in"), p′ᵢ⁺ the one that starts segment i ("out").
 *
 * Allocation convention: a formula is built fresh (on a rule or knot change, never per frame);
 * its slots' `read` functions allocate nothing.
 */
import { type RuleKind, ruleParams } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';
import { formatNumber } from '../core/format';
import { spokenNumber } from '../lessons/speechWords';
import { type Spline, segmentCount } from './spline';
import { type KnotNumbers, naturalRow } from './splineNumbers';

/** A live number: its element id, decimals and how to read it from a knot's numbers. */
export interface RuleSlot {
  readonly id: string;
  readonly digits: number;
  readonly read: (k: KnotNumbers) => number;
}

/** A spoken sentence: words, and live numbers said with `digits` decimals. */
export type RuleSpeechLine = readonly (
  | string
  | { readonly read: (k: KnotNumbers) => number; readonly digits: number }
)[];

/** One rule's formula for one knot. */
export interface RuleFormula {
  /** Same key, same TeX: the panel typesets again only when the key changes. */
  readonly key: string;
  readonly tex: string;
  readonly slots: readonly RuleSlot[];
  readonly speech: readonly RuleSpeechLine[];
  /** Where books differ, in a sentence or two (plain text). */
  readonly note: string;
}

type Read = (k: KnotNumbers) => number;
type ReadVec = (k: KnotNumbers) => Vec2;

/** The formula key: rule kind and variant, the knot, closure and knot count (the wrap and end rows). */
export function formulaKey(s: Spline, knot: number): string {
  const r = s.rule;
  const variant = r.kind === 'catmull-rom' && r.alpha === 0 ? 'uniform' : '';
  return `${r.kind}|${variant}|${knot}|${s.closed ? 'closed' : 'open'}|${s.knots.length}`;
}

/** An index as TeX and as words (U+2212 is TeX's job: '-' in math mode). */
const sub = (j: number): string => `{${j}}`;

/** What a rule's formula for knot i is written with: slots, spoken numbers, names and the end rows. */
function formulaKit(s: Spline, knot: number) {
  const n = s.knots.length;
  const i = Math.max(0, Math.min(n - 1, knot));
  const slots: RuleSlot[] = [];
  const slot = (read: Read, digits = 2): string => {
    const id = `sp-${slots.length}`;
    slots.push({ id, digits, read });
    return `\\htmlClass{hl-i}{\\htmlId{${id}}{0.00}}`;
  };
  const pt = (read: ReadVec): string => `(${slot((k) => read(k)[0])},\\ ${slot((k) => read(k)[1])})`;
  const say = (read: Read, digits = 2) => ({ read, digits });
  const sayPt = (read: ReadVec): RuleSpeechLine => ['(', say((k) => read(k)[0]), ', ', say((k) => read(k)[1]), ')'];
  // Neighbour indices as the formula writes them: wrapped when closed; past an open end, −1 and n.
  const lo = s.closed ? (i - 1 + n) % n : i - 1;
  const hi = s.closed ? (i + 1) % n : i + 1;
  const P = (j: number) => `\\mathbf{p}_${sub(j)}`;
  const IN = `\\mathbf{p}'^{\\,-}_${sub(i)}`;
  const OUT = `\\mathbf{p}'^{\\,+}_${sub(i)}`;
  const words = (j: number) => (j < 0 ? `p minus ${-j}` : `p ${j}`);
  const phantom = !s.closed && (i === 0 || i === n - 1);
  // A function: only the rules that use the phantom point may register its slots.
  const phantomTex = (): string =>
    !s.closed && i === 0
      ? `${P(-1)} &= 2${P(0)} - ${P(1)} = ${pt((k) => k.prev)} \\\\[2pt]`
      : !s.closed && i === n - 1
        ? `${P(n)} &= 2${P(n - 1)} - ${P(n - 2)} = ${pt((k) => k.next)} \\\\[2pt]`
        : '';
  const phantomSpeech: RuleSpeechLine[] = phantom
    ? [
        i === 0
          ? ['The phantom point p minus 1 = 2 p 0 minus p 1 = ', ...sayPt((k) => k.prev)]
          : [`The phantom point p ${n} = 2 p ${n - 1} minus p ${n - 2} = `, ...sayPt((k) => k.next)],
      ]
    : [];
  // Which segments the two tangents belong to (an open end has only one of them), as plain text:
  // a script-size line in the TeX would fall under the projector's legibility floor.
  const count = segmentCount(s);
  const sup = (c: string) => (c === '-' ? '⁻' : '⁺');
  const inPart = s.closed || i > 0 ? `p′${sup('-')} ends segment ${(i - 1 + count) % count}` : '';
  const outPart = s.closed || i < n - 1 ? `p′${sup('+')} starts segment ${i}` : '';
  const segNote = `${[inPart, outPart].filter((x) => x !== '').join(', ')}.`;
  const ends = s.closed ? 'Indices wrap around the closed curve.' : PHANTOM_NOTE;
  const params = ruleParams(s.rule);
  return {
    s,
    i,
    n,
    slots,
    slot,
    pt,
    say,
    sayPt,
    lo,
    hi,
    P,
    IN,
    OUT,
    words,
    phantomTex,
    phantomSpeech,
    segNote,
    ends,
    params,
  };
}

type FormulaKit = ReturnType<typeof formulaKit>;

/** A rule's formula for one knot: TeX lines, the spoken sentences and where books differ. */
interface RuleBody {
  readonly lines: readonly string[];
  readonly speech: readonly RuleSpeechLine[];
  readonly note: string;
}
/** Manual: the dragged tangents. */
function manualFormula(x: FormulaKit): RuleBody {
  const { i, pt, sayPt, IN, OUT } = x;
  const lines = [
    `${IN} &= ${pt((k) => k.in)} \\\\`,
    `${OUT} &= ${pt((k) => k.out)} \\\\[2pt]`,
    '&\\text{you drag the tangents}',
  ];
  const speech: RuleSpeechLine[] = [
    [`Manual rule: you drag the tangents. Knot ${i}: tangent in = `, ...sayPt((k) => k.in)],
    ['tangent out = ', ...sayPt((k) => k.out)],
  ];
  const note = 'Hand-drawn tangents: the join menu decides how in and out are tied (C0 free, G1 parallel, C1 equal).';
  return { lines, speech, note };
}

/** Uniform Catmull-Rom and cardinal (c): the tangent from the chord between the neighbours. */
const chordFormula =
  (c: boolean) =>
  (x: FormulaKit): RuleBody => {
    const { i, slot, pt, say, sayPt, lo, hi, P, IN, OUT, words, phantomTex, phantomSpeech, ends } = x;
    const factor = c ? `(1 - ${slot((k) => k.tension)})` : '';
    const lines = [
      phantomTex(),
      `${IN} = ${OUT} &= ${c ? '(1 - c)\\,' : ''}\\frac{${P(hi)} - ${P(lo)}}{2} \\\\`,
      `&= ${factor}\\frac{${pt((k) => k.next)} - ${pt((k) => k.prev)}}{2} \\\\`,
      `&= ${pt((k) => k.out)}`,
    ];
    const speech: RuleSpeechLine[] = [
      ...phantomSpeech,
      [
        `${c ? 'Cardinal' : 'Uniform Catmull-Rom'}: tangent ${i} = ${c ? '(1 minus c) times ' : ''}(${words(hi)} minus ${words(lo)}) over 2`,
        ...(c ? [', with c = ', say((k) => k.tension)] : []),
      ],
      ['= ', ...sayPt((k) => k.out)],
    ];
    const note = c
      ? `c = 0 is Catmull-Rom, c = 1 zero tangents. Some books write s = (1 − c)/2 instead. ${ends}`
      : `α = 0: every knot interval is 1. ${ends}`;
    return { lines, speech, note };
  };

/** Catmull-Rom with α > 0: the knot intervals and the non-uniform tangent. */
function alphaFormula(x: FormulaKit): RuleBody {
  const { i, slot, pt, say, sayPt, lo, hi, P, IN, OUT, phantomTex, phantomSpeech, ends } = x;
  const lines = [
    phantomTex(),
    `d_${sub(lo)} &= |${P(i)} - ${P(lo)}|^{\\alpha} = ${slot((k) => k.d0, 3)}, \\quad d_${sub(i)} = |${P(hi)} - ${P(i)}|^{\\alpha} = ${slot((k) => k.d1, 3)} \\\\`,
    `\\mathbf{m}_${sub(i)} &= \\frac{${P(i)} - ${P(lo)}}{d_${sub(lo)}} - \\frac{${P(hi)} - ${P(lo)}}{d_${sub(lo)} + d_${sub(i)}} + \\frac{${P(hi)} - ${P(i)}}{d_${sub(i)}} = ${pt((k) => k.m)} \\\\`,
    `${IN} &= d_${sub(lo)}\\,\\mathbf{m}_${sub(i)} = ${pt((k) => k.in)} \\\\`,
    `${OUT} &= d_${sub(i)}\\,\\mathbf{m}_${sub(i)} = ${pt((k) => k.out)}`,
  ];
  const speech: RuleSpeechLine[] = [
    ...phantomSpeech,
    [
      'Catmull-Rom with alpha = ',
      say((k) => k.alpha),
      `: knot intervals d ${lo} = `,
      say((k) => k.d0, 3),
      ` and d ${i} = `,
      say((k) => k.d1, 3),
    ],
    [`m ${i} = `, ...sayPt((k) => k.m)],
    [`tangent in = d ${lo} times m ${i} = `, ...sayPt((k) => k.in)],
    [`tangent out = d ${i} times m ${i} = `, ...sayPt((k) => k.out)],
  ];
  const note = `Barry–Goldman evaluate over the knot parameter; here each segment is a Hermite segment over t ∈ [0, 1], so mᵢ is scaled by the segment's own interval: in and out differ in length (G1 in u). ${ends}`;
  return { lines, speech, note };
}

/** Kochanek–Bartels: tension, bias and continuity weigh Δ⁻ and Δ⁺. */
function kbFormula(x: FormulaKit): RuleBody {
  const { i, slot, pt, say, sayPt, lo, hi, P, IN, OUT, phantomTex, phantomSpeech, ends } = x;
  const T = slot((k) => k.tension);
  const B = slot((k) => k.bias);
  const C = slot((k) => k.continuity);
  const lines = [
    phantomTex(),
    `\\Delta^- &= ${P(i)} - ${P(lo)} = ${pt((k) => k.before)}, \\quad \\Delta^+ = ${P(hi)} - ${P(i)} = ${pt((k) => k.after)} \\\\`,
    `T &= ${T}, \\quad B = ${B}, \\quad C = ${C} \\\\[2pt]`,
    `${OUT} &= \\tfrac{(1-T)(1+B)(1+C)}{2}\\Delta^- + \\tfrac{(1-T)(1-B)(1-C)}{2}\\Delta^+ \\\\`,
    `&= ${slot((k) => k.kbOut[0], 3)}\\,\\Delta^- + ${slot((k) => k.kbOut[1], 3)}\\,\\Delta^+ = ${pt((k) => k.out)} \\\\`,
    `${IN} &= \\tfrac{(1-T)(1+B)(1-C)}{2}\\Delta^- + \\tfrac{(1-T)(1-B)(1+C)}{2}\\Delta^+ \\\\`,
    `&= ${slot((k) => k.kbIn[0], 3)}\\,\\Delta^- + ${slot((k) => k.kbIn[1], 3)}\\,\\Delta^+ = ${pt((k) => k.in)}`,
  ];
  const speech: RuleSpeechLine[] = [
    ...phantomSpeech,
    [
      `Kochanek–Bartels at knot ${i}: tension `,
      say((k) => k.tension),
      ', bias ',
      say((k) => k.bias),
      ', continuity ',
      say((k) => k.continuity),
    ],
    ['delta minus = ', ...sayPt((k) => k.before), '; delta plus = ', ...sayPt((k) => k.after)],
    [
      'tangent out = ',
      say((k) => k.kbOut[0], 3),
      ' delta minus plus ',
      say((k) => k.kbOut[1], 3),
      ' delta plus = ',
      ...sayPt((k) => k.out),
    ],
    [
      'tangent in = ',
      say((k) => k.kbIn[0], 3),
      ' delta minus plus ',
      say((k) => k.kbIn[1], 3),
      ' delta plus = ',
      ...sayPt((k) => k.in),
    ],
  ];
  const note = `Written for uniform spacing: the 1984 paper also rescales by the neighbouring intervals; we do not, so T = B = C = 0 is uniform Catmull-Rom. ${ends}`;
  return { lines, speech, note };
}

/** Natural C2: the knot's row of the tridiagonal (or cyclic) system. */
function naturalFormula(x: FormulaKit): RuleBody {
  const { s, i, n, pt, sayPt, lo, hi, P } = x;
  const row = naturalRow(s, i);
  const M = (j: number) => `\\mathbf{p}'_${sub(j)}`;
  // Built lazily: only the row shown may register slots.
  const rowTex = (): [string, string, string] => {
    const mine = pt((k) => k.out);
    return row === 'first'
      ? [
          `2${M(0)} + ${M(1)} &= 3(${P(1)} - ${P(0)})`,
          `2${mine} + ${pt((k) => k.mNext)} &= ${pt((k) => k.rhs)}`,
          'First row: 2 p prime 0 plus p prime 1 = 3 (p 1 minus p 0)',
        ]
      : row === 'last'
        ? [
            `${M(n - 2)} + 2${M(n - 1)} &= 3(${P(n - 1)} - ${P(n - 2)})`,
            `${pt((k) => k.mPrev)} + 2${mine} &= ${pt((k) => k.rhs)}`,
            `Last row: p prime ${n - 2} plus 2 p prime ${n - 1} = 3 (p ${n - 1} minus p ${n - 2})`,
          ]
        : [
            `${M(lo)} + 4${M(i)} + ${M(hi)} &= 3(${P(hi)} - ${P(lo)})`,
            `${pt((k) => k.mPrev)} + 4${mine} + ${pt((k) => k.mNext)} &= ${pt((k) => k.rhs)}`,
            `Row ${i}: p prime ${lo} plus 4 p prime ${i} plus p prime ${hi} = 3 (p ${hi} minus p ${lo})`,
          ];
  };
  const [symbolic, numeric, spokenRow] = rowTex();
  const lines = [`${symbolic} \\\\`, numeric];
  const speech: RuleSpeechLine[] = [
    [spokenRow],
    [
      'with the solved tangents: ',
      ...(row === 'first' ? [] : sayPt((k) => k.mPrev)),
      ...(row === 'first' ? [] : ['; ']),
      'tangent ',
      String(i),
      ' = ',
      ...sayPt((k) => k.out),
      ...(row === 'last' ? [] : ['; ', ...sayPt((k) => k.mNext)]),
      '; right-hand side ',
      ...sayPt((k) => k.rhs),
    ],
  ];
  const note = s.closed
    ? 'Closed: the cyclic system, every row mᵢ₋₁ + 4mᵢ + mᵢ₊₁ = 3(pᵢ₊₁ − pᵢ₋₁), solved all at once (Sherman–Morrison). Uniform parameter, like the other rules.'
    : 'Natural ends: p″ = 0 at both ends (others clamp the end tangents). One tridiagonal system for all knots, uniform parameter: moving one knot moves every tangent.';
  return { lines, speech, note };
}

/** B-spline: the knot is a control point; the curve passes its joint. */
function bsplineFormula(x: FormulaKit): RuleBody {
  const { i, slot, pt, say, sayPt, lo, hi, P, IN, OUT, words, phantomTex, phantomSpeech, ends } = x;
  // The knot is a control point; the curve passes at the joint, with the chord tangent.
  const joint = (k: KnotNumbers, axis: 0 | 1) => (k.prev[axis] + 4 * k.here[axis] + k.next[axis]) / 6;
  const lines = [
    phantomTex(),
    `\\mathbf{p}(u_${sub(i)}) &= \\tfrac{1}{6}(${P(lo)} + 4${P(i)} + ${P(hi)}) = (${slot((k) => joint(k, 0))},\\ ${slot((k) => joint(k, 1))}) \\\\`,
    `${IN} = ${OUT} &= \\frac{${P(hi)} - ${P(lo)}}{2} = ${pt((k) => k.out)}`,
  ];
  const speech: RuleSpeechLine[] = [
    ...phantomSpeech,
    [
      `B-spline: the curve passes knot ${i}'s joint at one sixth of (${words(lo)} plus 4 ${words(i)} plus ${words(hi)}) = (`,
      say((k) => joint(k, 0)),
      ', ',
      say((k) => joint(k, 1)),
      ')',
    ],
    [`tangent ${i} = (${words(hi)} minus ${words(lo)}) over 2 = `, ...sayPt((k) => k.out)],
  ];
  const note = `The knots are control points: each segment takes four of them through the B-spline matrix ⅙·[…], so the curve passes near, not through, them and every join is C2. ${ends}`;
  return { lines, speech, note };
}
/** Each rule's formula: one record per rule (adding a rule adds an entry; the compiler asks for it). */
const RULE_FORMULAS: Readonly<Record<RuleKind, (x: FormulaKit) => RuleBody>> = {
  manual: manualFormula,
  'catmull-rom': (x) => (x.params.alpha === 0 ? chordFormula(false)(x) : alphaFormula(x)),
  cardinal: chordFormula(true),
  kb: kbFormula,
  natural: naturalFormula,
  bspline: bsplineFormula,
};

/** Knot i's formula under the spline's rule, with slots for every number. */
export function ruleFormula(s: Spline, knot: number): RuleFormula {
  const x = formulaKit(s, knot);
  const { lines, speech, note } = RULE_FORMULAS[s.rule.kind](x);
  const tex = ['\\begin{aligned}', ...lines.filter((l) => l !== ''), '\\end{aligned}'].join('\n');
  return { key: formulaKey(s, x.i), tex, slots: x.slots, speech, note: `At knot ${x.i}: ${x.segNote} ${note}` };
}

/** docs/splines.md's and CURVES.md's convention for open ends, in a sentence. */
export const PHANTOM_NOTE =
  'Open ends use phantom points by reflection, p₋₁ = 2p₀ − p₁ (some books repeat the end point instead).';

/** A slot's text: fixed decimals, U+2212. */
export const slotText = (slot: RuleSlot, k: KnotNumbers): string => formatNumber(slot.read(k), slot.digits);

/** A spoken sentence with its numbers filled in (minus said as a word). */
export function speakRuleLine(line: RuleSpeechLine, k: KnotNumbers): string {
  return line.map((part) => (typeof part === 'string' ? part : spokenNumber(part.read(k), part.digits))).join('');
}

/** The formula's numbers as shown, in slot order (tests compare them with `knotTangents`). */
export const slotTexts = (f: RuleFormula, k: KnotNumbers): string[] => f.slots.map((s) => slotText(s, k));
