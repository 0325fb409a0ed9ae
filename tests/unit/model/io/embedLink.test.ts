/**
 * The embed keys of the link grammar: `embed = "0" | "1"`, `panels = panel *( "," panel )` with
 * each panel id once; `panels` is read (and so checked) always but kept only with embed=1; the
 * writer writes them only for an embed, and every embed link round-trips exactly.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { linkFor, parseLink, wantsEmbed } from '../../../../src/model/io/link';
import { PANEL_IDS } from '../../../../src/model/lessons/lecture';
import { defaultScene } from '../../../../src/model/state/scene';

const errorsOf = (hash: string): string => {
  const r = parseLink(hash);
  return r.ok ? '' : r.errors.join(' ');
};
const ALLOWED = 'step, basis, coords, geometry, bases, custom, matrix, coef, forms, shader';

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
      ['embed=1&panels=matrix%2C%20basis', `panels must be a comma-separated list of ${ALLOWED}, not “matrix, basis”.`],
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
