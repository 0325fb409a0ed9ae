import { describe, expect, it } from 'vitest';
import { bestLayout, type LayoutFit } from '../../../../src/ui/kit/texFit';

const layout = (k: number, area: number, floor = 1): LayoutFit => ({ k, area, floor });

describe('choosing a formula layout for its room', () => {
  it('takes the layout that fills more of the room when it is set nearly as large', () => {
    // step 2 at 1920×1080: wide 1.91× (width-bound), narrow 1.73× (height-bound) covering more
    expect(bestLayout([layout(1.91, 3.1e5), layout(1.73, 3.5e5)], 0)).toBe(1);
  });

  it('keeps legibility first: a much smaller layout never wins on area', () => {
    expect(bestLayout([layout(2, 3e5), layout(1.5, 4e5)], 0)).toBe(0);
  });

  it('never picks a layout that would go under its floor (it would overflow)', () => {
    // step 1 at 1920×1080: the narrow layout would need 0.95× of a 1× floor
    expect(bestLayout([layout(1.1, 2e5), layout(0.95, 3e5)], 0)).toBe(0);
    // nothing fits: the largest
    expect(bestLayout([layout(0.8, 2e5), layout(0.9, 1e5)], 0)).toBe(1);
  });

  it('stays with the layout shown unless another covers clearly more (no flip-flopping)', () => {
    expect(bestLayout([layout(1.5, 3.1e5), layout(1.5, 3e5)], 1)).toBe(1);
    expect(bestLayout([layout(1.5, 3.3e5), layout(1.5, 3e5)], 1)).toBe(0);
    expect(bestLayout([null, layout(1.2, 1e5)], 0)).toBe(1);
  });
});
