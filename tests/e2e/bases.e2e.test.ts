/**
 * The basis panels on the production build (docs/bases.md): the Basis menu, keep the curve or
 * the numbers, exact fractions in the matrix panel's spoken text, the basis plot's labels, the
 * typed matrix (a singular one refused, a good one drawn), the conventions toggle (the typeset
 * matrix changes, the link does not), the clicker with the menu focused, and the layout of the
 * panels at 1024×768 and 1920×1080, normal and projector. Screenshots: tests/artifacts/bases/.
 */
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { sceneRows } from '../../src/model/state/scene';
import { appState, type E2E, openApp as openExplore, openWorkspace, startE2E } from './harness';

/** The app on its Bases workspace, where the basis menu and the typed M are. */
const openApp = async (...args: Parameters<typeof openExplore>) => {
  const page = await openExplore(...args);
  await openWorkspace(page, 'bases');
  return page;
};

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
  mkdirSync('tests/artifacts/bases', { recursive: true });
});
afterAll(async () => {
  await e.close();
});

const text = (page: Page, id: string) => page.evaluate((id) => document.getElementById(id)?.textContent ?? '', id);
/** Wait for a frame to have run (panels update in the frame after a dispatch). */
const frame = (page: Page) =>
  page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
/**
 * The text of a panel of another workspace, read with that workspace shown (a hidden workspace's
 * panels are not updated until they show; docs/performance.md), then back to the Bases workspace.
 */
const shownText = async (page: Page, id: string, workspace: 'hermite' | 'forms' = 'hermite') => {
  await openWorkspace(page, workspace);
  await frame(page);
  const t = await text(page, id);
  await openWorkspace(page, 'bases');
  return t;
};
/** The curve at 9 values of t, from the stored Hermite segment (what every renderer draws). */
const curveSamples = async (page: Page) => {
  const g = (await appState(page)).scene.geometry;
  return [0, 1, 2, 3, 4, 5, 6, 7, 8].map((k) => [...curvePoint(g, k / 8, HERMITE_MATRIX)]);
};
/** The canvas's pixels as a PNG buffer. */
const canvasShot = (page: Page) => page.locator('#canvas').screenshot();
const differingBytes = (a: Buffer, b: Buffer) => {
  let n = Math.abs(a.length - b.length);
  for (let i = 0; i < Math.min(a.length, b.length); i++) if (a[i] !== b[i]) n++;
  return n;
};

