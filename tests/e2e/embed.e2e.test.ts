/**
 * The embedded view (embed=1) in the production build, inside a parent page on another origin
 * (another port of 127.0.0.1): no chrome, only the chosen panels, nothing
 * overflowing the iframe; the postMessage interface answers the parent and ignores a sibling
 * frame and malformed messages; the clicker and Tab work inside the iframe; nothing is saved.
 */
import { createServer, type Server } from 'node:http';
import type { Frame, Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { sceneSegment } from '../../src/model/state/scene';
import { type E2E, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

/**
 * The parent pages come from a second small server on another port: another origin. (A page
 * answered by page.route counts as public, and Chromium refuses a public page a 127.0.0.1 iframe.)
 */
let parent: Server;
let parentOrigin = '';
const pages = new Map<string, string>();
beforeAll(async () => {
  parent = createServer((req, res) => {
    const body = pages.get(req.url ?? '');
    res.writeHead(body === undefined ? 404 : 200, { 'content-type': 'text/html; charset=utf-8' });
    res.end(body ?? 'not found');
  });
  await new Promise<void>((done) => parent.listen(0, '127.0.0.1', done));
  const address = parent.address();
  if (!address || typeof address === 'string') throw new Error('no parent server address');
  parentOrigin = `http://127.0.0.1:${address.port}`;
});
afterAll(async () => {
  await new Promise((done) => parent.close(done));
});

/** What the parent page's script collected from the embed. */
interface Received {
  readonly hermiteLab: number;
  readonly type: string;
  readonly id: string | number | null;
  readonly link?: string;
  readonly exercise?: string | null;
  readonly pass?: boolean | null;
  readonly message?: string | null;
  readonly errors?: string[];
}

/**
 * A parent page with the embed (at `hash`, `width`×`height`) and a sibling iframe on the parent's
 * origin; `onLoad` messages are posted to the embed from the iframe's load event, as the example in
 * docs/embedding.md does.
 */
async function openParent(
  hash: string,
  width: number,
  height: number,
  onLoad: readonly unknown[] = [],
): Promise<{ page: Page; frame: Frame }> {
  const context = await e.browser.newContext({ viewport: { width: width + 40, height: height + 120 } });
  const page = await context.newPage();
  page.on('pageerror', (err) => {
    throw err;
  });
  const html = `<!doctype html><html><body style="margin:0">
<iframe id="embed" title="Hermite Lab" style="width:${width}px;height:${height}px;border:0;display:block" src="${e.url}${hash}"></iframe>
<iframe id="sibling" title="another frame" style="width:10px;height:10px;border:0"></iframe>
<script>
  // The sibling posts to the embed (from its own window) when the parent pokes it.
  document.getElementById('sibling').srcdoc =
    '<script>addEventListener("message", () => parent.frames[0].postMessage({ hermiteLab: 1, type: "setStep", step: 6 }, "*")); parent.siblingReady = true;<\\/script>';
  window.received = [];
  const embed = document.getElementById('embed');
  window.addEventListener('message', (event) => {
    if (event.source === embed.contentWindow) window.received.push(event.data);
  });
  window.ask = (message) => embed.contentWindow.postMessage(message, '*');
  embed.addEventListener('load', () => { for (const m of ${JSON.stringify(onLoad)}) window.ask(m); });
</script></body></html>`;
  const path = `/parent-${pages.size}.html`;
  pages.set(path, html);
  await page.goto(`${parentOrigin}${path}`);
  const frame = page.frames().find((f) => f.url().startsWith(e.url));
  if (!frame)
    throw new Error(
      `no embed frame in ${page
        .frames()
        .map((f) => f.url())
        .join(' ')} (${e.url})`,
    );
  await frame.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt), null, { timeout: 20_000 });
  return { page, frame };
}

const ask = (page: Page, message: unknown) =>
  page.evaluate((m) => (window as unknown as { ask(m: unknown): void }).ask(m), message);
