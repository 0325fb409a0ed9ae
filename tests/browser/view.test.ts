/**
 * View control with real input: the wheel zooms about the pointer, a drag on empty canvas pans,
 * two fingers pinch, Fit and auto-fit bring far handles on screen, snapping and rounding, and an
 * off-canvas handle that gets focus never scrolls the stage (as Tab to p′0 = (30, 0) once did).
 */
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { commands, page, userEvent } from 'vitest/browser';
import type { App } from '../../src/app/compose';
import { cssPt, cssToWorld, visibleWorld, worldToCss } from '../../src/math/space';
import { handlesInView } from '../../src/model/canvas/camera';
import { handlePosition } from '../../src/model/canvas/handles';
import { parseLink } from '../../src/model/io/link';
import { lectureScene, sceneSegment } from '../../src/model/state/scene';
import { katexReady } from '../../src/ui/kit/texPanel';
import { mountApp } from './appHarness';
import { frames } from './glHelpers';

let app: App;
beforeEach(async () => {
  await page.viewport(1280, 800);
  app = mountApp();
  await katexReady();
  await frames(2);
});
afterEach(() => app.dispose());

const canvasRect = () => (document.getElementById('canvas') as HTMLElement).getBoundingClientRect();
const toClient = (q: readonly [number, number]): [number, number] => {
  const r = canvasRect();
  return [r.left + q[0], r.top + q[1]];
};

describe('zoom and pan', () => {
  it('the wheel zooms about the pointer: the world point under it stays under it', async () => {
    const q = cssPt(200, 150);
    const before = cssToWorld(app.view, q);
    const scale = app.view.cssPerUnit;
    await commands.mouseWheel(toClient(q), -300);
    await frames(2);
    expect(app.view.cssPerUnit).toBeGreaterThan(scale * 1.3);
    const after = cssToWorld(app.view, q);
    expect(after[0]).toBeCloseTo(before[0], 2);
    expect(after[1]).toBeCloseTo(before[1], 2);
  });

  it('dragging empty canvas pans the picture with the pointer and changes no geometry', async () => {
    const g = sceneSegment(app.store.state.scene);
    const from = cssPt(60, app.view.cssHeight - 60);
    const world = cssToWorld(app.view, from);
    await commands.mouseDrag([toClient(from), toClient([from[0] + 100, from[1] - 40])]);
    await frames(2);
    const now = worldToCss(app.view, world);
    expect(now[0]).toBeCloseTo(from[0] + 100, 0);
    expect(now[1]).toBeCloseTo(from[1] - 40, 0);
    expect(sceneSegment(app.store.state.scene)).toBe(g);
  });

  it('two fingers pinch-zoom', async () => {
    const scale = app.view.cssPerUnit;
    await commands.pinch(toClient([app.view.cssWidth / 2, app.view.cssHeight - 50]), 60, 180);
    await frames(2);
    expect(app.view.cssPerUnit / scale).toBeGreaterThan(2);
  });

  it('the buttons zoom, fit and reset; the grid and its numbers follow the scale', async () => {
    const numbers = () =>
      Array.from(document.querySelectorAll<HTMLElement>('.axis-label'))
        .filter((el) => !el.hidden)
        .map((el) => el.textContent);
    expect(numbers()).toContain('1'); // the lecture's view: a number at every whole unit
    const out = document.getElementById('zoom-out') as HTMLButtonElement;
    out.click();
    await frames(2);
    expect(numbers()).toContain('2'); // majors every 2 units at this scale, not every 1
    expect(numbers()).not.toContain('1');
    out.click();
    out.click();
    await frames(2);
    expect(numbers()).toContain('5');
    expect(numbers()).not.toContain('2');
    (document.getElementById('reset-view') as HTMLButtonElement).click();
    await frames(2);
    expect(visibleWorld(app.view).xMin).toBeLessThanOrEqual(-2.2);
    expect(visibleWorld(app.view).xMax).toBeGreaterThanOrEqual(2.2);
  });
});

