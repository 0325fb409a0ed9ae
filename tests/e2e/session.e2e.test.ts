/**
 * Never lost, adversarially, in the production build: links racing the autosave, earlier work
 * across fresh loads, hashchanges and reloads, storage that fails, an unreadable autosave, and a
 * fuzzed stream of links through hashchange (each applied or refused with a message, never dropped).
 * HASH_FUZZ_N sets the fuzz size (default 500, what CI can afford).
 */
import fc from 'fast-check';
import type { Page } from 'playwright';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { EXERCISES } from '../../src/model/exercises/exercises';
import { linkFor, parseLink } from '../../src/model/io/link';
import { PREVIOUS_KEY, RECOVERY_KEY, SAVE_KEY } from '../../src/model/io/savedWork';
import { sceneToJson } from '../../src/model/io/sceneFile';
import { LECTURE_LENGTH, stepAt } from '../../src/model/lessons/lecture';
import { lectureScene } from '../../src/model/state/scene';
import {
  appState,
  type E2E,
  exportItem,
  handleOnPage,
  holdChunk,
  openApp,
  startE2E,
  waitReady,
  waitSaveState,
} from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const B = '#p0=0,0&p1=1,0&dp0=0,1&dp1=0,1&t=0.5&mode=hermite';
const C = '#p0=0,0.5&p1=1.5,0&dp0=2,2&dp1=-2,2&t=0.25&mode=hermite';

/** The t (or u) a link's hash carries. */
const linkU = (hash: string): number | undefined => {
  const m = /[#&](?:t|u)=([^&]*)/.exec(hash);
  return m ? Number(m[1]) : undefined;
};

/** Open the app in the page's own context (keeps localStorage), as a fresh load. */
async function load(page: Page, hash = ''): Promise<void> {
  await page.goto('about:blank');
  await page.goto(`${e.url}${hash}`);
  await waitReady(page);
}

/**
 * In one task: set u to `before` (null: not), set the address to `hash`, flush the autosave (it
 * fires before the hashchange event is dispatched), set u to `after`; then wait for the hashchange
 * event (a listener added after the app's, so the app's own handler has run when it fires).
 * Returns the autosave's state just before the address changed.
 */
async function hashThen(page: Page, hash: string, before: number | null, after: number | null): Promise<string> {
  return page.evaluate(
    ([h, u0, u1]) =>
      new Promise<string>((resolve) => {
        const app = window.hermiteLab;
        if (u0 !== null) app?.store.dispatch({ type: 'setU', u: u0 });
        const state = document.documentElement.dataset.saveState ?? '';
        window.addEventListener('hashchange', () => resolve(state), { once: true });
        location.hash = h;
        app?.session.flush();
        if (u1 !== null) app?.store.dispatch({ type: 'setU', u: u1 });
      }),
    [hash, before, after] as const,
  );
}

/** Type a value into the geometry table (an edit, as the user makes it) and autosave now. */
async function edit(page: Page, key: string, value: string): Promise<void> {
  await page.fill(`input[data-key="${key}"]`, value);
  await page.press(`input[data-key="${key}"]`, 'Enter');
  await page.evaluate(() => window.hermiteLab?.session.flush());
}

describe('a link racing the autosave', () => {
  it('is applied when the autosave runs between the URL change and hashchange', async () => {
    const page = await openApp(e);
    await edit(page, 'p0.x', '-1.25'); // own hash in the URL, nothing pending
    expect(await hashThen(page, B, 0.35, null)).toBe('pending'); // an autosave was pending (the default u is 0.3)
    expect(await page.evaluate(() => location.hash)).not.toContain('p0=-1.25');
    expect((await appState(page)).scene.geometry).toEqual({ p0: [0, 0], p1: [1, 0], dp0: [0, 1], dp1: [0, 1] });
    expect(await page.evaluate(() => location.hash)).toContain('p1=1,0');
    expect(await page.isVisible('#storage-warning')).toBe(false); // working storage: no warning
    await page.context().close();
  });

  it('never re-applies its own stale hash (t does not jump back), and a bad link still gets a message', async () => {
    const page = await openApp(e);
    await hashThen(page, B, null, 0.9); // Play moved t on after the autosave
    let s = await appState(page);
    expect(s.scene.t).toBe(0.9);
    expect(s.scene.geometry.p1).toEqual([1, 0]);
    await hashThen(page, '#p0=oops&t=0.5', null, null);
    expect(await page.textContent('#notice')).toContain('could not be read');
    s = await appState(page);
    expect(s.scene.geometry.p1).toEqual([1, 0]);
    // after a refusal the address shows the scene again, so the same bad link opened again
    // (a real hashchange this time, no autosave involved) is refused again
    for (let i = 0; i < 2; i++) {
      await page.evaluate(() => {
        window.hermiteLab?.notice.clear();
        location.hash = '#p0=bad&t=0.6';
      });
      await page.waitForFunction(
        () => document.getElementById('notice')?.textContent?.includes('could not be read'),
        null,
        { timeout: 3000 },
      );
    }
    await page.context().close();
  });

  it('a link that arrives while the app is starting (after its first frame) is opened, and the app starts', async () => {
    // The session reads such a link as it is made, before the frame loop existed: its redraw
    // request hit the loop's declaration (a ReferenceError) and the app said it could not start.
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (err) => errors.push(String(err)));
    const release = await holdChunk(page, /\/assets\/compose-[\w-]+\.js(?:\?|$)/);
    const asked = page.waitForRequest(/\/assets\/compose-[\w-]+\.js/);
    await page.goto(e.url);
    await asked; // the first frame is drawn: the rest of the app is on its way
    await page.evaluate((h) => {
      location.hash = h;
    }, B);
    release();
    await waitReady(page);
    expect(errors).toEqual([]);
    expect((await appState(page)).scene.geometry).toEqual({ p0: [0, 0], p1: [1, 0], dp0: [0, 1], dp1: [0, 1] });
    expect(await page.textContent('#notice')).toContain('Opened the scene from the link');
    await context.close();
  });
});

