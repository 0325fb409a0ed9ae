/**
 * Editing every knot with a real mouse and keyboard in the production build: double-click on empty
 * canvas appends a knot (the link follows), double-click on the curve inserts one on it (under the
 * manual rule the curve does not change), Delete removes it, any knot's handles drag, Ctrl+Z undoes.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { type View, worldToCss } from '../../src/math/space';
import { curveHit } from '../../src/model/canvas/curveHit';
import { handlePosition, hitTest } from '../../src/model/canvas/handles';
import { type Spline, sameSpline, segmentCount, segments, splinePoint } from '../../src/model/spline/spline';
import type { Scene } from '../../src/model/state/scene';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const LINK = '#knots=-1.5,0;-0.5,0.8;0.5,-0.8;1.5,0&rule=catmull-rom';

const sceneOf = (page: Page): Promise<Scene> =>
  page.evaluate(() => {
    const s = window.hermiteLab?.store.state.scene;
    if (!s) throw new Error('no app');
    return s;
  });
const viewOf = (page: Page): Promise<View> =>
  page.evaluate(() => {
    const v = window.hermiteLab?.view;
    if (!v) throw new Error('no app');
    return v;
  });
/** Page coordinates of a world point on the canvas. */
async function onPage(page: Page, world: readonly [number, number]): Promise<[number, number]> {
  const view = await viewOf(page);
  const r = await page.evaluate(() => {
    const b = window.hermiteLab?.canvas.getBoundingClientRect();
    return [b?.left ?? 0, b?.top ?? 0] as const;
  });
  const c = worldToCss(view, world);
  return [r[0] + c[0], r[1] + c[1]];
}
/** The curve sampled at many u (world points), for "did the shape change?". */
const samples = (s: Spline, per = 16): [number, number][] => {
  const out: [number, number][] = [];
  for (let i = 0; i <= segmentCount(s) * per; i++) out.push(splinePoint(s, i / per));
  return out;
};
const knotCount = (page: Page) => page.evaluate(() => window.hermiteLab?.store.state.scene.spline.knots.length);

async function drag(page: Page, from: [number, number], by: [number, number]): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(from[0] + (by[0] * i) / 8, from[1] + (by[1] * i) / 8);
  await page.mouse.up();
}

