/**
 * The marks' cover (marks.vert): an arrow is shaded through a narrow shaft piece and a head piece
 * instead of one quad as wide as its head, and that must change no pixel. Checked exactly by
 * counting what is shaded (a counting fragment shader on the same vertex shader): every pixel
 * the CPU mark touches is shaded, none twice, and how many are shaded at all; and against a CPU
 * copy of marks.frag at every pixel centre (float64), through both the uniform path (≤ 64 marks)
 * and the textures, 12 levels of 255 allowed: SwiftShader's interpolated v_local is off by a few
 * hundredths of a px at the edges, with one quad as with the pieces. Device px, rows bottom-up;
 * world = device px here.
 */

import { afterEach, describe, expect, it } from 'vitest';
import { MARK_FIELD as F } from '../../src/model/display/displayMarks';
import { createMarksRenderer, MARK_FLOATS, MARK_VERTICES, marksVertex } from '../../src/render/gl/marksRenderer';
import { must } from '../../src/render/gl/must';
import { createProgram } from '../../src/render/gl/program';
import { makeCanvas, readAll, seededRandom, webgl2 } from './glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const W = 640;
const H = 480;
/** World → clip with world = device px (bottom-up). */
const PX_CLIP = new Float32Array([2 / W, 2 / H, -1, -1]);
const BACKGROUND = [0.2, 0.4, 0.6] as const;

interface TestMark {
  a: [number, number];
  b: [number, number];
  rgba: [number, number, number, number];
  radius: number;
  head: number;
  ring: number;
  inset: number;
}

function packMarks(marks: readonly TestMark[]): Float32Array {
  const data = new Float32Array(marks.length * MARK_FLOATS);
  marks.forEach((m, i) => {
    const o = i * MARK_FLOATS;
    data[o + F.ax] = m.a[0];
    data[o + F.ay] = m.a[1];
    data[o + F.bx] = m.b[0];
    data[o + F.by] = m.b[1];
    data[o + F.r] = m.rgba[0];
    data[o + F.g] = m.rgba[1];
    data[o + F.b] = m.rgba[2];
    data[o + F.alpha] = m.rgba[3];
    data[o + F.radius] = m.radius;
    data[o + F.head] = m.head;
    data[o + F.ring] = m.ring;
    data[o + F.inset] = m.inset;
  });
  return data;
}

const clamp01 = (v: number) => Math.max(0, Math.min(1, v));

/** marks.frag at device px (x, y) for mark `m`, premultiplied RGBA (float64). */
function cpuMark(m: TestMark, x: number, y: number): [number, number, number, number] {
  const dx = m.b[0] - m.a[0];
  const dy = m.b[1] - m.a[1];
  const full = Math.hypot(dx, dy);
  const ax = full > 1e-3 ? dx / full : 1;
  const ay = full > 1e-3 ? dy / full : 0;
  const len = Math.max(full - m.inset, 0);
  const px = x - m.a[0];
  const py = y - m.a[1];
  const lx = px * ax + py * ay;
  const ly = -px * ay + py * ax;
  const capsule = (l: number, r: number) => Math.hypot(lx - Math.max(0, Math.min(l, lx)), ly) - r;
  const r = m.radius;
  const head = Math.min(m.head, len);
  let dist: number;
  if (head > 0) {
    const hw = Math.max(head * 0.55, r * 1.8);
    const qx = lx - len;
    const n = Math.hypot(hw, head);
    const tri = Math.max(-(qx + head), (qx * hw + ly * head) / n, (qx * hw - ly * head) / n);
    dist = Math.min(capsule(Math.max(len - head * 0.8, 0), r), tri);
  } else dist = capsule(len, r);
  const outer = clamp01(0.5 - (dist - m.ring));
  const inner = clamp01(0.5 - dist);
  const [cr, cg, cb, ca] = m.rgba;
  return [
    (cr * inner + outer - inner) * ca,
    (cg * inner + outer - inner) * ca,
    (cb * inner + outer - inner) * ca,
    outer * ca,
  ];
}

/** The CPU picture of `marks` drawn in order over BACKGROUND (premultiplied over), RGB 0..255, bottom-up. */
function cpuPicture(marks: readonly TestMark[]): Float64Array {
  const out = new Float64Array(W * H * 3);
  for (let j = 0; j < H; j++)
    for (let i = 0; i < W; i++) {
      let r: number = BACKGROUND[0];
      let g: number = BACKGROUND[1];
      let b: number = BACKGROUND[2];
      for (const m of marks) {
        const s = cpuMark(m, i + 0.5, j + 0.5);
        if (s[3] === 0 && s[0] === 0 && s[1] === 0 && s[2] === 0) continue;
        r = s[0] + r * (1 - s[3]);
        g = s[1] + g * (1 - s[3]);
        b = s[2] + b * (1 - s[3]);
      }
      const o = 3 * (j * W + i);
      out[o] = r * 255;
      out[o + 1] = g * 255;
      out[o + 2] = b * 255;
    }
  return out;
}

function setup() {
  const canvas = makeCanvas(W, H);
  const gl = webgl2(canvas);
  gl.viewport(0, 0, W, H);
  return gl;
}

/** Draw `marks` with the app's marks renderer over BACKGROUND; RGBA bottom-up. */
function glPicture(gl: WebGL2RenderingContext, marks: readonly TestMark[]): Uint8Array {
  const renderer = createMarksRenderer(gl);
  gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.enable(gl.BLEND);
  gl.blendEquation(gl.FUNC_ADD);
  gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  renderer.draw(packMarks(marks), marks.length, PX_CLIP);
  const px = readAll(gl);
  renderer.dispose();
  return px;
}

