/**
 * The spline's link keys: spline → keys → spline is exact for every rule; old one-segment links
 * still mean the same 2-knot scene; hostile values are refused with sentences naming the key and
 * the limit, and nothing throws.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readSplineKeys, SPLINE_KEYS, writeSplineKeys } from '../../../../src/model/io/splineLink';
import { type Knot, type Spline, segmentCount } from '../../../../src/model/spline/spline';
import { splineFromGeometry } from '../../../../src/model/spline/splineEdit';
import { DEFAULT_GEOMETRY, DEFAULT_T } from '../../../../src/model/state/scene';
import { arbGeometry } from '../../helpers';
import { arbComputedSpline, arbManualSpline } from '../spline/splineArbitraries';

const RUNS = { numRuns: 500 };

/** The key → value map link.ts will hand over (it splits on the first "=" too). */
const mapOf = (pairs: readonly string[]): Map<string, string> =>
  new Map(pairs.map((p) => [p.slice(0, p.indexOf('=')), p.slice(p.indexOf('=') + 1)]));
const read = (link: string) => readSplineKeys(mapOf(link.split('&')));
const errorsOf = (link: string): string => {
  const r = read(link);
  return r.ok ? '' : r.errors.join(' ');
};
const arbU = (s: Spline) => fc.double({ min: 0, max: segmentCount(s), noNaN: true }).map((u) => u + 0);

describe('round trips', () => {
  it('manual splines (tangents, joins, closed) come back exactly', () => {
    fc.assert(
      fc.property(
        arbManualSpline.chain((s) => fc.tuple(fc.constant(s), arbU(s))),
        ([spline, u]) => {
          expect(readSplineKeys(mapOf(writeSplineKeys(spline, u)))).toEqual({ ok: true, value: { spline, u } });
        },
      ),
      RUNS,
    );
  });

  it('computed rules (with their parameters) come back exactly', () => {
    fc.assert(
      fc.property(
        arbComputedSpline.chain((s) => fc.tuple(fc.constant(s), arbU(s))),
        ([spline, u]) => {
          expect(readSplineKeys(mapOf(writeSplineKeys(spline, u)))).toEqual({ ok: true, value: { spline, u } });
        },
      ),
      RUNS,
    );
  });

  it('the lecture’s segment is still written and read as p0, p1, dp0, dp1, t', () => {
    fc.assert(
      fc.property(
        arbGeometry.map((g) => ({
          p0: [g.p0[0] + 0, g.p0[1] + 0] as const,
          p1: [g.p1[0] + 0, g.p1[1] + 0] as const,
          dp0: [g.dp0[0] + 0, g.dp0[1] + 0] as const,
          dp1: [g.dp1[0] + 0, g.dp1[1] + 0] as const,
        })),
        fc.double({ min: 0, max: 1, noNaN: true }).map((t) => t + 0),
        (g, t) => {
          const spline = splineFromGeometry(g);
          const keys = writeSplineKeys(spline, t);
          expect(keys.map((k) => k.split('=')[0])).toEqual(['p0', 'p1', 'dp0', 'dp1', 't']);
          expect(readSplineKeys(mapOf(keys))).toEqual({ ok: true, value: { spline, u: t } });
        },
      ),
      RUNS,
    );
  });
});

describe('reading', () => {
  it('reads the issue’s examples', () => {
    const cr = read('knots=0,0;1,1;2,0&rule=catmull-rom&alpha=0.5&u=1.25');
    expect(cr.ok && cr.value.spline.rule).toEqual({ kind: 'catmull-rom', alpha: 0.5 });
    expect(cr.ok && cr.value.u).toBe(1.25);
    expect(cr.ok && cr.value.spline.knots.map((k) => k.p)).toEqual([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const manual = read('knots=0,0;1,0&rule=manual&in=1,1;2,0&out=1,1;1,-1');
    expect(manual.ok && manual.value.spline.knots).toEqual([
      { p: [0, 0], in: [1, 1], out: [1, 1], join: 'C1' },
      { p: [1, 0], in: [2, 0], out: [1, -1], join: 'C0' },
    ] satisfies Knot[]);
    expect(read('knots=0,0;1,0&rule=cardinal&tension=0.25').ok && 'ok').toBe('ok');
    const kb = read('knots=0,0;1,0;2,1&rule=kb&tension=0.1&bias=-0.2&continuity=-1&closed=1');
    expect(kb.ok && kb.value.spline).toMatchObject({
      closed: true,
      rule: { kind: 'kb', tension: 0.1, bias: -0.2, continuity: -1 },
    });
    expect(read('knots=0,0;1,0&rule=natural').ok && 'ok').toBe('ok');
  });

  it('takes defaults: rule catmull-rom α = 0.5, open, u = 0; an old link without keys is the S-curve', () => {
    const r = read('knots=0,0;1,0');
    expect(r.ok && r.value).toMatchObject({
      spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 } },
      u: 0,
    });
    expect(readSplineKeys(new Map())).toEqual({
      ok: true,
      value: { spline: splineFromGeometry(DEFAULT_GEOMETRY), u: DEFAULT_T },
    });
    const old = read('p0=0.5,0.5&t=0.75');
    expect(old.ok && old.value.spline.knots[0]?.p).toEqual([0.5, 0.5]);
    expect(old.ok && old.value.u).toBe(0.75);
  });
});

