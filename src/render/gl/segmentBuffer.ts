/**
 * The per-segment data of one curve: G = [p0 p1 p′0 p′1] of every segment as two RGBA32F texels
 * of a data texture (floatTexture.ts) — texel 2i = p0.xy p1.xy, texel 2i + 1 = p′0.xy p′1.xy,
 * world units — fetched by curve.vert with texelFetch for the segment its gl_VertexID falls in.
 * Only segments that changed are uploaded: a segment is skipped when it is the same object as
 * last time (segments are immutable) or, failing that, has the same float32 values; changed
 * texels are sent in contiguous runs with texSubImage2D. Dragging one knot under a local rule
 * changes at most 4 segments, so a drag frame uploads at most 4 × 32 bytes.
 *
 * Allocation convention: the texture and its mirror are made for `capacity` segments and grow
 * (doubling) only when a curve has more, never per frame; `sync` allocates only texSubImage2D's views.
 */
import type { Geometry } from '../../math/hermite';
import { createFloatTexture } from './floatTexture';

/** Floats per segment: p0, p1, p′0, p′1. */
export const SEGMENT_FLOATS = 8;
/** Bytes per segment. */
export const SEGMENT_BYTES = SEGMENT_FLOATS * 4;

/** One curve's segment texture. */
export interface SegmentBuffer {
  /** The RGBA32F texture, 2 texels per segment (see floatTexture.ts for the layout). */
  readonly texture: WebGLTexture;
  /** Segments held after the last `sync`. */
  readonly count: number;
  /** Make the texture hold `segs` (leaves it bound to TEXTURE_2D); returns the bytes uploaded. */
  sync(segs: readonly Geometry[]): number;
  dispose(): void;
}

/** Create an (empty) segment texture with room for `capacity` segments. */
export function createSegmentBuffer(gl: WebGL2RenderingContext, capacity = 0): SegmentBuffer {
  const tex = createFloatTexture(gl, 4, 2, capacity);
  // What each slot holds, by identity (stale slots past `count` still match their mirror values).
  let held: (Geometry | undefined)[] = [];
  let last: readonly Geometry[] | null = null;
  let count = 0;

  return {
    get texture() {
      return tex.texture;
    },
    get count() {
      return count;
    },
    sync(segs) {
      if (segs === last) {
        gl.bindTexture(gl.TEXTURE_2D, tex.texture);
        return 0;
      }
      const n = segs.length;
      if (tex.reserve(n)) held = new Array(n); // grown and emptied: every segment goes up again
      for (let i = 0; i < n; i++) {
        const g = segs[i];
        if (!g || held[i] === g) continue;
        held[i] = g;
        tex.set(2 * i, g.p0[0], g.p0[1], g.p1[0], g.p1[1]);
        tex.set(2 * i + 1, g.dp0[0], g.dp0[1], g.dp1[0], g.dp1[1]);
      }
      last = segs;
      count = n;
      return tex.flush();
    },
    dispose() {
      tex.dispose();
    },
  };
}