describe('the basis menu', () => {
  it('Bézier: the matrix panel reads the Bernstein rows, the plot is labelled B0…B3, the curve stays', async () => {
    const page = await openApp(e);
    const before = await curveSamples(page);
    const pt = await text(page, 'pt');
    await page.selectOption('#basis-select', 'bezier');
    await frame(page);
    expect((await appState(page)).scene.basis.id).toBe('bezier');
    const spoken = await shownText(page, 'matrix-text');
    expect(spoken).toContain(
      'matrix M, 4 by 4: row 1: minus 1, 3, minus 3, 1; row 2: 3, minus 6, 3, 0; row 3: minus 3, 3, 0, 0; row 4: 1, 0, 0, 0',
    );
    expect(spoken).toContain('G is the column P zero, P one, P two, P three');
    expect(await page.getAttribute('#basis-plot', 'aria-label')).toContain('B0, B1, B2, B3');
    const labels = await page.evaluate(() => window.hermiteLab?.panels.labelBoxes().map((b) => b.text) ?? []);
    for (const l of ['B₀', 'B₁', 'B₂', 'B₃']) expect(labels.some((t) => t.startsWith(`${l} =`))).toBe(true);
    expect(labels.some((t) => t.startsWith('H₀'))).toBe(false);
    // The weights switch names Bézier's functions and rows; the canvas labels name its points.
    const weightsLabel = (await page.locator('label:has(#weights)').innerText()).replace(/\s+/g, ' ');
    expect(weightsLabel).toContain('Bᵢ(t)·Gᵢ tip to tail (Gᵢ = P0, P1, P2, P3)');
    expect(await page.locator('[data-label="p0"]').innerText()).toMatch(/^P\s*0/);
    expect(await curveSamples(page)).toEqual(before.map((p) => p.map((v) => expect.closeTo(v, 9))));
    expect(await text(page, 'pt')).toBe(pt);
    await page.locator('#panels').screenshot({ path: 'tests/artifacts/bases/bezier-panels.png' });
    await page.context().close();
  });

  it('B-spline: the accessible text says 1/6, never 0.1666; the curve does not move', async () => {
    const page = await openApp(e);
    const before = await curveSamples(page);
    const pt = await text(page, 'pt');
    await page.selectOption('#basis-select', 'bspline');
    await frame(page);
    const spoken = await shownText(page, 'matrix-text');
    expect(spoken).toContain(
      '1/6 times the matrix, 4 by 4: row 1: minus 1, 3, minus 3, 1; row 2: 3, minus 6, 3, 0; row 3: minus 3, 0, 3, 0; row 4: 1, 4, 1, 0',
    );
    expect(spoken).not.toMatch(/0\.16|0\.666/);
    expect(await page.locator('#basis-props').textContent()).toContain('p(0) = (1/6)P0 + (2/3)P1 + (1/6)P2');
    expect(await text(page, 'pt')).toBe(pt);
    expect(await curveSamples(page)).toEqual(before.map((p) => p.map((v) => expect.closeTo(v, 9))));
    expect(await shownText(page, 'forms-text', 'forms')).toContain(
      'Bézier (Bernstein): P zero, P one, P two, P three equal',
    );
    await page.context().close();
  });

  it('keep the numbers: the rows stay, the curve moves', async () => {
    const page = await openApp(e);
    const pt = await text(page, 'pt');
    const rows = sceneRows((await appState(page)).scene).map((r) => [...r]);
    await page.check('input[name="basis-keep"][value="numbers"]');
    await page.selectOption('#basis-select', 'bezier');
    await frame(page);
    const s = (await appState(page)).scene;
    expect(s.basis.id).toBe('bezier');
    expect(sceneRows(s).map((r) => [...r])).toEqual(rows.map((r) => r.map((v) => expect.closeTo(v, 9))));
    expect(await text(page, 'pt')).not.toBe(pt);
    await page.context().close();
  });

  it('cardinal takes an exact s; a spline of three knots is refused with the sentence', async () => {
    const page = await openApp(e);
    await page.selectOption('#basis-select', 'cardinal');
    await page.fill('#basis-s', '1/3');
    await page.press('#basis-s', 'Enter');
    await frame(page);
    const b = (await appState(page)).scene.basis;
    expect(b.id).toBe('cardinal');
    expect(b.s).toEqual({ num: 1, den: 3 });
    await page.fill('#basis-s', '0');
    await page.press('#basis-s', 'Enter');
    expect(await text(page, 'basis-error')).toContain('s: 0 makes both tangents zero');
    expect((await appState(page)).scene.basis.s).toEqual({ num: 1, den: 3 });
    await page.selectOption('#basis-select', 'hermite');
    await page.evaluate(() =>
      window.hermiteLab?.store.dispatch({ type: 'spline', edit: { type: 'addKnot', at: [1.8, -1] } }),
    );
    await openWorkspace(page, 'bases'); // a third knot opened the Spline workspace
    await page.selectOption('#basis-select', 'bezier');
    await frame(page);
    expect(await text(page, 'basis-error')).toContain('Other bases show one segment');
    expect((await appState(page)).scene.basis.id).toBe('hermite');
    expect(await page.inputValue('#basis-select')).toBe('hermite');
    await page.context().close();
  });

  it('PageDown with the menu focused steps the lecture and leaves the basis alone', async () => {
    const page = await openApp(e);
    await page.selectOption('#basis-select', 'bezier');
    await page.focus('#basis-select');
    await page.keyboard.press('PageDown');
    const s = await appState(page);
    expect(s.step).toBe(1);
    await page.keyboard.press('PageUp'); // step 1 is the first; Explore via its button
    await page.click('#step-explore');
    await frame(page);
    expect((await appState(page)).step).toBe(0);
    // the lecture showed Hermite (its step's first frame typesets its maths: wait for it)
    await page.waitForFunction(() => document.querySelector<HTMLSelectElement>('#basis-select')?.value === 'hermite');
    expect((await appState(page)).scene.basis.id).toBe('hermite');
    await page.context().close();
  });
});