describe('the autosave during a drag or Play', () => {
  it('leaves the address and the saved work alone while Play runs or a handle is held, and saves when it ends', async () => {
    const page = await openApp(e);
    await edit(page, 'p0.x', '-0.5');
    await waitSaveState(page, 'idle');
    const before = await page.evaluate(
      (key) => ({ hash: location.hash, saved: localStorage.getItem(key), u: window.hermiteLab?.store.state.scene.u }),
      SAVE_KEY,
    );
    // Play until u has moved for a while (every frame moves it): nothing written
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'play', on: true }));
    await page.waitForFunction(
      (u0) => Math.abs((window.hermiteLab?.store.state.scene.u ?? u0) - u0) > 0.05,
      before.u ?? 0,
      { timeout: 10_000 },
    );
    // the session holds the write (no debounce is running) until Play ends
    await waitSaveState(page, 'held');
    const during = await page.evaluate((key) => ({ hash: location.hash, saved: localStorage.getItem(key) }), SAVE_KEY);
    expect(during.hash).toBe(before.hash);
    expect(during.saved).toBe(before.saved);
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'play', on: false }));
    await waitSaveState(page, 'idle');
    const u = await page.evaluate(() => window.hermiteLab?.store.state.scene.u ?? Number.NaN);
    const after = await page.evaluate((key) => ({ hash: location.hash, saved: localStorage.getItem(key) }), SAVE_KEY);
    expect(parseLink(after.hash.slice(1))).toMatchObject({ ok: true }); // the address has the scene with its new u
    expect(Math.abs((linkU(after.hash) ?? Number.NaN) - u)).toBeLessThan(0.01);
    expect(after.saved).not.toBe(before.saved);
    // A held handle (the intents a pointer drag sends): nothing written until it is released
    const held = await page.evaluate((key) => {
      const app = window.hermiteLab;
      if (!app) throw new Error('no app');
      app.store.dispatch({ type: 'activate', handle: 'k1' });
      app.store.dispatch({ type: 'setEntry', key: 'p1', value: [1.3, 0.2] });
      return { hash: location.hash, saved: localStorage.getItem(key) };
    }, SAVE_KEY);
    await waitSaveState(page, 'held');
    expect(await page.evaluate(() => location.hash)).toBe(held.hash);
    await page.evaluate(() => window.hermiteLab?.store.dispatch({ type: 'activate', handle: null }));
    await waitSaveState(page, 'idle');
    expect(await page.evaluate(() => location.hash)).toContain('p1=1.3,0.2');
    expect(await page.evaluate((key) => localStorage.getItem(key), SAVE_KEY)).toContain('p1=1.3,0.2');
    await page.context().close();
  });
});

