/**
 * The GL renderer's warm-up (render/gl/renderer.ts `warm`, app/stage.ts): software GL builds a
 * pipeline at its first draw — the program with the target's kind, the blending and the stencil
 * test it runs under — ~50 ms apiece, so the frame that first shows the comb or the dots (the
 * splines lesson's speed step, a link with comb=1) waited ~190 ms for them (docs/performance.md,
 * "The clicker"). The warm-up's pieces must draw every pipeline a real frame uses: this test
 * records each draw's pipeline from outside (wrapping the context's methods) during the warm-up
 * and during real frames with everything on (the lecture with dots, comb, circle and box; a long
 * spline's sliced first picture; a partial redraw after a knot drag), and asks that the second
 * set is inside the first — the grid apart, which every first frame draws anyway.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { fitView } from '../../src/math/space';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import { NO_OVERLAYS, withOverlays } from '../../src/model/derivatives/overlays';
import { createDisplayList, fillDisplayList } from '../../src/model/display/display';
import type { Spline } from '../../src/model/spline/spline';
import { withKnotMoved } from '../../src/model/spline/splineEdit';
import type { AppState } from '../../src/model/state/intents';
import { DEFAULT_GEOMETRY, lectureScene } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createGlRenderer, DEFAULT_CURVE_SEGMENTS, MARKS_PER_FRAME } from '../../src/render/gl/renderer';
import { makeCanvas, webgl2 } from './glHelpers';
import { makeSpline } from './splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];
const W = 480;
const H = 320;
const view = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, W, H, 1);

/**
 * Wrap `gl` so that each draw call adds its pipeline's key to `into` (unless `into` is null):
 * which program (by its sources), into what (the canvas, a renderbuffer framebuffer — the
 * warm-up's stand-in for the canvas — counts as the canvas; a texture's framebuffer as a
 * texture), blending on or off with its equation and factors, the stencil test, the primitive.
 */
function recordPipelines(gl: WebGL2RenderingContext) {
  // Each program by its sources (the same sources, the same pipeline), named for a failure's
  // message by its fragment shader's first uniform. The grid's has u_background.
  const programs = new Map<WebGLProgram, string>();
  const sources = new Map<string, number>();
  const name = (p: WebGLProgram): string => {
    let n = programs.get(p);
    if (n === undefined) {
      const shaders = gl.getAttachedShaders(p) ?? [];
      const text = shaders.map((sh) => gl.getShaderSource(sh) ?? '').join('\n');
      const fragment = shaders.find((sh) => gl.getShaderParameter(sh, gl.SHADER_TYPE) === gl.FRAGMENT_SHADER);
      const first = (fragment ? (gl.getShaderSource(fragment) ?? '') : '')
        .split('\n')
        .find((l) => l.startsWith('uniform'));
      if (!sources.has(text)) sources.set(text, sources.size);
      n = `program ${sources.get(text)} (${first ?? 'no uniform'}; ${text.includes('u_background') ? 'grid' : 'not the grid'})`;
      programs.set(p, n);
    }
    return n;
  };
  const targetKind = new Map<WebGLFramebuffer, string>();
  let program: WebGLProgram | null = null;
  let target: WebGLFramebuffer | null = null;
  let blend = false;
  let stencil = false;
  let scissor = false;
  let equation: number = gl.FUNC_ADD;
  let factors = `${gl.ONE},${gl.ZERO}`;
  const state = { into: null as Set<string> | null };
  const g = gl as unknown as Record<string, (...a: unknown[]) => unknown>;
  const wrap = (name: string, after: (args: unknown[], result: unknown) => void) => {
    const f = g[name];
    if (typeof f !== 'function') throw new Error(`no ${name}`);
    const own = f.bind(gl);
    g[name] = (...args: unknown[]) => {
      const result = own(...args);
      after(args, result);
      return result;
    };
  };
  wrap('useProgram', (a) => {
    program = (a[0] as WebGLProgram | null) ?? null;
  });
  wrap('bindFramebuffer', (a) => {
    if (a[0] === gl.FRAMEBUFFER || a[0] === gl.DRAW_FRAMEBUFFER) target = (a[1] as WebGLFramebuffer | null) ?? null;
  });
  wrap('framebufferRenderbuffer', (a) => {
    if (target && a[1] === gl.COLOR_ATTACHMENT0) targetKind.set(target, 'canvas');
  });
  wrap('framebufferTexture2D', (a) => {
    if (target && a[1] === gl.COLOR_ATTACHMENT0) targetKind.set(target, 'texture');
  });
  const flag = (on: boolean) => (a: unknown[]) => {
    if (a[0] === gl.BLEND) blend = on;
    if (a[0] === gl.STENCIL_TEST) stencil = on;
    if (a[0] === gl.SCISSOR_TEST) scissor = on;
  };
  wrap('enable', flag(true));
  wrap('disable', flag(false));
  wrap('blendEquation', (a) => {
    equation = a[0] as number;
  });
  wrap('blendFunc', (a) => {
    factors = `${a[0]},${a[1]}`;
  });
  const draw = (a: unknown[]) => {
    if (!state.into || program === null) return;
    const into = target === null ? 'canvas' : (targetKind.get(target) ?? 'unknown');
    const blending = blend ? `blend ${equation} ${factors}` : 'no blend';
    state.into.add(`${name(program)} → ${into}, ${blending}, stencil ${stencil}, mode ${a[0]}`);
  };
  // A scissored clear is a draw too in ANGLE (a whole-target clear is not), with its own pipeline.
  wrap('clear', (a) => {
    if (!state.into || !scissor) return;
    const bits = [a[0] === gl.COLOR_BUFFER_BIT ? 'colour' : '', Number(a[0]) & gl.STENCIL_BUFFER_BIT ? 'stencil' : ''];
    state.into.add(
      `scissored ${bits.filter(Boolean).join('+')} clear → ${target === null ? 'canvas' : (targetKind.get(target) ?? 'unknown')}`,
    );
  });
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) wrap(name, draw);
  return { state };
}