describe('the typed matrix', () => {
  it('a singular matrix shows the sentence, marks the field and keeps the last good one', async () => {
    const page = await openApp(e);
    const cell = page.getByRole('textbox', { name: 'M row 4, column 1' });
    await cell.fill('0'); // row 4 of the Hermite matrix is [1 0 0 0]: now all zeros
    await frame(page);
    expect(await text(page, 'custom-error')).toContain('M is singular');
    expect(await cell.getAttribute('aria-invalid')).toBe('true');
    expect((await appState(page)).scene.basis.id).toBe('hermite');
    await cell.fill('1/x');
    expect(await text(page, 'custom-error')).toContain('M row 4, column 1');
    await page.locator('#custom-panel').screenshot({ path: 'tests/artifacts/bases/custom-singular.png' });
    await page.context().close();
  });

  it('a valid matrix becomes the basis at once and the drawn curve changes', async () => {
    const page = await openApp(e);
    const before = await canvasShot(page);
    const pt = await text(page, 'pt');
    await page.getByRole('textbox', { name: 'M row 3, column 3' }).fill('-1/2');
    await frame(page);
    await frame(page);
    const s = (await appState(page)).scene;
    expect(s.basis.id).toBe('custom');
    expect(s.basis.entries[10]).toBe('-0.5');
    expect(await text(page, 'custom-error')).toBe('');
    expect(await text(page, 'pt')).not.toBe(pt);
    expect(differingBytes(before, await canvasShot(page))).toBeGreaterThan(1000);
    expect(await page.inputValue('#basis-select')).toBe('custom');
    expect(await page.locator('#basis-props').textContent()).toContain('p′(0) = ');
    await page.context().close();
  });

  it('a cell forgives what the Geometry table does: “–” (en dash) or “−” for minus, a decimal comma, a leading +', async () => {
    const page = await openApp(e);
    const cell = page.getByRole('textbox', { name: 'M row 3, column 3' });
    for (const [typed, entry] of [
      ['\u20132', '-2'],
      ['\u22121/2', '-0.5'],
      ['2,5', '2.5'],
      ['+3', '3'],
    ] as const) {
      await cell.fill(typed);
      await frame(page);
      expect(await text(page, 'custom-error'), typed).toBe('');
      expect((await appState(page)).scene.basis.entries[10], typed).toBe(entry);
    }
    await page.context().close();
  });
});

