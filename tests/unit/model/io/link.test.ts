/**
 * The link reader and writer (link.ts) against docs/links.md's grammar: strings generated from the
 * grammar are read to the right values, near misses (hex, binary, "+", a trailing ".", spaces, huge
 * or tiny exponents, empty values, bad %-escapes) are refused with a sentence naming the key and
 * the limit, and unknown keys are ignored however malformed they are. The embed keys
 * (`embed = "0" | "1"`, `panels = panel *( "," panel )`, each panel once, kept only with embed=1)
 * and `renderer=2d` round-trip; hostile links never throw, and valid states round-trip.
 *
 * The step key: step = id | digits. An id is a step's stable name, lowercase words joined by
 * hyphens (`step=matrix-form`, any lesson's step; the app writes only this form); digits are the
 * numbers links carried before ids (the seed lecture's 0 … 8, or 1 … n after `lesson=`), read
 * through a frozen table (src/model/io/stepKey.ts), so they open the same steps forever.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { TangentRule } from '../../../../src/math/splineRules';
import { EXERCISES } from '../../../../src/model/exercises/exercises';
import { BASIS_KEYS } from '../../../../src/model/io/basisLink';
import {
  type LinkState,
  linkFor,
  linkSurelyTooLong,
  MAX_LINK_LENGTH,
  parseLink,
  wantsEmbed,
} from '../../../../src/model/io/link';
import { readSave, saveText } from '../../../../src/model/io/savedWork';
import { SPLINE_KEYS } from '../../../../src/model/io/splineLink';
import { NUMBERED_STEPS } from '../../../../src/model/io/stepKey';
import { LECTURE_LENGTH, PANEL_IDS, STEPS, stepNumber } from '../../../../src/model/lessons/lecture';
import type { Knot, Spline } from '../../../../src/model/spline/spline';
import { defaultScene, lectureScene, sceneSegment, sceneT, sceneWithGeometry } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { applyLink } from '../../../../src/ui/session/session';
import { arbStoredScene } from '../../helpers';

describe('the README grammar', () => {
  const RUNS = { numRuns: 2000 };
  const KNOWN = [
    'v',
    'p0',
    'p1',
    'dp0',
    'dp1',
    't',
    'mode',
    'step',
    'projector',
    'ex',
    'renderer',
    'embed',
    'panels',
    ...SPLINE_KEYS,
    ...BASIS_KEYS,
  ];
  const errorsOf = (hash: string): string => {
    const r = parseLink(hash);
    return r.ok ? '' : r.errors.join(' ');
  };

  // decimal = [ "-" ] digits [ "." digits ] [ ( "e" | "E" ) [ "+" | "-" ] digits ], kept within ±1 000 000.
  const coordLiteral = fc.oneof(
    fc.stringMatching(/^-?[0-9]{1,6}(\.[0-9]{1,6})?$/),
    fc.stringMatching(/^-?[0-9](\.[0-9]{1,4})?[eE][+-]?[0-5]$/),
    fc.stringMatching(/^-?[0-9]{1,3}(\.[0-9]{1,3})?[eE]-[0-9]{1,2}$/),
  );
  const tLiteral = fc.oneof(
    fc.stringMatching(/^0(\.[0-9]{1,6})?$/),
    fc.stringMatching(/^1(\.0{1,3})?$/),
    fc.stringMatching(/^[0-9](\.[0-9]{1,2})?[eE]-[1-9]$/),
  );
  /** What a grammar literal means: the nearest double, and no −0. */
  const meaning = (literal: string): number => Number(literal) || 0;

  const unknownKey = fc
    .string({ maxLength: 12 })
    .filter((k) => !k.includes('&') && !k.includes('=') && !KNOWN.includes(k));
  const junkValue = fc.oneof(
    fc.string({ maxLength: 20 }).filter((v) => !v.includes('&')),
    fc.constantFrom('100%', '%', '%E0%A4%A', '%zz', '%C3', '1,2,3', 'NaN'),
  );

  describe('the issue’s cases', () => {
    it('refuses each loose value with a sentence naming the key and what is allowed', () => {
      const cases: [string, RegExp][] = [
        ['p0=0x1,0b1', /p0 x: “0x1” is not a decimal number.*p0 y: “0b1” is not a decimal number/],
        ['t=0x1', /^t: “0x1” is not a decimal number/],
        ['step=', /^step: “” is not a whole number from 0 to 8/],
        ['step=0x3', /^step: “0x3” is not a whole number from 0 to 8/],
        ['step=8.0000000000000001', /^step: “8\.0000000000000001” is not a whole number from 0 to 8/],
        ['step=Matrix-form', /^step: “Matrix-form” is not a whole number from 0 to 8 .* nor the name of a step/],
        ['step=eight', /^step: “eight” is not a whole number from 0 to 8 .* nor the name of a step/],
        ['dp0=1e-400,0', /^dp0 x: 1e−400 is too close to 0 to be stored/],
        ['dp0=1e-400,+5.', /^dp0 x: 1e−400 is too close to 0 .* dp0 y: “\+5\.” is not a decimal number/],
        ['dp0=0,+5.', /^dp0 y: “\+5\.” is not a decimal number/],
        ['projector=yes', /^projector must be 0 or 1, not “yes”/],
        ['mode=Hermite', /^mode must be one of hermite, linear, not “Hermite”/],
        ['ex=', new RegExp(`^ex must be one of ${EXERCISES.map((e) => e.id).join(', ')}, not “”`)],
      ];
      for (const [link, message] of cases) expect(errorsOf(`#${link}`), link).toMatch(message);
    });

    it('gives the ±1 000 000 limit (with U+2212) when a coordinate is too large', () => {
      expect(errorsOf('#dp0=2000000,0')).toBe('dp0 x: 2000000 is outside ±1 000 000.');
      expect(errorsOf('#p1=0,-1e400')).toBe('p1 y: \u22121e400 is outside ±1 000 000.');
      expect(errorsOf('#t=2')).toBe('t: 2 is outside 0 … 1.');
    });

    it('ignores unknown keys entirely, even with a broken %-escape', () => {
      const r = parseLink('#p0=0.5,0.5&utm_source=100%');
      expect(r).toEqual({
        ok: true,
        value: {
          scene: sceneWithGeometry(defaultScene(), { ...sceneSegment(defaultScene()), p0: [0.5, 0.5] }),
          step: 0,
          projector: false,
          exercise: null,
        },
      });
    });

    it('a broken %-escape in a known key is an error naming that key', () => {
      expect(errorsOf('#p0=0.5,0.5&mode=%E0%A4%A')).toMatch(/^mode: “%E0%A4%A” has a broken %-escape/);
      expect(errorsOf('#p0=0.5%2C0.5')).toBe(''); // a good escape is decoded: %2C is the comma
    });

    it('refuses a known key given twice, and says the length limit', () => {
      expect(errorsOf('#t=0.1&t=0.1')).toBe('t is given more than once; give each key once.');
      expect(errorsOf(`#${'a'.repeat(MAX_LINK_LENGTH + 1)}`)).toMatch(
        /2 001 characters long; links of more than 2 000/,
      );
    });

    it('refuses links from a newer Hermite Lab and reads v=1', () => {
      expect(errorsOf('#v=2&t=0.5')).toMatch(/newer Hermite Lab \(link version 2\); this one reads version 1/);
      expect(parseLink('#v=1&step=2')).toMatchObject({ ok: true, value: { step: 2 } });
      expect(parseLink('#v=01')).toMatchObject({ ok: true });
      for (const bad of ['0', '1.0', '', 'x'])
        expect(errorsOf(`#v=${bad}`)).toMatch(/^v must be the link version 1, not “/);
    });
  });

  describe('fuzzed against the grammar', () => {
    it('every decimal literal is read as its value, or refused because it is out of range or underflows', () => {
      const anyDecimal = fc.stringMatching(/^-?[0-9]{1,12}(\.[0-9]{1,12})?([eE][+-]?[0-9]{1,4})?$/);
      fc.assert(
        fc.property(anyDecimal, fc.constantFrom('x', 'y'), (lit, axis) => {
          const v = Number(lit);
          const underflows = v === 0 && /[1-9]/.test(lit.replace(/[eE].*$/, ''));
          const r = parseLink(axis === 'x' ? `#dp1=${lit},0` : `#dp1=0,${lit}`);
          if (!underflows && Math.abs(v) <= 1e6) {
            expect(r.ok, lit).toBe(true);
            if (r.ok) expect(sceneSegment(r.value.scene).dp1[axis === 'x' ? 0 : 1]).toBe(meaning(lit));
          } else {
            expect(r.ok, lit).toBe(false);
            if (!r.ok)
              expect(r.errors.join(' ')).toMatch(underflows ? /^dp1 [xy]: .* too close to 0/ : /outside ±1 000 000/);
          }
        }),
        RUNS,
      );
    });

    it('links generated from the grammar, in any order, among unknown junk keys, read to the right state', () => {
      const fields = fc.record(
        {
          p0: fc.tuple(coordLiteral, coordLiteral),
          p1: fc.tuple(coordLiteral, coordLiteral),
          dp0: fc.tuple(coordLiteral, coordLiteral),
          dp1: fc.tuple(coordLiteral, coordLiteral),
          t: tLiteral,
          mode: fc.constantFrom('hermite', 'linear'),
          // step = id | digits (an old number, read through the frozen table)
          step: fc.oneof(fc.stringMatching(/^0{0,2}[0-8]$/), fc.constantFrom(...STEPS.map((s) => s.id))),
          projector: fc.constantFrom('0', '1'),
          ex: fc.constantFrom(...EXERCISES.map((e) => e.id)),
          v: fc.constant('1'),
        },
        { requiredKeys: [] },
      );
      const junk = fc.array(fc.tuple(unknownKey, junkValue), { maxLength: 4 });
      const link = fc.tuple(fields, junk).chain(([f, j]) => {
        const pairs = [
          ...Object.entries(f).map(([k, v]) => `${k}=${Array.isArray(v) ? v.join(',') : v}`),
          ...j.map(([k, v]) => `${k}=${v}`), // an empty key ("=v") is unknown too
          '', // an empty pair ("&&") is nothing
        ];
        return fc.tuple(
          fc.constant(f),
          fc.shuffledSubarray(pairs, { minLength: pairs.length }).map((p) => p.join('&')),
        );
      });
      fc.assert(
        fc.property(link, ([f, hash]) => {
          const r = parseLink(`#${hash}`);
          expect(r.ok, hash).toBe(true);
          if (!r.ok) return;
          const d = defaultScene();
          const step =
            f.step === undefined
              ? 0
              : /^[0-9]+$/.test(f.step)
                ? stepNumber(NUMBERED_STEPS.hermite[Number(f.step)] ?? '')
                : stepNumber(f.step);
          const pt = (
            p: [string, string] | undefined,
            fallback: readonly [number, number],
          ): readonly [number, number] => (p ? [meaning(p[0]), meaning(p[1])] : fallback);
          expect(r.value).toEqual({
            scene: lectureScene(
              {
                p0: pt(f.p0, sceneSegment(d).p0),
                p1: pt(f.p1, sceneSegment(d).p1),
                dp0: pt(f.dp0, sceneSegment(d).dp0),
                dp1: pt(f.dp1, sceneSegment(d).dp1),
              },
              // no t: a step with its own t opens at it (basis-functions), any other at the default
              f.t === undefined ? (STEPS[step ?? 0]?.t ?? sceneT(d)) : meaning(f.t),
              f.mode ?? d.mode,
            ),
            step,
            projector: f.projector === '1',
            exercise: f.ex ?? null,
          });
        }),
        RUNS,
      );
    });

    it('near misses of a valid number are refused with a sentence naming the key', () => {
      const mutate = fc.constantFrom(
        (l: string) => `+${l}`,
        (l: string) => `${l}.`,
        (l: string) => `.${l}`,
        (l: string) => ` ${l}`,
        (l: string) => `${l} `,
        (l: string) => `${l}%20`,
        (l: string) => `${l}_0`,
        (l: string) => `0x${l.replace(/\D/g, '') || '1'}`,
        (l: string) => `0b${l.replace(/\D/g, '') || '1'}`,
        (l: string) => `${l}e`,
        (l: string) => `${l.replace(/^-/, '')}e999`.replace(/^0+(?=\d)|^0(?=e)/, '1'),
        (l: string) => `1e-${400 + l.length}`,
        (l: string) => `${l}${l}`.replace(/^(-?\d+(\.\d+)?)/, '$1.'),
        (_: string) => '',
        (_: string) => 'Infinity',
        (_: string) => 'NaN',
        (_: string) => '\uFF11', // a full-width 1
      );
      const where = fc.constantFrom('t', 'p0 x', 'dp1 y', 'step');
      fc.assert(
        fc.property(coordLiteral, mutate, where, (lit, m, at) => {
          const bad = m(lit);
          const hash =
            at === 't'
              ? `#t=${bad}`
              : at === 'p0 x'
                ? `#p0=${bad},0`
                : at === 'dp1 y'
                  ? `#dp1=0,${bad}`
                  : `#step=${bad}`;
          const r = parseLink(hash);
          expect(r.ok, hash).toBe(false);
          if (!r.ok) {
            expect(r.errors.length).toBe(1);
            expect(r.errors[0]?.startsWith(at === 'p0 x' || at === 'dp1 y' ? `${at}:` : at), hash).toBe(true);
          }
        }),
        RUNS,
      );
    });

    it('step, projector, mode and ex take only their words', () => {
      for (const bad of ['9', '-0', '+1', '1e0', '8.0', ' 1', '0x3', '1,', 'eight'])
        expect(errorsOf(`#step=${bad}`)).toMatch(/^step: /);
      for (const bad of ['yes', 'true', '01', '', ' 1', 'on'])
        expect(errorsOf(`#projector=${bad}`)).toMatch(/^projector must be 0 or 1/);
      for (const bad of ['Linear', 'bezier', '', 'hermite '])
        expect(errorsOf(`#mode=${bad}`)).toMatch(/^mode must be one of/);
      expect(errorsOf('#projector')).toMatch(/^projector must be 0 or 1/); // a known key needs its value
    });

    it('junk under unknown keys never changes what a link reads', () => {
      const l = { scene: defaultScene(), step: 4, projector: true, exercise: null };
      const base = linkFor(l);
      fc.assert(
        fc.property(fc.array(fc.tuple(unknownKey, junkValue), { maxLength: 5 }), (junk) => {
          const extra = junk.map(([k, v]) => `${k}=${v}`).join('&');
          expect(parseLink(`#${base}&${extra}`)).toEqual({ ok: true, value: l });
        }),
        RUNS,
      );
    });
  });
});

