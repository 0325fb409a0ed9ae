/**
 * The spline panel's formulas: for every rule, open and closed, every knot — the TeX parses, it
 * has one element per slot, the numbers shown for the selected knot are the tangents
 * `knotTangents` draws with, and the intermediate numbers satisfy the rule's own equation
 * (computed here independently, so a formula that echoes the wrong quantity fails). The badges
 * name what `measureJoin` measures.
 */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { isLocalRule, RULE_KINDS, RULE_MATHS, type TangentRule } from '../../../../src/math/splineRules';
import type { Vec2 } from '../../../../src/math/vec';
import { formatNumber } from '../../../../src/model/core/format';
import { ENTRY_COLOR } from '../../../../src/model/display/palette';
import { knotOf, knotTangents, type Spline } from '../../../../src/model/spline/spline';
import { withJoin, withRule } from '../../../../src/model/spline/splineEdit';
import { knotNumbers } from '../../../../src/model/spline/splineNumbers';
import { formulaKey, ruleFormula, slotTexts, speakRuleLine } from '../../../../src/model/spline/splineTex';
import {
  countText,
  entryColour,
  joinBadge,
  joinRow,
  joinSummary,
  segmentName,
} from '../../../../src/model/spline/splineText';
import { expectClosePoint } from '../../helpers';

const POINTS: Vec2[] = [
  [-1.5, 0],
  [-0.5, 0.8],
  [0.5, -0.8],
  [1.5, 0],
  [2.1, 1.3],
];
const spline = (rule: TangentRule, closed = false): Spline => ({
  closed,
  rule,
  knots: POINTS.map((p) => ({ p, in: [1, 0.5], out: [0.7, -0.2], join: 'C0' as const })),
});
const RULES: TangentRule[] = [
  { kind: 'manual' },
  { kind: 'catmull-rom', alpha: 0 },
  { kind: 'catmull-rom', alpha: 0.5 },
  { kind: 'catmull-rom', alpha: 1 },
  { kind: 'cardinal', tension: 0.5 },
  { kind: 'kb', tension: 0.25, bias: -0.5, continuity: 0.75 },
  { kind: 'natural' },
];
const f2 = (v: number) => formatNumber(v, 2);
const add = (a: Vec2, b: Vec2, s = 1): Vec2 => [a[0] + s * b[0], a[1] + s * b[1]];

describe('rule formulas carry the selected knot’s numbers', () => {
  for (const rule of RULES)
    for (const closed of [false, true])
      it(`${JSON.stringify(rule)} ${closed ? 'closed' : 'open'}`, () => {
        const s = spline(rule, closed);
        const { ins, outs } = knotTangents(s);
        for (let i = 0; i < POINTS.length; i++) {
          const f = ruleFormula(s, i);
          const k = knotNumbers(s, i);
          expect(() =>
            katex.renderToString(f.tex, { throwOnError: true, strict: 'ignore', trust: true, displayMode: true }),
          ).not.toThrow();
          for (const slot of f.slots) expect(f.tex).toContain(`\\htmlId{${slot.id}}`);
          const shown = slotTexts(f, k).join(' ');
          const out = outs[i] ?? [0, 0];
          const inT = ins[i] ?? [0, 0];
          expect(k.out).toEqual(out);
          expect(k.in).toEqual(inT);
          // the tangent that starts segment i is in the formula, both coordinates
          expect(shown).toContain(`${f2(out[0])} ${f2(out[1])}`);
          if (rule.kind !== 'natural') expect(shown).toContain(`${f2(inT[0])} ${f2(inT[1])}`);
          const spoken = f.speech.map((l) => speakRuleLine(l, k)).join(' ');
          expect(spoken).toContain(`${f2(Math.abs(out[0]))}`);
          expect(f.key).toBe(formulaKey(s, i));
        }
      });
});

