/**
 * The shader panel on the production build: the exercise's text survives a reload (its own
 * storage key), a storage failure says so and keeps the text in the field, the new controls have
 * their names in the accessibility tree, and the exercise checks from the keyboard.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type E2E, openApp, openWorkspace, startE2E, waitReady } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

const KEY = 'hermite-lab/v1/shader-exercise';
const BODY = 'vec4 T = vec4(t * t * t, t * t, t, 1.0);\nreturn T * M; // mine';

describe('the shader exercise in the built app', () => {
  it('keeps the student’s text across a reload, under its own key, and checks it', async () => {
    const page = await openApp(e, '#view=shader', { width: 1920, height: 1080 });
    await page.evaluate(() => {
      (document.getElementById('shader-exercise') as HTMLDetailsElement).open = true;
    });
    const field = page.getByRole('textbox', { name: 'Body of vec4 basis(float t, mat4 M) {' });
    await field.fill(BODY);
    await page.waitForFunction((k) => localStorage.getItem(k) !== null, KEY);
    expect(await page.evaluate((k) => localStorage.getItem(k), KEY)).toBe(BODY);
    await page.reload();
    await waitReady(page);
    expect(await page.inputValue('#shader-ex-body')).toBe(BODY);
    // the restored text is checked when the exercise is opened
    expect(await page.textContent('#shader-ex-verdict')).toBe('');
    await page.evaluate(() => {
      (document.getElementById('shader-exercise') as HTMLDetailsElement).open = true;
    });
    await page.waitForFunction(() => /correct$/.test(document.getElementById('shader-ex-verdict')?.textContent ?? ''));
    // Reset goes back to the template, and that is what is kept
    await page.getByRole('button', { name: 'Reset to the template' }).click();
    await page.waitForFunction((k) => localStorage.getItem(k)?.includes('vec4(0.0, 0.0, t, 1.0)'), KEY);
    await page.context().close();
  });

  it('says so when storage fails, and nothing is lost in the field', async () => {
    const context = await e.browser.newContext({ viewport: { width: 1366, height: 768 } });
    await context.addInitScript(
      `Storage.prototype.setItem = function () { throw new DOMException('full', 'QuotaExceededError'); };`,
    );
    const page = await context.newPage();
    await page.goto(`${e.url}#view=shader`);
    await waitReady(page);
    await page.evaluate(() => {
      (document.getElementById('shader-exercise') as HTMLDetailsElement).open = true;
    });
    await page.fill('#shader-ex-body', BODY);
    await page.waitForSelector('#shader-ex-saved:not([hidden])');
    expect(await page.textContent('#shader-ex-saved')).toMatch(
      /^Not saved: its storage is full\. Your text stays in the field/,
    );
    expect(await page.inputValue('#shader-ex-body')).toBe(BODY);
    await context.close();
  });

  it('names its controls in the accessibility tree, and checks from the keyboard', async () => {
    const page = await openApp(e, '', { width: 1366, height: 768 });
    await openWorkspace(page, 'shader');
    const panel = page.locator('#shader-panel');
    const closed = await panel.ariaSnapshot();
    expect(closed).toContain('heading "Vertex shader curve.vert, as the app compiled it"');
    expect(closed).toContain('region "Source of curve.vert, the vertex shader"');
    expect(closed).toContain('table "uniform mat4 u_basis = M, by rows as on the slide:"');
    expect(closed).toContain('table "G of the segment under u:"');
    // the disclosure opens from the keyboard
    await page.locator('#shader-exercise > summary').focus();
    await page.keyboard.press('Enter');
    const open = await panel.ariaSnapshot();
    expect(open).toContain('textbox "Body of vec4 basis(float t, mat4 M) {"');
    expect(open).toContain('button "Check my shader"');
    expect(open).toContain('button "Reset to the template"');
    expect(open).toContain('checkbox "Draw my curve"');
    // type into the field, Tab leaves it (not captured), Enter on Check checks
    await page.getByRole('textbox', { name: 'Body of vec4 basis(float t, mat4 M) {' }).fill('return vec4(t) * Q;');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('shader-ex-check');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() =>
      /Does not compile/.test(document.getElementById('shader-ex-verdict')?.textContent ?? ''),
    );
    const errors = page.getByRole('list', { name: 'Compiler messages' });
    expect(await errors.textContent()).toMatch(/^Line 1: /);
    expect(await page.getAttribute('#shader-ex-verdict', 'role')).toBe('status');
    await page.context().close();
  });
});