describe('embed keys', () => {
  const errorsOf = (hash: string): string => {
    const r = parseLink(hash);
    return r.ok ? '' : r.errors.join(' ');
  };
  const ALLOWED = 'step, basis, coords, geometry, bases, custom, matrix, coef, forms, shader, derivatives';

  describe('embed and panels in the link', () => {
    it('reads embed=1 with its panels in the link’s order', () => {
      expect(parseLink('#embed=1&panels=matrix,basis')).toMatchObject({
        ok: true,
        value: { embed: true, panels: ['matrix', 'basis'] },
      });
      expect(parseLink('#embed=1')).toMatchObject({ ok: true, value: { embed: true, panels: [] } });
    });

    it('panels without embed=1 is checked but not kept; embed=0 is a normal link', () => {
      for (const hash of ['#panels=matrix', '#embed=0&panels=coef', '#embed=0']) {
        const r = parseLink(hash);
        expect(r.ok, hash).toBe(true);
        if (r.ok) {
          expect(r.value.embed, hash).toBeUndefined();
          expect(r.value.panels, hash).toBeUndefined();
        }
      }
      expect(errorsOf('#panels=menu')).toBe(`panels must be a comma-separated list of ${ALLOWED}, not “menu”.`);
    });

    it('refuses hostile values with the key and the allowed values', () => {
      const cases: [string, string][] = [
        ['embed=yes', 'embed must be 0 or 1, not “yes”.'],
        ['embed=', 'embed must be 0 or 1, not “”.'],
        ['embed=1&panels=', `panels must be a comma-separated list of ${ALLOWED}, not “”.`],
        ['embed=1&panels=Matrix', `panels must be a comma-separated list of ${ALLOWED}, not “Matrix”.`],
        ['embed=1&panels=matrix,', `panels must be a comma-separated list of ${ALLOWED}, not “matrix,”.`],
        [
          'embed=1&panels=matrix%2C%20basis',
          `panels must be a comma-separated list of ${ALLOWED}, not “matrix, basis”.`,
        ],
        ['embed=1&panels=__proto__', `panels must be a comma-separated list of ${ALLOWED}, not “__proto__”.`],
        ['embed=1&panels=basis,basis', 'panels names basis more than once; name each panel once.'],
        ['embed=1&embed=1', 'embed is given more than once; give each key once.'],
      ];
      for (const [link, message] of cases) expect(errorsOf(`#${link}`), link).toBe(message);
      expect(errorsOf('#embed=1&panels=%E0%A4%A')).toMatch(/^panels: “%E0%A4%A” has a broken %-escape/);
    });

    it('writes embed and panels only for an embed', () => {
      const plain = { scene: defaultScene(), step: 0, projector: false, exercise: null };
      expect(linkFor(plain)).not.toMatch(/embed|panels/);
      expect(linkFor({ ...plain, embed: false, panels: ['matrix'] })).not.toMatch(/embed|panels/);
      expect(linkFor({ ...plain, embed: true, panels: [] })).toMatch(/&embed=1$/);
      expect(linkFor({ ...plain, embed: true, panels: ['coef', 'step'] })).toMatch(/&embed=1&panels=coef,step$/);
    });

    it('every embed link round-trips exactly (fuzzed panel lists, steps, exercises)', () => {
      const panels = fc.uniqueArray(fc.constantFrom(...PANEL_IDS), { maxLength: PANEL_IDS.length });
      fc.assert(
        fc.property(panels, fc.integer({ min: 0, max: 8 }), fc.boolean(), (list, step, projector) => {
          const state = { scene: defaultScene(), step, projector, exercise: null, embed: true, panels: list };
          const link = linkFor(state);
          const back = parseLink(link);
          expect(back.ok, link).toBe(true);
          if (back.ok) {
            expect(back.value).toEqual(state);
            expect(linkFor(back.value)).toBe(link);
          }
          expect(wantsEmbed(`#${link}`)).toBe(true);
        }),
        { numRuns: 500 },
      );
    });

    it('any list with an unknown id is refused, whatever else it names', () => {
      const word = fc.stringMatching(/^[a-zA-Z_]{0,10}$/).filter((w) => !PANEL_IDS.some((p) => p === w));
      const list = fc
        .tuple(fc.uniqueArray(fc.constantFrom(...PANEL_IDS), { maxLength: 3 }), word, fc.nat(3))
        .map(([ids, w, at]) => {
          const out: string[] = [...ids];
          out.splice(Math.min(at, out.length), 0, w);
          return out.join(',');
        });
      fc.assert(
        fc.property(list, (l) => {
          expect(errorsOf(`#embed=1&panels=${encodeURIComponent(l)}`), l).toMatch(
            /^panels must be a comma-separated list/,
          );
        }),
        { numRuns: 500 },
      );
    });

    it('wantsEmbed sees an exact embed=1 pair, even in a link that is refused', () => {
      expect(wantsEmbed('#t=9&embed=1')).toBe(true);
      expect(wantsEmbed('embed=1')).toBe(true);
      for (const h of ['#embed=0', '#embed=11', '#xembed=1', '#embed', '', '#p0=embed=1'])
        expect(wantsEmbed(h), h).toBe(false);
    });
  });
});

