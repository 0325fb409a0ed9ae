/**
 * The tangent rules are one table per layer, keyed by rule kind (RULE_MATHS in
 * src/math/splineRules.ts, the formulas in splineTex.ts): every kind has its own entry, and the
 * entry a spline gets is its own rule's (not a neighbour's in the table).
 */
import { describe, expect, it } from 'vitest';
import { isLocalRule, RULE_KINDS, RULE_MATHS, type TangentRule } from '../../../../src/math/splineRules';
import { knotOf } from '../../../../src/model/spline/spline';
import { knotNumbers } from '../../../../src/model/spline/splineNumbers';
import { ruleFormula, speakRuleLine } from '../../../../src/model/spline/splineTex';

/** Each kind's rule as the panel would set it, and the words its spoken formula starts with. */
const RULES: readonly [TangentRule, string][] = [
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
    for (const [rule] of RULES) expect(isLocalRule(rule), rule.kind).toBe(local.includes(rule.kind));
  });

  it('give every spline its own rule’s formula', () => {
    for (const [rule, words] of RULES) {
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
