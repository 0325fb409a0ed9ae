/**
 * A long spline's curvature comb on the GPU (docs/derivatives.md, "Overlays"): every segment has
 * its 128 teeth (transform feedback over 100 segments against the CPU maths), and a frame draws
 * only the segments whose comb reaches into what it redraws — Play and a knot drag with the comb
 * on are partial frames that match a whole frame pixel for pixel.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { combToothInto } from '../../src/math/comb';
import { derivativeOf, pointAt } from '../../src/math/derivative';
import { HERMITE_MATRIX } from '../../src/math/hermite';
import { worldToClipParams } from '../../src/math/space';
import { vec2 } from '../../src/math/vec';
import { createDisplayList, fillDisplayList } from '../../src/model/display/display';
import { COMB_SAMPLES } from '../../src/model/display/overlays';
import { withKnotMoved } from '../../src/model/spline/splineEdit';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { COMB_CAPTURE_STRIDE, captureComb } from '../../src/render/gl/combCapture';
import {
  COMB_TOOTH_VERTICES,
  combVertexSample,
  combVertices,
  createCombRenderer,
} from '../../src/render/gl/combRenderer';
import { createRect } from '../../src/render/gl/damage';
import { createGlRenderer, DEFAULT_CURVE_SEGMENTS } from '../../src/render/gl/renderer';
import { combWave, COMB_H as H, combState as stateOf, COMB_VIEW as view, COMB_W as W } from './combHelpers';
import { drawCounters, makeCanvas, readAll, webgl2 } from './glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const wave = combWave(0.7, { kind: 'catmull-rom', alpha: 0.5 });

describe('a 100-segment comb', () => {
  it('has 128 samples on every segment, and comb.vert’s points and tips equal the CPU maths (transform feedback)', () => {
    const gl = webgl2(makeCanvas(64, 64));
    const renderer = createCombRenderer(gl);
    const comb = fillDisplayList(createDisplayList(), stateOf(wave, 0.5), view).overlays.comb;
    expect(comb.segments.length).toBe(100);
    const S = comb.samples;
    expect(S).toBeGreaterThanOrEqual(COMB_SAMPLES);
    const out = captureComb(gl, renderer, comb, new Float32Array([0.4, 0.4, 0, 0]));
    expect(out.length).toBe(combVertices(100, S) * COMB_CAPTURE_STRIDE);
    const perSegment = combVertices(1, S);
    const p = vec2();
    const tooth = vec2();
    let maxBase = 0;
    let maxTip = 0;
    let teeth = 0;
    comb.segments.forEach((g, i) => {
      const d = derivativeOf(g, HERMITE_MATRIX);
      for (let v = 0; v < perSegment; v++) {
        const k = combVertexSample(v, S);
        if (v < COMB_TOOTH_VERTICES * (S + 1) && v % COMB_TOOTH_VERTICES === 0) teeth++;
        pointAt(d, k / S, p);
        combToothInto(d, k / S, comb.scale, comb.maxTooth, tooth);
        const o = (i * perSegment + v) * COMB_CAPTURE_STRIDE;
        const at = (j: number) => out[o + j] ?? Number.NaN;
        maxBase = Math.max(maxBase, Math.abs(at(0) - p[0]), Math.abs(at(1) - p[1]));
        maxTip = Math.max(maxTip, Math.abs(at(2) - p[0] - tooth[0]), Math.abs(at(3) - p[1] - tooth[1]));
      }
    });
    console.info(
      `100-segment comb parity: ${teeth} teeth, max |Δp| ${maxBase.toExponential(2)}, max |Δtip| ${maxTip.toExponential(2)}`,
    );
    expect(teeth).toBe(100 * (S + 1));
    expect(maxBase).toBeLessThan(1e-5);
    expect(maxTip).toBeLessThan(5e-5);
    renderer.dispose();
  });

  it('keeps its layer: the same comb again runs no vertex; a changed segment redraws only the segments reaching its places', () => {
    const gl = webgl2(makeCanvas(W, H));
    const renderer = createCombRenderer(gl);
    const list = createDisplayList();
    const comb = fillDisplayList(list, stateOf(wave, 0.5), view).overlays.comb;
    const m = worldToClipParams(view, new Float32Array(4));
    renderer.draw(comb, m, 1);
    expect(renderer.drawnVertices).toBe(combVertices(100, comb.samples));
    renderer.draw(comb, m, 1);
    expect(renderer.drawnVertices).toBe(0);
    // Knot 50 moves: four segments change; their old and new combs' places are redrawn in the layer.
    const p = wave.knots[50]?.p ?? [0, 0];
    const moved = fillDisplayList(list, stateOf(withKnotMoved(wave, 50, [p[0], p[1] + 0.02]), 0.5), view).overlays.comb;
    const damage = createRect();
    expect(renderer.damage(moved, m, 1, damage)).toBe(true);
    renderer.draw(moved, m, 1, damage);
    expect(renderer.drawnVertices).toBeGreaterThan(0);
    expect(renderer.drawnVertices).toBeLessThan(combVertices(60, comb.samples));
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });

  it('paints its colour only over the box the comb reaches: every comb pixel inside, the rest of the canvas not covered', () => {
    const gl = webgl2(makeCanvas(W, H));
    const renderer = createCombRenderer(gl);
    const comb = fillDisplayList(createDisplayList(), stateOf(wave, 0.5), view).overlays.comb;
    const m = worldToClipParams(view, new Float32Array(4));
    // The scissor box in force at the paint pass (the one draw onto the canvas: a triangle of 3).
    let painted = [0, 0, 0, 0];
    let current = [0, 0, W, H];
    const scissor = gl.scissor.bind(gl);
    gl.scissor = (x, y, w, h) => {
      current = [x, y, w, h];
      scissor(x, y, w, h);
    };
    const drawArrays = gl.drawArrays.bind(gl);
    gl.drawArrays = (mode, first, count) => {
      if (count === 3 && gl.getParameter(gl.FRAMEBUFFER_BINDING) === null) painted = current;
      drawArrays(mode, first, count);
    };
    gl.clearColor(0, 0, 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    renderer.draw(comb, m, 1);
    const [x = 0, y = 0, w = 0, h = 0] = painted;
    expect(w * h, 'the paint covers less than the canvas').toBeLessThan(0.6 * W * H);
    const px = readAll(gl);
    let inked = 0;
    let outside = 0;
    for (let j = 0; j < H; j++)
      for (let i = 0; i < W; i++) {
        const o = 4 * (j * W + i);
        if ((px[o] ?? 0) + (px[o + 1] ?? 0) + (px[o + 2] ?? 0) === 0) continue;
        inked++;
        if (i < x || i >= x + w || j < y || j >= y + h) outside++;
      }
    expect(inked, 'the comb is drawn').toBeGreaterThan(1000);
    expect(outside).toBe(0);
    renderer.dispose();
  });

  it('Play and knot drags with the comb on are partial frames that match a whole frame pixel for pixel', async () => {
    const gl = webgl2(makeCanvas(W, H));
    const counts = drawCounters();
    const renderer = createGlRenderer(gl, DEFAULT_CURVE_SEGMENTS, counts);
    const list = createDisplayList();
    let spline = wave;
    renderer.draw(fillDisplayList(list, stateOf(spline, 0.5), view), view);
    expect(counts.drawnPixels).toBe(W * H);
    const fullDraw = (): Uint8Array => {
      const fresh = createGlRenderer(gl);
      fresh.draw(list, view);
      const pixels = readAll(gl);
      fresh.dispose();
      return pixels;
    };
    const frames: [string, () => void][] = [
      ...[0.52, 0.56, 40.2, 40.3].map((u): [string, () => void] => [
        `u = ${u}`,
        () => renderer.draw(fillDisplayList(list, stateOf(spline, u), view), view),
      ]),
      ...[50, 50, 50, 51, 97, 97].map((k, i): [string, () => void] => [
        `knot ${k} drag ${i}`,
        () => {
          const p = spline.knots[k]?.p ?? [0, 0];
          spline = withKnotMoved(spline, k, [p[0] + 0.01 * (i % 2 ? 1 : -1), p[1] + 0.04]);
          renderer.draw(fillDisplayList(list, stateOf(spline, 40.3), view), view);
        },
      ]),
    ];
    for (const [name, draw] of frames) {
      const before = counts.partialFrames;
      draw();
      expect(counts.partialFrames, `${name} is a partial frame`).toBe(before + 1);
      expect(counts.drawnPixels, `${name} redraws less than half the canvas`).toBeLessThanOrEqual(0.5 * W * H);
      await new Promise((r) => requestAnimationFrame(r));
      const kept = readAll(gl);
      const whole = fullDraw();
      let differing = 0;
      for (let i = 0; i < kept.length; i++) if (Math.abs((kept[i] ?? 0) - (whole[i] ?? 0)) > 1) differing++;
      expect(differing, `${name}: bytes that differ from a whole frame`).toBe(0);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
    renderer.dispose();
  });

  it('paints the curve with the comb in one pass when no dots sit between: the pixels of the two paints (within 1 level)', async () => {
    // The same frames drawn twice: as they are (comb on, no dots: the curve's paint goes with the
    // comb's, combLayers.ts), and with dots on but transparent (they paint nothing, but sit between
    // the curve and the comb, so the two are painted apart, as before the merged pass).
    const render = (withDots: boolean) => {
      const gl = webgl2(makeCanvas(W, H));
      const renderer = createGlRenderer(gl);
      const list = createDisplayList();
      // Draws of the merged pass (its program reads the curve's mask, `u_under`), per frame.
      let current: WebGLProgram | null = null;
      let merged = 0;
      const useProgram = gl.useProgram.bind(gl);
      gl.useProgram = (p) => {
        current = p;
        useProgram(p);
      };
      const drawArrays = gl.drawArrays.bind(gl);
      gl.drawArrays = (mode, first, count) => {
        if (current && gl.getUniformLocation(current, 'u_under') !== null) merged++;
        drawArrays(mode, first, count);
      };
      const fill = (spline: typeof wave, u: number) => {
        const state = stateOf(spline, u);
        fillDisplayList(list, withDots ? { ...state, dots: { on: true, count: 16 } } : state, view);
        if (withDots) {
          expect(list.dots.params, 'the dots are on').not.toBeNull();
          list.dots.colorT = [0, 0, 0, 0];
          list.dots.colorS = [0, 0, 0, 0];
        }
        return list;
      };
      let spline = wave;
      const out: { pixels: Uint8Array; merged: number }[] = [];
      const frame = (draw: () => void) => {
        merged = 0;
        draw();
        out.push({ pixels: readAll(gl), merged });
      };
      frame(() => renderer.draw(fill(spline, 0.5), view));
      for (const [i, k] of [50, 50, 51, 97].entries())
        frame(() => {
          const p = spline.knots[k]?.p ?? [0, 0];
          spline = withKnotMoved(spline, k, [p[0] + 0.01 * (i % 2 ? 1 : -1), p[1] + 0.04]);
          renderer.draw(fill(spline, 40.3), view);
        });
      // The wave flattened (a whole frame): its teeth reach past its box, over pixels where the
      // curve's mask still holds the tall wave — a merged pass must not paint that coverage.
      for (let k = 0; k < spline.knots.length; k++) {
        const p = spline.knots[k]?.p ?? [0, 0];
        spline = withKnotMoved(spline, k, [p[0], 0.1 * p[1]]);
      }
      frame(() => renderer.draw(fill(spline, 40.3), view));
      frame(() => {
        const p = spline.knots[30]?.p ?? [0, 0];
        spline = withKnotMoved(spline, 30, [p[0], p[1] - 0.02]);
        renderer.draw(fill(spline, 40.3), view);
      });
      expect(gl.getError()).toBe(gl.NO_ERROR);
      renderer.dispose();
      return out;
    };
    const one = render(false);
    const two = render(true);
    let worst = 0;
    for (const [f, a] of one.entries()) {
      const b = two[f];
      if (!b) throw new Error(`no frame ${f} with dots`);
      expect(a.merged, `frame ${f}: one merged paint`).toBe(1);
      expect(b.merged, `frame ${f} with dots: no merged paint`).toBe(0);
      let differing = 0;
      let inked = 0;
      for (let i = 0; i < a.pixels.length; i++) {
        const d = Math.abs((a.pixels[i] ?? 0) - (b.pixels[i] ?? 0));
        worst = Math.max(worst, d);
        if (d > 1) differing++;
        if (i % 4 === 0 && (a.pixels[i] ?? 0) < 128) inked++;
      }
      expect(inked, `frame ${f}: the curve and the comb are drawn`).toBeGreaterThan(1000);
      expect(differing, `frame ${f}: bytes more than 1 level from the two paints'`).toBe(0);
    }
    console.info(`merged curve-and-comb paint against the two paints: largest difference ${worst} (of 255)`);
    await new Promise((r) => requestAnimationFrame(r));
  });

  it('in Canvas 2D, a drag with the comb on (its layer kept, the hot segments stroked over it) matches a whole draw', () => {
    const canvas = makeCanvas(W, H);
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no Canvas 2D');
    const renderer = createCanvas2dRenderer(ctx);
    const other = makeCanvas(W, H).getContext('2d', { alpha: false });
    if (!other) throw new Error('no Canvas 2D');
    const list = createDisplayList();
    let spline = wave;
    renderer.draw(fillDisplayList(list, stateOf(spline, 0.5), view), view);
    const frames: [string, () => void][] = [
      ['u = 40.3', () => renderer.draw(fillDisplayList(list, stateOf(spline, 40.3), view), view)],
      ...[50, 50, 51, 20].map((k, i): [string, () => void] => [
        `knot ${k} drag ${i}`,
        () => {
          const p = spline.knots[k]?.p ?? [0, 0];
          spline = withKnotMoved(spline, k, [p[0] + 0.01 * (i % 2 ? 1 : -1), p[1] + 0.04]);
          renderer.draw(fillDisplayList(list, stateOf(spline, 40.3), view), view);
        },
      ]),
    ];
    let worst = 0;
    let most = 0;
    for (const [name, draw] of frames) {
      draw();
      const kept = ctx.getImageData(0, 0, W, H).data;
      const fresh = createCanvas2dRenderer(other);
      fresh.draw(list, view);
      fresh.dispose();
      const whole = other.getImageData(0, 0, W, H).data;
      // Chrome's canvas anti-aliases overlapping strokes in one surface together (its multisampled
      // paths): where a hot tooth's fringe crosses another comb's, the kept layer's pixel is the two
      // fringes composited one over the other, a whole draw's their union. Those few pixels may
      // differ, by an anti-aliasing step; a tooth missing or drawn twice differs by far more.
      let differing = 0;
      for (let i = 0; i < kept.length; i += 4) {
        let d = 0;
        for (let ch = 0; ch < 3; ch++) d = Math.max(d, Math.abs((kept[i + ch] ?? 0) - (whole[i + ch] ?? 0)));
        worst = Math.max(worst, d);
        if (d > 1) differing++;
      }
      most = Math.max(most, differing);
      expect(differing, `${name}: pixels that differ from a whole draw by more than 1`).toBeLessThanOrEqual(600);
    }
    console.info(
      `Canvas 2D comb, kept layers against a whole draw: at most ${most} pixels differ a frame, by at most ${worst}`,
    );
    expect(worst, 'largest difference in a colour channel').toBeLessThanOrEqual(64);
    renderer.dispose();
  }, 120_000);
});