describe('nothing off screen', () => {
  it('an app opened on a scene with p′0 = 1000 (a link) starts fitted', async () => {
    app.dispose();
    const g = { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1000, 0], dp1: [1.5, 3] } as const;
    app = mountApp({
      start: { scene: lectureScene(g, 0.3, 'hermite'), step: 8, projector: false, exercise: null },
    });
    await frames(2);
    expect(handlesInView(app.store.state.scene, app.view)).toBe(true);
  });

  it('p′0 = 1000 typed in the table: the view fits so every handle is on screen', async () => {
    const field = document.querySelector<HTMLInputElement>('input[data-key="dp0.x"]');
    if (!field) throw new Error('no field');
    field.focus();
    field.select();
    await userEvent.keyboard('1000{Enter}');
    await frames(3);
    expect(sceneSegment(app.store.state.scene).dp0[0]).toBe(1000);
    expect(handlesInView(app.store.state.scene, app.view)).toBe(true);
  });

  it('Play and the t slider crossing a knot leave a zoomed-in view alone (another segment, the same curve)', async () => {
    const link = parseLink('knots=-1.5,0;0,1;1.5,0;3,1&u=0.9');
    if (!link.ok) throw new Error(link.errors.join(' '));
    app.store.dispatch({ type: 'load', ...link.value });
    await frames(3);
    // zoomed in on the first knot: most handles are off the view
    const frame = { xMin: -1.8, xMax: -1.2, yMin: -0.3, yMax: 0.3 };
    app.store.dispatch({ type: 'setFrame', frame });
    await frames(2);
    expect(handlesInView(app.store.state.scene, app.view)).toBe(false);
    for (const u of [1.1, 2.05, 0.5]) {
      app.store.dispatch({ type: 'setU', u });
      await frames(2);
      expect(app.store.state.frame).toEqual(frame);
    }
    app.store.dispatch({ type: 'play', on: true });
    await frames(2);
    app.store.dispatch({ type: 'setU', u: 1.5 });
    await frames(2);
    app.store.dispatch({ type: 'play', on: false });
    expect(app.store.state.frame).toEqual(frame);
  });

  it('the loop preset is fully on screen', async () => {
    const item = document.getElementById('preset-loop');
    if (!item) throw new Error('no loop preset item');
    item.click();
    await frames(3);
    expect(handlesInView(app.store.state.scene, app.view)).toBe(true);
  });

  it('Tab to a handle outside the canvas never scrolls the stage; the handle sits at the edge and works', async () => {
    app.store.dispatch({ type: 'setFrame', frame: { xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 } });
    // far handles without a refit (a drag never refits): the overlay must clamp them
    app.store.dispatch({ type: 'activate', handle: 'k0.out' });
    app.store.dispatch({ type: 'setEntry', key: 'dp0', value: [30, 0] });
    app.store.dispatch({ type: 'activate', handle: null });
    await frames(2);
    const tip = worldToCss(app.view, handlePosition(app.store.state.scene, 'k0.out'));
    expect(tip[0]).toBeGreaterThan(app.view.cssWidth); // really off the canvas
    const handle = document.querySelector<HTMLElement>('[data-entry="dp0"]');
    handle?.focus();
    await frames(1);
    const stage = document.querySelector('.stage__view') as HTMLElement;
    expect([stage.scrollLeft, stage.scrollTop, document.scrollingElement?.scrollTop ?? 0]).toEqual([0, 0, 0]);
    const r = handle?.getBoundingClientRect() ?? new DOMRect();
    const c = canvasRect();
    expect(r.left + r.width / 2).toBeLessThanOrEqual(c.right);
    // its label points the way it is: an arrow to the right
    expect(document.querySelector('[data-label="dp0"]')?.textContent).toContain('→');
    await userEvent.keyboard('{ArrowUp}');
    expect(sceneSegment(app.store.state.scene).dp0).toEqual([30, 0.1]);
  });
});

describe('snap and rounding', () => {
  it('a drag writes 2-decimal values; with Snap the handle lands on the grid', async () => {
    const p0 = worldToCss(app.view, handlePosition(app.store.state.scene, 'k0'));
    await commands.mouseDrag([toClient(p0), toClient([p0[0] + 37.3, p0[1] - 21.7])]);
    await frames(1);
    const v = sceneSegment(app.store.state.scene).p0;
    for (const x of v) expect(Math.abs(x * 100 - Math.round(x * 100))).toBeLessThan(1e-9);
    (document.getElementById('snap') as HTMLInputElement).click();
    const p1 = worldToCss(app.view, handlePosition(app.store.state.scene, 'k1'));
    await commands.mouseDrag([toClient(p1), toClient([p1[0] - 41.3, p1[1] + 17.9])]);
    await frames(1);
    for (const x of sceneSegment(app.store.state.scene).p1)
      expect(Math.abs(x / 0.25 - Math.round(x / 0.25))).toBeLessThan(1e-9);
  });
});