/** Press the mouse on p0's handle and move it right by `steps` × 10 px; the button stays down. */
async function dragP0(page: Page, steps: number): Promise<[number, number]> {
  const at = await handleOnPage(page, 'p0');
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(at[0] + 10 * i, at[1]);
  return at;
}

describe('a drag that Undo or a link ends', () => {
  it('Ctrl+Z during a mouse drag takes the drag back, and the pointer moving on moves nothing', async () => {
    // The canvas kept dragging after the session ended the drag: each later move was an edit of
    // its own (five undo steps), and the redo of the drag was gone.
    const page = await openApp(e);
    const start = (await appState(page)).scene.geometry.p0;
    const at = await dragP0(page, 4);
    const dragged = (await appState(page)).scene.geometry.p0;
    expect(dragged[0]).toBeGreaterThan(start[0]);
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry.p0).toEqual(start);
    for (let i = 5; i <= 9; i++) await page.mouse.move(at[0] + 10 * i, at[1]);
    await page.mouse.up();
    expect((await appState(page)).scene.geometry.p0, 'the moves after Undo move nothing').toEqual(start);
    await page.keyboard.press('Control+Shift+z');
    expect((await appState(page)).scene.geometry.p0, 'and Redo brings the drag back').toEqual(dragged);
    await page.context().close();
  });

  it('a link opened during a drag ends it: the link’s scene stays as opened, and Undo brings back the dragged one', async () => {
    // The drag went on in the link's scene, moving whichever handle had the old one's id.
    const page = await openApp(e);
    const start = (await appState(page)).scene.geometry;
    const at = await dragP0(page, 4);
    const dragged = (await appState(page)).scene.geometry;
    await page.evaluate((h) => {
      location.hash = h;
    }, C);
    await page.waitForFunction(() => document.getElementById('notice')?.textContent?.includes('Opened'));
    const opened = (await appState(page)).scene.geometry;
    expect(opened).toEqual({ p0: [0, 0.5], p1: [1.5, 0], dp0: [2, 2], dp1: [-2, 2] });
    for (let i = 5; i <= 9; i++) await page.mouse.move(at[0] + 10 * i, at[1] + 5 * i);
    await page.mouse.up();
    expect((await appState(page)).scene.geometry, 'the link’s scene, untouched by the pointer').toEqual(opened);
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry, 'the dragged scene is not lost').toEqual(dragged);
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry).toEqual(start);
    await page.context().close();
  });
});

describe('two tabs of one browser (shared localStorage)', () => {
  it('A edits, B edits, A edits again: a new tab restores A’s scene, and B’s and A’s earlier work are one click away', async () => {
    const a = await openApp(e);
    const b = await a.context().newPage();
    await b.goto(e.url);
    await waitReady(b);
    await edit(a, 'dp1.y', '-2.5'); // A's work
    await edit(b, 'p0.y', '0.75'); // B's, saved over A's
    // A is told, and keeps its own work on the earlier-work stack
    await a.waitForFunction((k) => (localStorage.getItem(k) ?? '').includes('dp1=1.5,-2.5'), PREVIOUS_KEY, {
      polling: 50,
    });
    await a.waitForSelector('#notice:has-text("Another tab saved its work over this tab’s")');
    expect(await a.isVisible('#restore')).toBe(true);
    expect((await appState(a)).scene.geometry.dp1, 'A’s screen is left alone').toEqual([1.5, -2.5]);
    await edit(a, 'p0.x', '-0.5'); // A again: B's save is kept before A writes over it
    expect(await a.textContent('#notice')).toContain('saved over work another tab had saved');

    // A and B close (an open tab would keep its own screen again whenever C's autosave changes)
    const context = a.context();
    await a.close();
    await b.close();
    const c = await context.newPage();
    await c.goto(e.url);
    await waitReady(c);
    const now = (await appState(c)).scene.geometry;
    expect(now.p0, 'A’s last edit').toEqual([-0.5, -0.2]);
    expect(now.dp1).toEqual([1.5, -2.5]);
    await c.click('#restore-yes'); // the most recent: B's work
    const bWork = (await appState(c)).scene.geometry;
    expect(bWork.p0).toEqual([-1.5, 0.75]);
    expect(bWork.dp1).toEqual([1.5, 3]);
    await c.click('#restore-yes'); // then A's first edit
    const aWork = (await appState(c)).scene.geometry;
    expect(aWork.p0).toEqual([-1.5, -0.2]);
    expect(aWork.dp1).toEqual([1.5, -2.5]);
    await context.close();
  });
});

