/**
 * Legible from the back row, nothing cut off: for every step of both lessons × {normal, projector} ×
 * {1920×1080, 1400×862, 1366×768, 1024×768} on the production build —
 *   • no element's content overflows its box (no horizontal scroll anywhere, nothing clipped, no
 *     maths box that scrolls vertically);
 *   • no two labels overlap (canvas labels, axis numbers, the arrow note, plot labels);
 *   • the canvas keeps its place and size from step to step;
 *   • in projector mode every text a class reads is ≥ 24 px at 1920×1080 (scaled in proportion,
 *     min(w/1920, h/1080), in smaller windows),
 *     a formula judged by its size (its sub- and superscripts with it), and plot strokes are ≥ 4 px.
 * Screenshots of every projector step at 1024×768 are kept in tests/artifacts/projector-1024/.
 */
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { LAST_STEP } from '../../src/model/lessons/lecture';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
  mkdirSync('tests/artifacts/projector-1024', { recursive: true });
});
afterAll(async () => {
  await e.close();
});

/** Every problem on the page as a sentence (empty when the layout is right). */
function layoutProblems(page: Page, projector: boolean) {
  return page.evaluate((projector) => {
    const problems: string[] = [];
    const W = innerWidth;
    const H = innerHeight;
    const name = (el: Element) =>
      `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${typeof el.className === 'string' && el.className ? `.${el.className.trim().split(/\s+/).join('.')}` : ''}`;
    const shown = (el: Element): el is HTMLElement =>
      el instanceof HTMLElement &&
      el.getClientRects().length > 0 &&
      !el.closest('.sr-only,[hidden],[aria-hidden="true"] .sr-only');
    const root = document.scrollingElement ?? document.documentElement;
    if (root.scrollWidth > W + 1) problems.push(`page scrolls horizontally (${root.scrollWidth} > ${W})`);
    if (root.scrollHeight > H + 1) problems.push(`page scrolls vertically (${root.scrollHeight} > ${H})`);
    const step = window.hermiteLab?.store.state.step ?? 0;
    // The label and handle layers clip what lies past the canvas edge by design (a handle's 44 px
    // focus ring); instead every handle's centre must be inside the canvas (an off-view handle is
    // shown at the edge), so focusing it can never scroll the stage.
    const canvasRect = (document.getElementById('canvas') as HTMLElement).getBoundingClientRect();
    for (const el of document.querySelectorAll<HTMLElement>('.handle')) {
      if (!shown(el)) continue;
      const r = el.getBoundingClientRect();
      const cx = r.left + r.width / 2;
      const cy = r.top + r.height / 2;
      if (cx < canvasRect.left || cx > canvasRect.right || cy < canvasRect.top || cy > canvasRect.bottom)
        problems.push(`handle ${el.dataset.handle} is outside the canvas`);
    }
    for (const el of document.querySelectorAll('#app *')) {
      if (!shown(el) || el.closest('.sr-only') || el.matches('.stage__view, .handles, .labels')) continue;
      const cs = getComputedStyle(el);
      if (cs.overflowX !== 'visible' && el.scrollWidth > el.clientWidth + 1)
        problems.push(`${name(el)} overflows horizontally (${el.scrollWidth} > ${el.clientWidth})`);
      const clipsY = cs.overflowY === 'hidden' || cs.overflowY === 'clip';
      const mustNotScroll = projector && step > 0 && el.id === 'panels';
      if ((clipsY || mustNotScroll) && el.scrollHeight > el.clientHeight + 1)
        problems.push(`${name(el)} cuts off or scrolls vertically (${el.scrollHeight} > ${el.clientHeight})`);
      // Maths boxes scroll sideways for wide maths only: a vertical overflow of a few px is a
      // scrollbar in Firefox (KaTeX's last row hanging below the box, 1400×862 projector).
      if (el.classList.contains('tex') && cs.overflowY !== 'visible' && el.scrollHeight > el.clientHeight + 1)
        problems.push(`${name(el)} scrolls vertically (${el.scrollHeight} > ${el.clientHeight})`);
      // A text outside the window is cut off — unless a scrolling column holds it (Explore's
      // side column scrolls vertically; a lecture step's must not, see above).
      const r = el.getBoundingClientRect();
      if (el.childElementCount === 0 && (el.textContent ?? '').trim() !== '' && r.width > 0) {
        const scroller = el.parentElement?.closest('#panels');
        const outY = !scroller && (r.top < -1 || r.bottom > H + 1);
        if (r.left < -1 || r.right > W + 1 || outY)
          problems.push(`${name(el)} “${el.textContent?.slice(0, 20)}” is outside the window`);
      }
    }
    // labels: canvas overlay, axis numbers, the note, and the plots' own label boxes
    type Box = { what: string; l: number; t: number; r: number; b: number };
    const boxes: Box[] = [];
    for (const el of document.querySelectorAll('.canvas-label, .axis-label, .stage__note')) {
      if (!shown(el)) continue;
      const r = el.getBoundingClientRect();
      boxes.push({
        what: `${name(el)} “${el.textContent?.slice(0, 16)}”`,
        l: r.left,
        t: r.top,
        r: r.right,
        b: r.bottom,
      });
    }
    for (const b of window.hermiteLab?.panels.labelBoxes() ?? [])
      boxes.push({ what: `plot label “${b.text}”`, l: b.left, t: b.top, r: b.left + b.width, b: b.top + b.height });
    for (let i = 0; i < boxes.length; i++)
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i];
        const b = boxes[j];
        if (!a || !b) continue;
        const w = Math.min(a.r, b.r) - Math.max(a.l, b.l);
        const h = Math.min(a.b, b.b) - Math.max(a.t, b.t);
        if (w > 1 && h > 1) problems.push(`${a.what} overlaps ${b.what}`);
      }
    if (projector) {
      const min = 24 * Math.min(H / 1080, W / 1920) - 0.25; // the design's 24 px, scaled to the window
      const readable =
        '.step__title, .step__say, .tex, .readout, .readout-label, .t-control__label, .canvas-label, .axis-label, .stage__note';
      for (const host of document.querySelectorAll(readable)) {
        if (!shown(host)) continue;
        const walker = document.createTreeWalker(host, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) {
          const parent = n.parentElement;
          if (
            !parent ||
            (n.textContent ?? '').replace(/[\s\u200b]/g, '') === '' ||
            !shown(parent) ||
            parent.closest('.katex-mathml')
          )
            continue;
          // typeset sub- and superscripts are judged by their formula's size (docs/teaching.md)
          const px = Number.parseFloat(getComputedStyle(parent.closest('.katex') ?? parent).fontSize);
          if (px < min)
            problems.push(
              `“${n.textContent?.trim().slice(0, 12)}” in ${name(host)} is ${px.toFixed(1)} px (< ${min.toFixed(1)})`,
            );
        }
      }
      for (const p of window.hermiteLab?.panels.plotStyles() ?? []) {
        if (!p.shown) continue;
        if (p.fontPx < min) problems.push(`${p.name} plot text is ${p.fontPx.toFixed(1)} px (< ${min.toFixed(1)})`);
        if (p.strokePx < 4) problems.push(`${p.name} plot strokes are ${p.strokePx} px (< 4)`);
      }
    }
    return [...new Set(problems)];
  }, projector);
}

