/**
 * The frame that first draws a long spline (a 1 000-knot file import) sets nothing up: the GL
 * renderer's idle warm-up (renderer.ts `warm`, called by app/stage.ts) has drawn every pipeline
 * such a frame uses, and its data textures were made for the longest spline at creation
 * (floatTexture.ts). Software GL builds a pipeline at its first draw and a new texture is a new
 * image, so both used to land in that one frame (docs/performance.md, the import section).
 * Counted, not timed: the GL calls that allocate, and the pipelines a draw is the first to use —
 * a program with the target's formats, the primitive and the blend and stencil state.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { fitView, type View } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { MAX_KNOTS } from '../../../../src/model/spline/spline';
import { defaultScene } from '../../../../src/model/state/scene';
import { initialState } from '../../../../src/model/state/store';
import { createGlRenderer } from '../../../../src/render/gl/renderer';
import { makeCanvas, webgl2 } from '../../../browser/glHelpers';
import { makeSpline } from '../../../browser/splineHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

type P = [number, number];

const W = 320;
const H = 240;
const view: View = fitView({ xMin: -2.2, xMax: 2.2, yMin: -1.4, yMax: 1.4 }, W, H, 1);
const panned: View = fitView({ xMin: -2.1, xMax: 2.3, yMin: -1.4, yMax: 1.4 }, W, H, 1);

/** The bench's import: MAX_KNOTS manual knots, tangents (1, 0). */
const longSpline = makeSpline(
  Array.from({ length: MAX_KNOTS }, (_, i): P => [-2 + (4 * i) / (MAX_KNOTS - 1), 0.5 * Math.sin(i * 0.9)]),
  { kind: 'manual' },
  false,
  Array.from({ length: MAX_KNOTS }, (): [P, P] => [
    [1, 0],
    [1, 0],
  ]),
);

/** Watches a context: the calls that allocate, and the draws that are the first of their pipeline. */
function watchGl(gl: WebGL2RenderingContext) {
  const allocations: string[] = [];
  const seen = new Set<string>();
  let fresh: string[] = [];
  const ids = new Map<WebGLProgram, number>();
  let current: WebGLProgram | null = null;
  const target = gl as unknown as Record<string, (...args: unknown[]) => unknown>;
  const wrap = (name: string, before: (...args: unknown[]) => void) => {
    const original = target[name]?.bind(gl);
    if (!original) throw new Error(`no ${name} on the context`);
    target[name] = (...args: unknown[]) => {
      before(...args);
      return original(...args);
    };
  };
  for (const name of ['texImage2D', 'texStorage2D', 'renderbufferStorage', 'bufferData', 'linkProgram'])
    wrap(name, () => allocations.push(name));
  wrap('useProgram', (p) => {
    current = p as WebGLProgram | null;
  });
  const key = (mode: unknown) => {
    if (current && !ids.has(current)) ids.set(current, ids.size);
    const bits = [gl.RED_BITS, gl.GREEN_BITS, gl.BLUE_BITS, gl.ALPHA_BITS, gl.STENCIL_BITS].map((b) =>
      gl.getParameter(b),
    );
    const blend = gl.isEnabled(gl.BLEND)
      ? [gl.BLEND_EQUATION_RGB, gl.BLEND_SRC_RGB, gl.BLEND_DST_RGB].map((b) => gl.getParameter(b)).join('/')
      : 'off';
    const stencil = gl.isEnabled(gl.STENCIL_TEST) ? `${gl.getParameter(gl.STENCIL_FUNC)}` : 'off';
    return `program ${current ? ids.get(current) : '-'} mode ${mode} target ${bits.join(',')} blend ${blend} stencil ${stencil}`;
  };
  wrap('drawArrays', (mode) => {
    const k = key(mode);
    if (!seen.has(k)) fresh.push(k);
    seen.add(k);
  });
  return {
    allocations,
    /** The pipelines first used since the last `reset`. */
    get fresh() {
      return fresh;
    },
    reset() {
      allocations.length = 0;
      fresh = [];
    },
  };
}

describe('a long spline’s first frame sets nothing up (renderer.ts warm)', () => {
  const startUp = (warm: boolean) => {
    const gl = webgl2(makeCanvas(W, H));
    const watch = watchGl(gl);
    const renderer = createGlRenderer(gl);
    const list = createDisplayList();
    // The lecture's first frames (a second one, panned, leaves the blend state as every later frame finds it).
    const lecture = initialState(defaultScene());
    renderer.draw(fillDisplayList(list, lecture, view), view);
    renderer.draw(fillDisplayList(list, lecture, panned), panned);
    // every piece, as the stage sends them one idle moment apart
    if (warm) for (let piece = 0; renderer.warm?.(piece); piece++);
    watch.reset();
    const imported = initialState({ spline: longSpline, u: 0.5, mode: 'hermite', basis: HERMITE_CHOICE });
    renderer.draw(fillDisplayList(list, imported, view), view);
    return watch;
  };

  it('after the warm-up, the frame that first draws 1 000 knots allocates nothing and uses no new pipeline', () => {
    const watch = startUp(true);
    expect(watch.allocations).toEqual([]);
    expect(watch.fresh).toEqual([]);
  });

  it('without it, that frame is the first to use the spline’s pipelines (what the warm-up takes away)', () => {
    const watch = startUp(false);
    // the coverage mask and what a sliced curve has shown of it (its data textures were made for
    // the longest spline anyway) …
    expect(watch.allocations).toEqual(['texStorage2D', 'texStorage2D']);
    // … and the coverage pass into it and the paint through it
    expect(watch.fresh.length).toBeGreaterThanOrEqual(2);
  });
});