describe('renderer key', () => {
  describe('renderer link key', () => {
    it('renderer=2d is read, written back, and gl (or absent) is the default', () => {
      const two = parseLink('#step=2&renderer=2d');
      expect(two.ok && two.value.renderer).toBe('2d');
      if (!two.ok) return;
      expect(linkFor(two.value)).toContain('&renderer=2d');
      expect(parseLink(linkFor(two.value))).toEqual(two);
      for (const hash of ['#step=2', '#step=2&renderer=gl']) {
        const gl = parseLink(hash);
        expect(gl.ok && gl.value.renderer).toBeUndefined();
        if (gl.ok) expect(linkFor(gl.value)).not.toContain('renderer');
      }
    });

    it('another value is refused with a message', () => {
      const bad = parseLink('#renderer=webgpu');
      expect(bad.ok).toBe(false);
      if (!bad.ok) expect(bad.errors.join(' ')).toContain('renderer must be one of gl, 2d');
    });
  });
});

describe('hostile links', () => {
  const arbScene = arbStoredScene;
  const arbLink: fc.Arbitrary<LinkState> = fc.record({
    scene: arbScene,
    step: fc.integer({ min: 0, max: LECTURE_LENGTH }),
    projector: fc.boolean(),
    exercise: fc.constantFrom(null, ...EXERCISES.map((e) => e.id)),
  });
  const RUNS = { numRuns: 10_000 };

  describe('links', () => {
    it('valid states round-trip through the hash (10 000 cases)', () => {
      fc.assert(
        fc.property(arbLink, (l) => {
          const back = parseLink(`#${linkFor(l)}`);
          expect(back.ok).toBe(true);
          if (back.ok) expect(back.value).toEqual(l);
        }),
        RUNS,
      );
    });

    it('arbitrary strings never throw and never yield a non-finite or out-of-range value (10 000 cases)', () => {
      const keyish = fc.constantFrom('p0', 'p1', 'dp0', 'dp1', 't', 'mode', 'step', 'ex', 'projector', 'zz');
      const valueish = fc.oneof(
        fc.string({ maxLength: 30 }),
        fc.constantFrom(
          'NaN',
          'Infinity',
          '-Infinity',
          '1e999',
          '1,2,3',
          ',',
          '%E0%A4%A',
          '<script>alert(1)</script>',
          '1e6,1e6',
          '1000001,0',
        ),
      );
      const hostile = fc.oneof(
        fc.string({ maxLength: 200 }),
        fc.array(fc.tuple(keyish, valueish), { maxLength: 8 }).map((kv) => kv.map(([k, v]) => `${k}=${v}`).join('&')),
      );
      fc.assert(
        fc.property(hostile, (h) => {
          const r = parseLink(h);
          if (!r.ok) {
            expect(r.errors.length).toBeGreaterThan(0);
            return;
          }
          const g = sceneSegment(r.value.scene);
          for (const v of [...g.p0, ...g.p1, ...g.dp0, ...g.dp1, sceneT(r.value.scene)]) {
            expect(Number.isFinite(v) && Math.abs(v) <= 1e6).toBe(true);
          }
          expect(sceneT(r.value.scene) >= 0 && sceneT(r.value.scene) <= 1).toBe(true);
        }),
        RUNS,
      );
    });

    it('says what is wrong, keeps defaults for missing keys, ignores unknown ones', () => {
      expect(parseLink('#step=3').ok && parseLink('#step=3')).toMatchObject({
        value: { step: 3, scene: defaultScene() },
      });
      const bad = parseLink('#p0=1,NaN&t=2&mode=bezier&step=99');
      expect(bad.ok).toBe(false);
      if (!bad.ok) {
        expect(bad.errors).toEqual([
          'p0 y: “NaN” is not a decimal number like 1.5, 0.25 or 2e3, with “-” in front for negatives.',
          't: 2 is outside 0 … 1.',
          'mode must be one of hermite, linear, not “bezier”.',
          'step: 99 is outside 0 … 8.',
        ]);
      }
      expect(parseLink('#p0=1e7,0').ok).toBe(false);
      expect(parseLink(`#${'a'.repeat(MAX_LINK_LENGTH + 1)}`).ok).toBe(false);
      expect(parseLink('#whatever=1&p1=0.5,0.25').ok).toBe(true);
    });
  });
});

