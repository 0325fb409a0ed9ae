/**
 * The handle layer rewrites only the slots of knots whose point or tangents changed (a drag of a
 * 1 000-knot spline touches a few of its 3 000 handles): after any chain of edits every handle's
 * place, value and visibility equal those of a layer built fresh on the final state.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { userEvent } from 'vitest/browser';
import { fitView } from '../../src/math/space';
import { handleId, hasHandle, KNOT_ROLES } from '../../src/model/canvas/handles';
import type { AppState } from '../../src/model/state/intents';
import { defaultScene, type Scene, WORLD_FRAME } from '../../src/model/state/scene';
import { createStore, initialState, reduce } from '../../src/model/state/store';
import { createHandleControls, WINDOW } from '../../src/ui/canvas/handleControls';
import { seededRandom } from './glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const view = fitView(WORLD_FRAME, 900, 600, 1);

function spline(n: number, rule: Scene['spline']['rule']): AppState {
  const knots = Array.from({ length: n }, (_, i) => ({
    p: [-2 + (4 * i) / (n - 1), 0.5 * Math.sin(i * 0.9)] as const,
    in: [0.2, 0.1] as const,
    out: [0.2, -0.1] as const,
    join: 'C0' as const,
  }));
  return initialState({ ...defaultScene(), spline: { closed: false, rule, knots }, u: n / 2 + 0.5 });
}

/** Every handle's transform, value and hidden flag, by its id. */
function snapshot(layer: HTMLElement): string[] {
  return [...layer.querySelectorAll<HTMLElement>('[data-handle]')].map(
    (el) =>
      `${el.dataset.handle} ${el.style.transform} ${el.getAttribute('aria-valuenow')} ${el.getAttribute('aria-valuetext')} ${el.hidden} ${el.getAttribute('data-entry')}`,
  );
}

function layerFor(state: AppState) {
  const layer = document.createElement('div');
  document.body.appendChild(layer);
  const handles = createHandleControls(layer, createStore(state));
  handles.update(state, view);
  return { layer, handles };
}

describe('handle layer: a frame rewrites only the changed knots’ handles', () => {
  for (const rule of [{ kind: 'catmull-rom', alpha: 0.5 }, { kind: 'manual' }] as const) {
    it(`${rule.kind}: after a chain of point and tangent edits, every handle equals a fresh layer's`, () => {
      let state = spline(200, rule);
      const { layer, handles } = layerFor(state);
      const rand = seededRandom(7);
      for (let step = 0; step < 30; step++) {
        const knot = Math.floor(rand() * 200);
        const role = rule.kind === 'manual' ? ((['p', 'in', 'out'] as const)[step % 3] ?? 'p') : 'p';
        const value: [number, number] = [rand() * 4 - 2, rand() * 2 - 1];
        state = reduce(state, { type: 'spline', edit: { type: 'setKnot', knot, role, value } });
        handles.update(state, view);
        const fresh = layerFor(state);
        expect(snapshot(layer)).toEqual(snapshot(fresh.layer));
        fresh.layer.remove();
      }
    });
  }
});

describe('handle layer: a long spline builds a window of handles, and Tab still walks them all', () => {
  it('300 knots: few elements; Tab and Shift+Tab visit every handle in knot order with the same names', async () => {
    const n = 300;
    const state = spline(n, { kind: 'manual' });
    const { layer } = layerFor(state);
    const built = layer.querySelectorAll('[data-handle]').length;
    expect(built).toBeLessThan(3 * (2 * WINDOW + 6));
    const order: string[] = [];
    for (let k = 0; k < n; k++)
      for (const role of KNOT_ROLES) if (hasHandle(state.scene, k, role)) order.push(handleId(k, role));
    const first = layer.querySelector<HTMLElement>('[data-handle]');
    first?.focus();
    const seen = [document.activeElement?.getAttribute('data-handle')];
    const names = [document.activeElement?.getAttribute('aria-label')];
    const steps = 3 * 2 * WINDOW + 10; // past the first window
    for (let i = 0; i < steps; i++) {
      await userEvent.keyboard('{Tab}');
      seen.push(document.activeElement?.getAttribute('data-handle'));
      names.push(document.activeElement?.getAttribute('aria-label'));
    }
    expect(seen).toEqual(order.slice(0, steps + 1));
    expect(names.slice(0, 4)).toEqual(['knot 0', 'knot 0 out-tangent', 'knot 1', 'knot 1 in-tangent']);
    for (let i = 0; i < steps; i++) await userEvent.keyboard('{Shift>}{Tab}{/Shift}');
    expect(document.activeElement?.getAttribute('data-handle')).toBe(order[0]);
    expect(layer.querySelectorAll('[data-handle]').length).toBeLessThan(3 * (2 * WINDOW + 6));
  });
});