describe('hostile values', () => {
  const lots = (n: number, entry: string) => Array.from({ length: n }, () => entry).join(';');

  it('are refused with a sentence naming the key and the limit', () => {
    const cases: [string, RegExp | string][] = [
      [`knots=${lots(1001, '0,0')}`, 'knots: 1 001 knots is more than the 1 000 a spline may have.'],
      ['knots=1,2', /^knots: a spline needs at least 2 knots separated by “;”, not “1,2”\.$/],
      ['knots=0,0;2000000,0', 'knots 1 x: 2000000 is outside ±1 000 000.'],
      ['knots=0,0;0,-1e400', 'knots 1 y: \u22121e400 is outside ±1 000 000.'],
      ['knots=0,0;0x1,0', /^knots 1 x: “0x1” is not a decimal number/],
      ['knots=0,0;;1,1', /^knots 1 must be two numbers x,y with one comma/],
      ['knots=0,0;1,1;', /^knots 2 must be two numbers x,y/],
      ['knots=0,0;1,1&alpha=2', 'alpha: 2 is outside 0 … 1.'],
      ['knots=0,0;1,1&alpha=NaN', /^alpha: “NaN” is not a decimal number/],
      ['knots=0,0;1,1&rule=cardinal&tension=1.5', 'tension: 1.5 is outside ±1.'],
      [
        'knots=0,0;1,1&rule=kb&bias=-2&continuity=+1',
        /^bias: \u22122 is outside ±1\. continuity: “\+1” is not a decimal/,
      ],
      [
        'knots=0,0;1,1&rule=Catmull-Rom',
        /^rule must be one of manual, catmull-rom, cardinal, kb, natural, bspline, not “Catmull-Rom”/,
      ],
      ['knots=0,0;1,1&rule=manual&out=1,0;1,0', /^in is needed with rule=manual: one tangent x,y per knot/],
      ['knots=0,0;1,1;2,2&rule=manual&in=1,0;1,0&out=1,0;1,0;1,0', 'in: 2 tangents for 3 knots; give one per knot.'],
      ['knots=0,0;1,1&rule=manual&in=1,0;1,0&out=1,0;1,0&joins=C2;C1', /^joins 0 must be C0, G1 or C1, not “C2”/],
      ['knots=0,0;1,1&closed=yes', 'closed must be 0 or 1, not “yes”.'],
      ['knots=0,0;1,1;2,2&u=3', 'u: 3 is outside 0 … 2.'],
      ['knots=0,0;1,1;2,2&closed=1&u=3.5', 'u: 3.5 is outside 0 … 3.'],
      [
        'knots=0,0;1,1&rule=natural&alpha=0.5',
        'alpha applies only to rule=catmull-rom, and this link has rule=natural.',
      ],
      ['knots=0,0;1,1&in=1,0;1,0', 'in applies only to rule=manual, and this link has rule=catmull-rom.'],
      ['knots=0,0;1,1&p0=0,0', /^p0 cannot be given with knots/],
      ['rule=natural', /^rule needs knots=…/],
      ['u=0.5', /^u needs knots=…/],
      ['p0=1,2,3', /^p0 must be two numbers x,y/],
      ['t=2', 't: 2 is outside 0 … 1.'],
    ];
    for (const [link, message] of cases) {
      const got = errorsOf(link);
      if (typeof message === 'string') expect(got, link).toBe(message);
      else expect(got, link).toMatch(message);
    }
  });

  it('a list of 1 000 bad entries costs a few sentences, not a thousand', () => {
    const r = read(`knots=${lots(1000, 'x')}`);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors.length).toBe(6);
    expect(r.errors.at(-1)).toBe('knots: and 995 more knots like these.');
  });

  it('never throw, and every refusal names the key that was wrong', () => {
    const junk = fc.oneof(
      fc.string({ maxLength: 30 }),
      fc.constantFrom('', ';', ',', '1,2;3', 'NaN,0;0,0', '1e400,0;0,0', '0,0;0,0;', 'C1;C1', '-0', '1.', '.5'),
    );
    fc.assert(
      fc.property(
        fc.constantFrom(...SPLINE_KEYS),
        junk,
        fc.constantFrom('manual', 'kb', 'catmull-rom'),
        (key, value, rule) => {
          const values = new Map([
            ['knots', '0,0;1,1'],
            ['rule', rule],
            ['in', '1,0;1,0'],
            ['out', '1,0;1,0'],
          ]);
          if (rule !== 'manual') {
            values.delete('in');
            values.delete('out');
          }
          values.set(key, value);
          const r = readSplineKeys(values);
          if (!r.ok) expect(r.errors.join(' ')).toContain(key);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