describe('the conventions toggle', () => {
  it('rewrites the typeset matrix (rows reversed) but not the link', async () => {
    const page = await openApp(e);
    await page.selectOption('#basis-select', 'bezier');
    await frame(page);
    await page.waitForFunction(() => location.hash.includes('basis=bezier'));
    const link = await page.evaluate(() => location.hash);
    const typesetBefore = await shownText(page, 'matrix-tex');
    await page.selectOption('#basis-convention', 'reversed');
    await frame(page);
    const spoken = await shownText(page, 'matrix-text');
    expect(spoken).toContain('row 1, t, t squared, t cubed, times M prime times G');
    expect(spoken).toContain(
      '4 by 4: row 1: 1, 0, 0, 0; row 2: minus 3, 3, 0, 0; row 3: 3, minus 6, 3, 0; row 4: minus 1, 3, minus 3, 1',
    );
    expect(await shownText(page, 'matrix-tex')).not.toBe(typesetBefore);
    expect(await shownText(page, 'matrix-tex')).toContain('M′');
    // The link is written (debounced) after edits, and the toggle is not one. A sentinel edit after
    // it (t moves) is written by the same debounce: once its link is in the address, anything the
    // toggle had put in the link would be there too, so the link may differ only in t.
    // (reading the matrix panel showed the Hermite workspace, which the link names while it shows)
    await page.waitForFunction((l) => location.hash === l, link);
    const u = await page.evaluate(() => {
      const store = window.hermiteLab?.store;
      if (!store) throw new Error('no app');
      const next = store.state.scene.u < 0.5 ? 0.75 : 0.25;
      store.dispatch({ type: 'setU', u: next });
      return next;
    });
    await page.waitForFunction((before) => location.hash !== before, link);
    const changed = (await page.evaluate(() => location.hash)).split('&').filter((kv) => !link.split('&').includes(kv));
    expect(changed).toEqual([`t=${u}`]);
    await page.selectOption('#basis-convention', 'column');
    await frame(page);
    expect(await shownText(page, 'matrix-text')).toContain('G transposed');
    await openWorkspace(page, 'hermite'); // the matrix form's own workspace
    await page.locator('#matrix-panel').screenshot({ path: 'tests/artifacts/bases/bezier-column.png' });
    await openWorkspace(page, 'bases'); // the convention menu lives with the basis menu
    await page.selectOption('#basis-convention', 'lecture');
    await page.context().close();
  });
});

describe('layout of the basis panels', () => {
  for (const [w, h] of [
    [1024, 768],
    [1920, 1080],
  ] as const)
    for (const projector of [false, true])
      it(`${w}×${h}${projector ? ', projector' : ''}: nothing cut off, no horizontal scroll`, async () => {
        const page = await openApp(e, projector ? '#projector=1' : '', { width: w, height: h });
        await page.selectOption('#basis-select', 'bspline');
        await frame(page);
        for (const [id, workspace] of [
          ['basis-panel', 'bases'],
          ['custom-panel', 'bases'],
          ['matrix-panel', 'hermite'],
          ['coef-panel', 'hermite'],
          ['forms-panel', 'forms'],
        ] as const) {
          await openWorkspace(page, workspace); // each panel is laid out in its own workspace
          await page.evaluate((id) => document.getElementById(id)?.scrollIntoView(), id);
          await frame(page);
          const problems = await page.evaluate((id) => {
            const out: string[] = [];
            const root = document.scrollingElement ?? document.documentElement;
            if (root.scrollWidth > innerWidth + 1) out.push(`page scrolls horizontally (${root.scrollWidth})`);
            const panel = document.getElementById(id);
            if (!panel || panel.getClientRects().length === 0) return [`${id} is not shown`];
            const side = document.getElementById('panels')?.getBoundingClientRect();
            for (const el of [panel, ...panel.querySelectorAll<HTMLElement>('*')]) {
              // KaTeX's stretchy brackets are wide SVGs clipped by their own boxes, by design
              if (el.closest('.sr-only, svg') || el.getClientRects().length === 0) continue;
              const cs = getComputedStyle(el);
              if (cs.overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 1)
                out.push(`${id}: ${el.tagName}.${el.className} overflows (${el.scrollWidth} > ${el.clientWidth})`);
              const r = el.getBoundingClientRect();
              if (side && r.width > 0 && (r.right > side.right + 1 || r.left < side.left - 1))
                out.push(`${id}: ${el.tagName}.${el.className} leaves the column (${r.left}–${r.right})`);
            }
            return out;
          }, id);
          expect(problems).toEqual([]);
          await page.screenshot({
            path: `tests/artifacts/bases/${id}-${w}x${h}${projector ? '-projector' : ''}.png`,
          });
        }
        await page.context().close();
      });
});
