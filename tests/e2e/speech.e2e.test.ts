/**
 * A screen-reader pass on the production build: every lecture step's equation, the matrix form
 * and the coefficients are in Chromium's accessibility tree as sentences with the live numbers,
 * in reading order (title, sentence, equation), once each; after a drag they carry the new
 * numbers, but nothing rewrote them while the pointer was still moving.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { basisAt, coefficients, curvePoint, HERMITE_MATRIX, LERP_MATRIX } from '../../src/math/hermite';
import { stepAt } from '../../src/model/lessons/lecture';
import { spokenNumber } from '../../src/model/lessons/speechWords';
import { knotTangents, measureJoin } from '../../src/model/spline/spline';
import { appState, type E2E, handleOnPage, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const say2 = (v: number) => spokenNumber(v, 2);
const say3 = (v: number) => spokenNumber(v, 3);

/** What step n's equation must say, with the numbers of the scene now on screen. */
async function expectedPhrases(page: Page, n: number): Promise<string[]> {
  const { scene } = await appState(page);
  const g = scene.geometry;
  const t = scene.t;
  const p = curvePoint(g, t, n === 1 ? LERP_MATRIX : HERMITE_MATRIX);
  const c = coefficients(g, HERMITE_MATRIX);
  const h = basisAt(t, HERMITE_MATRIX);
  const signed = (v: number) => (say3(v).startsWith('minus') ? say3(v) : `plus ${say3(v)}`);
  switch (n) {
    case 1:
      return [
        `p of 0 equals p zero, equals (${say2(g.p0[0])}, ${say2(g.p0[1])})`,
        `equals 1 minus ${say3(t)}, times ${say2(g.p0[0])}, plus ${say3(t)} times ${say2(g.p1[0])}; equals ${say2(p[0])}`,
      ];
    case 2:
      return [`p prime of 0 equals p prime zero, equals (${say2(g.dp0[0])}, ${say2(g.dp0[1])})`];
    case 3:
      return [`y prime of 1 equals y prime one, equals ${say2(g.dp1[1])}`];
    case 4:
      return [`x of t equals ${say2(c.x[0] ?? 0)} t cubed, plus`, `x of ${say3(t)} equals ${say2(p[0])}`];
    case 5:
      return [
        `A equals 2 x zero, minus 2 x one, plus x prime zero, plus x prime one; equals 2 times ${say2(g.p0[0])}, minus 2 times ${say2(g.p1[0])}`,
        `D equals x zero, equals ${say2(c.x[3] ?? 0)}`,
      ];
    case 6:
      return [`p of ${say3(t)} equals (${say2(p[0])}, ${say2(p[1])})`];
    case 7:
      return [
        'Hermite matrix M, 4 by 4: row 1: 2, minus 2, 1, 1; row 2: minus 3, 3, minus 2, minus 1; row 3: 0, 0, 1, 0; row 4: 1, 0, 0, 0',
        `row 1, p zero: ${say2(g.p0[0])}, ${say2(g.p0[1])}`,
      ];
    default:
      return [
        `p of ${say3(t)} equals ${say3(h[0])} p zero, ${signed(h[1])} p one, ${signed(h[2])} p prime zero, ${signed(h[3])} p prime one`,
      ];
  }
}

/** The text nodes Chromium's accessibility tree holds under `selector`, in tree order. */
async function axTexts(page: Page, selector: string): Promise<string[]> {
  const cdp = await page.context().newCDPSession(page);
  const { root } = await cdp.send('DOM.getDocument', { depth: 0 });
  const { nodeId } = await cdp.send('DOM.querySelector', { nodeId: root.nodeId, selector });
  const { nodes } = await cdp.send('Accessibility.queryAXTree', { nodeId, role: 'StaticText' });
  await cdp.detach();
  return nodes.filter((x) => !x.ignored).map((x) => String(x.name?.value ?? ''));
}

