/**
 * De Casteljau's construction as both renderers draw it: the display list's construction marks
 * alone (they come first), on a fresh canvas; every pixel inked in level 1's olive lies on level
 * 1's CPU points and segments (Q0–Q1–Q2), every one in level 2's indigo on R0–R1, and each CPU
 * point of those levels is inked in its colour. Top-down pixels (readPixels is flipped).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../src/math/casteljau';
import { type View, worldToCss } from '../../src/math/space';
import { registeredChoice } from '../../src/model/bases/basisChoice';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../src/model/display/display';
import { defaultScene, drawMatrix, type Scene, sceneRowsGeometry, sceneT } from '../../src/model/state/scene';
import { withBasis } from '../../src/model/state/sceneBasis';
import { initialState } from '../../src/model/state/store';
import { distanceToPolyline } from './glHelpers';
import { PIXEL_VIEW, type RendererKind, renderPixels } from './renderHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const view: View = PIXEL_VIEW;
const W = view.cssWidth;
const H = view.cssHeight;

/** Draw `list` with one renderer in the tests' view; RGBA rows top-down. */
const render = (kind: RendererKind, list: DisplayList): Uint8ClampedArray => renderPixels(kind, list, view);

/** The construction's marks only (no curve, no handles). */
function constructionOnly(scene: Scene): DisplayList {
  const s = initialState(scene);
  const bare = fillDisplayList(createDisplayList(), s, view).markCount;
  const list = fillDisplayList(createDisplayList(), { ...s, casteljau: true }, view);
  list.markCount -= bare; // the construction's marks come first
  list.curveCount = 0;
  return list;
}

// Core pixels of each level's colour (#6B6B00 olive, #3A2A91 indigo), clear of the greys, the
// white outlines and the blends with the background.
const olive = (r: number, g: number, b: number) => Math.abs(r - 107) < 30 && Math.abs(g - 107) < 30 && b < 40;
const indigo = (r: number, g: number, b: number) => r < 90 && g < 80 && b > 120 && b - r > 50;

function polyline(c: Float64Array, from: number, count: number): Float64Array {
  const out = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    const [x, y] = worldToCss(view, [c[from + 2 * i] ?? 0, c[from + 2 * i + 1] ?? 0]);
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return out;
}

const scenes: [string, Scene][] = [
  ['Hermite', { ...defaultScene(), u: 0.4 }],
  [
    'B-spline',
    (() => {
      const r = withBasis({ ...defaultScene(), u: 0.65 }, registeredChoice('bspline'), 'curve');
      return r.ok ? r.value : defaultScene();
    })(),
  ],
];

describe('the drawn construction lies on the CPU construction', () => {
  for (const kind of ['gl', '2d'] as const)
    for (const [name, scene] of scenes)
      it(`${kind}: ${name}, levels 1 and 2`, () => {
        const c = casteljauOfBasis(
          sceneRowsGeometry(scene),
          drawMatrix(scene),
          sceneT(scene),
          new Float64Array(CASTELJAU_FLOATS),
        );
        const px = render(kind, constructionOnly(scene));
        const levels = [
          { test: olive, poly: polyline(c, 8, 3), reach: 5 + 1.5 + 1 },
          { test: indigo, poly: polyline(c, 14, 2), reach: 5 + 1.5 + 1 },
        ];
        for (const { test, poly, reach } of levels) {
          let ink = 0;
          let worst = 0;
          for (let j = 0; j < H; j++)
            for (let i = 0; i < W; i++) {
              const o = 4 * (j * W + i);
              if (!test(px[o] ?? 255, px[o + 1] ?? 255, px[o + 2] ?? 255)) continue;
              ink++;
              worst = Math.max(worst, distanceToPolyline(i + 0.5, j + 0.5, poly));
            }
          expect(ink).toBeGreaterThan(40);
          expect(worst).toBeLessThanOrEqual(reach);
          // each CPU point is inked in its level's colour
          for (let k = 0; k < poly.length; k += 2) {
            const o = 4 * (Math.floor(poly[k + 1] ?? 0) * W + Math.floor(poly[k] ?? 0));
            expect(test(px[o] ?? 255, px[o + 1] ?? 255, px[o + 2] ?? 255), `point ${k / 2}`).toBe(true);
          }
        }
      });
});
