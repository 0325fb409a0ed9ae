/** The hodograph's fit (derivativePlots.ts): its control points' box with the origin fills the plot. */
import { describe, expect, it } from 'vitest';
import { hodographFit } from '../../../../src/ui/plots/derivativePlots';

const W = 300;
const H = 200;
const PAD = 8;

/** Where world point (x, y) lands, CSS px. */
const at = (f: { cx: number; cy: number; k: number }, x: number, y: number): [number, number] => [
  f.cx + x * f.k,
  f.cy - y * f.k,
];

describe('hodographFit', () => {
  it('an S-curve’s hodograph off to one side of the origin fills the plot’s height, origin included', () => {
    // the lecture's curve: p′ runs from (1.5, 3) through (~0, −4) to (1.5, 3)
    const box = [-1, 4.5, -4, 3] as const;
    const f = hodographFit(box, W, H, PAD);
    const [l, t] = at(f, box[0], box[3]);
    const [r, b] = at(f, box[1], box[2]);
    // the box spans the plot's whole height (the tighter side) within a pixel, and lies inside it
    expect(b - t).toBeGreaterThan(H - 2 * PAD - 1);
    expect(t).toBeGreaterThanOrEqual(PAD - 1e-9);
    expect(b).toBeLessThanOrEqual(H - PAD + 1e-9);
    expect(l).toBeGreaterThanOrEqual(PAD - 1e-9);
    expect(r).toBeLessThanOrEqual(W - PAD + 1e-9);
  });

  it('a hodograph wholly on one side still shows the origin', () => {
    const f = hodographFit([2, 6, 1, 3], W, H, PAD);
    const [ox, oy] = at(f, 0, 0);
    expect(ox).toBeGreaterThanOrEqual(PAD - 1e-9);
    expect(oy).toBeLessThanOrEqual(H - PAD + 1e-9);
    const [x6, y3] = at(f, 6, 3);
    expect(x6).toBeLessThanOrEqual(W - PAD + 1e-9);
    expect(y3).toBeGreaterThanOrEqual(PAD - 1e-9);
    // one scale for both axes, the tighter one: 6 wide in 284 px or 3 tall in 184 px
    expect(f.k).toBeCloseTo(Math.min((W - 2 * PAD) / 6, (H - 2 * PAD) / 3), 9);
  });
});
