/**
 * The maths typeset at build time (docs/performance.md, "Maths typeset at build time") in real
 * Chromium: the first page and the Hermite lesson typeset from the tables (Explore's, and the
 * lessons', which the harness has loaded) without asking for KaTeX's chunk; the tables' markup
 * builds the very DOM `katex.render` builds; maths outside them shows its TeX as text until KaTeX
 * has loaded and typeset it.
 */

import EXPLORE_TABLE from 'virtual:tex-table';
import LESSON_TABLE from 'virtual:tex-table-lessons';
import katex from 'katex';
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../src/app/compose';
import { registeredChoice } from '../../src/model/bases/basisChoice';
import { basisMatrixFormTex } from '../../src/model/bases/basisPanelTex';
import { TEX_OPTIONS, texKey } from '../../src/model/core/texKey';
import { lessonById } from '../../src/model/lessons/lecture';
import { exploreCatalog, lessonCatalog, texCatalog } from '../../src/model/lessons/texCatalog';
import { katexReady, katexRequested, tableTex } from '../../src/ui/kit/texPanel';
import { mountApp } from './appHarness';
import { frames } from './glHelpers';

/** Both tables, as the page has them once the lessons' has arrived. */
const TEX_TABLE: Readonly<Record<string, string>> = { ...EXPLORE_TABLE, ...LESSON_TABLE };

let app: App | null = null;
afterEach(() => {
  app?.dispose();
  app = null;
});

/**
 * The same tree with every style attribute written as the browser writes it (KaTeX's DOM sets
 * style properties, its markup writes the attribute) and without empty class attributes (its DOM
 * sets `className = ""` where its markup leaves the attribute out: no class either way) or an
 * svg's xmlns attribute (its markup writes it; its DOM makes the element in that namespace).
 */
function normalised(host: HTMLElement): HTMLElement {
  for (const el of host.querySelectorAll<HTMLElement>('[style]')) el.setAttribute('style', el.style.cssText);
  for (const el of host.querySelectorAll('[class=""]')) el.removeAttribute('class');
  for (const el of host.querySelectorAll('svg')) el.removeAttributeNS('http://www.w3.org/2000/xmlns/', 'xmlns');
  return host;
}

/** Where two trees first differ (null when they are equal), for the failure message. */
function firstDifference(a: Node, b: Node): string | null {
  if (a.nodeName !== b.nodeName || (a as Element).namespaceURI !== (b as Element).namespaceURI)
    return `${a.nodeName} vs ${b.nodeName}`;
  if (a instanceof Element && b instanceof Element) {
    const attrs = (e: Element) =>
      e
        .getAttributeNames()
        .sort()
        .map((n) => `${n}="${e.getAttribute(n)}"`)
        .join(' ');
    if (attrs(a) !== attrs(b)) return `<${attrs(a)}> vs <${attrs(b)}>`;
  }
  if (a.nodeValue !== b.nodeValue) return `${JSON.stringify(a.nodeValue)} vs ${JSON.stringify(b.nodeValue)}`;
  if (a.childNodes.length !== b.childNodes.length)
    return `${a.childNodes.length} vs ${b.childNodes.length} children in ${(a as Element).outerHTML?.slice(0, 200)}`;
  for (const [i, c] of a.childNodes.entries()) {
    const other = b.childNodes[i];
    const d = other ? firstDifference(c, other) : 'missing';
    if (d) return d;
  }
  return null;
}

describe('maths typeset at build time', () => {
  it('the tables hold the catalog, as the build made it, each string in one of them', () => {
    for (const [table, catalog] of [
      [EXPLORE_TABLE, exploreCatalog()],
      [LESSON_TABLE, lessonCatalog()],
    ] as const) {
      expect(Object.keys(table).length).toBe(catalog.length);
      for (const tex of catalog) expect(table[texKey(tex)], tex.slice(0, 80)).toBeDefined();
    }
    expect(Object.keys(TEX_TABLE).length).toBe(texCatalog().length);
  });

  it('is the DOM katex.render builds: same elements, classes, ids, text and styles', () => {
    for (const tex of texCatalog()) {
      const a = document.createElement('div');
      katex.render(tex, a, TEX_OPTIONS);
      const b = document.createElement('div');
      b.innerHTML = TEX_TABLE[texKey(tex)] ?? '';
      expect(firstDifference(normalised(a), normalised(b)), tex.slice(0, 80)).toBeNull();
      expect(b.isEqualNode(a)).toBe(true);
    }
  });

  it('the panels build that DOM from each entry parsed once: every copy is whole and its own', () => {
    for (const tex of texCatalog()) {
      const a = document.createElement('div');
      katex.render(tex, a, TEX_OPTIONS);
      const copies = [0, 1].map(() => {
        const host = document.createElement('div');
        host.append(tableTex(document, tex) ?? '');
        return host;
      });
      const [first, second] = copies;
      if (!first || !second) throw new Error('two copies');
      expect(firstDifference(normalised(a), normalised(first)), tex.slice(0, 80)).toBeNull();
      // the second comes from the parsed entry, and patching one copy's slot leaves the other's
      expect(normalised(second).isEqualNode(first)).toBe(true);
      const slot = second.querySelector('[id]');
      if (slot) {
        slot.textContent = 'patched';
        expect(first.querySelector(`[id="${slot.id}"]`)?.textContent).not.toBe('patched');
      }
    }
  });

  it("Explore and all 8 steps of the Hermite lesson typeset without KaTeX's chunk", async () => {
    app = mountApp();
    await frames(2);
    expect(document.querySelectorAll('#matrix-tex .katex').length).toBeGreaterThan(0);
    const l = lessonById('hermite');
    expect(l.last - l.first + 1).toBe(8);
    for (let n = l.first; n <= l.last; n++) {
      app.store.dispatch({ type: 'setStep', step: n });
      await frames(2);
      const shown = [...document.querySelectorAll('#step-tex > div:not([hidden])')];
      expect(shown.length).toBe(1);
      expect(shown[0]?.querySelector('.katex')).not.toBeNull();
      expect(shown[0]?.textContent).not.toMatch(/NaN|undefined/);
      // every slot has its number: none is left empty or at the placeholder
      for (const s of shown[0]?.querySelectorAll('[id^="st"]') ?? []) expect(s.textContent).toMatch(/^[−+]?\d|^[+−]$/);
    }
    expect(document.querySelector('.tex-source')).toBeNull();
    expect(katexRequested()).toBe(false);
  }, 90_000); // entering the lecture lays out the column again: seconds on 2 shared cores

  it('shows the TeX as text while KaTeX loads for maths outside the table, then typesets it', async () => {
    app = mountApp();
    await frames(2);
    const bezier = registeredChoice('bezier');
    const tex = basisMatrixFormTex(bezier, 'lecture').tex;
    expect(TEX_TABLE[texKey(tex)]).toBeUndefined();
    app.store.dispatch({ type: 'setBasis', basis: bezier, keep: 'curve' });
    app.drawNow();
    const source = [...document.querySelectorAll('#matrix-tex .tex-source')].find((e) => e.textContent === tex);
    expect(source).toBeDefined();
    expect(katexRequested()).toBe(true);
    await katexReady();
    await frames(2);
    expect(document.querySelector('#matrix-tex .tex-source')).toBeNull();
    const slot = document.getElementById('bmfl-0');
    expect(slot?.closest('.katex')).not.toBeNull();
    expect(slot?.textContent).toMatch(/^−?\d+\.\d+$/);
  }, 60_000);
});