const received = (page: Page) => page.evaluate(() => (window as unknown as { received: Received[] }).received);
/** Wait for the parent to have `n` answers, and return them. */
async function answers(page: Page, n: number): Promise<Received[]> {
  await page.waitForFunction((k) => (window as unknown as { received: unknown[] }).received.length >= k, n);
  return received(page);
}
const embedState = (frame: Frame) =>
  frame.evaluate(() => {
    const s = window.hermiteLab?.store.state;
    if (!s) throw new Error('no app');
    return { scene: s.scene, step: s.step, exercise: s.exercise, ignored: window.hermiteLabEmbed?.ignored ?? -1 };
  });

describe('the embedded view', () => {
  for (const [width, height] of [
    [800, 500],
    [480, 360],
  ] as const) {
    it(`at ${width}×${height}: no chrome, only the chosen panels, nothing overflows, the canvas shows`, async () => {
      const { page, frame } = await openParent('#embed=1&panels=matrix,basis', width, height);
      // The maths is fitted to its box in a frame or two (texFit.ts: a correction the first
      // measure could not predict lands in the next frame); on a loaded machine that can be late.
      await frame
        .waitForFunction(
          () =>
            ['#canvas', '#matrix-panel', '#basis-plot'].every(
              (sel) => (document.querySelector(sel)?.getBoundingClientRect().bottom ?? 0) <= window.innerHeight + 0.5,
            ),
          null,
          { timeout: 5000 },
        )
        .catch(() => {}); // the assertions below say what is still wrong
      const r = await frame.evaluate(() => {
        const shown = (sel: string) =>
          Array.from(document.querySelectorAll<HTMLElement>(sel)).some((el) => el.getClientRects().length > 0);
        const box = (sel: string) => {
          const el = document.querySelector(sel);
          const b = el?.getBoundingClientRect();
          return b
            ? { left: b.left, top: b.top, right: b.right, bottom: b.bottom, width: b.width, height: b.height }
            : null;
        };
        const root = document.documentElement;
        return {
          chrome: [
            '.panels__header .sessionbar',
            '#title-card',
            '#tools-panel',
            '.toolbar',
            '.viewbar',
            '#step-panel',
          ].filter(shown),
          panels: Array.from(document.querySelectorAll<HTMLElement>('[data-panel]'))
            .filter((el) => el.getClientRects().length > 0)
            .map((el) => el.dataset.panel),
          canvas: box('#canvas'),
          matrix: box('#matrix-panel'),
          basis: box('#basis-plot'),
          scroll: [root.scrollWidth, root.clientWidth, root.scrollHeight, root.clientHeight],
          vw: window.innerWidth,
          vh: window.innerHeight,
        };
      });
      expect(r.chrome).toEqual([]);
      expect(r.panels.sort()).toEqual(['basis', 'matrix']);
      const [sw, cw, sh, ch] = r.scroll;
      expect(sw).toBeLessThanOrEqual(cw as number);
      expect(sh).toBeLessThanOrEqual(ch as number);
      for (const b of [r.canvas, r.matrix, r.basis]) {
        expect(b).not.toBeNull();
        if (!b) continue;
        expect(b.left).toBeGreaterThanOrEqual(0);
        expect(b.top).toBeGreaterThanOrEqual(0);
        expect(b.right).toBeLessThanOrEqual(r.vw + 0.5);
        expect(b.bottom).toBeLessThanOrEqual(r.vh + 0.5);
      }
      expect(r.canvas?.width).toBeGreaterThan(width / 3);
      expect(r.canvas?.height).toBeGreaterThan(height / 3);
      expect(r.basis?.height).toBeGreaterThan(40);
      await page.context().close();
    });
  }

  it('the clicker key PageDown steps inside the iframe, and Tab reaches a handle', async () => {
    const { page, frame } = await openParent('#embed=1&panels=step', 800, 500);
    await frame.locator('#step-indicator').click(); // focus in the iframe, on something inert
    await page.keyboard.press('PageDown');
    await page.keyboard.press('PageDown');
    expect((await embedState(frame)).step).toBe(2);
    await frame.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '2 / 8');
    // A student tabbing in from the parent page lands on the canvas's handles first (the toolbars
    // are gone): focus the parent page itself, then Tab into the iframe.
    await page.evaluate(() => {
      (document.activeElement as HTMLElement | null)?.blur();
      document.body.tabIndex = -1;
      document.body.focus();
    });
    const focused: string[] = [];
    for (let i = 0; i < 2; i++) {
      await page.keyboard.press('Tab');
      focused.push(
        await frame.evaluate(() => {
          const a = document.activeElement as HTMLElement | null;
          return a?.dataset.entry ?? a?.id ?? ''; // the lecture's entry names (data-handle is k0, k1.out …)
        }),
      );
    }
    expect(focused.join(' ')).toMatch(/^(p0|p1|dp0|dp1) (p0|p1|dp0|dp1)$/);
    await page.context().close();
  });
});