/** Pixels where GL and the CPU differ by more than `tolerance` levels in a channel. */
function differing(gl: Uint8Array, cpu: Float64Array, tolerance = 12): number {
  let far = 0;
  for (let p = 0; p < W * H; p++)
    for (let c = 0; c < 3; c++)
      if (Math.abs((gl[4 * p + c] ?? 0) - (cpu[3 * p + c] ?? 0)) > tolerance) {
        far++;
        break;
      }
  return far;
}

const COUNT_FRAGMENT = `#version 300 es
precision highp float;
out vec4 count;
void main() { count = vec4(1.0 / 255.0, 0.0, 0.0, 0.0); }
`;

/** Per pixel, how many fragments marks.vert's cover of `marks` shades (additive counting shader). */
function shadedCounts(gl: WebGL2RenderingContext, marks: readonly TestMark[]): Uint8Array {
  const program = createProgram(gl, marksVertex, COUNT_FRAGMENT, { label: 'count' });
  const vao = must(gl.createVertexArray(), 'no vertex array');
  gl.useProgram(program.program);
  gl.uniform1i(program.uniform('u_fromTexture'), 0);
  gl.uniform4fv(program.uniform('u_marks'), packMarks(marks));
  gl.uniform4fv(program.uniform('u_worldToClip'), PX_CLIP);
  gl.uniform2f(program.uniform('u_viewportPx'), W, H);
  gl.clearColor(0, 0, 0, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.enable(gl.BLEND);
  gl.blendFunc(gl.ONE, gl.ONE);
  gl.bindVertexArray(vao);
  gl.drawArrays(gl.TRIANGLES, 0, MARK_VERTICES * marks.length);
  gl.bindVertexArray(null);
  const px = readAll(gl);
  const counts = new Uint8Array(W * H);
  for (let p = 0; p < W * H; p++) counts[p] = px[4 * p] ?? 0;
  program.dispose();
  gl.deleteVertexArray(vao);
  return counts;
}

/** A spline's out-arrow at dpr 1 (displayMarks.ts writeOtherKnots): radius 2, head 14, outline 1.5. */
const handleArrow = (a: [number, number], b: [number, number], inset = 0): TestMark => ({
  a,
  b,
  rgba: [0.35, 0.36, 0.33, 1],
  radius: 2,
  head: 14,
  ring: 1.5,
  inset,
});

function randomMarks(rand: () => number, n: number): TestMark[] {
  return Array.from({ length: n }, (_, i) => {
    const a: [number, number] = [40 + rand() * (W - 80), 40 + rand() * (H - 80)];
    const angle = rand() * 2 * Math.PI;
    // discs, capsules, short arrows (one quad) and long ones (the pieces)
    const kind = i % 4;
    const length = kind === 0 ? 0 : kind === 1 ? rand() * 20 : 5 + rand() * 150;
    const b: [number, number] = [a[0] + length * Math.cos(angle), a[1] + length * Math.sin(angle)];
    const radius = 0.5 + rand() * 8;
    return {
      a,
      b,
      rgba: [rand(), rand(), rand(), rand() < 0.3 ? 0.3 + 0.6 * rand() : 1],
      radius,
      // Heads at least as wide as the app draws them (0.55 head ≥ 1.8 radius): a head narrowed
      // to 1.8 radius reaches past the one quad (marks.vert's `reach`) as it always has.
      head: kind >= 2 ? 3.3 * radius + rand() * 25 : 0,
      ring: rand() < 0.2 ? 0 : rand() * 3,
      inset: rand() < 0.3 ? rand() * 12 : 0,
    };
  });
}

describe('marks: narrow cover, same pixels', () => {
  it('random discs, capsules and arrows match marks.frag on the CPU, through the uniform array and the textures', () => {
    const rand = seededRandom(31);
    const gl = setup();
    for (const n of [40, 90]) {
      const marks = randomMarks(rand, n);
      const far = differing(glPicture(gl, marks), cpuPicture(marks));
      expect(far, `${n} marks: pixels off the CPU marks`).toBe(0);
    }
  });

  it('every pixel a mark touches is shaded once, and an ~84 px handle arrow shades under 40 % of the one quad', () => {
    const gl = setup();
    const rand = seededRandom(7);
    for (const m of randomMarks(rand, 24)) {
      const counts = shadedCounts(gl, [m]);
      let twice = 0;
      let missed = 0;
      for (let j = 0; j < H; j++)
        for (let i = 0; i < W; i++) {
          const c = counts[j * W + i] ?? 0;
          if (c > 1) twice++;
          // touched: a visible share of the mark (half a level) at the pixel centre
          if (c === 0 && cpuMark(m, i + 0.5, j + 0.5)[3] > 0.5 / 255) missed++;
        }
      expect([twice, missed], JSON.stringify(m)).toEqual([0, 0]);
    }
    // The bench's spline at 252.5 px per unit: tangent (1, 0) drawn at ⅓ is ~84 px.
    const arrow = handleArrow([100, 200], [100 + 84 * Math.cos(0.3), 200 + 84 * Math.sin(0.3)]);
    const counts = shadedCounts(gl, [arrow]);
    const shaded = counts.reduce((s, c) => s + c, 0);
    let drawn = 0;
    for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) if (cpuMark(arrow, i + 0.5, j + 0.5)[3] > 0) drawn++;
    const reach = arrow.radius + arrow.ring + arrow.head * 0.6 + 1.5;
    const oneQuad = 2 * reach * (84 + 2 * reach);
    expect(shaded).toBeGreaterThanOrEqual(drawn);
    expect(shaded / oneQuad).toBeLessThan(0.4);
    // The same picture as the CPU's, the in-arrow's inset included.
    const pair = [arrow, handleArrow([300, 300], [390, 260], 10)];
    expect(differing(glPicture(gl, pair), cpuPicture(pair))).toBe(0);
  });
});
