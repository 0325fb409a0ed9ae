/**
 * Figures for slides and handouts in the production build: "Save SVG" and "Save plots SVG"
 * download standalone SVG that the browser parses and draws, "Copy TikZ" copies the document,
 * and printing (Chromium’s PDF) gives one page for the current step and one per step of its lesson for all steps.
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { appState, type E2E, exportItem, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/** Parse an SVG in the page: its curves, label texts and its size when drawn as an image. */
const inspectSvg = (page: Page, svg: string) =>
  page.evaluate(async (text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const img = new Image();
    img.src = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
    await img.decode();
    return {
      error: doc.getElementsByTagName('parsererror').length,
      root: doc.documentElement.localName,
      curves: doc.querySelectorAll('path.curve').length,
      basis: doc.querySelectorAll('path[class^="basis "]').length,
      labels: Array.from(doc.querySelectorAll('text.label'), (t) => t.textContent),
      size: [img.naturalWidth, img.naturalHeight],
    };
  }, svg);

/** Pages of a PDF made by Chromium (each page object is `/Type /Page`). */
const pdfPages = (pdf: Buffer) => (pdf.toString('latin1').match(/\/Type\s*\/Page(?![s\w])/g) ?? []).length;

/**
 * Press a print button without the dialog (window.print is stubbed to count calls), run `inspect`
 * on the page in print media, then make the PDF (Chromium fires beforeprint/afterprint around it).
 */
async function printPdf<T>(page: Page, button: string, inspect: () => Promise<T>) {
  await page.evaluate(() => {
    const w = window as unknown as { printCalls: number };
    w.printCalls = 0;
    window.print = () => {
      w.printCalls++;
    };
  });
  await (await exportItem(page, button.slice(1))).click();
  await page.emulateMedia({ media: 'print' });
  const seen = await inspect();
  const pdf = await page.pdf({ format: 'A4', printBackground: true });
  await page.emulateMedia({ media: 'screen' });
  const calls = await page.evaluate(() => (window as unknown as { printCalls: number }).printCalls);
  return { pdf, calls, seen };
}