describe('the postMessage interface', () => {
  it('a setScene during a drag in the embed ends the drag: the scene stays as sent', async () => {
    // The drag went on in the sent scene, moving its handle of the old one's id.
    const { page, frame } = await openParent('#embed=1', 800, 500);
    await frame.waitForFunction(() => window.hermiteLab?.warming === false, null, { timeout: 40_000 });
    // the iframe sits at the parent's top left (margin 0), so its coordinates are the page's
    const at = await frame.evaluate(() => {
      const r = document.querySelector('[data-entry="p0"]')?.getBoundingClientRect();
      if (!r) throw new Error('no p0 handle');
      return [r.left + r.width / 2, r.top + r.height / 2] as const;
    });
    await page.mouse.move(at[0], at[1]);
    await page.mouse.down();
    for (let i = 1; i <= 4; i++) await page.mouse.move(at[0] + 10 * i, at[1]);
    expect(await frame.evaluate(() => window.hermiteLab?.store.state.active)).toBe('k0');
    await ask(page, { hermiteLab: 1, type: 'setScene', id: 1, link: 'p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.25' });
    await answers(page, 1);
    for (let i = 5; i <= 9; i++) await page.mouse.move(at[0] + 10 * i, at[1] + 5 * i);
    await page.mouse.up();
    expect(sceneSegment((await embedState(frame)).scene)).toEqual({ p0: [0, 0], p1: [1, 1], dp0: [1, 0], dp1: [0, 1] });
    await page.context().close();
  });

  it('setStep, setScene and getScene from the parent change and read the state; answers carry the id', async () => {
    const { page, frame } = await openParent('#embed=1&panels=matrix,basis', 800, 500);
    await ask(page, { hermiteLab: 1, type: 'setStep', id: 's', step: 3 });
    let got = await answers(page, 1);
    expect(got[0]).toMatchObject({ hermiteLab: 1, type: 'scene', id: 's' });
    expect(got[0]?.link).toMatch(/&step=coordinates&embed=1&panels=matrix,basis$/);
    expect((await embedState(frame)).step).toBe(3);

    await ask(page, { hermiteLab: 1, type: 'setScene', id: 7, link: 'p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.25&step=2' });
    got = await answers(page, 2);
    const s = await embedState(frame);
    expect(sceneSegment(s.scene)).toEqual({ p0: [0, 0], p1: [1, 1], dp0: [1, 0], dp1: [0, 1] });
    expect(s.scene.u).toBe(0.25);
    expect(s.step).toBe(2);
    expect(got[1]).toMatchObject({ type: 'scene', id: 7 });

    await ask(page, { hermiteLab: 1, type: 'getScene', id: 'g' });
    got = await answers(page, 3);
    expect(got[2]).toEqual({
      hermiteLab: 1,
      type: 'scene',
      id: 'g',
      link: 'p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.25&mode=hermite&step=hermite&embed=1&panels=matrix,basis',
    });

    await ask(page, { hermiteLab: 1, type: 'setScene', id: 'bad', link: 't=2' });
    got = await answers(page, 4);
    expect(got[3]).toEqual({ hermiteLab: 1, type: 'error', id: 'bad', errors: ['t: 2 is outside 0 … 1.'] });
    expect((await embedState(frame)).scene.u).toBe(0.25);

    // a scene with an exercise brings the exercise's Check button (and nothing else of the tools)
    expect(await frame.isVisible('#exercise-check')).toBe(false);
    await ask(page, { hermiteLab: 1, type: 'setScene', id: 'ex', link: 'ex=cusp' });
    await answers(page, 5);
    await frame.waitForSelector('#exercise-check', { state: 'visible' });
    expect(await frame.isVisible('#export-png')).toBe(false);

    // an embed is a view of its link: nothing was saved in the embed's storage
    expect(await frame.evaluate(() => localStorage.length)).toBe(0);
    await page.context().close();
  });

  it('messages posted on the iframe load event (docs/embedding.md) are answered, in order, even while the app starts', async () => {
    const early = [
      { hermiteLab: 1, type: 'setStep', id: 'a', step: 4 },
      { hermiteLab: 1, type: 'getScene', id: 'b' },
    ];
    const { page, frame } = await openParent('#embed=1&panels=matrix', 800, 500, early);
    const got = await answers(page, 2);
    expect(got.map((m) => [m.type, m.id])).toEqual([
      ['scene', 'a'],
      ['scene', 'b'],
    ]);
    expect(got[1]?.link).toContain('step=cubic');
    expect((await embedState(frame)).step).toBe(4);
    await page.context().close();
  });

  it('while the app starts, a sibling’s 100 junk messages do not crowd out the parent’s getExercise + setScene; overflow is refused; a 3 000-character link gets its error', async () => {
    const context = await e.browser.newContext({ viewport: { width: 840, height: 620 } });
    // hold the app's main chunk until the parent has posted, so every message comes while it starts
    let release = () => {};
    const gate = new Promise<void>((done) => {
      release = done;
    });
    await context.route(
      (url) => url.pathname.includes('/assets/compose-'),
      async (route) => {
        await gate;
        await route.continue();
      },
    );
    const page = await context.newPage();
    page.on('pageerror', (err) => {
      throw err;
    });
    const html = `<!doctype html><html><body>
<iframe id="embed" title="Hermite Lab" style="width:800px;height:500px;border:0" src="${e.url}#embed=1&panels=matrix"></iframe>
<iframe id="sibling" title="another frame" srcdoc="<script>addEventListener('message', () => { for (let i = 0; i < 100; i++) parent.frames[0].postMessage({ junk: i }, '*'); parent.postMessage('done', '*'); });</script>"></iframe>
<script>
  window.received = [];
  const embed = document.getElementById('embed');
  window.addEventListener('message', (event) => {
    if (event.source === embed.contentWindow) window.received.push(event.data);
    if (event.data !== 'done') return;
    embed.contentWindow.postMessage({ hermiteLab: 1, type: 'getExercise', id: 1 }, '*');
    embed.contentWindow.postMessage({ hermiteLab: 1, type: 'setScene', id: 2, link: 'p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.5' }, '*');
    for (let i = 0; i < 64; i++) embed.contentWindow.postMessage({ hermiteLab: 1, type: 'getScene', id: 'q' + i }, '*');
    window.asked = true;
  });
  window.ask = (message) => embed.contentWindow.postMessage(message, '*');
</script></body></html>`;
    const path = `/parent-${pages.size}.html`;
    pages.set(path, html);
    await page.goto(`${parentOrigin}${path}`);
    const frame = page.frames().find((f) => f.url().startsWith(e.url));
    if (!frame) throw new Error('no embed frame');
    // main.ts (and its early queue) has run; the app itself waits for the held chunk
    await frame.waitForFunction(() => document.readyState !== 'loading');
    expect(await frame.evaluate(() => window.hermiteLab === undefined)).toBe(true);
    await page.evaluate(() =>
      (document.getElementById('sibling') as HTMLIFrameElement).contentWindow?.postMessage('go', '*'),
    );
    await page.waitForFunction(() => (window as unknown as { asked?: boolean }).asked === true);
    release();
    const got = await answers(page, 66);
    // 66 requests, 64 kept: the last two are refused at once (so they come first), not dropped
    const kept = got.filter((m) => m.type !== 'error');
    expect(kept.slice(0, 2).map((m) => [m.type, m.id])).toEqual([
      ['exercise', 1],
      ['scene', 2],
    ]);
    expect(kept.slice(2).map((m) => m.id)).toEqual(Array.from({ length: 62 }, (_, i) => `q${i}`));
    const refused = got.filter((m) => m.type === 'error');
    expect(refused.map((m) => m.id)).toEqual(['q62', 'q63']);
    expect(refused[0]?.errors?.[0]).toContain('still starting');
    expect(sceneSegment((await embedState(frame)).scene).p1).toEqual([1, 1]);

    await ask(page, { hermiteLab: 1, type: 'setScene', id: 'long', link: `t=0.5&${'x'.repeat(2994)}` });
    const long = (await answers(page, 67)).at(-1);
    expect(long?.type).toBe('error');
    expect(long?.id).toBe('long');
    expect(long?.errors?.join(' ')).toContain('This link is 3 000 characters long; links of more than 2 000');
    await context.close();
  });

  it('a message from a sibling frame, or of the wrong shape, is ignored: no answer, no change', async () => {
    const { page, frame } = await openParent('#embed=1&panels=matrix', 800, 500);
    const before = await embedState(frame);
    await page.waitForFunction(() => (window as unknown as { siblingReady?: boolean }).siblingReady === true);
    // the sibling's own window posts a well-shaped setStep (its source is not the embed's parent)
    await page.evaluate(() =>
      (document.getElementById('sibling') as HTMLIFrameElement).contentWindow?.postMessage('go', '*'),
    );
    await frame.waitForFunction((n) => (window.hermiteLabEmbed?.ignored ?? 0) > n, before.ignored);
    for (const bad of [
      { hermiteLab: 1, type: 'setStep', step: '6' },
      { hermiteLab: 1, type: 'setStep', step: 6, extra: true },
      { hermiteLab: 2, type: 'setStep', step: 6 },
      { type: 'setStep', step: 6 },
      'setStep 6',
      { hermiteLab: 1, type: 'setScene', link: `t=0.5&junk=${'x'.repeat(9000)}` }, // data over 8 192 characters
    ])
      await ask(page, bad);
    await ask(page, { hermiteLab: 1, type: 'getScene', id: 'last' }); // a good one, to know the rest arrived
    const got = await answers(page, 1);
    expect(got).toHaveLength(1);
    expect(got[0]?.id).toBe('last');
    const after = await embedState(frame);
    expect(after.step).toBe(before.step);
    expect(after.scene).toEqual(before.scene);
    expect(after.ignored - before.ignored).toBe(7);
    await page.context().close();
  });

  it('a verdict shown is posted to the parent, and getExercise answers it', async () => {
    const { page, frame } = await openParent('#embed=1&ex=loop', 800, 500);
    expect(await frame.isVisible('#exercise-check')).toBe(true);
    expect(await frame.isVisible('#export-png')).toBe(false);
    await ask(page, { hermiteLab: 1, type: 'getExercise', id: 1 });
    let got = await answers(page, 1);
    expect(got[0]).toEqual({ hermiteLab: 1, type: 'exercise', id: 1, exercise: 'loop', pass: null, message: null });
    await frame.click('#exercise-check');
    got = await answers(page, 2);
    expect(got[1]).toMatchObject({ type: 'exercise', id: null, exercise: 'loop', pass: false });
    expect(got[1]?.message).toBe((await frame.textContent('#exercise-feedback'))?.replace(/^✗ /, ''));
    await ask(page, { hermiteLab: 1, type: 'getExercise', id: 2 });
    got = await answers(page, 3);
    expect(got[2]).toMatchObject({ id: 2, pass: false, message: got[1]?.message });
    await page.context().close();
  });

  it('the app opened on its own (no parent) with embed=1 answers no one', async () => {
    const context = await e.browser.newContext();
    const page = await context.newPage();
    await page.goto(`${e.url}#embed=1`);
    await page.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt), null, { timeout: 20_000 });
    await page.evaluate(() => window.postMessage({ hermiteLab: 1, type: 'setStep', step: 4 }, '*'));
    await page.waitForFunction(() => (window.hermiteLabEmbed?.ignored ?? 0) >= 1);
    expect(await page.evaluate(() => window.hermiteLab?.store.state.step)).toBe(0);
    await context.close();
  });
});