describe('two tabs and the shader exercise’s text', () => {
  const KEY = 'hermite-lab/v1/shader-exercise';
  const EARLIER = 'hermite-lab/v1/shader-exercise-earlier';
  /** Type `text` into the exercise (as an input event) and wait for its save. */
  const type = async (page: Page, text: string) => {
    await page.evaluate((t) => {
      const field = document.getElementById('shader-ex-body') as HTMLTextAreaElement;
      field.value = t;
      field.dispatchEvent(new Event('input', { bubbles: true }));
    }, text);
    await page.waitForFunction((kt) => localStorage.getItem(kt.k) === kt.t, { k: KEY, t: text }, { polling: 50 });
  };
  const field = (page: Page) =>
    page.evaluate(() => (document.getElementById('shader-ex-body') as HTMLTextAreaElement).value);
  const restore = (page: Page) => page.evaluate(() => document.getElementById('shader-ex-restore')?.click());

  // The Shader workspace shows in each tab: its exercise is built when its panel first shows
  // (ui/panels/panelChunks.ts), as where a student types.
  const SHADER = '#view=shader';
  it('A types, B types, A types again: a new tab shows A’s text, and B’s and A’s first are a Restore away', async () => {
    const a = await openApp(e, SHADER);
    const b = await a.context().newPage();
    await b.goto(`${e.url}${SHADER}`);
    await waitReady(b);
    await type(a, '// A\nreturn vec4(0.0);');
    await type(b, '// B\nreturn vec4(1.0);');
    await a.waitForFunction((k) => (localStorage.getItem(k) ?? '').includes('// A'), EARLIER, { polling: 50 });
    expect(await a.textContent('#shader-ex-saved')).toContain('Another tab saved its text over this one');
    expect(await field(a), 'A’s field is left alone').toContain('// A');
    await type(a, '// A2\nreturn vec4(0.5);');
    expect(await a.textContent('#shader-ex-saved')).toContain('Saved over a text another tab had saved');
    const context = a.context();
    await a.close();
    await b.close();
    const c = await context.newPage();
    await c.goto(`${e.url}${SHADER}`);
    await waitReady(c);
    expect(await field(c)).toContain('// A2');
    expect(await c.evaluate(() => document.getElementById('shader-ex-restore')?.hidden)).toBe(false);
    await restore(c);
    expect(await field(c)).toContain('// B');
    await restore(c);
    expect(await field(c)).toContain('// A\n');
    await context.close();
  });
});

