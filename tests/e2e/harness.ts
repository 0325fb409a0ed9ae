/** Helpers for end-to-end tests against the production build in headless Chromium. */
import type { Browser, Locator, Page } from 'playwright';
import { afterAll, beforeAll } from 'vitest';
import { launchChromium, serveBuild } from '../../scripts/harness.mjs';
import type { WorkspaceId } from '../../src/model/lessons/workspaces';
import { sceneSegment, sceneT } from '../../src/model/state/scene';

export interface E2E {
  browser: Browser;
  url: string;
  close(): Promise<void>;
}

/** Serve dist/ and launch Chromium. */
export async function startE2E(): Promise<E2E> {
  const server = await serveBuild();
  const browser = await launchChromium();
  return {
    browser,
    url: server.url,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

/**
 * Serve the build and launch Chromium for a test file, opening one page first and closing it: the
 * first page of a run compiles the GL pipelines from cold (slow on a shared 2-core machine), which
 * then happens under beforeAll's longer timeout rather than in a test's. Call it at the file's top
 * level; the returned function gives the running E2E inside the tests.
 */
export function warmE2E(): () => E2E {
  let e: E2E | null = null;
  beforeAll(async () => {
    e = await startE2E();
    const warm = await openApp(e).catch(() => null);
    await warm?.context().close();
  }, 120_000);
  afterAll(async () => {
    await e?.close();
  });
  return () => {
    if (!e) throw new Error('e2e: not started (warmE2E runs in beforeAll)');
    return e;
  };
}

/** Open the app (optionally with a hash) in a fresh context; waits for the first curve frame. */
export async function openApp(e: E2E, hash = '', viewport = { width: 1366, height: 768 }): Promise<Page> {
  const context = await e.browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  page.on('pageerror', (err) => {
    throw err;
  });
  await page.goto(`${e.url}${hash}`);
  await waitReady(page);
  return page;
}

/** Wait until the app has started and its GL view has replaced the first frames' stand-in. */
export async function waitReady(page: Page): Promise<void> {
  // 40 s: under a loaded 2-core machine the first frames of a fresh context took over 20 s (the
  // test itself has 60 s); a quiet machine takes well under 1 s
  await page.waitForFunction(() => window.hermiteLab?.warming === false, null, { timeout: 40_000 });
  // and the typeset panels are in (KaTeX arrives as its own chunk)
  await page.waitForSelector('#matrix-tex .katex', { state: 'attached', timeout: 20_000 });
  // and a panel on screen whose code is a chunk of its own has it (ui/panels/panelChunks.ts)
  await page.waitForFunction(() => document.querySelector('.panel__loading') === null, null, { timeout: 20_000 });
}

/**
 * Wait until the autosave is in `state` (the session's `data-save-state` on the root element:
 * 'idle' nothing waits to be written, 'pending' the debounce runs, 'held' a drag or Play holds it).
 */
export async function waitSaveState(page: Page, state: 'idle' | 'pending' | 'held', timeout = 10_000): Promise<void> {
  await page.waitForFunction((s) => document.documentElement.dataset.saveState === s, state, { timeout });
}

/**
 * The store's scene and presentation state. The scene is a spline; `geometry` and `t` are the
 * segment under u in the lecture's names, derived here by the app's own model code.
 */
export const appState = async (page: Page) => {
  const s = await page.evaluate(() => {
    const s = window.hermiteLab?.store.state;
    if (!s) throw new Error('no app');
    return { scene: s.scene, step: s.step, projector: s.projector, exercise: s.exercise };
  });
  return { ...s, scene: { ...s.scene, geometry: sceneSegment(s.scene), t: sceneT(s.scene) } };
};

/** A handle's centre in page coordinates. */
export const handleOnPage = (page: Page, id: 'p0' | 'p1' | 'dp0' | 'dp1') =>
  page.evaluate((key) => {
    const el = document.querySelector<HTMLElement>(`[data-entry="${key}"]`);
    const canvas = document.getElementById('canvas');
    if (!el || !canvas) throw new Error('no handle');
    const r = canvas.getBoundingClientRect();
    const m = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(el.style.transform);
    return [r.left + Number(m?.[1]), r.top + Number(m?.[2])] as [number, number];
  }, id);

/** Show a workspace of the side column by clicking its tab (panels it does not hold are hidden). */
export async function openWorkspace(page: Page, id: WorkspaceId): Promise<void> {
  await page.click(`#tab-${id}`);
  await page.waitForFunction((w) => document.getElementById('workspace')?.dataset.workspace === w, id);
  // and its panels are built (a workspace whose code is a chunk of its own: ui/panels/panelChunks.ts;
  // the Bases workspace loads KaTeX too and typesets its forms, which took over 20 s once on the
  // 2 cores shared with other jobs). Only the panels on screen: a workspace left while its chunk
  // was on its way keeps its "Loading…" until it is shown again (ui/kit/lazy.ts), which waiting
  // for every note on the page never saw end (CI: a knot added opened Spline, then Bases).
  await page.waitForFunction(
    () => [...document.querySelectorAll<HTMLElement>('.panel__loading')].every((n) => n.getClientRects().length === 0),
    null,
    { timeout: 45_000 },
  );
}

/** Choose preset `id` from the Presets menu button, as a user does: open it, click the item. */
export async function pickPreset(page: Page, id: string): Promise<void> {
  await page.click('#preset');
  await page.click(`#preset-${id}`);
}

/** Choose exercise `id` (null: "No exercise") from the Exercises menu button. */
export async function pickExercise(page: Page, id: string | null): Promise<void> {
  await page.click('#exercise');
  await page.click(`#exercise-${id ?? 'none'}`);
}

/** An item of the session bar's Export menu, the menu opened first (a click chooses it). */
export async function exportItem(page: Page, id: string): Promise<Locator> {
  if ((await page.getAttribute('#export-button', 'aria-expanded')) !== 'true') await page.click('#export-button');
  return page.locator(`#${id}`);
}

/** The GL canvas's pixels, read back through a 2D canvas (so the top row comes first, unlike readPixels). */
export interface CanvasPixels {
  /** Device px. */
  readonly width: number;
  readonly height: number;
  /** CSS px per device px (the canvas's box over its drawing buffer). */
  readonly cssPerPx: number;
  /** RGBA bytes, row by row. */
  readonly data: Uint8Array;
}

/**
 * The GL canvas's pixels; with `nextFrame`, read after the next frame, in the same task as the wait
 * (the frame the store's state asks for is drawn by the next animation frame). The bytes cross to
 * Node as base64: a plain array of them would be ~10× the size.
 */
export async function canvasPixels(page: Page, { nextFrame = false } = {}): Promise<CanvasPixels> {
  const got = await page.evaluate(async (wait) => {
    if (wait) await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const gl = document.getElementById('canvas') as HTMLCanvasElement;
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d');
    if (!ctx) throw new Error('no 2D context');
    ctx.drawImage(gl, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    // in chunks: one String.fromCharCode call takes only so many arguments
    let bin = '';
    for (let i = 0; i < px.length; i += 0x8000) bin += String.fromCharCode(...px.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, cssPerPx: gl.getBoundingClientRect().width / c.width, bytes: btoa(bin) };
  }, nextFrame);
  const { bytes, ...size } = got;
  return { ...size, data: new Uint8Array(Buffer.from(bytes, 'base64')) };
}

/** The curve's ink on the GL canvas (palette.curve, #1F2430, within 24 per channel): its box in CSS px and its pixel count. */
export async function curveInkBox(
  page: Page,
  { nextFrame = false } = {},
): Promise<{ left: number; right: number; top: number; bottom: number; count: number }> {
  const { width, cssPerPx: k, data: px } = await canvasPixels(page, { nextFrame });
  let x0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  let count = 0;
  for (let i = 0; i < px.length; i += 4) {
    const ink =
      Math.abs((px[i] ?? 0) - 0x1f) < 24 &&
      Math.abs((px[i + 1] ?? 0) - 0x24) < 24 &&
      Math.abs((px[i + 2] ?? 0) - 0x30) < 24;
    if (!ink) continue;
    const x = (i / 4) % width;
    const y = Math.floor(i / 4 / width);
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
    count++;
  }
  return { left: x0 * k, right: (x1 + 1) * k, top: y0 * k, bottom: (y1 + 1) * k, count };
}

/** How much of one colour the GL canvas shows: its pixel count and their mean byte offset (where). */
export interface CanvasInk {
  readonly count: number;
  /** The mean offset into the RGBA bytes of the matching pixels (0 with none): it moves when the ink does. */
  readonly where: number;
}

/**
 * The GL canvas's pixels within 20 per channel of each of `hexes` (`#rrggbb`), after the next
 * frame (canvasPixels).
 */
export async function canvasInk(page: Page, hexes: readonly string[]): Promise<CanvasInk[]> {
  const px = (await canvasPixels(page, { nextFrame: true })).data;
  const rgb = hexes.map((h) => [1, 3, 5].map((i) => Number.parseInt(h.slice(i, i + 2), 16)));
  const counts = hexes.map(() => 0);
  const sums = hexes.map(() => 0);
  for (let i = 0; i < px.length; i += 4)
    rgb.forEach((c3, k) => {
      if (!c3.every((v, j) => Math.abs((px[i + j] ?? 0) - v) < 20)) return;
      counts[k] = (counts[k] ?? 0) + 1;
      sums[k] = (sums[k] ?? 0) + i;
    });
  return counts.map((count, k) => ({ count, where: count > 0 ? (sums[k] ?? 0) / count : 0 }));
}

/** The lessons' typeset maths chunk (src/ui/kit/lessonTexTable.ts), by its URL. */
export const LESSONS_CHUNK = /\/_virtual_tex-table-lessons-[\w-]+\.js(?:\?|$)/;

/** Hold the requests matching `chunk` back from `page` until the returned function is called. */
export async function holdChunk(page: Page, chunk: RegExp): Promise<() => void> {
  let release = () => {};
  const released = new Promise<void>((r) => {
    release = r;
  });
  await page.route(chunk, async (route) => {
    await released;
    await route.continue();
  });
  return release;
}

/** Hold the lessons' table's chunk back from `page` until the returned function is called. */
export const holdLessons = (page: Page): Promise<() => void> => holdChunk(page, LESSONS_CHUNK);