describe('the intermediate numbers satisfy the rule (independent arithmetic)', () => {
  it('cardinal: p′ = (1 − c)(pᵢ₊₁ − pᵢ₋₁)/2, phantoms by reflection', () => {
    const s = spline({ kind: 'cardinal', tension: 0.5 });
    const k0 = knotNumbers(s, 0);
    expectClosePoint(k0.prev, [2 * -1.5 - -0.5, 2 * 0 - 0.8]);
    for (let i = 0; i < POINTS.length; i++) {
      const k = knotNumbers(s, i);
      expectClosePoint(k.out, [(0.5 * (k.next[0] - k.prev[0])) / 2, (0.5 * (k.next[1] - k.prev[1])) / 2], 1e-12);
    }
  });
  it('Catmull-Rom α: in = dᵢ₋₁·m, out = dᵢ·m, dⱼ = |Δ|^α', () => {
    const s = spline({ kind: 'catmull-rom', alpha: 0.5 });
    for (let i = 0; i < POINTS.length; i++) {
      const k = knotNumbers(s, i);
      expect(k.d0).toBeCloseTo(Math.hypot(k.before[0], k.before[1]) ** 0.5, 12);
      expect(k.d1).toBeCloseTo(Math.hypot(k.after[0], k.after[1]) ** 0.5, 12);
      expectClosePoint(k.in, [k.d0 * k.m[0], k.d0 * k.m[1]], 1e-12);
      expectClosePoint(k.out, [k.d1 * k.m[0], k.d1 * k.m[1]], 1e-12);
    }
  });
  it('Kochanek–Bartels: out and in are the weighted Δ⁻, Δ⁺', () => {
    const s = spline({ kind: 'kb', tension: 0.25, bias: -0.5, continuity: 0.75 });
    const k = knotNumbers(s, 2);
    const w = (1 - 0.25) / 2;
    expectClosePoint(k.out, add([0, 0], add(k.before, k.after, (w * 1.5 * 0.25) / (w * 0.5 * 1.75)), w * 0.5 * 1.75));
    expectClosePoint(k.in, add(add([0, 0], k.before, w * 0.5 * 0.25), k.after, w * 1.5 * 1.75), 1e-12);
  });
  for (const closed of [false, true])
    it(`natural ${closed ? 'closed' : 'open'}: every knot’s row holds with the numbers shown`, () => {
      const s = spline({ kind: 'natural' }, closed);
      const n = POINTS.length;
      for (let i = 0; i < n; i++) {
        const k = knotNumbers(s, i);
        const end = !closed && (i === 0 || i === n - 1);
        const lhs = add(add(k.mPrev, k.out, end ? 2 : 4), k.mNext);
        expectClosePoint(lhs, k.rhs, 1e-9);
      }
    });
});

describe('join badges', () => {
  it('name what measureJoin finds, with the numbers', () => {
    const manual = withRule(spline({ kind: 'catmull-rom', alpha: 0 }), { kind: 'manual' });
    expect(joinRow(manual, 0)).toBeNull(); // an open end has no join
    const c1 = withJoin(spline({ kind: 'manual' }), 2, 'C1');
    const row = joinRow(c1, 2);
    expect(row?.badge).toBe('C1');
    expect(row?.numbers).toContain('|Δp′| = 0.000');
    const c0 = joinRow(spline({ kind: 'manual' }), 2);
    expect(c0?.badge).toBe('C0');
    const natural = joinRow(spline({ kind: 'natural' }), 2);
    expect(natural?.badge).toBe('C2');
    expect(joinSummary(spline({ kind: 'natural' }))).toBe('3 joins: 3 C2');
    expect(joinSummary(spline({ kind: 'natural' }, true))).toBe('5 joins: 5 C2');
  });
  it('badge order: C2 needs C1; G1 is parallel only', () => {
    const base = { c0: 0, c1: 1, g1: 0, c2: 0 };
    expect(joinBadge({ ...base, holds: { C0: true, C1: false, G1: true, C2: true } })).toBe('G1');
    expect(joinBadge({ ...base, holds: { C0: true, C1: true, G1: true, C2: true } })).toBe('C2');
  });
  it('counts knots and segments', () => {
    expect(countText(spline({ kind: 'manual' }))).toBe('5 knots, 4 segments');
    expect(countText(spline({ kind: 'manual' }, true))).toBe('5 knots, 5 segments');
  });
});

