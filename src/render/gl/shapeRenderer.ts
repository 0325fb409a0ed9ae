/**
 * The overlay shapes on the GPU: the osculating circle (a ring), its centre (a disc) and the
 * bounding box (a rectangle's outline), each one quad over the device-pixel box that holds it,
 * cut to the viewport, with shape.frag computing every pixel's coverage from the exact distance
 * (no tessellation: a circle of radius 10⁵ px stays round, and costs only the pixels it crosses).
 *
 * Allocation convention: the program and the vertex array are made once; drawing allocates nothing.
 */
import { must } from './must';
import { createProgram, type Program } from './program';
import shapeFragment from './shape.frag?raw';
import shapeVertex from './shape.vert?raw';

export { shapeFragment, shapeVertex };

type Rgba = readonly [number, number, number, number];

/** Draws overlay shapes into the bound framebuffer (device px, bottom-up). */
export interface ShapeRenderer {
  /** A ring of centre (cx, cy), radius r and half-width `half`; skipped where it misses the viewport. */
  ring(cx: number, cy: number, r: number, half: number, color: Rgba): void;
  /** A disc of centre (cx, cy) and radius r. */
  disc(cx: number, cy: number, r: number, color: Rgba): void;
  /** The outline of the rectangle [x0, x1] × [y0, y1] with half-width `half`. */
  rect(x0: number, y0: number, x1: number, y1: number, half: number, color: Rgba): void;
  dispose(): void;
}

/**
 * Pieces of the ring's band (shape.vert): its outer corners reach (r + h)(1 / cos(π / pieces) − 1)
 * past the ring, ~7 px at r = 10⁵ px, so even a nearly straight curve's circle covers a thin band.
 */
const RING_PIECES = 256;

/** Create the shape renderer. */
export function createShapeRenderer(gl: WebGL2RenderingContext): ShapeRenderer {
  const program: Program = createProgram(gl, shapeVertex, shapeFragment, { label: 'overlay shape' });
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  const u = {
    box: program.uniform('u_boxPx'),
    viewport: program.uniform('u_viewportPx'),
    kind: program.uniform('u_kind'),
    center: program.uniform('u_centerPx'),
    radius: program.uniform('u_radiusPx'),
    rect: program.uniform('u_rectPx'),
    half: program.uniform('u_halfPx'),
    color: program.uniform('u_color'),
    pieces: program.uniform('u_ringPieces'),
    reach: program.uniform('u_reachPx'),
  };

  /** Draw kind `kind` over the box [x0, x1] × [y0, y1] (device px), cut to the viewport. */
  function quad(kind: number, x0: number, y0: number, x1: number, y1: number, color: Rgba): void {
    const W = gl.drawingBufferWidth;
    const H = gl.drawingBufferHeight;
    const bx0 = Math.max(0, Math.floor(x0));
    const by0 = Math.max(0, Math.floor(y0));
    const bx1 = Math.min(W, Math.ceil(x1));
    const by1 = Math.min(H, Math.ceil(y1));
    if (!(bx1 > bx0 && by1 > by0)) return;
    gl.uniform1i(u.kind, kind);
    gl.uniform1i(u.pieces, 0);
    gl.uniform4f(u.box, bx0, by0, bx1, by1);
    gl.uniform2f(u.viewport, W, H);
    gl.uniform4f(u.color, color[0], color[1], color[2], color[3]);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  }

  const begin = () => {
    gl.useProgram(program.program);
    gl.bindVertexArray(vao);
  };

  return {
    ring(cx, cy, r, half, color) {
      const reach = r + half + 1;
      // A viewport wholly inside the ring's hole, or a ring wholly off it, draws nothing.
      const W = gl.drawingBufferWidth;
      const H = gl.drawingBufferHeight;
      const nx = Math.min(Math.max(cx, 0), W) - cx;
      const ny = Math.min(Math.max(cy, 0), H) - cy;
      const far = Math.hypot(Math.max(Math.abs(cx), Math.abs(cx - W)), Math.max(Math.abs(cy), Math.abs(cy - H)));
      if (Math.hypot(nx, ny) > reach || far < r - half - 1) return;
      begin();
      gl.uniform2f(u.center, cx, cy);
      gl.uniform1f(u.radius, r);
      gl.uniform1f(u.half, half);
      gl.uniform1f(u.reach, half + 1);
      gl.uniform1i(u.kind, 0);
      gl.uniform1i(u.pieces, RING_PIECES);
      gl.uniform2f(u.viewport, W, H);
      gl.uniform4f(u.color, color[0], color[1], color[2], color[3]);
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, 2 * RING_PIECES + 2);
      gl.bindVertexArray(null);
    },
    disc(cx, cy, r, color) {
      begin();
      gl.uniform2f(u.center, cx, cy);
      gl.uniform1f(u.radius, r);
      quad(1, cx - r - 1, cy - r - 1, cx + r + 1, cy + r + 1, color);
      gl.bindVertexArray(null);
    },
    rect(x0, y0, x1, y1, half, color) {
      begin();
      gl.uniform4f(u.rect, x0, y0, x1, y1);
      gl.uniform1f(u.half, half);
      const pad = half + 1;
      quad(2, x0 - pad, y0 - pad, x1 + pad, y1 + pad, color);
      gl.bindVertexArray(null);
    },
    dispose() {
      program.dispose();
      if (vao) gl.deleteVertexArray(vao);
      vao = null;
    },
  };
}
