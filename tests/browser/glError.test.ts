/**
 * A shader the driver refuses: Canvas 2D takes over, its note says in one sentence that the GPU
 * view is off and why, and keeps the compiler log (with source line numbers) inside a closed
 * <details>. The failure is real — the app's own program.ts path compiles a shader that this test
 * breaks on its way into the driver.
 */
import { afterEach, describe, expect, it } from 'vitest';
import type { App } from '../../src/app/compose';
import { GL_FAILURE_SUMMARY } from '../../src/ui/canvas/glError';
import { mountApp } from './appHarness';

const proto = WebGL2RenderingContext.prototype;
const realShaderSource = proto.shaderSource;
let app: App | undefined;
afterEach(() => {
  proto.shaderSource = realShaderSource;
  app?.dispose();
  app = undefined;
});

describe('a shader that fails to compile', () => {
  it('Canvas 2D takes over; its note has a sentence and the log with line numbers folded in <details>', () => {
    // Same line, so the log's line numbers still match the source program.ts numbers.
    proto.shaderSource = function (this: WebGL2RenderingContext, shader: WebGLShader, source: string) {
      realShaderSource.call(
        this,
        shader,
        source.replace(/void main\(\) \{/, 'void main() { float broken = undeclaredThing;'),
      );
    };
    const consoleError = console.error;
    console.error = () => {}; // the stage also logs the full message
    try {
      app = mountApp();
    } finally {
      console.error = consoleError;
    }
    expect(app.renderer).toBe('2d');
    expect(document.getElementById('gl-error')?.hidden).toBe(true);
    const box = document.getElementById('renderer-note');
    if (!box) throw new Error('no #renderer-note');
    expect(box.hidden).toBe(false);
    const sentence = box.firstChild;
    expect(sentence?.nodeType).toBe(Node.TEXT_NODE);
    expect(sentence?.textContent).toMatch(
      /^GPU view off: the WebGL2 renderer failed to build .*Drawing with Canvas 2D\.$/,
    );
    const details = box.querySelector('details');
    expect(details).toBeInstanceOf(HTMLDetailsElement);
    expect((details as HTMLDetailsElement).open).toBe(false);
    expect(details?.querySelector('summary')?.textContent).toBe(GL_FAILURE_SUMMARY);
    const log = details?.querySelector('pre')?.textContent ?? '';
    expect(log).toMatch(/shader failed to compile/);
    expect(log).toMatch(/undeclaredThing/);
    expect(log).toMatch(/^ +\d+ \| .*void main\(\)/m); // the offending source line, numbered
    expect(log).not.toMatch(/\0/); // the driver's trailing NUL is not shown as a box
    // the sentence is what shows: the log is inside the closed <details>
    // biome-ignore lint/performance/useDomNodeTextContent: innerText is the rendered text, which is the point
    expect(box.innerText).not.toMatch(/undeclaredThing|ERROR/);
    app.store.dispatch({ type: 'setU', u: 0.25 });
    app.drawNow();
    expect(document.getElementById('t-value')?.textContent).toBe('0.250');
  });
});
