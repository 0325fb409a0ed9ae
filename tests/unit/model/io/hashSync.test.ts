/** Whose hash is it: the app's own (known), or a link to open or refuse — whatever the timing. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readHash } from '../../../../src/model/io/hashSync';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { defaultScene, sceneSegment } from '../../../../src/model/state/scene';

const own = `#${linkFor({ scene: defaultScene(), step: 0, projector: false, exercise: null })}`;
const B = '#p0=0,0&p1=1,0&dp0=0,1&dp1=0,1&t=0.5&mode=hermite';

describe('readHash', () => {
  it('the hash the app last wrote is known, even when the scene moved on since (no stale re-apply)', () => {
    expect(readHash(own, own)).toEqual({ kind: 'known' });
  });

  it('a different hash is a link to open, even when it arrived while an autosave was pending', () => {
    const r = readHash(own, B);
    expect(r.kind).toBe('open');
    if (r.kind === 'open') expect(sceneSegment(r.link.scene).p1).toEqual([1, 0]);
  });

  it('a bad foreign hash is refused with reasons; once handled it is known', () => {
    const r = readHash(own, '#p0=oops');
    expect(r.kind).toBe('refuse');
    if (r.kind === 'refuse') expect(r.errors.join(' ')).toContain('p0');
    expect(readHash('#p0=oops', '#p0=oops')).toEqual({ kind: 'known' });
  });

  it('an empty hash opens nothing', () => {
    expect(readHash(own, '')).toEqual({ kind: 'empty' });
    expect(readHash(own, '#')).toEqual({ kind: 'empty' });
  });

  it('every foreign non-empty hash is opened or refused exactly as parseLink says (never dropped)', () => {
    fc.assert(
      fc.property(fc.string({ minLength: 1 }), (s) => {
        const hash = `#${s}`;
        fc.pre(hash !== own && s.trim().length > 0);
        const r = readHash(own, hash);
        expect(r.kind).toBe(parseLink(hash).ok ? 'open' : 'refuse');
      }),
      { numRuns: 2000 },
    );
  });
});