describe('earlier work stays one click away', () => {
  it('(a) fresh loads of link B then link C keep work A, also across a reload', async () => {
    const page = await openApp(e);
    await edit(page, 'dp1.y', '-2.5'); // work A
    await load(page, B);
    expect(await page.isVisible('#restore')).toBe(true);
    await load(page, C); // the offer was not answered
    expect((await appState(page)).scene.geometry.dp1).toEqual([-2, 2]);
    expect(await page.isVisible('#restore')).toBe(true);
    await page.reload();
    await waitReady(page);
    expect(await page.isVisible('#restore')).toBe(true);
    await page.click('#restore-yes');
    expect((await appState(page)).scene.geometry.dp1).toEqual([1.5, -2.5]);
    expect(await page.isVisible('#restore')).toBe(false);
    await page.context().close();
  });

  it('(b) a link opened by hashchange keeps the work it replaced, also across a reload', async () => {
    const page = await openApp(e);
    await edit(page, 'dp1.y', '-2.5'); // work A
    await page.evaluate((b) => {
      location.hash = b;
    }, B);
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots[1]?.p[0] === 1);
    expect(await page.isVisible('#restore')).toBe(true);
    await page.evaluate(() => window.hermiteLab?.session.flush()); // the autosave now holds B
    await page.evaluate((c) => {
      location.hash = c; // and C on top, unanswered
    }, C);
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots[1]?.p[0] === 1.5);
    await page.evaluate(() => window.hermiteLab?.session.flush());
    await page.reload();
    await waitReady(page);
    expect((await appState(page)).scene.geometry.p1).toEqual([1.5, 0]);
    expect(await page.isVisible('#restore')).toBe(true);
    await page.click('#restore-yes');
    expect((await appState(page)).scene.geometry.dp1).toEqual([1.5, -2.5]);
    await page.context().close();
  });

  it('"Keep the link’s scene" is the user’s choice: the offer is gone, also after a reload', async () => {
    const page = await openApp(e);
    await edit(page, 'dp1.y', '-2.5');
    await load(page, B);
    await page.click('#restore-no');
    expect(await page.isVisible('#restore')).toBe(false);
    await page.reload();
    await waitReady(page);
    expect(await page.isVisible('#restore')).toBe(false);
    await page.context().close();
  });

  it('an edited link scene is work too: it is kept when the next link replaces it', async () => {
    const page = await openApp(e, B);
    await edit(page, 'p0.y', '0.75'); // B edited: B′
    await load(page, C);
    await page.click('#restore-yes');
    expect((await appState(page)).scene.geometry.p0).toEqual([0, 0.75]);
    await page.context().close();
  });
});

describe('work longer than a link, or in another basis, survives a reload', () => {
  it('a 66-knot scene file: reload restores it from the autosave; the address is bare; Copy link offers Save scene', async () => {
    const page = await openApp(e);
    const d = lectureScene({ p0: [0, 0], p1: [1, 0], dp0: [1, 0], dp1: [1, 0] }, 0.5, 'hermite');
    const knots = Array.from({ length: 66 }, (_, i) => ({
      p: [i / 4 - 8, (i % 5) / 3] as const,
      in: [0.25, 0.5] as const,
      out: [0.25, 0.5] as const,
      join: 'C1' as const,
    }));
    const file = sceneToJson({ ...d, u: 0.5, spline: { ...d.spline, knots } });
    await page.setInputFiles('#import-file', {
      name: 'long.json',
      mimeType: 'application/json',
      buffer: Buffer.from(file),
    });
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 66);
    await page.evaluate(() => window.hermiteLab?.session.flush());
    expect(await page.evaluate(() => location.hash), 'no link no reader accepts').toBe('');
    const saved = await page.evaluate((k) => localStorage.getItem(k), SAVE_KEY);
    expect(saved?.length ?? 0).toBeGreaterThan(2000);
    await load(page);
    expect(await page.textContent('#notice')).toBe('Restored your work from last time.');
    const knotsBack = await page.evaluate(() => window.hermiteLab?.store.state.scene.spline.knots.map((k) => k.p));
    expect(knotsBack).toEqual(knots.map((k) => k.p));
    await (await exportItem(page, 'copy-link')).click();
    await page.waitForSelector('#link-too-long:not([hidden])');
    expect(await page.textContent('#link-too-long-text')).toMatch(
      /too long for a link \([0-9 ]+ characters; links hold at most 2 000\)/,
    );
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('link-too-long-save');
    await page.close();
  });

  it('a 1 000-knot scene file: its autosave lands by itself, undo brings back the lecture, and a reload restores every knot exactly', async () => {
    const page = await openApp(e);
    const d = lectureScene({ p0: [0, 0], p1: [1, 0], dp0: [1, 0], dp1: [1, 0] }, 0.5, 'hermite');
    // Full-precision numbers and every join kind (C1 where in = out, as a link's default would be).
    const knots = Array.from({ length: 1000 }, (_, i) => {
      const t: readonly [number, number] = [Math.cos(i / 7) / 3, Math.sin(i / 3) / 7];
      const join = (['C0', 'G1', 'C1'] as const)[i % 3] ?? 'C0';
      return {
        p: [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)] as const,
        in: t,
        out: join === 'C1' ? t : ([t[0] * 2, t[1] * 2] as const),
        join,
      };
    });
    const file = sceneToJson({ ...d, u: 0.5, spline: { ...d.spline, rule: { kind: 'manual' }, knots } });
    await page.setInputFiles('#import-file', {
      name: 'long.json',
      mimeType: 'application/json',
      buffer: Buffer.from(file),
    });
    await page.waitForFunction(() => window.hermiteLab?.store.state.scene.spline.knots.length === 1000);
    await waitSaveState(page, 'idle'); // no flush: the debounced write itself
    // the join count, measured after the import's frame, is written
    await page.waitForFunction(() =>
      /^998 joins: \d/.test(document.getElementById('spline-joins-summary')?.textContent ?? ''),
    );
    const saved = await page.evaluate((k) => localStorage.getItem(k), SAVE_KEY);
    await page.click('#undo');
    expect((await appState(page)).scene.spline.knots.length).toBe(2);
    await page.click('#redo');
    expect((await appState(page)).scene.spline.knots.length).toBe(1000);
    await waitSaveState(page, 'idle');
    expect(await page.evaluate((k) => localStorage.getItem(k), SAVE_KEY)).toBe(saved);
    await load(page);
    expect(await page.textContent('#notice')).toBe('Restored your work from last time.');
    const back = await page.evaluate(() => window.hermiteLab?.store.state.scene.spline.knots);
    expect(back).toEqual(knots.map((k) => ({ p: [...k.p], in: [...k.in], out: [...k.out], join: k.join })));
    await page.close();
  }, 120_000);

  it('a scene in the Bézier basis: the bare address restores it, basis and rows', async () => {
    const page = await openApp(e);
    await load(page, '#basis=bezier&g=0,0;1,1;2,1;3,0');
    await page.evaluate(() => window.hermiteLab?.session.flush());
    await load(page, '');
    expect(await page.textContent('#notice')).toBe('Restored your work from last time.');
    const s = await appState(page);
    expect(s.scene.basis.id).toBe('bezier');
    expect(s.scene.geometry).toEqual({ p0: [0, 0], p1: [3, 0], dp0: [3, 3], dp1: [3, -3] });
    await page.close();
  });
});

