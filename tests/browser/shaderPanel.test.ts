/**
 * The live vertex shader and the shader exercise in the real app (docs/shader.md): the panel
 * shows curve.vert and its uniforms' values as they change; the exercise compiles a student's
 * basis() in a program of its own, checks it by transform feedback against the CPU, maps compile
 * errors to the student's lines, survives hostile text, and the main view still draws afterwards.
 */
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { commands, page } from 'vitest/browser';
import type { App } from '../../src/app/compose';
import { curvePoint, HERMITE_MATRIX } from '../../src/math/hermite';
import { cssPt, cssToWorld, worldToCss, worldToDeviceBottomUp } from '../../src/math/space';
import { registeredChoice } from '../../src/model/bases/basisChoice';
import { entryHandle, handlePosition } from '../../src/model/canvas/handles';
import { formatNumber } from '../../src/model/core/format';
import { CANVAS_COLOR, rgb } from '../../src/model/display/palette';
import { sceneSegment } from '../../src/model/state/scene';
import curveVertexSource from '../../src/render/gl/curve.vert?raw';
import { katexReady } from '../../src/ui/kit/texPanel';
import { SHADER_EXERCISE_KEY, SHADER_EXERCISE_STARTER } from '../../src/ui/panels/shaderExercisePanel';
import { STORAGE_KEY } from '../../src/ui/session/session';
import { createSafeStorage } from '../../src/ui/session/storage';
import { mountApp } from './appHarness';
import { frames } from './glHelpers';

let app: App;
beforeEach(async () => {
  await page.viewport(1280, 800);
  app = mountApp();
  app.store.dispatch({ type: 'setWorkspace', workspace: 'shader' }); // the panel shows in its workspace
  await katexReady();
  await frames(2);
});
afterEach(() => app.dispose());

const el = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;
const field = () => el<HTMLTextAreaElement>('shader-ex-body');
const CORRECT = '// T = [t³ t² t 1]\nvec4 T = vec4(t * t * t, t * t, t, 1.0);\nreturn T * M;';

/** Type `text` as the body and check it now; the verdict and the listed messages. */
function check(text: string) {
  field().value = text;
  field().dispatchEvent(new Event('input'));
  app.panels.shaderExercise.check();
  const errors = Array.from(el('shader-ex-errors').querySelectorAll('li'), (li) => li.textContent ?? '');
  return { verdict: el('shader-ex-verdict').textContent ?? '', errors };
}