describe('maths for assistive tech', () => {
  it('a screen-reader pass of the whole lecture hears each step’s equation with its live numbers', async () => {
    const page = await openApp(e, '#step=1');
    for (let n = 1; n <= 8; n++) {
      if (n > 1) {
        await page.click('#step-next');
        await page.waitForFunction((k) => document.getElementById('step-indicator')?.textContent === `${k} / 8`, n);
      }
      const phrases = await expectedPhrases(page, n);
      // Playwright's view of the accessibility tree …
      const snapshot = await page.locator('#step-panel').ariaSnapshot();
      for (const phrase of phrases) expect(snapshot, `step ${n}`).toContain(phrase);
      // … and Chromium's own: title, sentence, then the equation, each once (the typeset maths
      // is aria-hidden, so nothing is read twice)
      const texts = await axTexts(page, '#step-panel');
      const all = texts.join('\n');
      const at = (s: string) => texts.findIndex((x) => x.includes(s));
      const step = stepAt(n);
      expect(at(step.title), `step ${n} title`).toBeGreaterThanOrEqual(0);
      expect(at(step.say), `step ${n} sentence`).toBeGreaterThan(at(step.title));
      // between the sentence and the button: this step's sentences, no other step's
      const button = texts.indexOf('Read the equation');
      expect(button - at(step.say) - 1, `step ${n} sentences`).toBe(step.speech(HERMITE_MATRIX).lines.length);
      for (const phrase of phrases) {
        expect(at(phrase), `step ${n}: ${phrase}`).toBeGreaterThan(at(step.say));
        expect(at(phrase), `step ${n}: ${phrase}`).toBeLessThan(button);
        expect(all.split(phrase).length - 1, `step ${n} says it once`).toBe(1);
      }
    }
    await page.context().close();
  });

  it('the clicker goes on from the lecture into the splines lesson, and each splines step is heard with its numbers', async () => {
    const page = await openApp(e, '#step=8');
    expect(await page.textContent('#step-next')).toBe('Next: Splines ▶');
    for (let n = 9; n <= 15; n++) {
      await page.keyboard.press('PageDown');
      await page.waitForFunction(
        (k) => document.getElementById('step-indicator')?.textContent === `Splines ${k} / 7`,
        n - 8,
      );
      const { scene } = await appState(page);
      const sp = scene.spline;
      const k = sp.knots;
      const pt = (p: readonly [number, number] | undefined) => `(${say2(p?.[0] ?? 0)}, ${say2(p?.[1] ?? 0)})`;
      const m = knotTangents(sp).outs[1];
      const phrase = [
        `the join p 1 equals ${pt(k[1]?.p)}`,
        `the jump in p prime is ${say3(measureJoin(sp, 1)?.c1 ?? Number.NaN)}`,
        `equals one half of ${pt(k[2]?.p)} minus ${pt(k[0]?.p)}; equals ${pt(m)}, the in and the out tangent`,
        `c equals ${say2(0.5)}`,
        `c equals ${say2(0.8)}`,
        // the cusp step opens at t = ½, where p′ is zero
        `the speed, the length of p prime of t, is ${say2(0)}, at t equal to ${say3(0.5)}`,
        `out 1 equals d times m, equals ${pt(m)}`,
      ][n - 9];
      const texts = (await axTexts(page, '#step-panel')).join('\n');
      expect(texts, `step ${n}`).toContain(stepAt(n).title);
      expect(texts, `step ${n}`).toContain(phrase);
      expect(await page.locator('#step-panel').ariaSnapshot(), `step ${n}`).toContain(phrase ?? '');
    }
    await page.context().close();
  });

  it('Explore’s matrix and coefficient panels read the Hermite matrix row by row and A–D', async () => {
    const page = await openApp(e);
    const { scene } = await appState(page);
    const c = coefficients(scene.geometry, HERMITE_MATRIX);
    const matrix = await page.locator('#matrix-panel').ariaSnapshot();
    expect(matrix).toContain(
      'Hermite matrix M, 4 by 4: row 1: 2, minus 2, 1, 1; row 2: minus 3, 3, minus 2, minus 1; row 3: 0, 0, 1, 0; row 4: 1, 0, 0, 0',
    );
    expect(matrix).toContain(`row 1, p zero: ${say2(scene.geometry.p0[0])}, ${say2(scene.geometry.p0[1])}`);
    const coef = await page.locator('#coef-panel').ariaSnapshot();
    expect(coef).toContain(`row A: ${say2(c.x[0] ?? 0)}, ${say2(c.y[0] ?? 0)}; row B: ${say2(c.x[1] ?? 0)}`);
    expect(coef).toContain('A x equals 2 x zero, minus 2 x one, plus x prime zero, plus x prime one; equals 2 times');
    await page.context().close();
  });

  it('a drag rewrites the spoken equation once, when it ends, never during it', async () => {
    const page = await openApp(e, '#step=7');
    await page.evaluate(() => {
      const w = window as unknown as { speechMutations: number };
      w.speechMutations = 0;
      const host = document.getElementById('step-text');
      if (!host) throw new Error('no #step-text');
      new MutationObserver((records) => {
        w.speechMutations += records.length;
      }).observe(host, { subtree: true, childList: true, characterData: true });
    });
    const mutations = () => page.evaluate(() => (window as unknown as { speechMutations: number }).speechMutations);
    const typesetX = () => page.textContent('#step-tex > div:not([hidden]) [data-edit="p0.x"]');
    const before = await typesetX();
    const [x, y] = await handleOnPage(page, 'p0');
    await page.mouse.move(x, y);
    await page.mouse.down();
    const seen = new Set<string | null>();
    for (let i = 1; i <= 8; i++) {
      await page.mouse.move(x + 12 * i, y - 6 * i, { steps: 2 });
      // let frames run: the typeset numbers follow the pointer…
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      seen.add(await typesetX());
      // … the spoken ones wait (past the throttle too: a drag is never spoken frame by frame)
      expect(await mutations(), `move ${i}`).toBe(0);
    }
    await page.waitForTimeout(600);
    expect(await mutations(), 'held still, still dragging').toBe(0);
    expect(seen.size, 'the typeset numbers changed during the drag').toBeGreaterThan(3);
    await page.mouse.up();
    const after = (await appState(page)).scene.geometry.p0;
    expect(say2(after[0])).not.toBe(before);
    const phrase = `row 1, p zero: ${say2(after[0])}, ${say2(after[1])}`;
    await page.waitForFunction((s) => document.getElementById('step-text')?.textContent?.includes(s), phrase);
    expect(await page.locator('#step-panel').ariaSnapshot()).toContain(phrase);
    // one write: at most one mutation per sentence of the step
    const written = await mutations();
    expect(written).toBeGreaterThan(0);
    expect(written).toBeLessThanOrEqual(await page.locator('#step-text > div:not([hidden]) > p').count());
    await page.context().close();
  });

  it('“Read the equation” announces the current step through a polite status, on request', async () => {
    const page = await openApp(e, '#step=7');
    expect(await page.getAttribute('#step-announce', 'aria-live')).toBe('polite');
    expect(await page.textContent('#step-announce')).toBe('');
    await page.focus('#step-read');
    // a keyboard reaches it, and then a sighted keyboard user sees it too
    expect((await page.locator('#step-read').boundingBox())?.width ?? 0).toBeGreaterThan(40);
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => (document.getElementById('step-announce')?.textContent ?? '') !== '');
    const said = (await page.textContent('#step-announce')) ?? '';
    expect(said).toContain('row 1: 2, minus 2, 1, 1');
    // exactly the sentences in the tree, read in one go
    const sentences = await page.$$eval('#step-text > div:not([hidden]) > p', (ps) => ps.map((p) => p.textContent));
    expect(said).toBe(sentences.join(' '));
    await page.context().close();
  });
});