const wave: Spline = makeSpline(
  Array.from({ length: 1000 }, (_, i): P => [-2 + (4 * i) / 999, 0.5 * Math.sin(i * 0.9)]),
  { kind: 'manual' },
  false,
);

describe('the GL warm-up', () => {
  it('draws every pipeline a frame with the curve, marks, dots, comb, circle and box uses — also a sliced first picture and a partial redraw', () => {
    const gl = webgl2(makeCanvas(W, H));
    const rec = recordPipelines(gl);
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, null, MARKS_PER_FRAME);
    const warm = renderer.warm?.bind(renderer);
    if (!warm) throw new Error('the GL renderer has no warm-up');
    expect(warm(-1), 'no piece before the first').toBe(false);
    const warmed = new Set<string>();
    rec.state.into = warmed;
    let pieces = 0;
    while (warm(pieces)) pieces++;
    expect(pieces).toBeGreaterThan(0);

    const real = new Set<string>();
    rec.state.into = real;
    const everything = (s: AppState): AppState => ({
      ...s,
      dots: { on: true, count: 12 },
      overlays: withOverlays(NO_OVERLAYS, { comb: true, osc: true, bbox: true }),
    });
    renderer.draw(
      fillDisplayList(
        createDisplayList(),
        everything(initialState(lectureScene(DEFAULT_GEOMETRY, 0.5, 'hermite'))),
        view,
      ),
      view,
    );
    const long = everything(initialState({ spline: wave, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE }));
    const list = fillDisplayList(createDisplayList(), long, view);
    renderer.draw(list, view);
    for (let i = 0; i < 20 && renderer.pending?.(); i++) renderer.draw(list, view);
    expect(renderer.pending?.() ?? false, 'the sliced picture is whole').toBe(false);
    // A knot drag with the comb alone (a change of the dots, the circle or the box draws a frame
    // whole): a partial redraw.
    const still = { ...long, dots: { on: false, count: 12 }, overlays: withOverlays(NO_OVERLAYS, { comb: true }) };
    renderer.draw(fillDisplayList(list, still, view), view);
    for (let i = 0; i < 20 && renderer.pending?.(); i++) renderer.draw(list, view);
    const k = wave.knots[500]?.p ?? [0, 0];
    const nudged: P = [k[0] + 0.01, k[1] + 0.04];
    const dragged = { ...still, scene: { ...still.scene, spline: withKnotMoved(wave, 500, nudged) } };
    renderer.draw(fillDisplayList(list, dragged, view), view);
    expect(
      real.has('scissored colour clear → canvas'),
      `the drag is a partial redraw: ${[...real].filter((k) => k.includes('clear'))}`,
    ).toBe(true);
    rec.state.into = null;

    // Every first frame draws the grid, so the warm-up leaves it out.
    const missing = [...real].filter((k) => !k.includes('; grid)') && !warmed.has(k));
    expect(missing, 'pipelines a real frame builds that the warm-up does not').toEqual([]);
    expect(real.size, 'the real frames draw more than the grid').toBeGreaterThan(4);
    renderer.dispose();
  });
});
