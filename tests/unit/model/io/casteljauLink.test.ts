/**
 * `casteljau=1` (docs/links.md): opens with de Casteljau's construction on and the Bases workspace
 * shown, round-trips through the link and the autosave, and an unknown value is refused like any
 * other key's.
 */
import { describe, expect, it } from 'vitest';
import { type LinkState, linkFor, parseLink } from '../../../../src/model/io/link';
import { readSave, saveText } from '../../../../src/model/io/savedWork';
import { defaultScene } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { applyLink } from '../../../../src/ui/session/session';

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