describe('storage that fails is reported once', () => {
  const cases: [string, string, RegExp][] = [
    [
      'full (QuotaExceededError)',
      `Storage.prototype.setItem = function () { throw new DOMException('full', 'QuotaExceededError'); };`,
      /full/,
    ],
    [
      'getItem throws',
      `Storage.prototype.getItem = function () { throw new DOMException('no', 'SecurityError'); };`,
      /not being saved/,
    ],
    [
      'storage absent',
      `Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('denied', 'SecurityError'); } });`,
      /not being saved/,
    ],
    ['writes that do not stick', `Storage.prototype.setItem = function () {};`, /not being saved/],
  ];
  for (const [name, script, reason] of cases) {
    it(`${name}: a polite notice with Save scene (JSON), said once`, async () => {
      const context = await e.browser.newContext({ acceptDownloads: true });
      await context.addInitScript(`${script}
        window.__warnings = 0; // times the warning's text was (re)written
        new MutationObserver((ms) => {
          for (const m of ms) if (m.target.id === 'storage-warning-text' && m.addedNodes.length > 0) window.__warnings++;
        }).observe(document, { subtree: true, childList: true });`);
      const page = await context.newPage();
      await page.goto(e.url);
      await waitReady(page);
      for (let i = 0; i < 3; i++) await edit(page, 'p0.x', String(-1 - i / 10)); // autosaves that fail
      await page.waitForSelector('#storage-warning:not([hidden])');
      const text = await page.textContent('#storage-warning');
      expect(text).toContain('Your work is not being saved in this browser');
      expect(text).toMatch(reason);
      expect(await page.getAttribute('#storage-warning', 'role')).toBe('status');
      expect(await page.evaluate(() => (window as unknown as { __warnings: number }).__warnings)).toBe(1);
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#storage-save')]);
      expect(download.suggestedFilename()).toContain('.json');
      await context.close();
    });
  }
});

/** Leave `text` as the autosave when the page goes (after the app's own flush on pagehide). */
const spoilSave = (page: Page, text: string) =>
  page.evaluate(([k, v]) => window.addEventListener('pagehide', () => localStorage.setItem(k, v)), [
    SAVE_KEY,
    text,
  ] as const);