/** The main view draws the curve: the GL pixel at the CPU's p(0.5) has the curve's colour. */
function mainViewDrawsCurve(): boolean {
  const gl = app.gl;
  if (!gl) throw new Error('no WebGL2');
  app.drawNow();
  const [x, y] = worldToDeviceBottomUp(app.view, curvePoint(sceneSegment(app.store.state.scene), 0.5, HERMITE_MATRIX));
  const px = new Uint8Array(4);
  gl.readPixels(Math.floor(x), Math.floor(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const ink = rgb(CANVAS_COLOR.curve).map((v) => Math.round(v * 255));
  return Math.abs(px[0]! - ink[0]!) + Math.abs(px[1]! - ink[1]!) + Math.abs(px[2]! - ink[2]!) < 24;
}

describe('the live vertex shader', () => {
  it('shows curve.vert’s own text, highlighted, with the lines that read u_basis marked', () => {
    const code = el('shader-code');
    const lines = Array.from(code.querySelectorAll('.glsl__text'), (l) => l.textContent?.replace(/\n$/, '') ?? '');
    expect(lines.join('\n')).toBe(curveVertexSource.replace(/\s+$/, ''));
    expect(code.querySelector('.tok--keyword')?.textContent).toBeTruthy();
    expect(Array.from(code.querySelectorAll('.tok--type'), (t) => t.textContent)).toContain('mat4');
    expect(Array.from(code.querySelectorAll('.tok--uniform'), (t) => t.textContent)).toContain('u_basis');
    expect(code.querySelector('.tok--comment')).not.toBeNull();
    expect(code.querySelector('.tok--number')).not.toBeNull();
    const marked = Array.from(code.querySelectorAll('.glsl__line--basis'), (l) => l.textContent ?? '');
    expect(marked.length).toBeGreaterThanOrEqual(2); // the declaration and its uses
    for (const l of marked) expect(l).toContain('u_basis');
  });

  it('shows u_basis as the Hermite matrix, row by row, and by column as GLSL stores it; linear mode switches it', async () => {
    const rows = () =>
      Array.from(el('shader-values').querySelectorAll('.shader-matrix tr'), (tr) =>
        Array.from(tr.querySelectorAll('td'), (td) => td.textContent),
      );
    expect(rows()).toEqual([
      ['2', '−2', '1', '1'],
      ['−3', '3', '−2', '−1'],
      ['0', '0', '1', '0'],
      ['1', '0', '0', '0'],
    ]);
    expect(el('shader-values').textContent).toContain(
      'In memory: (2, −3, 0, 1), (−2, 3, 0, 0), (1, −2, 1, 0), (1, −1, 0, 0).',
    );
    app.store.dispatch({ type: 'setMode', mode: 'linear' });
    await frames(2);
    expect(rows()[2]).toEqual(['−1', '1', '0', '0']);
  });

  it('follows the basis: Bézier’s M and G’s rows P0 … P3; the exercise checks against that M', async () => {
    app.store.dispatch({ type: 'setBasis', basis: registeredChoice('bezier'), keep: 'curve' });
    await frames(2);
    const first = el('shader-values').querySelector('.shader-matrix tr');
    expect(Array.from(first?.querySelectorAll('td') ?? [], (td) => td.textContent)).toEqual(['−1', '3', '−3', '1']);
    const names = Array.from(el('shader-values').querySelectorAll('.shader-geometry th'), (th) => th.textContent);
    expect(names).toEqual(['P0', 'P1', 'P2', 'P3']);
    expect(check(CORRECT).verdict).toMatch(/correct$/);
  });

  it('follows a dragged point: G’s p0 shows the new value', async () => {
    const canvas = el<HTMLCanvasElement>('canvas');
    const r = canvas.getBoundingClientRect();
    const c = worldToCss(app.view, handlePosition(app.store.state.scene, entryHandle(app.store.state.scene, 'p0')));
    const from: [number, number] = [r.left + c[0], r.top + c[1]];
    const to: [number, number] = [from[0] + 90, from[1] - 40];
    await commands.mouseDrag([from, to]);
    await frames(2);
    const p0 = sceneSegment(app.store.state.scene).p0;
    const expected = cssToWorld(app.view, cssPt(to[0] - r.left, to[1] - r.top));
    expect(p0[0]).toBeCloseTo(expected[0], 1);
    const row = el('shader-values').querySelector('.shader-geometry tr');
    const cells = Array.from(row?.querySelectorAll('td') ?? [], (td) => td.textContent);
    expect(cells).toEqual([formatNumber(p0[0]), formatNumber(p0[1])]);
    expect(cells[0]).not.toBe(formatNumber(-1.5));
  });
});

describe('the shader exercise', () => {
  it('draws nothing and checks nothing while the exercise is closed', async () => {
    await frames(3);
    expect(el('shader-ex-verdict').textContent).toBe('');
    expect(el<HTMLCanvasElement>('shader-overlay').hidden).toBe(true);
  });

  it('accepts a correct body: max error ≤ 1e-5, and draws the student’s curve on the overlay', async () => {
    el<HTMLDetailsElement>('shader-exercise').open = true;
    const { verdict, errors } = check(CORRECT);
    expect(errors).toEqual([]);
    const m = /^max error (\S+): correct$/.exec(verdict);
    expect(m, verdict).not.toBeNull();
    expect(Number((m?.[1] ?? '').replace('−', '-'))).toBeLessThanOrEqual(1e-5);
    expect(el('shader-ex-verdict').dataset.pass).toBe('true');
    await frames(2);
    const overlay = el<HTMLCanvasElement>('shader-overlay');
    expect(overlay.hidden).toBe(false);
    // the dashed curve passes through p(0.5): some pixel near it is the overlay's orange
    const ctx = overlay.getContext('2d');
    const q = worldToCss(app.view, curvePoint(sceneSegment(app.store.state.scene), 0.5, HERMITE_MATRIX));
    const d = app.view.dpr;
    const px =
      ctx?.getImageData(Math.round(q[0] * d) - 8, Math.round(q[1] * d) - 8, 17, 17).data ?? new Uint8ClampedArray();
    let opaque = 0;
    for (let i = 3; i < px.length; i += 4) if ((px[i] ?? 0) > 200) opaque++;
    expect(opaque).toBeGreaterThan(0);
    expect(mainViewDrawsCurve()).toBe(true);
  });

  it('rejects a wrong body, naming the t where it is wrong', () => {
    // wrong only at t = 1 (exactly representable: the last of the 64 values)
    const { verdict } = check(
      'vec4 T = vec4(t * t * t, t * t, t, 1.0);\nif (t == 1.0) return vec4(0.0);\nreturn T * M;',
    );
    expect(verdict).toMatch(/^wrong at t = 1: expected \(1\.50, 0\.20\), got \(0\.00, 0\.00\)$/);
    expect(el('shader-ex-verdict').dataset.pass).toBe('false');
    // the starting template is wrong too (t³ and t² missing)
    expect(check(SHADER_EXERCISE_STARTER).verdict).toMatch(
      /^wrong at t = 1: expected \(1\.50, 0\.20\), got \(0\.00, 2\.80\)/,
    );
  });

  it('reports a syntax error on the student’s own line, and marks it in the gutter', () => {
    const { verdict, errors } = check('vec4 T = vec4(t * t * t, t * t, t, 1.0);\n\nreturn T * Q;');
    expect(verdict).toBe('Does not compile: see the messages beside the code.');
    expect(errors.length).toBeGreaterThan(0);
    expect(errors[0]).toMatch(/^Line 3: .*Q/);
    expect(el('shader-ex-gutter').querySelector('.is-error')?.textContent).toBe('3');
    expect(field().getAttribute('aria-invalid')).toBe('true');
    // a missing semicolon on line 1 is found on line 1 or where the compiler notices it, line 2
    expect(check('vec4 T = vec4(t * t * t, t * t, t, 1.0)\nreturn T * M;').errors[0]).toMatch(/^Line [12]: /);
  });

  it('survives hostile input, and the main view still draws afterwards', () => {
    const cases: [string, RegExp][] = [
      ['x'.repeat(1_000_000), /at most 4000/],
      ['#define X vec4(1.0)\nreturn X;', /preprocessor/],
      ['while (true) {}\nreturn vec4(0.0);', /Loops \(while\)/],
      ['for (;;) {}', /Loops \(for\)/],
      ['do {} while (false); return vec4(0.0);', /Loops \(do\)/],
      ['float é = 1.0;\nreturn vec4(é) * M;', /“é” \(U\+00E9\) cannot be used/],
      ['return vec4(0.0); /* never closed', /never closed/],
      ['return T * M; \\\n', /backslash/],
    ];
    for (const [text, why] of cases) {
      const { verdict, errors } = check(text);
      expect(verdict, text.slice(0, 30)).toMatch(/^Not checked/);
      expect(errors.join(' '), text.slice(0, 30)).toMatch(why);
    }
    // compiled, but wrong or broken: every one is a verdict, never an exception
    const compiled = [
      '/* a /* b */ c */ return vec4(t) * M;', // comments do not nest
      'return T * M; }\nvoid main() {', // escaping the function
      'return vec4(t) * M; } vec4 basis(float t, mat4 M) { return vec4(0.0);', // a second definition
      'float a[100000000];\nreturn vec4(a[0]) * M;', // a huge array
      `return vec4(${'t + '.repeat(900)}t) * M;`, // a long expression within the limits
      '// ünïcödé ✓ in a comment is fine\nreturn vec4(t * t * t, t * t, t, 1.0) * M;',
      'return vec4(1.0 / 0.0) * M;', // ∞ and NaN
      'gl_Position = vec4(1e30); return vec4(t) * M;',
    ];
    for (const text of compiled) {
      const { verdict } = check(text);
      expect(verdict, text.slice(0, 30)).toMatch(/^(wrong at t = |Does not (compile|link)|max error )/);
    }
    expect(check(compiled[5]!).verdict).toMatch(/correct$/);
    expect(mainViewDrawsCurve()).toBe(true);
    expect(app.renderer).toBe('gl');
    expect(app.gl?.getError()).toBe(app.gl?.NO_ERROR);
  });

  it('leaves the shared context as the renderers expect it (no program, VAO or feedback left bound)', () => {
    const gl = app.gl;
    if (!gl) throw new Error('no WebGL2');
    check(CORRECT);
    expect(gl.getParameter(gl.VERTEX_ARRAY_BINDING)).toBeNull();
    expect(gl.getParameter(gl.TRANSFORM_FEEDBACK_BINDING)).toBeNull();
    expect(gl.isEnabled(gl.RASTERIZER_DISCARD)).toBe(false);
    expect(gl.getParameter(gl.ARRAY_BUFFER_BINDING)).toBeNull();
    expect(mainViewDrawsCurve()).toBe(true);
  });

  it('Reset restores the template, and Undo reset brings the text back', () => {
    field().value = CORRECT;
    field().dispatchEvent(new Event('input'));
    el<HTMLButtonElement>('shader-ex-reset').click();
    expect(field().value).toBe(SHADER_EXERCISE_STARTER);
    expect(el('shader-ex-undo-reset').hidden).toBe(false);
    el<HTMLButtonElement>('shader-ex-undo-reset').click();
    expect(field().value).toBe(CORRECT);
  });
});

describe('without WebGL2', () => {
  it('renderer=2d: the panel says the exercise needs WebGL2; the code view and the app still work', async () => {
    app.dispose();
    app = mountApp({ renderer: '2d' });
    app.store.dispatch({ type: 'setWorkspace', workspace: 'shader' }); // the panel shows in its workspace
    await frames(2);
    expect(app.renderer).toBe('2d');
    expect(el('shader-ex-needs').hidden).toBe(false);
    expect(el('shader-ex-needs').textContent).toMatch(/needs WebGL2/);
    expect(el<HTMLButtonElement>('shader-ex-check').disabled).toBe(true);
    expect(check(CORRECT).verdict).toMatch(/needs WebGL2/);
    expect(el('shader-code').textContent).toContain('uniform mat4 u_basis');
    app.store.dispatch({ type: 'setEntry', key: 'p1', value: [1, 1] });
    await frames(2);
    expect(el('shader-values').querySelectorAll('.shader-geometry tr')[1]?.textContent).toContain('1.00');
  });
});

describe('the exercise’s saved text', () => {
  /** An in-memory Storage; setItem for `full` throws the browser's quota error. */
  function memory(initial: Record<string, string>, full: string | null = null): Storage {
    const m = new Map(Object.entries(initial));
    return {
      get length() {
        return m.size;
      },
      clear: () => m.clear(),
      key: (i) => [...m.keys()][i] ?? null,
      getItem: (k) => m.get(k) ?? null,
      setItem: (k, v) => {
        if (k === full) throw new DOMException('full', 'QuotaExceededError');
        m.set(k, v);
      },
      removeItem: (k) => void m.delete(k),
    };
  }
  const remount = (backing: Storage) => {
    app.dispose();
    app = mountApp({ persist: true, storage: createSafeStorage(() => backing) });
  };

  it('text longer than the field holds is not loaded (the starter is, with a sentence saying why)', () => {
    const long = 'x;\n'.repeat(300_000);
    const backing = memory({ [SHADER_EXERCISE_KEY]: long });
    remount(backing);
    expect(field().value).toBe(SHADER_EXERCISE_STARTER);
    const saved = el('shader-ex-saved');
    expect(saved.hidden).toBe(false);
    expect(saved.textContent).toMatch(/900 000 characters, more than the 20 000 this field holds/);
    expect(backing.getItem(SHADER_EXERCISE_KEY)).toBe(long); // left as it was until an edit
  });

  it('a quota failure on the shader text is said below the field, not as the scene autosave’s warning', async () => {
    const backing = memory({}, SHADER_EXERCISE_KEY);
    remount(backing);
    field().value = CORRECT;
    field().dispatchEvent(new Event('input'));
    window.dispatchEvent(new Event('pagehide')); // flushes the shader text and the scene now
    await frames(1);
    expect(el('shader-ex-saved').hidden).toBe(false);
    expect(el('shader-ex-saved').textContent).toMatch(/^Not saved: its storage is full\./);
    expect(backing.getItem(STORAGE_KEY)).not.toBeNull(); // the scene autosave works…
    expect(el('storage-warning').hidden).toBe(true); // …so nothing says it does not
  });
});
