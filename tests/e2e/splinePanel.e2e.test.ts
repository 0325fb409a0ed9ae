/**
 * The spline panel and the parameter u on the production build: a 4-knot centripetal link names
 * the slider "u" (0…3) and its outputs "p(u)", "p′(u)" with the CPU's values; the rule switched to
 * cardinal c = 0.5 through the UI writes the link and the formula shows `knotTangents`' numbers; a
 * manual knot set to C1 measures |Δp′| = 0; closing adds a segment; the lecture is untouched
 * (t, p(t), p′(t), no spline panel in its steps); the panel fits at 1024×768.
 */
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { formatNumber, formatPoint } from '../../src/model/core/format';
import { knotTangents, type Spline, splinePoint, splineTangent } from '../../src/model/spline/spline';
import { knotNumbers } from '../../src/model/spline/splineNumbers';
import { ruleFormula, slotTexts } from '../../src/model/spline/splineTex';
import { appState, type E2E, openApp, openWorkspace, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const LINK = '#knots=-1.5,0;-0.5,0.8;0.5,-0.8;1.5,0&rule=catmull-rom&alpha=0.5&u=1.25';
const spline = async (page: Page): Promise<Spline> => (await appState(page)).scene.spline;
const frames = (page: Page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
/** The numbers typeset in the spline formula, in slot order. */
const formulaNumbers = (page: Page) =>
  page.$$eval('#spline-tex [id^="sp-"]', (els) =>
    els.sort((a, b) => Number(a.id.slice(3)) - Number(b.id.slice(3))).map((el) => el.textContent ?? ''),
  );

describe('the parameter u and the spline panel', () => {
  it('names u, p(u), p′(u) in the accessibility tree with the CPU values, and the segment', async () => {
    const page = await openApp(e, LINK);
    const slider = page.getByRole('slider', { name: 'u', exact: true });
    expect(await slider.getAttribute('max')).toBe('3');
    expect(await slider.inputValue()).toBe('1.25');
    const s = await spline(page);
    expect(await page.getByRole('status', { name: 'p(u)', exact: true }).textContent()).toBe(
      formatPoint(splinePoint(s, 1.25)),
    );
    expect(await page.getByRole('status', { name: 'p′(u)', exact: true }).textContent()).toBe(
      formatPoint(splineTangent(s, 1.25)),
    );
    expect((await page.textContent('#t-value'))?.replace(/\s+/g, ' ')).toBe('segment 1, t = 0.250');
    const tree = await page.locator('.toolbar').ariaSnapshot();
    expect(tree).toContain('slider "u"');
    expect(tree).toContain('status "p(u)"');
    expect(tree).toContain('status "p′(u)"');
    expect(await page.isVisible('#spline-panel')).toBe(true);
    expect(await page.textContent('#spline-count')).toBe('4 knots, 3 segments');
    const panel = await page.locator('#spline-panel').ariaSnapshot();
    expect(panel).toContain('combobox "Tangent rule"');
    expect(panel).toContain('slider "α (parametrisation)"');
    expect(panel).toContain('checkbox "Closed curve"');
    expect(panel).toContain('button "Delete knot"');
    await page.context().close();
  });

  it('cardinal c = 0.5 through the UI: the link says so and the formula has knotTangents’ numbers', async () => {
    const page = await openApp(e, LINK);
    await page.selectOption('#spline-rule', 'cardinal');
    const tension = page.getByRole('textbox', { name: 'Tension c, exact value' });
    await tension.fill('0.5');
    await tension.press('Tab');
    await page.waitForFunction(() => /rule=cardinal/.test(location.hash) && /tension=0\.5(&|$)/.test(location.hash));
    const knot = page.getByRole('spinbutton', { name: 'Knot' });
    await knot.fill('1');
    await knot.press('Tab');
    await frames(page);
    const s = await spline(page);
    expect(s.rule).toEqual({ kind: 'cardinal', tension: 0.5 });
    const shown = await formulaNumbers(page);
    expect(shown).toEqual(slotTexts(ruleFormula(s, 1), knotNumbers(s, 1)));
    const out = knotTangents(s).outs[1] ?? [0, 0];
    // (1 − c)(p₂ − p₀)/2 with c = 0.5: typed out here, independent of the app's arithmetic
    expect(out[0]).toBeCloseTo((0.5 * (0.5 - -1.5)) / 2, 12);
    expect(shown.join(' ')).toContain(`${formatNumber(out[0])} ${formatNumber(out[1])}`);
    expect(shown).toContain('0.50'); // the tension itself
    expect(await page.textContent('#spline-formula-title')).toContain('knot 1');
    await page.context().close();
  });

  it('manual, knot 2 set to C1: its badge says C1 and |Δp′| = 0; closing adds a segment', async () => {
    const page = await openApp(e, LINK);
    await page.selectOption('#spline-rule', 'manual');
    const knot = page.getByRole('spinbutton', { name: 'Knot' });
    await knot.fill('2');
    await knot.press('Tab');
    // centripetal tangents baked in: G1 where the neighbouring chords differ in length
    await page.selectOption('#spline-join', 'C0');
    await page.selectOption('#spline-join', 'C1');
    await frames(page);
    expect((await spline(page)).knots[2]?.join).toBe('C1');
    const badge = (await page.textContent('#spline-badge')) ?? '';
    expect(badge).toContain('Knot 2: C1');
    expect(badge).toContain('|Δp′| = 0.000');
    const row = (await page.textContent('#spline-joins li[data-knot="2"]')) ?? '';
    expect(row).toContain('C1');
    expect(row).toContain('|Δp′| = 0.000');
    expect(await page.getAttribute('#spline-joins li[data-knot="2"]', 'aria-current')).toBe('true');
    await page.getByRole('checkbox', { name: 'Closed curve' }).check();
    await frames(page);
    expect(await page.getByRole('slider', { name: 'u', exact: true }).getAttribute('max')).toBe('4');
    expect(await page.textContent('#spline-count')).toBe('4 knots, 4 segments');
    expect(await page.locator('#spline-joins li').count()).toBe(4); // every knot has a join when closed
    await page.context().close();
  });

  it('typesets the formula once per rule: a parameter drag and knot moves only patch its numbers', async () => {
    const page = await openApp(e, `${LINK.replace('alpha=0.5', 'alpha=0.3')}`);
    // the formula is typeset when KaTeX arrives (openApp waits only for the matrix panel's)
    await page.waitForSelector('#spline-tex .katex', { state: 'attached' });
    await page.evaluate(() => document.querySelector('#spline-tex .katex')?.setAttribute('data-mark', 'first'));
    const before = await formulaNumbers(page);
    await page.evaluate(async () => {
      const app = window.hermiteLab;
      for (let k = 0; k < 10; k++) {
        app?.store.dispatch({
          type: 'spline',
          edit: { type: 'setRule', rule: { kind: 'catmull-rom', alpha: 0.3 + k / 20 } },
        });
        app?.store.dispatch({
          type: 'spline',
          edit: { type: 'setKnot', knot: 1, role: 'p', value: [-0.5, 0.8 + k / 50] },
        });
        app?.drawNow();
      }
    });
    expect(await page.getAttribute('#spline-tex .katex', 'data-mark')).toBe('first'); // the same typeset tree
    const after = await formulaNumbers(page);
    expect(after).not.toEqual(before);
    const s = await spline(page);
    expect(after).toEqual(slotTexts(ruleFormula(s, 0), knotNumbers(s, 0)));
    await page.context().close();
  });

  it('the moving point’s canvas label says p(u) on a spline, as the readouts do, and p(t) on one segment', async () => {
    const label = (page: Page) => page.textContent('.canvas-label[data-label="pt"]');
    const page = await openApp(e, '#knots=-1,0;0,1;1,0&rule=natural');
    expect(await label(page)).toBe('p(u)');
    await page.context().close();
    const one = await openApp(e);
    expect(await label(one)).toBe('p(t)');
    await one.context().close();
  });

  it('a parameter’s exact field reads what was pasted: “−0.5” (U+2212, as the panels write it) is −0.5', async () => {
    // A number field dropped the characters it does not know: U+2212 or "–" went, and −0.5 became
    // 0.5 without a word; "1,5e-2" became 15e-2.
    const page = await openApp(e, '#knots=0,0;1,1;2,0;3,1&rule=kb');
    await openWorkspace(page, 'spline');
    const field = page.locator('#spline-params .spline-param:not([hidden]) .spline-number').first();
    expect(await field.getAttribute('aria-label')).toBe('Tension T, exact value');
    for (const [pasted, tension] of [
      ['\u22120.5', -0.5],
      ['\u20130.25', -0.25],
      ['1,5e-2', -0.25], // refused with a sentence, not read as 15e-2: the tension stays
    ] as const) {
      await field.click();
      await page.keyboard.press('Control+a');
      await page.keyboard.insertText(pasted); // as a paste puts it in
      await page.keyboard.press('Enter');
      const rule = (await appState(page)).scene.spline.rule;
      expect(rule.kind === 'kb' ? rule.tension : Number.NaN, pasted).toBe(tension);
    }
    await page.context().close();
  });

  it('a knot number the field cannot read (1e400, "abc") is refused with a sentence that says so, and the selection stays', async () => {
    const page = await openApp(e, '#knots=-1.5,0;-0.5,0.8;0.5,-0.8;1.5,0&rule=catmull-rom');
    await openWorkspace(page, 'spline');
    const field = page.locator('#spline-knot');
    const selected = () => page.evaluate(() => window.hermiteLab?.store.state.selectedKnot);
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'selectKnot', knot: 2 }));
    const before = await selected();
    expect(before).toBe(2);
    for (const typed of ['1e400', 'abc', '7']) {
      await field.fill(typed === '7' ? '7' : '');
      if (typed !== '7') {
        await field.click();
        await page.keyboard.insertText(typed);
      }
      await field.press('Enter');
      await field.evaluate((el) => el.dispatchEvent(new Event('change', { bubbles: true })));
      const notice = (await page.textContent('#notice')) ?? '';
      expect(notice, typed).not.toMatch(/knot {2}/); // never a blank where the value goes
      expect(notice, typed).toMatch(
        typed === '7' ? /There is no knot 7 \(knots are 0 … 3\)/ : /not a knot number.*0 … 3/,
      );
      expect(await selected(), typed).toBe(before);
    }
    await page.context().close();
  });

  it('a refused delete (2 knots) says why in the notice and keeps the curve', async () => {
    const page = await openApp(e, '#knots=-1,0;1,0&rule=natural');
    await page.getByRole('button', { name: 'Delete knot' }).click();
    expect(await page.textContent('#notice')).toContain('at least 2 knots');
    expect((await spline(page)).knots).toHaveLength(2);
    await page.context().close();
  });

  it('the lecture is unchanged: t, p(t), p′(t), and no spline panel in steps 1–8', async () => {
    const page = await openApp(e, '#step=7');
    expect(await page.getByRole('slider', { name: 't', exact: true }).getAttribute('max')).toBe('1');
    expect(await page.getByRole('status', { name: 'p(t)', exact: true }).count()).toBe(1);
    expect(await page.getByRole('status', { name: 'p′(t)', exact: true }).count()).toBe(1);
    expect(await page.textContent('#t-value')).toBe('0.300');
    expect(await page.isVisible('#spline-panel')).toBe(false);
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'setStep', step: 0 }));
    await frames(page);
    // Explore with the lecture's one segment shows no spline controls until they are asked for
    expect(await page.isVisible('#spline-panel')).toBe(false);
    await openWorkspace(page, 'spline');
    expect(await page.isVisible('#spline-panel')).toBe(true);
    await page.context().close();
  });

  it('fits at 1024×768: nothing in the panel or the toolbar overflows or leaves the window', async () => {
    const page = await openApp(e, `${LINK}&rule=kb&tension=0.2&bias=-0.3&continuity=0.4`, { width: 1024, height: 768 });
    await page.evaluate(() => document.fonts.ready);
    await frames(page);
    const problems = await page.evaluate(() => {
      const out: string[] = [];
      const root = document.scrollingElement ?? document.documentElement;
      if (root.scrollWidth > innerWidth + 1) out.push(`page scrolls horizontally (${root.scrollWidth})`);
      const side = document.getElementById('panels')?.getBoundingClientRect();
      for (const el of document.querySelectorAll<HTMLElement>('#spline-panel *, .toolbar *')) {
        if (el.getClientRects().length === 0 || el.closest('.sr-only')) continue;
        const cs = getComputedStyle(el);
        if (cs.overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 1)
          out.push(`${el.id || el.className} overflows (${el.scrollWidth} > ${el.clientWidth})`);
        const r = el.getBoundingClientRect();
        if (r.right > innerWidth + 1 || (side && el.closest('#spline-panel') && r.right > side.right + 1))
          out.push(`${el.id || el.className} sticks out (${r.right})`);
      }
      return out;
    });
    expect(problems).toEqual([]);
    await page.context().close();
  });
});