describe('an unreadable autosave', () => {
  it('is reported as unreadable, kept under a recovery key, and never doubled or overwritten', async () => {
    const page = await openApp(e);
    await spoilSave(page, 'garbage');
    await load(page);
    const notice = await page.textContent('#notice');
    expect(notice).not.toContain('Restored');
    expect(notice).toContain('could not be read');
    expect(notice).toContain(RECOVERY_KEY);
    expect((await appState(page)).scene.geometry.p0).toEqual([-1.5, -0.2]);
    expect(await page.evaluate((k) => localStorage.getItem(k), RECOVERY_KEY)).toBe('garbage');
    await spoilSave(page, 'garbage');
    await load(page); // the same unreadable value again: the same key, no second copy
    expect(await page.textContent('#notice')).toContain(RECOVERY_KEY);
    const keys = () =>
      page.evaluate(() =>
        Object.keys(localStorage)
          .filter((k) => k.startsWith('hermite-lab/v1/unreadable'))
          .sort(),
      );
    expect(await keys()).toEqual([RECOVERY_KEY]);
    // different garbage later does not overwrite the first recovery
    await spoilSave(page, '{"half a json');
    await load(page, B); // with a link: the link opens, the unreadable save is still reported
    expect((await appState(page)).scene.geometry.p1).toEqual([1, 0]);
    expect(await page.textContent('#notice')).toContain('could not be read');
    expect(await page.evaluate((k) => localStorage.getItem(k), RECOVERY_KEY)).toBe('garbage');
    expect((await keys()).length).toBe(2);
    await page.context().close();
  });
});

// ---- the fuzz ------------------------------------------------------------------------------

const FUZZ_N = Number(process.env.HASH_FUZZ_N ?? 500);
const coord = fc.double({ min: -50, max: 50, noNaN: true }).map((v) => Math.round(v * 1e4) / 1e4 || 0);
const validLink = fc
  .record({
    scene: fc
      .record({
        geometry: fc.record({
          p0: fc.tuple(coord, coord),
          p1: fc.tuple(coord, coord),
          dp0: fc.tuple(coord, coord),
          dp1: fc.tuple(coord, coord),
        }),
        t: fc.double({ min: 0, max: 1, noNaN: true }).map((v) => Math.round(v * 1e3) / 1e3 || 0),
        mode: fc.constantFrom('linear' as const, 'hermite' as const),
      })
      .map((r) => lectureScene(r.geometry, r.t, r.mode)),
    step: fc.integer({ min: 0, max: LECTURE_LENGTH }),
    projector: fc.constant(false),
    exercise: fc.constantFrom(null, ...EXERCISES.map((x) => x.id)),
  })
  .map(linkFor);
const junk = fc.constantFrom('abc', '1e999', 'NaN', '', '%E0%A4%A', '<b>x</b>', '1,2,3', 'Infinity', '2e6', ' , ');
const badLink = fc
  .tuple(validLink, fc.constantFrom('p0', 'p1', 'dp0', 'dp1', 't', 'step', 'mode', 'ex'), junk)
  .map(([l, key, v]) => l.replace(new RegExp(`(^|&)${key}=[^&]*`), `$1${key}=${v}`));
const anyText = fc
  .string({ minLength: 1, maxLength: 60 })
  .filter((s) => s.trim().length > 0)
  .map((s) => encodeURIComponent(s));
const tooLong = fc.nat().map((n) => `p0=1,1&t=0.5&x=${n}${'1'.repeat(2100)}`);
const fuzzLink = fc.oneof(
  { weight: 5, arbitrary: validLink },
  { weight: 3, arbitrary: badLink },
  { weight: 1, arbitrary: anyText },
  { weight: 1, arbitrary: tooLong },
);

interface Outcome {
  hash: string;
  how: number;
  before: unknown;
  after: { spline: unknown; mode: string; step: number; exercise: string | null; t: number };
  errors: number;
  infos: number;
  tSet: number;
  /** The link equalled the address already (no navigation, no hashchange): nothing to open. */
  same: boolean;
}

