/** Hostile scene files: the reader validates, never throws, and valid scenes round-trip. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fileTooLarge, MAX_FILE_BYTES, sceneFromJson, sceneToJson } from '../../../../src/model/io/sceneFile';
import { defaultScene } from '../../../../src/model/state/scene';
import { arbStoredScene } from '../../helpers';

const arbScene = arbStoredScene;
const RUNS = { numRuns: 10_000 };

/** A version-1 file as the app wrote them before splines: the lecture's one segment. */
const V1_GOOD = {
  format: 'hermite-lab-scene',
  version: 1,
  p0: [-1.5, -0.2],
  p1: [1.5, 0.2],
  dp0: [1.5, 3],
  dp1: [1.5, 3],
  t: 0.3,
  mode: 'hermite',
};

describe('scene files', () => {
  it('valid scenes round-trip through JSON (10 000 cases)', () => {
    fc.assert(
      fc.property(arbScene, (s) => {
        const back = sceneFromJson(sceneToJson(s));
        expect(back).toEqual({ ok: true, value: s });
      }),
      RUNS,
    );
  });

  it('arbitrary text and JSON values never throw (10 000 cases)', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string({ maxLength: 300 }),
          fc.jsonValue().map((v) => JSON.stringify(v)),
        ),
        (text) => {
          const r = sceneFromJson(text);
          expect(typeof r.ok).toBe('boolean');
        },
      ),
      RUNS,
    );
  });

  it('rejects missing keys, NaN-ish numbers, huge values, wrong shapes and huge files (version 1)', () => {
    const good = V1_GOOD;
    const cases = [
      { ...good, p0: undefined },
      { ...good, p1: ['1', 2] },
      { ...good, dp0: [1e7, 0] },
      { ...good, dp1: [1, 2, 3] },
      { ...good, t: -0.5 },
      { ...good, mode: 'spline' },
      { ...good, format: 'something-else' },
    ];
    for (const c of cases) expect(sceneFromJson(JSON.stringify(c)).ok, JSON.stringify(c)).toBe(false);
    expect(sceneFromJson('{"format":"hermite-lab-scene","p0":[1e999,0]}').ok).toBe(false);
    expect(sceneFromJson('not json').ok).toBe(false);
    expect(sceneFromJson(' '.repeat(200_000)).ok).toBe(false);
    expect(sceneFromJson(JSON.stringify({ ...good, extra: 'ignored' })).ok).toBe(true);
  });
});

describe('scene file versions and limits', () => {
  const good = V1_GOOD;
  const errorsOf = (o: unknown) => {
    const r = sceneFromJson(JSON.stringify(o));
    return r.ok ? '' : r.errors.join(' ');
  };

  it('reads exactly versions 1 and 2, and says why any other version is refused', () => {
    expect(errorsOf(good)).toBe('');
    expect(errorsOf(JSON.parse(sceneToJson(defaultScene())))).toBe('');
    expect(errorsOf({ ...good, version: 99 })).toBe(
      'The file was made by a newer Hermite Lab (version 99); this one reads version 2.',
    );
    expect(errorsOf({ ...good, version: '1' })).toBe(
      'The file\u2019s "version" is the text “1”, not a number; Hermite Lab scene files say "version": 2.',
    );
    expect(errorsOf({ ...good, version: null })).toMatch(/"version" is null, not a number/);
    expect(errorsOf({ ...good, version: undefined })).toMatch(/^The file has no "version"; .* "version": 2\.$/);
    expect(errorsOf({ ...good, version: 0.5 })).toMatch(/"version" 0.5 is not a Hermite Lab version/);
    expect(errorsOf({ ...good, version: 0 })).toMatch(/"version" 0 is not a Hermite Lab version/);
  });

  it('a joins entry is one join: "C1;C1" is not two for a 2-knot spline', () => {
    const v2 = JSON.parse(sceneToJson(defaultScene()));
    const manual = {
      ...v2,
      spline: {
        knots: [
          [0, 0],
          [1, 1],
        ],
        rule: 'manual',
        in: [
          [1, 0],
          [1, 0],
        ],
        out: [
          [1, 0],
          [1, 0],
        ],
      },
    };
    expect(errorsOf({ ...manual, spline: { ...manual.spline, joins: ['C1', 'C0'] } })).toBe('');
    expect(errorsOf({ ...manual, spline: { ...manual.spline, joins: ['C1;C1'] } })).toBe(
      'spline joins must be a list of "C0", "G1" or "C1".',
    );
  });

  it('numbers out of range name the entry and the limit', () => {
    expect(errorsOf({ ...good, dp0: [2e6, 0] })).toBe('dp0 x: 2000000 is outside ±1 000 000.');
    expect(errorsOf({ ...good, p1: [0, -3e6] })).toBe('p1 y: \u22123000000 is outside ±1 000 000.');
    expect(errorsOf({ ...good, t: 1.5 })).toBe('t: 1.5 is outside 0 … 1.');
  });

  it('reads back the longest file the app writes: 1 000 manual knots at full precision', () => {
    const d = defaultScene();
    const knots = Array.from({ length: 1000 }, (_, i) => ({
      p: [i * 0.123456789012345 - 60, Math.sin(i + 0.5) * -3.333333333333333] as const,
      in: [Math.cos(i) / -3, 0.7777777777777777] as const,
      out: [Math.cos(i) / 7, -0.1111111111111111] as const,
      join: 'G1' as const,
    }));
    const scene = { ...d, spline: { ...d.spline, knots } };
    const text = sceneToJson(scene);
    expect(text.length).toBeGreaterThan(100_000);
    const r = sceneFromJson(text);
    expect(r.ok && r.value.spline.knots).toEqual(knots);
  });

  it('a file over the limit is told its exact size in bytes and the limit', () => {
    const text = `${sceneToJson(defaultScene()).trimEnd()}${' '.repeat(MAX_FILE_BYTES + 1 - sceneToJson(defaultScene()).trimEnd().length)}`;
    expect(text.length).toBe(1_000_001);
    expect(sceneFromJson(text)).toEqual({
      ok: false,
      errors: ['The file is 1 000 001 bytes; scene files can be at most 1 000 000 bytes.'],
    });
    expect(fileTooLarge(1_000_001)).toBe('The file is 1 000 001 bytes; scene files can be at most 1 000 000 bytes.');
    // the limit counts UTF-8 bytes (as File.size does), not UTF-16 characters
    const wide = JSON.stringify({ ...good, note: 'é'.repeat(500_001) }); // 2 bytes each in UTF-8
    expect(wide.length).toBeLessThan(MAX_FILE_BYTES);
    expect(sceneFromJson(wide).ok).toBe(false);
  });
});