describe('editing the knots of a spline with a real mouse', () => {
  it('double-click adds and inserts, Delete removes, handles drag, Ctrl+Z undoes', async () => {
    const page = await openApp(e, LINK);
    expect(await knotCount(page)).toBe(4);

    // 1. Double-click on empty canvas (clear of the curve and every handle): a fifth knot there.
    let scene = await sceneOf(page);
    let view = await viewOf(page);
    const empty: [number, number] = [1.9, 1.1];
    const ec = worldToCss(view, empty);
    expect(hitTest(scene, view, ec)).toBeNull();
    expect(curveHit(scene, view, ec)).toBeNull();
    const hashBefore = await page.evaluate(() => location.hash);
    await page.mouse.dblclick(...(await onPage(page, empty)));
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 5);
    scene = await sceneOf(page);
    const added = scene.spline.knots[4]?.p ?? [0, 0];
    expect(added[0]).toBeCloseTo(1.9, 1);
    expect(added[1]).toBeCloseTo(1.1, 1);
    await page.waitForFunction((h) => location.hash !== h && location.hash.includes('knots='), hashBefore);
    expect(await page.evaluate(() => location.hash)).toContain(`;${added[0]},${added[1]}&`);

    // 2. Double-click on the curve (segment 1 at t = 0.4): a knot inserted on it, selected.
    const five = scene.spline;
    const g1 = segments(five)[1];
    if (!g1) throw new Error('no segment 1');
    const onCurve = curvePoint(g1, 0.4, HERMITE_MATRIX);
    await page.mouse.dblclick(...(await onPage(page, onCurve)));
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 6);
    scene = await sceneOf(page);
    const inserted = scene.spline.knots[2]?.p ?? [0, 0];
    // within a pixel of where it was clicked, on the old curve (the rule recomputes the tangents)
    view = await viewOf(page);
    expect(Math.hypot(inserted[0] - onCurve[0], inserted[1] - onCurve[1]) * view.cssPerUnit).toBeLessThan(1.5);
    expect(await page.evaluate(() => window.hermiteLab?.store.state.selectedKnot)).toBe(2);

    // 3. Delete removes the selected (inserted) knot: back to the five knots.
    await page.keyboard.press('Delete');
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 5);
    expect(sameSpline((await sceneOf(page)).spline, five)).toBe(true);

    // 4. Drag knot 3's out-tangent: the spline becomes manual (the drag bakes the rule's tangents in).
    scene = await sceneOf(page);
    const tip = await onPage(page, handlePosition(scene, 'k3.out'));
    await drag(page, tip, [30, -25]);
    scene = await sceneOf(page);
    expect(scene.spline.rule.kind).toBe('manual');
    // and now inserting on the curve leaves its shape exactly as it was
    const manual = scene.spline;
    const g3 = segments(manual)[3];
    if (!g3) throw new Error('no segment 3');
    const before = samples(manual);
    await page.mouse.dblclick(...(await onPage(page, curvePoint(g3, 0.5, HERMITE_MATRIX))));
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 6);
    const split = (await sceneOf(page)).spline;
    // the same curve: every old sample lies on the new curve (the new one has a knot more, so
    // compare against a dense sampling of it)
    const dense = samples(split, 400);
    for (const p of before) {
      const nearest = Math.min(...dense.map((q) => Math.hypot(q[0] - p[0], q[1] - p[1])));
      expect(nearest).toBeLessThan(2e-3);
    }
    // away from the split, exactly the same points
    expect(splinePoint(split, 1.5)).toEqual(splinePoint(manual, 1.5));

    // 5. Drag knot 1 with the mouse, then Ctrl+Z puts it back.
    const k1 = split.knots[1]?.p ?? [0, 0];
    await drag(page, await onPage(page, k1), [40, 30]);
    const moved = (await sceneOf(page)).spline.knots[1]?.p ?? [0, 0];
    expect(Math.hypot(moved[0] - k1[0], moved[1] - k1[1])).toBeGreaterThan(0.1);
    await page.keyboard.press('Control+z');
    expect((await sceneOf(page)).spline.knots[1]?.p).toEqual(k1);
    await page.keyboard.press('Control+z'); // and the insertion
    expect(sameSpline((await sceneOf(page)).spline, manual)).toBe(true);

    await page.screenshot({ path: 'tests/artifacts/spline-edit.png' });
    await page.context().close();
  });

  it('Delete at the lecture’s two knots changes nothing and says why', async () => {
    const page = await openApp(e);
    const before = await sceneOf(page);
    await page.keyboard.press('Delete');
    await page.waitForSelector('#notice:not([hidden])');
    expect(await page.textContent('#notice')).toMatch(/at least 2 knots/);
    expect(sameSpline((await sceneOf(page)).spline, before.spline)).toBe(true);
    await page.context().close();
  });

  it('Delete on a focused knot’s handle removes it and the focus stays on a handle, without a page error', async () => {
    // The handles are rebuilt under the focus, and the refocus runs the layer's focusin, which
    // updated the handles again: a rebuild inside the rebuild, until the stack ran out.
    const page = await openApp(e, LINK);
    const errors: string[] = [];
    page.removeAllListeners('pageerror'); // collected here, so the test itself fails (openApp's throws outside it)
    page.on('pageerror', (err) => errors.push(String(err)));
    await page.focus('[data-handle="k1"]');
    await page.keyboard.press('Delete');
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 3);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(errors).toEqual([]);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-handle'))).toBe('k1');
    await page.context().close();
  });
});

describe('the seed lecture keeps its one segment', () => {
  it('a stray double-click during lecture steps 1–8 adds nothing; in the splines lesson it adds a knot', async () => {
    const page = await openApp(e, '#step=3');
    const at = await onPage(page, [1.9, 1.1]);
    await page.mouse.dblclick(...at);
    await page.waitForTimeout(100);
    expect(await knotCount(page)).toBe(2);
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setStep', step: 9 }));
    expect(await knotCount(page)).toBe(3); // the lesson's curve
    await page.mouse.dblclick(...(await onPage(page, [1.9, 1.1])));
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 4);
    await page.context().close();
  });
});