describe('naming and colouring the segment under u', () => {
  it('names the knots a segment runs between (a closed curve’s last one ends at knot 0)', () => {
    expect(segmentName(2, 5)).toBe('segment 2: knots 2 → 3');
    expect(segmentName(4, 5)).toBe('segment 4: knots 4 → 0');
  });
  it('keeps the lecture’s four colours for one segment; a spline colours entries by their knot', () => {
    for (const key of ['p0', 'p1', 'dp0', 'dp1'] as const) expect(entryColour(key, 0, 1)).toBe(ENTRY_COLOR[key]);
    // segment 1: knot 1 (odd) gives p0, p′0; knot 2 (even) gives p1, p′1 — and knot 2 keeps its colour in segment 2
    expect(entryColour('p0', 1, 3)).toBe(entryColour('dp0', 1, 3));
    expect(entryColour('p1', 1, 3)).toBe(entryColour('dp1', 1, 3));
    expect(entryColour('p1', 1, 3)).toBe(entryColour('p0', 2, 3));
    expect(entryColour('p0', 1, 3)).not.toBe(entryColour('p1', 1, 3));
  });
});

// The tangent rules are one table per layer, keyed by rule kind (RULE_MATHS in
// src/math/splineRules.ts, the formulas in splineTex.ts): every kind has its own entry, and the
// entry a spline gets is its own rule's (not a neighbour's in the table).
/** Each kind's rule as the panel would set it, and the words its spoken formula starts with. */
const RULE_WORDS: readonly [TangentRule, string][] = [
  [{ kind: 'manual' }, 'Manual rule'],
  [{ kind: 'catmull-rom', alpha: 0 }, 'Uniform Catmull-Rom'],
  [{ kind: 'catmull-rom', alpha: 0.5 }, 'Catmull-Rom with alpha'],
  [{ kind: 'cardinal', tension: 0.3 }, 'Cardinal'],
  [{ kind: 'kb', tension: 0.1, bias: 0.2, continuity: -0.3 }, 'Kochanek–Bartels'],
  [{ kind: 'natural' }, 'Row 1'],
  [{ kind: 'bspline' }, 'B-spline'],
];

describe('the rule tables', () => {
  it('have one entry per kind, local exactly for the rules computed from the neighbours', () => {
    expect(Object.keys(RULE_MATHS).sort()).toEqual([...RULE_KINDS].sort());
    const local = RULE_KINDS.filter((k) => RULE_MATHS[k].at !== null);
    expect(local).toEqual(['catmull-rom', 'cardinal', 'kb', 'bspline']);
    expect(RULE_KINDS.filter((k) => RULE_MATHS[k].all !== null)).toEqual(['natural']);
    for (const [rule] of RULE_WORDS) expect(isLocalRule(rule), rule.kind).toBe(local.includes(rule.kind));
  });

  it('give every spline its own rule’s formula', () => {
    for (const [rule, words] of RULE_WORDS) {
      const s = {
        closed: false,
        rule,
        knots: [knotOf([0, 0], [1, 0]), knotOf([1, 1], [1, 1]), knotOf([2, 0.5], [0.5, -1])],
      };
      const f = ruleFormula(s, 1);
      const spoken = f.speech.map((l) => speakRuleLine(l, knotNumbers(s, 1))).join(' ');
      expect(spoken.startsWith(words), `${rule.kind}: ${spoken}`).toBe(true);
    }
  });
});
