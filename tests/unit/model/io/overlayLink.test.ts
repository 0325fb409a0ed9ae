/**
 * `comb=1`, `combScale=`, `osc=1`, `bbox=1` (docs/links.md): the curvature overlays open on, in
 * the Derivatives workspace, round-trip through the link and the autosave, and an unknown or
 * out-of-range value is refused like any other key's.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { COMB_SCALE, type DerivOverlays, NO_OVERLAYS, withOverlays } from '../../../../src/model/derivatives/overlays';
import { type LinkState, linkFor, parseLink } from '../../../../src/model/io/link';
import { readSave, saveText } from '../../../../src/model/io/savedWork';
import { defaultScene } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { applyLink } from '../../../../src/ui/session/session';

const base: LinkState = { scene: defaultScene(), step: 0, projector: false, exercise: null };
const on = (change: Partial<DerivOverlays>): DerivOverlays => withOverlays(NO_OVERLAYS, change);

describe('the curvature overlays in links', () => {
  it('comb=1&combScale=1.25&osc=1&bbox=1 opens all three on, in the Derivatives workspace', () => {
    const r = parseLink('p1=1,0&comb=1&combScale=1.25&osc=1&bbox=1');
    if (!r.ok) throw new Error(r.errors.join(' '));
    expect(r.value.overlays).toEqual({ comb: true, combScale: 1.25, osc: true, bbox: true });
    expect(r.value.view).toBe('derivatives');
    const store = createStore(initialState(defaultScene()));
    applyLink(store, r.value);
    expect(store.state.overlays).toEqual({ comb: true, combScale: 1.25, osc: true, bbox: true });
    expect(store.state.workspace).toBe('derivatives');
  });

  it('fast-check: every combination and scale round-trips, writing no view= for the workspace it opens', () => {
    const scale = fc.integer({ min: 1, max: 80 }).map((k) => k * COMB_SCALE.step);
    fc.assert(
      fc.property(fc.boolean(), fc.boolean(), fc.boolean(), scale, (comb, osc, bbox, s) => {
        const overlays = on({ comb, osc, bbox, combScale: s });
        const anyOn = comb || osc || bbox;
        const text = linkFor({ ...base, overlays, view: anyOn ? 'derivatives' : 'hermite' });
        expect(text.includes('view=')).toBe(false);
        const back = parseLink(text);
        if (!back.ok) throw new Error(back.errors.join(' '));
        expect(back.value.overlays ?? NO_OVERLAYS).toEqual(overlays);
        expect(back.value.view).toBe(anyOn ? 'derivatives' : undefined);
      }),
    );
  });

  it('writes nothing for the defaults, and view= when another workspace is shown', () => {
    expect(linkFor({ ...base, overlays: NO_OVERLAYS })).toBe(linkFor(base));
    const elsewhere = linkFor({ ...base, overlays: on({ osc: true }), view: 'hermite' });
    expect(elsewhere).toContain('osc=1');
    expect(elsewhere).toContain('view=hermite');
    const r = parseLink(elsewhere);
    expect(r.ok && r.value.view).toBe('hermite');
    // de Casteljau's construction keeps opening its own workspace
    const both = parseLink('casteljau=1&comb=1');
    expect(both.ok && both.value.view).toBe('bases');
    expect(parseLink('comb=0&osc=0&bbox=0').ok).toBe(true);
  });

  it('refuses an unknown or out-of-range value with a sentence naming the key', () => {
    for (const key of ['comb', 'osc', 'bbox'])
      for (const v of ['2', 'on', '', 'true']) {
        const r = parseLink(`p1=1,0&${key}=${v}`);
        expect(r.ok, `${key}=${v}`).toBe(false);
        if (!r.ok) expect(r.errors).toEqual([`${key} must be 0 or 1, not “${v}”.`]);
      }
    const cases: [string, string][] = [
      ['5', 'combScale: 5 is outside 0.05 … 4.'],
      ['0', 'combScale: 0 is outside 0.05 … 4.'],
      ['-1', 'combScale: −1 is outside 0.05 … 4.'],
    ];
    for (const [v, message] of cases) {
      const r = parseLink(`comb=1&combScale=${v}`);
      expect(r.ok, v).toBe(false);
      if (!r.ok) expect(r.errors).toEqual([message]);
    }
    for (const v of ['big', '1,5', 'NaN', 'Infinity', '']) {
      const r = parseLink(`comb=1&combScale=${encodeURIComponent(v)}`);
      expect(r.ok, v).toBe(false);
      if (!r.ok) expect(r.errors[0]).toMatch(/^combScale: .* is not a decimal number/);
    }
  });

  it('survives the autosave', () => {
    const overlays = on({ comb: true, combScale: 2, bbox: true });
    const r = readSave(saveText({ ...base, overlays, view: 'derivatives' }));
    expect(r.kind === 'ok' && r.value.overlays).toEqual(overlays);
    const off = readSave(saveText({ ...base, view: 'derivatives' }));
    expect(off.kind === 'ok' && (off.value.overlays ?? NO_OVERLAYS)).toEqual(NO_OVERLAYS);
  });

  it('a link without the keys turns them off; a load without them keeps them', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'overlays', change: { comb: true, combScale: 3 } });
    const r = parseLink('p1=1,0');
    if (r.ok) applyLink(store, r.value);
    expect(store.state.overlays).toEqual(NO_OVERLAYS);
    store.dispatch({ type: 'overlays', change: { osc: true } });
    store.dispatch({ type: 'load', scene: defaultScene(), step: 0, projector: false, exercise: null });
    expect(store.state.overlays.osc).toBe(true);
  });
});

describe('the overlays intent', () => {
  it('clamps the comb scale and changes nothing when nothing changes', () => {
    const store = createStore(initialState(defaultScene()));
    const before = store.state;
    store.dispatch({ type: 'overlays', change: { comb: false } });
    expect(store.state).toBe(before);
    store.dispatch({ type: 'overlays', change: { combScale: 100 } });
    expect(store.state.overlays.combScale).toBe(COMB_SCALE.max);
    store.dispatch({ type: 'overlays', change: { combScale: -1 } });
    expect(store.state.overlays.combScale).toBe(COMB_SCALE.min);
    const kept = store.state;
    store.dispatch({ type: 'overlays', change: { combScale: Number.NaN } });
    expect(store.state).toBe(kept);
  });
});