describe('view= (the side column’s workspace)', () => {
  const base: LinkState = { scene: defaultScene(), step: 0, projector: false, exercise: null };
  it('round-trips every workspace, and writes none for the scene’s own', () => {
    for (const view of ['hermite', 'spline', 'bases', 'forms', 'shader', 'derivatives'] as const) {
      const text = linkFor({ ...base, view });
      expect(text.includes('view='), view).toBe(view !== 'hermite');
      const back = parseLink(text);
      expect(back.ok && (back.value.view ?? 'hermite')).toBe(view);
    }
    expect(linkFor(base)).not.toContain('view=');
  });
  it('refuses an unknown workspace with a sentence naming the key', () => {
    const r = parseLink('p1=1,0&view=hodograph');
    expect(r.ok).toBe(false);
    if (!r.ok)
      expect(r.errors).toEqual([
        'view must be one of hermite, spline, bases, forms, shader, derivatives, not “hodograph”.',
      ]);
  });
});

describe('linkSurelyTooLong (the autosave skips writing an address link that cannot fit)', () => {
  // Digits 0 … 9 write the shortest points ("3,0"): the splines where the bound is tightest.
  const digit = fc.integer({ min: 0, max: 9 });
  const point = fc.tuple(digit, digit);
  const arbLong = fc
    .tuple(
      fc.integer({ min: 150, max: 560 }),
      fc.oneof(
        fc.constant<TangentRule>({ kind: 'manual' }),
        fc.constant<TangentRule>({ kind: 'catmull-rom', alpha: 0 }),
        fc.constant<TangentRule>({ kind: 'natural' }),
      ),
      fc.boolean(),
      point,
    )
    .chain(([n, rule, closed, first]) =>
      fc.array(fc.tuple(point, point), { minLength: n, maxLength: n }).map((rest) => ({
        closed,
        rule,
        knots: rest.map(([p, t], i): Knot => ({ p: i === 0 ? first : p, in: t, out: t, join: 'C1' })),
      })),
    );
  const state = (spline: Spline): LinkState => ({
    scene: { ...defaultScene(), spline, u: 0 },
    step: 0,
    projector: false,
    exercise: null,
  });

  it('only says so of links that are longer than MAX_LINK_LENGTH (shortest points, every knot count near the bound)', () => {
    let said = 0;
    fc.assert(
      fc.property(arbLong, (spline) => {
        const s = state(spline);
        if (!linkSurelyTooLong(s)) return;
        said++;
        expect(linkFor(s).length).toBeGreaterThan(MAX_LINK_LENGTH);
      }),
      { numRuns: 300 },
    );
    expect(said).toBeGreaterThan(0);
  });

  it('says so of a 1 000-knot manual spline and of 501 knots under a computed rule, not of the lecture', () => {
    const knots = (n: number): Knot[] =>
      Array.from({ length: n }, (_, i): Knot => ({ p: [i % 10, 0], in: [1, 0], out: [1, 0], join: 'C1' }));
    expect(linkSurelyTooLong(state({ closed: false, rule: { kind: 'manual' }, knots: knots(1000) }))).toBe(true);
    expect(linkSurelyTooLong(state({ closed: false, rule: { kind: 'natural' }, knots: knots(501) }))).toBe(true);
    expect(linkSurelyTooLong(state(defaultScene().spline))).toBe(false);
  });
});

