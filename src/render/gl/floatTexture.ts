/**
 * A float data texture read by a vertex shader with texelFetch: item i's texels are
 * i · texelsPerItem … (i + 1) · texelsPerItem − 1, laid out row by row, ROW_TEXELS texels a row
 * (texel k at column k % ROW_TEXELS, row k / ROW_TEXELS). A CPU mirror holds what the texture
 * holds (float32); `set` writes one texel into it and marks it dirty only when a float changed;
 * `flush` sends the dirty texels in contiguous runs (split at row ends) with texSubImage2D.
 * So a frame that changes a few texels uploads those texels' bytes and nothing else.
 *
 * Why a texture and not an instance buffer: SwiftShader pays ~40 µs per instance of an instanced
 * draw of small quads (measured at 1267×707: 306 instanced marks ≈ 12 ms, the same marks as one
 * non-instanced draw ≈ 1–3 ms), so the renderers draw everything in one non-instanced draw whose
 * gl_VertexID picks the item, and fetch the item's data from here.
 *
 * Allocation convention: the texture and the mirror are made for `items` items at creation (the
 * renderers pass their most, so a long spline's first frame allocates nothing: a new texture is a
 * new image for software GL to set up in that frame); they grow (doubling rows, emptied) only when
 * more items than that are held, never per frame; `set` and `flush` allocate only the subarray
 * views handed to texSubImage2D (one per run).
 */
import { must } from './must';

/** Texels per texture row (must match ROW_TEXELS in the shaders that read the texture). */
export const ROW_TEXELS = 256;

/** One data texture and its mirror. */
export interface FloatTexture {
  /** The texture (bind it before drawing); null after dispose. */
  readonly texture: WebGLTexture;
  /** Make room for `items` items; true when it grew, which empties it (the caller sets every texel again). */
  reserve(items: number): boolean;
  /** Write texel `texel` (channels beyond the format's are ignored); true when it changed. */
  set(texel: number, x: number, y: number, z?: number, w?: number): boolean;
  /** Upload the dirty texels; returns the bytes sent. Leaves the texture bound to TEXTURE_2D. */
  flush(): number;
  dispose(): void;
}

/** Create a data texture of `channels` (2 or 4) float32 channels, `texelsPerItem` texels an item, with room for `items`. */
export function createFloatTexture(
  gl: WebGL2RenderingContext,
  channels: 2 | 4,
  texelsPerItem: number,
  items = 0,
): FloatTexture {
  const internal = channels === 4 ? gl.RGBA32F : gl.RG32F;
  const format = channels === 4 ? gl.RGBA : gl.RG;
  let texture: WebGLTexture | null = null;
  let rows = 0;
  let mirror = new Float32Array(0);
  let dirty = new Uint8Array(0);
  let lo = Number.POSITIVE_INFINITY; // dirty texel range, inclusive lo … exclusive hi
  let hi = 0;

  const allocate = (newRows: number) => {
    const oldTexture = texture;
    rows = newRows;
    mirror = new Float32Array(rows * ROW_TEXELS * channels).fill(Number.NaN); // NaN: never "unchanged"
    dirty = new Uint8Array(rows * ROW_TEXELS);
    lo = Number.POSITIVE_INFINITY;
    hi = 0;
    texture = must(gl.createTexture(), 'could not create a data texture');
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, internal, ROW_TEXELS, rows);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    if (oldTexture) gl.deleteTexture(oldTexture);
  };
  allocate(Math.max(1, Math.ceil((items * texelsPerItem) / ROW_TEXELS)));

  const upload = (from: number, to: number): number => {
    let bytes = 0;
    for (let k = from; k < to; ) {
      const row = Math.floor(k / ROW_TEXELS);
      const end = Math.min(to, (row + 1) * ROW_TEXELS);
      const view = mirror.subarray(k * channels, end * channels);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, k - row * ROW_TEXELS, row, end - k, 1, format, gl.FLOAT, view);
      bytes += view.byteLength;
      k = end;
    }
    return bytes;
  };

  return {
    get texture() {
      return must(texture, 'data texture used after dispose');
    },
    reserve(items) {
      const need = Math.ceil((items * texelsPerItem) / ROW_TEXELS);
      if (need <= rows) return false;
      allocate(Math.max(need, rows * 2));
      return true;
    },
    set(texel, x, y, z = 0, w = 0) {
      const o = texel * channels;
      const fx = Math.fround(x);
      const fy = Math.fround(y);
      let changed = mirror[o] !== fx || mirror[o + 1] !== fy;
      mirror[o] = fx;
      mirror[o + 1] = fy;
      if (channels === 4) {
        const fz = Math.fround(z);
        const fw = Math.fround(w);
        changed = changed || mirror[o + 2] !== fz || mirror[o + 3] !== fw;
        mirror[o + 2] = fz;
        mirror[o + 3] = fw;
      }
      if (changed) {
        dirty[texel] = 1;
        if (texel < lo) lo = texel;
        if (texel + 1 > hi) hi = texel + 1;
      }
      return changed;
    },
    flush() {
      gl.bindTexture(gl.TEXTURE_2D, texture);
      if (hi <= lo) return 0;
      let bytes = 0;
      let run = -1;
      for (let k = lo; k < hi; k++) {
        if (dirty[k]) {
          dirty[k] = 0;
          if (run < 0) run = k;
        } else if (run >= 0) {
          bytes += upload(run, k);
          run = -1;
        }
      }
      if (run >= 0) bytes += upload(run, hi);
      lo = Number.POSITIVE_INFINITY;
      hi = 0;
      return bytes;
    },
    dispose() {
      if (texture) gl.deleteTexture(texture);
      texture = null;
    },
  };
}
