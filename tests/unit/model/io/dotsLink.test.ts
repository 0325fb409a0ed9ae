/**
 * `dots=`, `dotsN=` and `play=` (docs/links.md): they round-trip through the link and the
 * autosave, are written only when not the default, reach the store, and an unknown or
 * out-of-range value is refused with a sentence naming the key, like any other key's.
 */
import { describe, expect, it } from 'vitest';
import { DOTS_DEFAULT } from '../../../../src/model/derivatives/dotsOptions';
import { type LinkState, linkFor, parseLink } from '../../../../src/model/io/link';
import { readSave, saveText } from '../../../../src/model/io/savedWork';
import { defaultScene } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { applyLink } from '../../../../src/ui/session/session';

const base: LinkState = { scene: defaultScene(), step: 0, projector: false, exercise: null };

describe('dots=, dotsN=, play= (the dots and constant-speed Play)', () => {
  it('round-trips every combination, writing only what is not the default', () => {
    for (const on of [false, true])
      for (const count of [2, DOTS_DEFAULT, 37, 64])
        for (const playBy of ['t', 'arc'] as const) {
          const link = linkFor({ ...base, dots: { on, count }, playBy });
          expect(link.includes('dots=1'), link).toBe(on);
          expect(link.includes('dotsN='), link).toBe(count !== DOTS_DEFAULT);
          expect(link.includes('play=arc'), link).toBe(playBy === 'arc');
          const back = parseLink(link);
          expect(back.ok).toBe(true);
          if (!back.ok) continue;
          expect(back.value.dots ?? { on: false, count: DOTS_DEFAULT }).toEqual({ on, count });
          expect(back.value.playBy ?? 't').toBe(playBy);
          expect(linkFor(back.value)).toBe(link);
        }
    expect(linkFor(base)).not.toMatch(/dots|play/);
  });

  it('reaches the store, and a link without the keys turns them off', () => {
    const store = createStore(initialState(defaultScene()));
    const r = parseLink('view=derivatives&dots=1&dotsN=24&play=arc');
    expect(r.ok).toBe(true);
    if (r.ok) applyLink(store, r.value);
    expect(store.state.dots).toEqual({ on: true, count: 24 });
    expect(store.state.playBy).toBe('arc');
    expect(store.state.workspace).toBe('derivatives');
    const plain = parseLink('t=0.5');
    if (plain.ok) applyLink(store, plain.value);
    expect(store.state.dots.on).toBe(false);
    expect(store.state.playBy).toBe('t');
  });

  it('refuses unknown and out-of-range values with a sentence naming the key', () => {
    const refused: [string, string][] = [
      ['dots=2', 'dots must be 0 or 1, not “2”.'],
      ['dots=on', 'dots must be 0 or 1, not “on”.'],
      ['dotsN=1', 'dotsN: 1 is outside 2 … 64.'],
      ['dotsN=65', 'dotsN: 65 is outside 2 … 64.'],
      ['dotsN=16.0', 'dotsN must be a whole number of dots, 2 … 64, not “16.0”.'],
      ['dotsN=+16', 'dotsN must be a whole number of dots, 2 … 64, not “+16”.'],
      ['dotsN=', 'dotsN must be a whole number of dots, 2 … 64, not “”.'],
      ['play=s', 'play must be one of t, arc, not “s”.'],
      ['play=ARC', 'play must be one of t, arc, not “ARC”.'],
    ];
    for (const [pair, error] of refused) {
      const r = parseLink(`p1=1,0&${pair}`);
      expect(r.ok, pair).toBe(false);
      if (!r.ok) expect(r.errors).toEqual([error]);
    }
    const twice = parseLink('dots=1&dots=1');
    expect(twice.ok).toBe(false);
    expect(parseLink('dotsN=016').ok && parseLink('dotsN=016')).toMatchObject({ value: { dots: { count: 16 } } });
    expect(parseLink('dots=0&play=t').ok).toBe(true);
  });

  it('survives the autosave', () => {
    const r = readSave(saveText({ ...base, dots: { on: true, count: 9 }, playBy: 'arc' }));
    expect(r.kind === 'ok' && r.value.dots).toEqual({ on: true, count: 9 });
    expect(r.kind === 'ok' && r.value.playBy).toBe('arc');
  });
});