// `casteljau=1` (docs/links.md): opens with de Casteljau's construction on and the Bases workspace
// shown, round-trips through the link and the autosave, and an unknown value is refused like any
// other key's.
const base: LinkState = { scene: defaultScene(), step: 0, projector: false, exercise: null };

describe('casteljau= (de Casteljau’s construction)', () => {
  it('casteljau=1 opens with it on, in the Bases workspace', () => {
    const r = parseLink('p1=1,0&casteljau=1');
    expect(r.ok && r.value.casteljau).toBe(true);
    expect(r.ok && r.value.view).toBe('bases');
    const store = createStore(initialState(defaultScene()));
    if (r.ok) applyLink(store, r.value);
    expect(store.state.casteljau).toBe(true);
    expect(store.state.workspace).toBe('bases');
  });

  it('round-trips, writing no view= for the workspace it opens anyway', () => {
    const on = linkFor({ ...base, casteljau: true, view: 'bases' });
    expect(on).toContain('casteljau=1');
    expect(on).not.toContain('view=');
    const back = parseLink(on);
    expect(back.ok && back.value.casteljau).toBe(true);
    expect(back.ok && back.value.view).toBe('bases');
    // another workspace is written, and read back over the construction's own
    const elsewhere = linkFor({ ...base, casteljau: true, view: 'hermite' });
    expect(elsewhere).toContain('view=hermite');
    const there = parseLink(elsewhere);
    expect(there.ok && there.value.view).toBe('hermite');
    // off writes nothing and reads back off
    const off = linkFor({ ...base, view: 'bases' });
    expect(off).not.toContain('casteljau');
    const r = parseLink(off);
    expect(r.ok && (r.value.casteljau ?? false)).toBe(false);
    expect(parseLink('casteljau=0').ok).toBe(true);
  });

  it('refuses an unknown value with a sentence naming the key', () => {
    for (const v of ['2', 'on', '', 'true']) {
      const r = parseLink(`p1=1,0&casteljau=${v}`);
      expect(r.ok, v).toBe(false);
      if (!r.ok) expect(r.errors).toEqual([`casteljau must be 0 or 1, not “${v}”.`]);
    }
  });

  it('survives the autosave', () => {
    const r = readSave(saveText({ ...base, casteljau: true, view: 'bases' }));
    expect(r.kind === 'ok' && r.value.casteljau).toBe(true);
    const off = readSave(saveText({ ...base, view: 'bases' }));
    expect(off.kind === 'ok' && (off.value.casteljau ?? false)).toBe(false);
  });

  it('a link without the key turns the construction off; a load without it keeps it', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'casteljau', on: true });
    const r = parseLink('p1=1,0');
    if (r.ok) applyLink(store, r.value);
    expect(store.state.casteljau).toBe(false);
    store.dispatch({ type: 'casteljau', on: true });
    store.dispatch({ type: 'load', scene: defaultScene(), step: 0, projector: false, exercise: null });
    expect(store.state.casteljau).toBe(true);
  });
});
