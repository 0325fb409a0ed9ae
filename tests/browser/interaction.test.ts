/**
 * End to end in Chromium with real input: drags (mouse and touch), keyboard nudges, the t slider,
 * exact entry, the panels' numbers, pixels, an axe audit, and a full-app screenshot.
 */

import axe from 'axe-core';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { commands, page, userEvent } from 'vitest/browser';
import type { App } from '../../src/app/compose';
import { coefficients, curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { cssPt, cssToWorld, worldToCss, worldToDeviceBottomUp } from '../../src/math/space';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import type { HandleId } from '../../src/model/canvas/handleId';
import { entryHandle, handlePosition } from '../../src/model/canvas/handles';
import { formatNumber, formatPoint } from '../../src/model/core/format';
import { CANVAS_COLOR, rgb } from '../../src/model/display/palette';
import { type Scene, sceneSegment, sceneT } from '../../src/model/state/scene';
import { WINDOW } from '../../src/ui/canvas/handleControls';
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
afterEach(() => {
  app.dispose();
  window.scrollTo(0, 0); // a test that scrolled a panel into view leaves the next one at the top
});

const canvas = () => document.getElementById('canvas') as HTMLCanvasElement;
const text = (id: string) => document.getElementById(id)?.textContent ?? '';

/** A handle's centre in test-iframe client coordinates. */
function handleClient(id: 'p0' | 'p1' | 'dp0' | 'dp1'): [number, number] {
  const r = canvas().getBoundingClientRect();
  const c = worldToCss(app.view, handlePosition(app.store.state.scene, entryHandle(app.store.state.scene, id)));
  return [r.left + c[0], r.top + c[1]];
}

function pixelAt(world: readonly [number, number]): [number, number, number] {
  const gl = app.gl;
  if (!gl) throw new Error('no WebGL2');
  app.drawNow();
  const [x, y] = worldToDeviceBottomUp(app.view, world);
  const px = new Uint8Array(4);
  gl.readPixels(Math.floor(x), Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return [px[0]!, px[1]!, px[2]!];
}

const isCurveColoured = (c: [number, number, number]) => {
  const ink = rgb(CANVAS_COLOR.curve).map((v) => Math.round(v * 255));
  return Math.abs(c[0] - ink[0]!) + Math.abs(c[1] - ink[1]!) + Math.abs(c[2] - ink[2]!) < 24;
};

/** Text of a KaTeX slot, by panel prefix and index (see lectureTex.ts). */
const slotText = (id: string) => document.getElementById(id)?.textContent ?? '';

/**
 * Scroll the coefficient panel into view: below the matrix form it is out of view at this size,
 * and maths out of view is not repainted per frame (it catches up when shown).
 */
async function showCoefficients(): Promise<void> {
  document.getElementById('coef-panel')?.scrollIntoView();
  await frames(2);
}

describe('dragging', () => {
  it('a mouse drag of p0 moves it; readouts, matrix numbers and pixels agree with the maths', async () => {
    app.store.dispatch({ type: 'setU', u: 0.1 });
    await frames(1);
    const before = sceneSegment(app.store.state.scene).p0;
    const [x, y] = handleClient('p0');
    const target: [number, number] = [x + 120, y - 60];
    await commands.mouseDrag([
      [x, y],
      [target[0], target[1]],
    ]);
    await frames(2);
    const g = sceneSegment(app.store.state.scene);
    const r = canvas().getBoundingClientRect();
    const expected = cssToWorld(app.view, cssPt(target[0] - r.left, target[1] - r.top));
    expect(g.p0).not.toEqual(before);
    expect(g.p0[0]).toBeCloseTo(expected[0], 2);
    expect(g.p0[1]).toBeCloseTo(expected[1], 2);
    // The tangent came along unchanged (it is a vector).
    expect(g.dp0).toEqual([1.5, 3]);
    // readouts
    expect(text('pt')).toBe(formatPoint(curvePoint(g, 0.1, HERMITE_MATRIX)));
    // matrix panel: the G rows (the slots of p0.x and p0.y)
    expect(document.querySelector('#matrix-tex [data-edit="p0.x"]')?.textContent).toBe(formatNumber(g.p0[0]));
    expect(document.querySelector('#matrix-tex [data-edit="p0.y"]')?.textContent).toBe(formatNumber(g.p0[1]));
    // coefficient panel: A_x, B_x, D_y
    const c = coefficients(g, HERMITE_MATRIX);
    await showCoefficients();
    await expect.poll(() => slotText('cf-0')).toBe(formatNumber(c.x[0]));
    expect(slotText('cf-2')).toBe(formatNumber(c.x[1]));
    expect(slotText('cf-7')).toBe(formatNumber(c.y[3]));
    // the exact-entry field followed
    const field = document.querySelector<HTMLInputElement>('input[data-key="p0.x"]');
    expect(Number(field?.value.replace('\u2212', '-'))).toBeCloseTo(g.p0[0], 2);
    // pixels: the GPU curve passes through the CPU p(0.5) of the new geometry
    expect(isCurveColoured(pixelAt(curvePoint(g, 0.5, HERMITE_MATRIX)))).toBe(true);
  });

  it('a drag that leaves the canvas keeps the handle (pointer capture)', async () => {
    const [x, y] = handleClient('p1');
    const r = canvas().getBoundingClientRect();
    await commands.mouseDrag([
      [x, y],
      [r.right + 80, y], // off the canvas, over the panels
      [x - 50, y + 30], // and back
    ]);
    await frames(1);
    const expected = cssToWorld(app.view, cssPt(x - 50 - r.left, y + 30 - r.top));
    expect(sceneSegment(app.store.state.scene).p1[0]).toBeCloseTo(expected[0], 2);
    expect(sceneSegment(app.store.state.scene).p1[1]).toBeCloseTo(expected[1], 2);
    expect(app.store.state.active).toBeNull();
  });

  it('dragging a tangent handle sets p′ = (tip − p0)/(1/3)', async () => {
    const [x, y] = handleClient('dp0');
    await commands.mouseDrag([
      [x, y],
      [x + 40, y + 40],
    ]);
    await frames(1);
    const g = sceneSegment(app.store.state.scene);
    const r = canvas().getBoundingClientRect();
    const tip = cssToWorld(app.view, cssPt(x + 40 - r.left, y + 40 - r.top));
    expect(g.dp0[0]).toBeCloseTo((tip[0] - g.p0[0]) * 3, 1);
    expect(g.dp0[1]).toBeCloseTo((tip[1] - g.p0[1]) * 3, 1);
  });

  it('a touch drag moves p1', async () => {
    const before = sceneSegment(app.store.state.scene).p1;
    const [x, y] = handleClient('p1');
    await commands.touchDrag([
      [x, y],
      [x - 90, y + 70],
    ]);
    await frames(2);
    const after = sceneSegment(app.store.state.scene).p1;
    const r = canvas().getBoundingClientRect();
    const expected = cssToWorld(app.view, cssPt(x - 90 - r.left, y + 70 - r.top));
    expect(after).not.toEqual(before);
    expect(after[0]).toBeCloseTo(expected[0], 1);
    expect(after[1]).toBeCloseTo(expected[1], 1);
  });

  it('the nearest handle wins and empty canvas does nothing', async () => {
    const before = app.store.state.scene;
    const r = canvas().getBoundingClientRect();
    await commands.mouseDrag([
      [r.left + 10, r.top + 10],
      [r.left + 200, r.top + 200],
    ]);
    await frames(1);
    expect(app.store.state.scene).toBe(before);
  });
});

/** A 4-knot manual spline (knot 1 joined C1), u in its first segment. */
function fourKnots(join: 'C0' | 'G1' | 'C1' = 'C1'): Scene {
  const pts: [number, number][] = [
    [-1.5, 0],
    [-0.5, 0.8],
    [0.5, -0.8],
    [1.5, 0],
  ];
  const knots = pts.map((p) => ({ p, in: [0.9, 0] as [number, number], out: [0.9, 0] as [number, number], join }));
  return { spline: { closed: false, rule: { kind: 'manual' }, knots }, u: 0.3, mode: 'hermite', basis: HERMITE_CHOICE };
}

/** Any handle's centre in test-iframe client coordinates. */
function anyHandleClient(id: HandleId): [number, number] {
  const r = canvas().getBoundingClientRect();
  const c = worldToCss(app.view, handlePosition(app.store.state.scene, id));
  return [r.left + c[0], r.top + c[1]];
}

describe('spline knots', () => {
  it('a mouse drag of knot 2 of a 4-knot spline moves that knot (and selects it); the others stay', async () => {
    app.store.dispatch({ type: 'setScene', scene: fourKnots() });
    await frames(2);
    const before = app.store.state.scene.spline.knots;
    const [x, y] = anyHandleClient('k2');
    await commands.mouseDrag([
      [x, y],
      [x + 50, y + 40],
    ]);
    await frames(2);
    const after = app.store.state.scene.spline.knots;
    const r = canvas().getBoundingClientRect();
    const expected = cssToWorld(app.view, cssPt(x + 50 - r.left, y + 40 - r.top));
    expect(after[2]?.p[0]).toBeCloseTo(expected[0], 2);
    expect(after[2]?.p[1]).toBeCloseTo(expected[1], 2);
    expect(after[2]?.out).toEqual(before[2]?.out); // a vector: it comes along
    for (const k of [0, 1, 3]) expect(after[k]).toBe(before[k]);
    expect(app.store.state.selectedKnot).toBe(2);
    // its focusable handle followed it
    const el = document.querySelector<HTMLElement>('[data-handle="k2"]');
    const c = worldToCss(app.view, handlePosition(app.store.state.scene, 'k2'));
    expect(el?.style.transform).toBe(`translate(${c[0].toFixed(1)}px, ${c[1].toFixed(1)}px)`);
    // one undo step brings it back
    app.session.undo();
    expect(app.store.state.scene.spline.knots[2]).toEqual(before[2]);
  });

  it('dragging one tangent of a C1 knot moves the other with it, live on the canvas overlay', async () => {
    app.store.dispatch({ type: 'setScene', scene: fourKnots('C1') });
    await frames(2);
    const inEl = document.querySelector<HTMLElement>('[data-handle="k2.in"]');
    const inBefore = inEl?.style.transform;
    const [x, y] = anyHandleClient('k2.out');
    await commands.mouseDrag([
      [x, y],
      [x + 10, y - 45],
    ]);
    await frames(2);
    const k = app.store.state.scene.spline.knots[2];
    if (!k) throw new Error('no knot 2');
    expect(k.out).not.toEqual([0.9, 0]);
    expect(k.in).toEqual(k.out); // C1: in = out
    expect(k.join).toBe('C1');
    // the in-tangent's handle moved to p − in/3 too
    expect(inEl?.style.transform).not.toBe(inBefore);
    const c = worldToCss(app.view, handlePosition(app.store.state.scene, 'k2.in'));
    expect(inEl?.style.transform).toBe(`translate(${c[0].toFixed(1)}px, ${c[1].toFixed(1)}px)`);
  });

  it('with more knots the handles are named by knot, in knot order, and Delete removes the focused knot', async () => {
    app.store.dispatch({ type: 'setScene', scene: fourKnots('G1') });
    await frames(2);
    const names = Array.from(document.querySelectorAll<HTMLElement>('#handles [data-handle]')).map((el) =>
      el.getAttribute('aria-label'),
    );
    expect(names.slice(0, 5)).toEqual([
      'knot 0',
      'knot 0 out-tangent',
      'knot 1',
      'knot 1 in-tangent',
      'knot 1 out-tangent',
    ]);
    expect(names.length).toBe(3 * 4 - 2);
    // the segment under u keeps the lecture's selectors
    expect(document.querySelector('[data-entry="p1"]')?.getAttribute('data-handle')).toBe('k1');
    document.querySelector<HTMLElement>('[data-handle="k2"]')?.focus();
    expect(app.store.state.selectedKnot).toBe(2);
    await userEvent.keyboard('{Delete}');
    await frames(1);
    expect(app.store.state.scene.spline.knots.map((k) => k.p)).toEqual([
      [-1.5, 0],
      [-0.5, 0.8],
      [1.5, 0],
    ]);
    expect(document.querySelectorAll('#handles [data-handle]').length).toBe(3 * 3 - 2);
    // the focus stays in the handles: on the knot that took the deleted one's place
    expect(document.activeElement?.getAttribute('data-handle')).toBe('k2');
  });

  it('1000 knots: the handle layer is built once, and a drag frame touches only the dragged knot’s nodes', async () => {
    const knots = Array.from({ length: 1000 }, (_, i) => ({
      p: [-2 + (4 * i) / 999, Math.sin(i / 20)] as [number, number],
      in: [0.01, 0] as [number, number],
      out: [0.01, 0] as [number, number],
      join: 'C1' as const,
    }));
    const t0 = performance.now();
    app.store.dispatch({
      type: 'setScene',
      scene: {
        spline: { closed: false, rule: { kind: 'manual' }, knots },
        u: 0,
        mode: 'hermite',
        basis: HERMITE_CHOICE,
      },
    });
    app.drawNow();
    const buildMs = performance.now() - t0;
    // a window of them is built (handleControls.ts), not all 2 998
    const built = document.querySelectorAll('#handles [data-handle]').length;
    expect(built).toBeGreaterThan(3 * WINDOW);
    expect(built).toBeLessThan(200);
    app.store.dispatch({ type: 'selectKnot', knot: 500 }); // the window follows the selected knot
    app.drawNow();
    const layer = document.getElementById('handles') as HTMLElement;
    const seen: MutationRecord[] = [];
    const observer = new MutationObserver((m) => seen.push(...m));
    observer.observe(layer, { attributes: true, childList: true, subtree: true });
    app.store.dispatch({ type: 'activate', handle: 'k500' });
    const t1 = performance.now();
    for (let f = 0; f < 10; f++) {
      app.store.dispatch({ type: 'spline', edit: { type: 'setKnot', knot: 500, role: 'p', value: [0.01 * f, 0.5] } });
      app.drawNow();
    }
    const frameMs = (performance.now() - t1) / 10;
    app.store.dispatch({ type: 'activate', handle: null });
    await Promise.resolve();
    const records = seen.splice(0);
    observer.disconnect();
    const touched = new Set(records.map((r) => (r.target as Element).getAttribute?.('data-handle')));
    expect(records.some((r) => r.type === 'childList')).toBe(false); // never rebuilt
    expect([...touched].sort()).toEqual(['k500', 'k500.in', 'k500.out']);
    console.log(`1000 knots: build + first frame ${buildMs.toFixed(1)} ms, drag frame ${frameMs.toFixed(2)} ms`);
  });

  it('Delete at two knots is refused: the scene stays and the notice says why', async () => {
    const before = app.store.state.scene;
    document.querySelector<HTMLElement>('[data-entry="p1"]')?.focus();
    await userEvent.keyboard('{Delete}');
    expect(app.store.state.scene).toBe(before);
    expect(text('notice')).toMatch(/at least 2 knots/);
  });
});

const expectClose = (a: readonly number[], b: readonly number[]) => {
  expect(a[0]).toBeCloseTo(b[0] ?? Number.NaN, 9);
  expect(a[1]).toBeCloseTo(b[1] ?? Number.NaN, 9);
};

describe('keyboard and exact entry', () => {
  it('ArrowRight on p′1 moves its handle right, as a drag would: x′1 − 0.1, so A − 0.1 and B + 0.1', async () => {
    const before = coefficients(sceneSegment(app.store.state.scene), HERMITE_MATRIX);
    const drawnBefore = handlePosition(app.store.state.scene, entryHandle(app.store.state.scene, 'dp1'));
    const handle = document.querySelector<HTMLElement>('[data-entry="dp1"]');
    handle?.focus();
    expect(document.activeElement).toBe(handle);
    await userEvent.keyboard('{ArrowRight}');
    await frames(1);
    const after = coefficients(sceneSegment(app.store.state.scene), HERMITE_MATRIX);
    // p′1's handle is drawn at p1 − p′1/3: moving it right makes x′1 smaller by the step.
    // A = … + x′1 and B = … − x′1, so Δx′1 = −0.1 gives ΔA = −0.1, ΔB = +0.1.
    expect(after.x[0] - before.x[0]).toBeCloseTo(-0.1, 9);
    expect(after.x[1] - before.x[1]).toBeCloseTo(0.1, 9);
    await showCoefficients();
    await expect.poll(() => slotText('cf-0')).toBe(formatNumber(before.x[0] - 0.1));
    expect(slotText('cf-2')).toBe(formatNumber(before.x[1] + 0.1));
    const drawnAfter = handlePosition(app.store.state.scene, entryHandle(app.store.state.scene, 'dp1'));
    expect(drawnAfter[0]).toBeGreaterThan(drawnBefore[0]);
    expect(drawnAfter[1]).toBeCloseTo(drawnBefore[1], 12);
    await userEvent.keyboard('{Shift>}{ArrowUp}{/Shift}');
    await frames(1);
    expect(sceneSegment(app.store.state.scene).dp1[1]).toBeCloseTo(3 - 1, 9);
    // the announced value stays the true p′1
    expect(handle?.getAttribute('aria-valuetext')).toBe(`x ${formatNumber(1.4)}, y ${formatNumber(2)}`);
  });

  it('a burst of arrow presses is one undo step', async () => {
    const before = sceneSegment(app.store.state.scene).p0;
    const handle = document.querySelector<HTMLElement>('[data-entry="p0"]');
    handle?.focus();
    await userEvent.keyboard('{ArrowRight}{ArrowRight}{ArrowUp}');
    expect(sceneSegment(app.store.state.scene).p0).toEqual([before[0] + 0.02, before[1] + 0.01]);
    handle?.blur(); // ends the burst
    app.session.undo();
    expect(sceneSegment(app.store.state.scene).p0).toEqual(before);
  });

  it('Ctrl+Z right after a nudge (inside the burst) undoes that nudge, and Ctrl+Shift+Z redoes it', async () => {
    const handle = document.querySelector<HTMLElement>('[data-entry="p1"]');
    handle?.focus();
    const start = sceneSegment(app.store.state.scene).p1;
    await userEvent.keyboard('{ArrowUp}');
    const edited = sceneSegment(app.store.state.scene).p1;
    await userEvent.keyboard('{ArrowRight}'); // a second burst press, no pause
    const nudged = sceneSegment(app.store.state.scene).p1;
    expectClose(nudged, [start[0] + 0.01, start[1] + 0.01]);
    expectClose(edited, [start[0], start[1] + 0.01]);
    await userEvent.keyboard('{Control>}z{/Control}'); // well inside the 700 ms burst
    expect(sceneSegment(app.store.state.scene).p1, 'the whole burst is undone').toEqual(start);
    await userEvent.keyboard('{Control>}{Shift>}z{/Shift}{/Control}');
    expect(sceneSegment(app.store.state.scene).p1, 'and redone').toEqual(nudged);
    handle?.blur();
  });

  it('Shift+Arrow past ±1 000 000 stops at the limit instead of doing nothing', async () => {
    app.store.dispatch({ type: 'setEntry', key: 'dp0', value: [999_999.5, -999_999.5] });
    const handle = document.querySelector<HTMLElement>('[data-entry="dp0"]');
    handle?.focus();
    await userEvent.keyboard('{Shift>}{ArrowRight}{/Shift}'); // +1 would be 1 000 000.5
    expect(sceneSegment(app.store.state.scene).dp0).toEqual([1_000_000, -999_999.5]);
    await userEvent.keyboard('{Shift>}{ArrowDown}{/Shift}');
    expect(sceneSegment(app.store.state.scene).dp0).toEqual([1_000_000, -1_000_000]);
    await userEvent.keyboard('{Shift>}{ArrowRight}{/Shift}'); // at the limit: stays, never NaN
    expect(sceneSegment(app.store.state.scene).dp0).toEqual([1_000_000, -1_000_000]);
    await userEvent.keyboard('{ArrowLeft}'); // and comes back in by one step
    expect(sceneSegment(app.store.state.scene).dp0).toEqual([999_999.9, -1_000_000]);
    await frames(1);
    expect(text('pt')).not.toMatch(/NaN|—/);
  });

  it('Tab cycles through the handles', async () => {
    document.querySelector<HTMLElement>('[data-entry="p0"]')?.focus();
    await userEvent.tab();
    expect(document.activeElement?.getAttribute('data-entry')).toBe('p1');
    await userEvent.tab();
    expect(document.activeElement?.getAttribute('data-entry')).toBe('dp0');
  });

  it('typing an exact value applies on Enter; nonsense changes nothing and says why', async () => {
    const field = document.querySelector<HTMLInputElement>('input[data-key="p1.y"]');
    if (!field) throw new Error('no p1.y field');
    await userEvent.clear(field);
    await userEvent.type(field, '0.125{Enter}');
    expect(sceneSegment(app.store.state.scene).p1[1]).toBe(0.125);
    expect(field.value).toBe('0.125');
    const before = app.store.state.scene;
    await userEvent.clear(field);
    await userEvent.type(field, 'NaN{Enter}');
    expect(app.store.state.scene).toBe(before);
    expect(field.getAttribute('aria-invalid')).toBe('true');
    expect(text('coords-error')).toMatch(/not a number/);
    await userEvent.keyboard('{Escape}');
    expect(field.value).toBe('0.125');
  });

  it('clicking a coordinate in the typeset matrix opens its exact-entry field', async () => {
    const number = document.querySelector<HTMLElement>('#matrix-tex [data-edit="dp0.y"]');
    if (!number) throw new Error('no clickable p′0 y in the matrix');
    // (KaTeX's zero-height vlist boxes fail Playwright's visibility check, so click in the page)
    number.click();
    expect(document.activeElement?.getAttribute('data-key')).toBe('dp0.y');
  });

  it('moving the t slider: the p(t) readout equals the CPU value', async () => {
    const slider = document.getElementById('t') as HTMLInputElement;
    slider.focus();
    await userEvent.keyboard('{End}');
    await frames(1);
    expect(sceneT(app.store.state.scene)).toBe(1);
    await userEvent.keyboard('{ArrowLeft}{ArrowLeft}{ArrowLeft}');
    await frames(1);
    const t = sceneT(app.store.state.scene);
    expect(t).toBeCloseTo(0.997, 9);
    expect(text('pt')).toBe(formatPoint(curvePoint(sceneSegment(app.store.state.scene), t, HERMITE_MATRIX)));
    expect(text('t-value')).toBe('0.997');
  });

  it('Play animates t through the rAF loop; Pause stops it', async () => {
    const play = document.getElementById('play') as HTMLButtonElement;
    const t0 = sceneT(app.store.state.scene);
    await userEvent.click(play);
    await frames(20);
    expect(play.getAttribute('aria-pressed')).toBe('true');
    expect(play.textContent).toBe('Pause');
    const t1 = sceneT(app.store.state.scene);
    expect(t1).not.toBe(t0);
    await userEvent.click(play);
    const t2 = sceneT(app.store.state.scene);
    await frames(10);
    expect(sceneT(app.store.state.scene)).toBe(t2);
    expect(text('pt')).toBe(formatPoint(curvePoint(sceneSegment(app.store.state.scene), t2, HERMITE_MATRIX)));
  });

  it('linear mode shows only p0 and p1 and the lerp formula', async () => {
    const linear = document.querySelector<HTMLInputElement>('input[name="mode"][value="linear"]');
    await userEvent.click(linear as HTMLInputElement);
    await frames(1);
    expect(app.store.state.scene.mode).toBe('linear');
    expect(document.querySelector<HTMLElement>('[data-entry="dp0"]')?.hidden).toBe(true);
    expect(document.getElementById('coef-panel')?.hidden).toBe(true);
    const g = sceneSegment(app.store.state.scene);
    // p(0.5) is the midpoint of p0 and p1, and that pixel is on the drawn segment
    const mid: [number, number] = [(g.p0[0] + g.p1[0]) / 2, (g.p0[1] + g.p1[1]) / 2];
    app.store.dispatch({ type: 'setU', u: 0.2 });
    await frames(1);
    expect(isCurveColoured(pixelAt(mid))).toBe(true);
    expect(text('pt')).toBe(formatPoint([0.8 * g.p0[0] + 0.2 * g.p1[0], 0.8 * g.p0[1] + 0.2 * g.p1[1]]));
  });
});

describe('click to edit', () => {
  it('every coordinate of G typeset in the panels can be clicked (no KaTeX box covers one)', async () => {
    for (const step of [0, 2, 3, 7]) {
      app.store.dispatch({ type: 'setStep', step });
      await frames(2);
      const editable = Array.from(document.querySelectorAll<HTMLElement>('.tex [data-edit]')).filter(
        (el) => el.getClientRects().length > 0,
      );
      expect(editable.length, `step ${step}`).toBeGreaterThanOrEqual(step === 0 ? 8 : 4);
      const missed = editable.filter((el) => {
        el.scrollIntoView({ block: 'nearest' });
        const r = el.getBoundingClientRect();
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        return hit?.closest('[data-edit]') !== el;
      });
      expect(missed.map((el) => el.dataset.edit)).toEqual([]);
    }
    // and a click opens that exact field
    app.store.dispatch({ type: 'setStep', step: 0 });
    await frames(2);
    const dp1y = document.querySelector<HTMLElement>('#matrix-tex [data-edit="dp1.y"]');
    dp1y?.scrollIntoView({ block: 'nearest' });
    const r = dp1y?.getBoundingClientRect() ?? new DOMRect();
    await commands.mouseDrag([
      [r.left + r.width / 2, r.top + r.height / 2],
      [r.left + r.width / 2, r.top + r.height / 2],
    ]);
    expect(document.activeElement?.getAttribute('data-key')).toBe('dp1.y');
  });
});

describe('lecture steps', () => {
  it('every step typesets without a KaTeX error and shows its live numbers', async () => {
    for (let step = 1; step <= 8; step++) {
      app.store.dispatch({ type: 'setStep', step });
      await frames(1);
      expect(document.getElementById('step-indicator')?.textContent).toBe(`${step} / 8`);
    }
    expect(document.querySelectorAll('.katex-error').length).toBe(0);
    // step 3's x0 slot shows p0.x
    const x0 = document.getElementById('st3-0');
    expect(x0?.textContent).toBe(formatNumber(sceneSegment(app.store.state.scene).p0[0]));
  });
});

describe('accessibility and look', () => {
  it('axe reports no serious or critical violations (explore, a lecture step, projector mode)', async () => {
    for (const setup of [
      () => {},
      () => app.store.dispatch({ type: 'setStep', step: 3 }),
      () => app.store.dispatch({ type: 'setProjector', on: true }),
    ]) {
      setup();
      await frames(2);
      const result = await axe.run(document, { resultTypes: ['violations'] });
      const bad = result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
      const summary = bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
      expect(summary).toEqual([]);
    }
  });

  it('full app at 1920×1080 (screenshot kept in tests/artifacts)', async () => {
    await page.viewport(1920, 1080);
    await frames(3);
    app.store.dispatch({ type: 'showWeights', on: true });
    app.store.dispatch({ type: 'setU', u: 0.35 });
    await frames(2);
    // Nothing on the page overflows the window: no scrolling at 1920×1080.
    expect(document.documentElement.scrollHeight).toBeLessThanOrEqual(1080);
    expect(document.documentElement.scrollWidth).toBeLessThanOrEqual(1920);
    await page.screenshot({ path: '../artifacts/app-1920x1080.png' });
    await page.viewport(1366, 768);
    await frames(3);
    expect(document.documentElement.scrollHeight).toBeLessThanOrEqual(768);
    await page.screenshot({ path: '../artifacts/app-1366x768.png' });
    // a phone: the panels stack below a full-width canvas
    await page.viewport(390, 844);
    await frames(3);
    const c = canvas().getBoundingClientRect();
    const rect = (id: string) => document.getElementById(id)?.getBoundingClientRect() ?? new DOMRect();
    expect(c.width).toBeGreaterThan(380);
    // the canvas comes first, then the plots, then the lecture's navigation and the rest
    expect(rect('basis-plot').top).toBeGreaterThanOrEqual(c.bottom);
    expect(rect('step-panel').top).toBeGreaterThanOrEqual(rect('basis-plot').bottom);
    expect(rect('step-next').top).toBeGreaterThanOrEqual(rect('basis-plot').bottom);
    expect(rect('tools-panel').top).toBeGreaterThanOrEqual(c.bottom);
    expect(document.documentElement.scrollWidth).toBeLessThanOrEqual(390);
  });
});
