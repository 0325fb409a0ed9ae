/**
 * The clicker never dies: PageDown/PageUp, arrows, Space and "." / b drive the lecture whatever
 * was clicked before — a field just typed into, the preset <select>, a button, the file input, a
 * handle — and no control acts on a lecture key. Real keyboard input on the production build.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { stepNumber } from '../../src/model/lessons/lecture';
import { PRESETS } from '../../src/model/state/presets';
import { appState, type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const step = async (page: Awaited<ReturnType<typeof openApp>>) => (await appState(page)).step;

describe('the clicker', () => {
  it('steps after typing a value in the Geometry table (Enter keeps focus there)', async () => {
    const page = await openApp(e, '#step=2');
    await page.fill('input[data-key="p1.x"]', '1.25');
    await page.press('input[data-key="p1.x"]', 'Enter');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-key'))).toBe('p1.x');
    expect((await appState(page)).scene.geometry.p1[0]).toBe(1.25);
    await page.keyboard.press('PageDown');
    expect(await step(page)).toBe(3);
    await page.keyboard.press('PageUp');
    expect(await step(page)).toBe(2);
    // the field keeps its own editing keys: arrows and Space edit text, they do not step
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('Space');
    expect(await step(page)).toBe(2);
    await page.context().close();
  });

  it('steps with the preset menu focused, and the menu does not replace the curve', async () => {
    const page = await openApp(e, '#step=3');
    const before = (await appState(page)).scene.geometry;
    await page.focus('#preset');
    // 3 → 4 → 5 → 6 → 5 → 4: each key is a lecture step, none moves the menu
    for (const key of ['PageDown', 'ArrowRight', 'PageDown', 'PageUp', 'ArrowLeft']) await page.keyboard.press(key);
    const s = await appState(page);
    expect(s.step).toBe(4);
    expect(s.scene.geometry).toEqual(before);
    expect(await page.getAttribute('#preset', 'aria-expanded')).toBe('false');
    await page.keyboard.press('PageDown');
    expect(await step(page)).toBe(5);
    await page.context().close();
  });

  it('step 6 at 1024×768: click Preset, PageDown, click the canvas: the lecture moved, the curve is kept', async () => {
    // A native <select> popup swallowed the PageDown and applied the option under the next click.
    const page = await openApp(e, '#step=6', { width: 1024, height: 768 });
    const before = (await appState(page)).scene.spline;
    await page.click('#preset');
    expect(await page.isVisible('#preset-menu')).toBe(true);
    await page.keyboard.press('PageDown');
    expect(await step(page)).toBe(7);
    expect(await page.isVisible('#preset-menu')).toBe(false);
    expect(await page.getAttribute('#preset', 'aria-expanded')).toBe('false');
    const box = await page.locator('#canvas').boundingBox();
    if (!box) throw new Error('no canvas');
    await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.85);
    const s = await appState(page);
    expect(s.step).toBe(7);
    expect(s.scene.spline).toEqual(before);
    await page.context().close();
  });

  it('the preset and exercise menus by keyboard: arrows, Home/End, type-ahead, Enter, Space, Escape', async () => {
    const page = await openApp(e);
    const focused = () => page.evaluate(() => document.activeElement?.id ?? '');
    await page.focus('#preset');
    await page.keyboard.press('Enter');
    expect(await focused()).toBe('preset-s-curve');
    const last = `preset-${PRESETS[PRESETS.length - 1]?.id}`;
    await page.keyboard.press('End');
    expect(await focused()).toBe(last);
    await page.keyboard.press('ArrowDown'); // wraps
    expect(await focused()).toBe('preset-s-curve');
    await page.keyboard.press('Home');
    await page.keyboard.press('ArrowUp');
    expect(await focused()).toBe(last);
    // "b" and "." are type-ahead here: they neither blank the screen nor leave the menu
    await page.keyboard.press('b');
    await page.keyboard.press('.');
    expect(await page.isHidden('#blank')).toBe(true);
    expect(await page.isVisible('#preset-menu')).toBe(true);
    await page.keyboard.press('l'); // Loop
    expect(await focused()).toBe('preset-loop');
    await page.keyboard.press('Escape');
    expect([await page.isVisible('#preset-menu'), await focused()]).toEqual([false, 'preset']);
    expect((await appState(page)).scene.geometry.p0).not.toEqual([-0.6, -0.6]);
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('l');
    await page.keyboard.press('Enter');
    expect((await appState(page)).scene.geometry.p0).toEqual([-0.6, -0.6]);
    expect([await page.isVisible('#preset-menu'), await focused()]).toEqual([false, 'preset']);
    // the exercise menu is a choice: Space picks, the menu reopens on the checked item
    await page.focus('#exercise');
    await page.keyboard.press('ArrowDown');
    expect(await focused()).toBe('exercise-none');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press(' ');
    expect((await appState(page)).exercise).toBe('match');
    // the menu shows the choice on the next frame (the panels update there)
    await page.waitForFunction(
      () => document.getElementById('exercise-match')?.getAttribute('aria-checked') === 'true',
    );
    expect(await page.textContent('#exercise-value')).toBe('Match the dashed curve');
    await page.keyboard.press('Enter');
    expect(await focused()).toBe('exercise-match');
    await page.keyboard.press('Tab');
    expect(await page.isVisible('#exercise-menu')).toBe(false);
    await page.context().close();
  });

  it('Space on a focused button steps the lecture and does not press the button', async () => {
    const page = await openApp(e, '#step=4&p0=-1,0');
    await page.focus('#reset');
    await page.keyboard.press('Space');
    const s = await appState(page);
    expect(s.step).toBe(5);
    expect(s.scene.geometry.p0).toEqual([-1, 0]); // Reset was not pressed
    await page.focus('#step-next');
    await page.keyboard.press('Space'); // one step, not two (keydown steps, the keyup click is swallowed)
    expect(await step(page)).toBe(6);
    await page.context().close();
  });

  it('steps with the file input focused, and no file chooser opens', async () => {
    const page = await openApp(e, '#step=1');
    let chooser = false;
    page.on('filechooser', () => {
      chooser = true;
    });
    await page.focus('#import-file');
    await page.keyboard.press('Space');
    await page.keyboard.press('PageDown');
    await page.waitForTimeout(200);
    expect(await step(page)).toBe(3);
    expect(chooser).toBe(false);
    await page.context().close();
  });

  it('Ctrl+Z works while a handle has focus; arrows there nudge, they do not step', async () => {
    const page = await openApp(e, '#step=2');
    const before = (await appState(page)).scene.geometry.p0;
    await page.focus('[data-entry="p0"]');
    await page.keyboard.press('ArrowRight');
    expect((await appState(page)).scene.geometry.p0[0]).toBeCloseTo(before[0] + 0.01, 9);
    expect(await step(page)).toBe(2);
    await page.waitForTimeout(800); // the nudge burst ends: one undo step
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry.p0).toEqual(before);
    await page.keyboard.press('PageDown');
    expect(await step(page)).toBe(3);
    await page.context().close();
  });

  it('"." and b blank the screen; the next clicker key brings it back without stepping', async () => {
    const page = await openApp(e, '#step=2');
    const blank = () => page.evaluate(() => !(document.getElementById('blank') as HTMLElement).hidden);
    await page.keyboard.press('.');
    expect(await blank()).toBe(true);
    await page.keyboard.press('PageDown');
    expect([await blank(), await step(page)]).toEqual([false, 2]);
    await page.keyboard.press('b');
    expect(await blank()).toBe(true);
    await page.keyboard.press('Escape');
    expect(await blank()).toBe(false);
    await page.keyboard.press('b');
    await page.keyboard.press('b');
    expect(await blank()).toBe(false);
    await page.context().close();
  });

  it('a whole lecture at 1024×768 in projector mode from the clicker alone, after clicking around', async () => {
    const page = await openApp(e, '#projector=1', { width: 1024, height: 768 });
    // whatever the lecturer clicked before: the t slider, a mode radio, then the canvas
    await page.focus('#t');
    await page.keyboard.press('PageDown');
    const seen: [number, string, string][] = [];
    for (let i = 0; i < 8; i++) {
      const s = await appState(page);
      await page.waitForFunction((n) => document.getElementById('step-indicator')?.textContent === `${n} / 8`, s.step);
      seen.push([s.step, s.scene.mode, (await page.textContent('#step-indicator')) ?? '']);
      // mid-lecture the lecturer touches things: the preset menu, the weights checkbox, the Play button
      if (i === 2) await page.focus('#preset');
      if (i === 4) await page.focus('#weights');
      if (i === 5) await page.focus('#play');
      await page.keyboard.press('PageDown');
    }
    expect(seen.map((r) => r[0])).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    expect(seen.map((r) => r[1])).toEqual(['linear', ...Array(7).fill('hermite')]);
    expect(seen[0]?.[2]).toBe('1 / 8');
    // the last PageDown goes on from the lecture into the splines lesson, and PageUp comes back
    expect(await step(page)).toBe(9);
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === 'Splines 1 / 7');
    await page.keyboard.press('PageUp');
    expect(await step(page)).toBe(8);
    await page.context().close();
  });
});

describe('each lesson keeps its scene across the clicker', () => {
  it('step 8 → PageDown → PageUp shows the lecture’s curve again, edits and all', async () => {
    const page = await openApp(e, '#step=basis-functions&p0=-1.25,0.75');
    const lecture = (await appState(page)).scene.spline;
    await page.focus('#step-next');
    await page.keyboard.press('PageDown');
    const splines = await appState(page);
    expect(splines.step).toBe(9);
    expect(splines.scene.spline.knots.length).toBe(3);
    await page.keyboard.press('PageUp');
    const back = await appState(page);
    expect(back.step).toBe(8);
    expect(back.scene.spline).toEqual(lecture);
    // the panel shows the step on the next frame
    await page.waitForFunction(() => document.getElementById('step-indicator')?.textContent === '8 / 8');
    await page.context().close();
  });

  it('the centripetal step by clicker equals it by its link (the uneven knots whose uniform curve loops)', async () => {
    const page = await openApp(e, '#step=zero-tangent');
    await page.focus('#step-next');
    await page.keyboard.press('PageDown');
    const clicked = await appState(page);
    await page.context().close();
    const linked = await openApp(e, '#step=centripetal');
    const opened = await appState(linked);
    expect(clicked.step).toBe(stepNumber('centripetal'));
    expect(opened.step).toBe(stepNumber('centripetal'));
    expect(clicked.scene.spline).toEqual(opened.scene.spline);
    expect(clicked.scene.spline.knots.length).toBe(4);
    await linked.context().close();
  });

  it('Reset lesson brings the lesson’s curve back, and one Undo brings the edited one back', async () => {
    const page = await openApp(e, '#step=coordinates&p0=-1.25,0.75');
    const edited = (await appState(page)).scene.geometry;
    await page.click('#step-reset');
    const reset = await appState(page);
    expect(reset.step).toBe(3);
    expect(reset.scene.geometry.p0).not.toEqual(edited.p0);
    await page.keyboard.press('Control+z');
    expect((await appState(page)).scene.geometry).toEqual(edited);
    await page.context().close();
  });

  it('steps 12–13 show the parameter they talk about: α to uniform live in the centripetal step', async () => {
    const page = await openApp(e, '#step=centripetal');
    const row = page.locator('#step-params .spline-param:not([hidden])');
    await row.first().waitFor();
    expect(await row.count()).toBe(1);
    await page.click('#step-params button[data-value="0"]');
    expect((await appState(page)).scene.spline.rule).toEqual({ kind: 'catmull-rom', alpha: 0 });
    await page.fill('#step-params .spline-param:not([hidden]) .spline-number', '0.5');
    await page.press('#step-params .spline-param:not([hidden]) .spline-number', 'Enter');
    expect((await appState(page)).scene.spline.rule).toEqual({ kind: 'catmull-rom', alpha: 0.5 });
    await page.context().close();
    const tension = await openApp(e, '#step=tension');
    await tension.locator('#step-params .spline-param:not([hidden])').first().waitFor();
    await tension.fill('#step-params .spline-param:not([hidden]) .spline-number', '0.25');
    await tension.press('#step-params .spline-param:not([hidden]) .spline-number', 'Enter');
    expect((await appState(tension)).scene.spline.rule).toEqual({ kind: 'cardinal', tension: 0.25 });
    await tension.context().close();
  });
});