describe('figures', () => {
  it('Save SVG downloads the canvas view: a standalone SVG with the curve and its labels', async () => {
    const page = await openApp(e);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      (await exportItem(page, 'export-svg')).click(),
    ]);
    expect(download.suggestedFilename()).toBe('hermite-lab.svg');
    const svg = readFileSync(await download.path(), 'utf8');
    const r = await inspectSvg(page, svg);
    expect(r.error).toBe(0);
    expect(r.root).toBe('svg');
    expect(r.curves).toBe(1);
    expect(r.labels.sort()).toEqual(['p(t)', 'p₀', 'p₁', 'p′₀', 'p′₁'].sort());
    const canvas = await page.evaluate(() => {
      const c = document.getElementById('canvas') as HTMLCanvasElement;
      return [c.clientWidth, c.clientHeight];
    });
    expect(r.size).toEqual(canvas); // CSS px of the canvas view
    await page.context().close();
  });

  it('Save plots SVG downloads both plots, the basis functions as four curves', async () => {
    const page = await openApp(e);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      (await exportItem(page, 'export-plots-svg')).click(),
    ]);
    expect(download.suggestedFilename()).toBe('hermite-lab-plots.svg');
    const r = await inspectSvg(page, readFileSync(await download.path(), 'utf8'));
    expect(r.error).toBe(0);
    expect(r.basis).toBe(4);
    expect(r.size[0]).toBeGreaterThan(600);
    await page.context().close();
  });

  it('Copy TikZ puts a standalone tikzpicture on the clipboard', async () => {
    const page = await openApp(e);
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: e.url });
    await (await exportItem(page, 'copy-tikz')).click();
    await page.waitForFunction(() => document.getElementById('notice')?.textContent?.includes('TikZ'));
    expect(await page.textContent('#notice')).toBe('TikZ copied to the clipboard.');
    const tex = await page.evaluate(() => navigator.clipboard.readText());
    expect(tex).toContain('\\documentclass[tikz,border=0pt]{standalone}');
    expect(tex).toContain('\\begin{tikzpicture}');
    expect(tex).toMatch(/\.\. controls \([\d.]+,[\d.]+\) and/);
    expect(tex.trim().endsWith('\\end{document}')).toBe(true);
    await page.context().close();
  });

  it('without a clipboard, Copy TikZ shows its text in a named box; until then no stray "Text to copy" is read out', async () => {
    const page = await openApp(e);
    const session = page.getByRole('complementary', { name: 'Lecture panels' });
    expect(await session.ariaSnapshot()).not.toContain('Text to copy');
    await page.evaluate(() => {
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new Error('no clipboard')) },
      });
    });
    await (await exportItem(page, 'copy-tikz')).click();
    const box = page.getByRole('textbox', { name: 'Text to copy' });
    await box.waitFor();
    expect(await box.inputValue()).toContain('\\begin{tikzpicture}');
    expect(await page.textContent('#notice')).toContain('select and copy it from the box below');
    await page.context().close();
  });

  it('Print step prints one page: the step title, its equations and the curve as SVG; no chrome', async () => {
    const page = await openApp(e, '#step=3');
    expect((await appState(page)).step).toBe(3);
    const { pdf, calls, seen } = await printPdf(page, '#print-step', () =>
      page.evaluate(() => {
        const sheet = document.getElementById('print-sheet');
        const shown = (el: Element | null) => !!el && getComputedStyle(el).display !== 'none';
        return {
          sheet: shown(sheet),
          app: shown(document.getElementById('app')),
          title: sheet?.querySelector('.print-page__title')?.textContent,
          tex: sheet?.querySelectorAll('.print-page__tex .katex').length,
          curve: sheet?.querySelectorAll('svg.print-page__figure path.curve').length,
          figureHeight: sheet?.querySelector('svg.print-page__figure')?.getBoundingClientRect().height ?? 0,
        };
      }),
    );
    expect(calls).toBe(1);
    expect(pdfPages(pdf)).toBe(1);
    expect(seen.sheet).toBe(true);
    expect(seen.app).toBe(false);
    expect(seen.title).toBe(await page.textContent('#step-title'));
    expect(seen.tex).toBe(1);
    expect(seen.curve).toBe(1);
    expect(seen.figureHeight).toBeGreaterThan(100);
    // afterprint (fired around the PDF) empties the sheet
    expect(await page.locator('#print-sheet > *').count()).toBe(0);
    await page.context().close();
  });

  it('Print all steps prints eight pages, one per step, each with its title and figure', async () => {
    const page = await openApp(e);
    const { pdf, seen: pages } = await printPdf(page, '#print-all', () =>
      page.evaluate(() =>
        Array.from(document.querySelectorAll('#print-sheet .print-page'), (p) => ({
          step: p.getAttribute('data-step'),
          title: p.querySelector('.print-page__title')?.textContent ?? '',
          curves: p.querySelectorAll('path.curve').length,
        })),
      ),
    );
    expect(pdfPages(pdf)).toBe(8);
    expect(pages.map((p) => p.step)).toEqual(['1', '2', '3', '4', '5', '6', '7', '8']);
    for (const p of pages) {
      expect(p.title.length).toBeGreaterThan(0);
      expect(p.curves).toBe(1);
    }
    expect(new Set(pages.map((p) => p.title)).size).toBe(8);
    await page.context().close();
  });

  it('in a later lesson the pages are headed as the screen counts, and Print all steps prints that lesson', async () => {
    const page = await openApp(e, '#step=repeated-lerp');
    const one = await printPdf(page, '#print-step', () =>
      page.evaluate(() => document.querySelector('#print-sheet .print-page__indicator')?.textContent),
    );
    expect(one.seen).toBe(await page.textContent('#step-indicator'));
    expect(one.seen).toBe('Other bases 3 / 7');
    const all = await printPdf(page, '#print-all', () =>
      page.evaluate(() =>
        Array.from(document.querySelectorAll('#print-sheet .print-page__indicator'), (p) => p.textContent),
      ),
    );
    expect(pdfPages(all.pdf)).toBe(7);
    expect(all.seen).toEqual([1, 2, 3, 4, 5, 6, 7].map((k) => `Other bases ${k} / 7`));
    await page.context().close();
  });

  it('Ctrl+P (beforeprint) fills the sheet with the current step', async () => {
    const page = await openApp(e, '#step=2');
    // What the sheet holds once the app's beforeprint listener ran (listeners run in order).
    await page.evaluate(() => {
      window.addEventListener('beforeprint', () => {
        const pages = document.querySelectorAll('#print-sheet .print-page');
        document.body.dataset.printed = Array.from(pages, (p) => p.getAttribute('data-step')).join(',');
      });
    });
    await page.emulateMedia({ media: 'print' });
    expect(pdfPages(await page.pdf({ format: 'A4' }))).toBe(1);
    expect(await page.evaluate(() => document.body.dataset.printed)).toBe('2');
    await page.context().close();
  });
});
