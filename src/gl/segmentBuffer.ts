/**
 * The per-segment instance buffer of one curve: G = [p0 p1 p′0 p′1] of every segment as 8 floats
 * (a_points = p0.xy p1.xy, a_tangents = p′0.xy p′1.xy, world units), read by curve.vert once per
 * instance. Only segments that changed are uploaded: a segment is skipped when it is the same
 * object as last time (segments are immutable) or, failing that, has the same float32 values;
 * changed segments are sent in contiguous runs with bufferSubData. Dragging one knot under a
 * local rule changes at most 4 segments, so a drag frame uploads at most 4 × 32 bytes.
 *
 * Allocation convention: the CPU mirror and the buffer grow (doubling) when a curve has more
 * segments than ever before, never per frame; `sync` allocates nothing.
 */
import type { Geometry } from '../math/hermite';
import { must } from './must';

/** Floats per segment instance: p0, p1, p′0, p′1. */
export const SEGMENT_FLOATS = 8;
/** Bytes per segment instance. */
export const SEGMENT_BYTES = SEGMENT_FLOATS * 4;

/** One curve's instance buffer and the vertex array that reads it. */
export interface SegmentBuffer {
  /** The VAO with a_points / a_tangents bound to this buffer (divisor 1). */
  readonly vao: WebGLVertexArrayObject;
  /** Segments in the buffer after the last `sync`. */
  readonly count: number;
  /** Make the buffer hold `segs`; returns the bytes uploaded (0 when nothing changed). */
  sync(segs: readonly Geometry[]): number;
  dispose(): void;
}

/** Attribute locations of curve.vert's per-instance inputs. */
export interface SegmentAttributes {
  readonly points: number;
  readonly tangents: number;
}

/** Create an (empty) segment buffer for a program with the given attribute locations. */
export function createSegmentBuffer(gl: WebGL2RenderingContext, attrs: SegmentAttributes): SegmentBuffer {
  let vao: WebGLVertexArrayObject | null = must(gl.createVertexArray(), 'could not create a vertex array');
  let buffer: WebGLBuffer | null = must(gl.createBuffer(), 'could not create a segment buffer');
  let capacity = 0;
  let mirror = new Float32Array(0);
  // What each slot holds, by identity (stale slots past `count` still match their mirror values).
  let held: (Geometry | undefined)[] = [];
  let last: readonly Geometry[] | null = null;
  let count = 0;

  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.enableVertexAttribArray(attrs.points);
  gl.vertexAttribPointer(attrs.points, 4, gl.FLOAT, false, SEGMENT_BYTES, 0);
  gl.vertexAttribDivisor(attrs.points, 1);
  gl.enableVertexAttribArray(attrs.tangents);
  gl.vertexAttribPointer(attrs.tangents, 4, gl.FLOAT, false, SEGMENT_BYTES, 16);
  gl.vertexAttribDivisor(attrs.tangents, 1);
  gl.bindVertexArray(null);

  const grow = (n: number) => {
    capacity = Math.max(n, capacity * 2, 4);
    mirror = new Float32Array(capacity * SEGMENT_FLOATS).fill(Number.NaN); // NaN: never "unchanged"
    held = new Array(capacity);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, mirror.byteLength, gl.DYNAMIC_DRAW);
  };

  /** Write g into slot i of the mirror; true when any float changed. */
  const write = (i: number, g: Geometry): boolean => {
    const o = i * SEGMENT_FLOATS;
    // Bitwise OR, not ||: every float must be written.
    const changed =
      setFloat(mirror, o, g.p0[0]) |
      setFloat(mirror, o + 1, g.p0[1]) |
      setFloat(mirror, o + 2, g.p1[0]) |
      setFloat(mirror, o + 3, g.p1[1]) |
      setFloat(mirror, o + 4, g.dp0[0]) |
      setFloat(mirror, o + 5, g.dp0[1]) |
      setFloat(mirror, o + 6, g.dp1[0]) |
      setFloat(mirror, o + 7, g.dp1[1]);
    return changed !== 0;
  };

  const upload = (from: number, to: number): number => {
    gl.bufferSubData(
      gl.ARRAY_BUFFER,
      from * SEGMENT_BYTES,
      mirror,
      from * SEGMENT_FLOATS,
      (to - from) * SEGMENT_FLOATS,
    );
    return (to - from) * SEGMENT_BYTES;
  };

  return {
    get vao() {
      return must(vao, 'segment buffer used after dispose');
    },
    get count() {
      return count;
    },
    sync(segs) {
      if (segs === last) return 0;
      const n = segs.length;
      if (n > capacity) grow(n);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      let bytes = 0;
      let run = -1;
      for (let i = 0; i < n; i++) {
        const g = segs[i];
        let dirty = false;
        if (g && held[i] !== g) {
          held[i] = g;
          dirty = write(i, g);
        }
        if (dirty && run < 0) run = i;
        else if (!dirty && run >= 0) {
          bytes += upload(run, i);
          run = -1;
        }
      }
      if (run >= 0) bytes += upload(run, n);
      last = segs;
      count = n;
      return bytes;
    },
    dispose() {
      if (vao) gl.deleteVertexArray(vao);
      if (buffer) gl.deleteBuffer(buffer);
      vao = null;
      buffer = null;
    },
  };
}

/** Store v (as float32) at m[k]; 1 when that changed the value, else 0. */
function setFloat(m: Float32Array, k: number, v: number): number {
  const f = Math.fround(v);
  if (m[k] === f) return 0;
  m[k] = f;
  return 1;
}
