/**
 * De Casteljau's construction as both renderers draw it: the display list's construction marks
 * alone (they come first), on a fresh canvas; every pixel inked in level 0's grey lies on the CPU
 * control polygon (P0–P1–P2–P3), every one in level 1's olive on Q0–Q1–Q2, every one in level 2's
 * indigo on R0–R1, the ring's near-black round p(t); and each CPU point of those levels is inked in
 * its colour. Top-down pixels (readPixels is flipped).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../src/math/casteljau';
import { type View, worldToCss } from '../../src/math/space';
import { registeredChoice } from '../../src/model/bases/basisChoice';
import { writeCasteljauMarks } from '../../src/model/display/casteljauMarks';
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

/** The construction's marks only (no curve, no handles): the first ones, as many as it writes. */
function constructionOnly(scene: Scene): DisplayList {
  const s = { ...initialState(scene), casteljau: true };
  const list = fillDisplayList(createDisplayList(), s, view);
  list.markCount = writeCasteljauMarks(s, 1, view.cssPerUnit, new Float64Array(list.marks.length));
  list.curveCount = 0;
  return list;
}

// Core pixels of each level's colour (#6B6B00 olive, #3A2A91 indigo), clear of the greys, the
// white outlines and the blends with the background.
const olive = (r: number, g: number, b: number) => Math.abs(r - 107) < 30 && Math.abs(g - 107) < 30 && b < 40;
const indigo = (r: number, g: number, b: number) => r < 90 && g < 80 && b > 120 && b - r > 50;
// Level 0's neutral grey (#55554F) and the near-black ring round p(t) (#1F2430).
const grey = (r: number, g: number, b: number) =>
  Math.abs(r - 85) < 20 && Math.abs(g - 85) < 20 && Math.abs(b - 79) < 12 && Math.abs(r - g) < 4;
const ring = (r: number, g: number, b: number) => r < 60 && g < 60 && b < 75;

function polyline(c: Float64Array, from: number, count: number): Float64Array {
  const out = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    const [x, y] = worldToCss(view, [c[from + 2 * i] ?? 0, c[from + 2 * i + 1] ?? 0]);
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return out;
}

/** The point at float index `from` as a polyline of one zero-length segment (its distance is to the point). */
function dot(c: Float64Array, from: number): Float64Array {
  const p = polyline(c, from, 1);
  return Float64Array.of(p[0] ?? 0, p[1] ?? 0, p[0] ?? 0, p[1] ?? 0);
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
      it(`${kind}: ${name}, the control polygon, levels 1 and 2, and the ring round p(t)`, () => {
        const c = casteljauOfBasis(
          sceneRowsGeometry(scene),
          drawMatrix(scene),
          sceneT(scene),
          new Float64Array(CASTELJAU_FLOATS),
        );
        const px = render(kind, constructionOnly(scene));
        const levels = [
          { name: 'level 0', test: grey, poly: polyline(c, 0, 4), reach: 4 + 1.5 + 1 },
          { name: 'level 1', test: olive, poly: polyline(c, 8, 3), reach: 5 + 1.5 + 1 },
          { name: 'level 2', test: indigo, poly: polyline(c, 14, 2), reach: 5 + 1.5 + 1 },
          { name: 'ring', test: ring, poly: dot(c, 18), reach: 10 + 1 },
        ];
        const centre = dot(c, 18);
        for (const { name, test, poly, reach } of levels) {
          let ink = 0;
          let worst = 0;
          for (let j = 0; j < H; j++)
            for (let i = 0; i < W; i++) {
              const o = 4 * (j * W + i);
              if (!test(px[o] ?? 255, px[o + 1] ?? 255, px[o + 2] ?? 255)) continue;
              // the ring's anti-aliased edge passes through greys: level 0 is judged outside it
              if (name === 'level 0' && distanceToPolyline(i + 0.5, j + 0.5, centre) < 10 + 2) continue;
              ink++;
              worst = Math.max(worst, distanceToPolyline(i + 0.5, j + 0.5, poly));
            }
          expect(ink, name).toBeGreaterThan(40);
          expect(worst, name).toBeLessThanOrEqual(reach);
          // each CPU point is inked in its level's colour
          for (let k = 0; k < poly.length; k += 2) {
            const o = 4 * (Math.floor(poly[k + 1] ?? 0) * W + Math.floor(poly[k] ?? 0));
            expect(test(px[o] ?? 255, px[o + 1] ?? 255, px[o + 2] ?? 255), `${name} point ${k / 2}`).toBe(true);
          }
        }
      });
});