/** Drive links through hashchange in the page, in four timings; returns what happened to each. */
function drive(page: Page, links: string[], offset: number): Promise<Outcome[]> {
  return page.evaluate(
    async ({ links, offset }) => {
      const app = window.hermiteLab;
      if (!app) throw new Error('no app');
      let errors = 0;
      let infos = 0;
      const show = app.notice.show.bind(app.notice);
      app.notice.show = (m, kind) => {
        if (kind === 'error') errors++;
        else infos++;
        show(m, kind);
      };
      const out: Outcome[] = [];
      const nextHashChange = () =>
        new Promise<void>((res) => {
          const done = () => {
            clearTimeout(timer);
            window.removeEventListener('hashchange', done);
            res();
          };
          const timer = setTimeout(done, 200); // a hash equal to the current one fires no event
          window.addEventListener('hashchange', done);
        });
      for (let i = 0; i < links.length; i++) {
        const how = (i + offset) % 4;
        const s = app.store.state;
        const before = s.scene.spline;
        errors = 0;
        infos = 0;
        app.store.dispatch({ type: 'play', on: how === 3 });
        if (how === 3) await new Promise((r) => setTimeout(r, Math.random() * 30));
        else app.store.dispatch({ type: 'setU', u: (s.scene.u + 0.137) % 1 }); // an autosave pending
        const event = nextHashChange();
        const prior = location.hash;
        location.hash = links[i] ?? '';
        const hash = location.hash;
        let tSet = Number.NaN;
        if (how === 1 || how === 2) app.session.flush(); // the autosave between the change and the event
        if (how === 2) {
          tSet = 0.321;
          app.store.dispatch({ type: 'setU', u: tSet });
        }
        await event;
        await new Promise((r) => setTimeout(r, 0));
        const a = app.store.state;
        out.push({
          hash,
          how,
          before,
          after: { spline: a.scene.spline, mode: a.scene.mode, step: a.step, exercise: a.exercise, t: a.scene.u },
          errors,
          infos,
          tSet,
          same: prior === hash,
        });
      }
      app.store.dispatch({ type: 'play', on: false });
      app.notice.show = show;
      return out;
    },
    { links, offset },
  );
}

describe('fuzzed links through hashchange', () => {
  it(
    `${FUZZ_N} links, valid and invalid, in four timings: each applied or refused with a message`,
    async () => {
      const links = fc.sample(fuzzLink, { numRuns: FUZZ_N, seed: Number(process.env.HASH_FUZZ_SEED ?? 418) });
      const page = await openApp(e);
      const outcomes: Outcome[] = [];
      for (let i = 0; i < links.length; i += 100) outcomes.push(...(await drive(page, links.slice(i, i + 100), i)));
      const lost: { hash: string; how: number; why: string }[] = [];
      let applied = 0;
      let refused = 0;
      let unchanged = 0;
      for (const o of outcomes) {
        if (o.same) {
          unchanged++;
          continue;
        }
        const l = parseLink(o.hash);
        if (l.ok) {
          const want = l.value;
          const same =
            JSON.stringify(o.after.spline) === JSON.stringify(want.scene.spline) &&
            // a lecture step owns the mode (the store draws the scene in the step's mode)
            o.after.mode === (want.step > 0 ? stepAt(want.step).mode : want.scene.mode) &&
            o.after.step === want.step &&
            o.after.exercise === want.exercise &&
            (o.how === 3 || Number.isNaN(o.tSet) || o.after.t === o.tSet);
          if (same && o.errors === 0) applied++;
          else lost.push({ hash: o.hash, how: o.how, why: same ? 'error shown' : 'not applied' });
        } else if (o.errors === 1 && JSON.stringify(o.after.spline) === JSON.stringify(o.before)) refused++;
        else lost.push({ hash: o.hash, how: o.how, why: `refused with ${o.errors} messages` });
      }
      console.log(
        `hash fuzz: ${outcomes.length} links, ${applied} applied, ${refused} refused with a message, ` +
          `${unchanged} equal to the address already, ${lost.length} lost`,
      );
      const timings = ['hashchange', 'autosave before the event', 'autosave, then t moves', 'Play running'];
      for (const [i, name] of timings.entries()) {
        const n = outcomes.filter((o) => o.how === i).length;
        console.log(`  ${name}: ${n} links, ${lost.filter((x) => x.how === i).length} lost`);
      }
      expect(lost.slice(0, 5)).toEqual([]);
      expect(unchanged).toBeLessThan(FUZZ_N / 100);
      expect(applied + refused + unchanged).toBe(FUZZ_N);
      await page.context().close();
    },
    30_000 + FUZZ_N * 60,
  );
});
