/** The `renderer` link key: `renderer=2d` asks for the Canvas 2D view; gl is the default and not written. */
import { describe, expect, it } from 'vitest';
import { linkFor, parseLink } from '../../../../src/model/io/link';

describe('renderer link key', () => {
  it('renderer=2d is read, written back, and gl (or absent) is the default', () => {
    const two = parseLink('#step=2&renderer=2d');
    expect(two.ok && two.value.renderer).toBe('2d');
    if (!two.ok) return;
    expect(linkFor(two.value)).toContain('&renderer=2d');
    expect(parseLink(linkFor(two.value))).toEqual(two);
    for (const hash of ['#step=2', '#step=2&renderer=gl']) {
      const gl = parseLink(hash);
      expect(gl.ok && gl.value.renderer).toBeUndefined();
      if (gl.ok) expect(linkFor(gl.value)).not.toContain('renderer');
    }
  });

  it('another value is refused with a message', () => {
    const bad = parseLink('#renderer=webgpu');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.errors.join(' ')).toContain('renderer must be one of gl, 2d');
  });
});