const canvasBox = (page: Page) =>
  page.evaluate(() => {
    const r = (document.getElementById('canvas') as HTMLElement).getBoundingClientRect();
    return [Math.round(r.left), Math.round(r.top), Math.round(r.width), Math.round(r.height)].join(',');
  });

const SIZES = [
  [1920, 1080],
  [1400, 862],
  [1366, 768],
  [1024, 768],
] as const;

describe('layout of every step', () => {
  for (const [w, h] of SIZES) {
    for (const projector of [false, true]) {
      it(`${w}×${h} ${projector ? 'projector' : 'normal'}: nothing cut off, no overlaps${projector ? ', legible' : ''}, the canvas stays put`, async () => {
        const page = await openApp(e, projector ? '#projector=1' : '', { width: w, height: h });
        const problems: string[] = [];
        const canvases = new Set<string>();
        for (let step = 0; step <= LAST_STEP; step++) {
          await page.evaluate((n) => window.hermiteLab?.store.dispatch({ type: 'setStep', step: n }), step);
          // what a viewer sees once the step's maths is typeset (a step in another basis waits for
          // KaTeX's chunk, showing its TeX as text meanwhile) and its fonts have arrived
          await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
          await page.waitForFunction(() => document.querySelector('.tex-source') === null, null, { timeout: 60_000 });
          await page.evaluate(() => document.fonts.ready);
          await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
          for (const p of await layoutProblems(page, projector)) problems.push(`step ${step}: ${p}`);
          if (step > 0) canvases.add(await canvasBox(page));
          if (projector && w === 1024)
            await page.screenshot({ path: `tests/artifacts/projector-1024/step${step}.png` });
        }
        // the report is this run's: a passing case removes an earlier run's (stale reports misled)
        const report = `tests/artifacts/layout-${w}x${h}-${projector ? 'proj' : 'norm'}.txt`;
        if (problems.length > 0) writeFileSync(report, problems.join('\n'));
        else rmSync(report, { force: true });
        expect(problems).toEqual([]);
        expect([...canvases], 'the canvas jumps between steps').toHaveLength(1);
        await page.context().close();
        // twenty steps, each typeset and laid out: over a minute on two shared cores
      }, 240_000);
    }
  }
});

// The coordinate plot's x(t) and y(t) strips, CSS px: 40 is what a 1024×768 window can give each
// under its legend (the canvas keeps its height); a 10 px strip shows no curve at all.
const MIN_STRIP = 40;

describe('the strip of plots and the tab bar, no link', () => {
  // a 1366×768 laptop's strips were 32 px (the plots' row 24vh under two-line legends): as at 1024×768 now
  for (const [width, projector, min] of [
    [1024, false, MIN_STRIP],
    [1024, true, MIN_STRIP],
    [1366, false, 42],
  ] as const) {
    it(`${width}×768 ${projector ? 'projector' : 'normal'}: each coordinate strip is ≥ ${min} px, its legends are inside the plot, the tabs are one row`, async () => {
      const page = await openApp(e, projector ? '#projector=1' : '', { width, height: 768 });
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const m = await page.evaluate(() => {
        const plot = (document.getElementById('coord-plot') as HTMLElement).getBoundingClientRect();
        const labels = window.hermiteLab?.panels.labelBoxes() ?? [];
        return {
          strips: (window.hermiteLab?.panels.coordAreas() ?? []).map((a) => a.height),
          // the coordinate plot's labels (its legends and x(t), y(t)) that stick out of its canvas
          cut: labels
            .filter((b) => b.left >= plot.left - 0.5 && b.left < plot.right)
            .filter((b) => b.top < plot.top - 0.5 || b.top + b.height > plot.bottom + 0.5)
            .map((b) => b.text),
          tabRows: new Set(
            [...document.querySelectorAll('[role="tab"]')].map((t) => Math.round(t.getBoundingClientRect().top)),
          ).size,
        };
      });
      expect(m.strips).toHaveLength(2);
      for (const h of m.strips) expect(h).toBeGreaterThanOrEqual(min);
      expect(m.cut).toEqual([]);
      expect(m.tabRows).toBe(1);
      await page.context().close();
    });
  }
});
