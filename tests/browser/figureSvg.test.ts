/**
 * The SVG figure drawn by the browser: the curve's pixels lie within ~2 px of the CPU curve (as
 * renderers.test.ts checks the two renderers), and the whole default scene matches the Canvas 2D
 * renderer up to anti-aliasing — the SVG writer mirrors it from the same display list.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { curvePoint, type Geometry } from '../../src/math/hermite';
import { fitView, type View, worldToCss } from '../../src/math/space';
import { createDisplayList, type DisplayList, fillDisplayList } from '../../src/model/display/display';
import { sceneSvg } from '../../src/model/figures/figureSvg';
import type { AppState } from '../../src/model/state/intents';
import { defaultScene, lectureScene, type Mode, sceneSegment, WORLD_FRAME } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { importSvg } from '../../src/ui/kit/dom';
import { distanceToPolyline, makeCanvas, randomGeometry, seededRandom } from './glHelpers';
import { farPixels } from './renderHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const W = 480;
const H = 320;
const view: View = fitView(WORLD_FRAME, W, H, 1);

/** Draw an SVG document (as an <img> from a blob: URL) onto a W×H canvas; RGBA rows top-down. */
async function rasterise(svg: string): Promise<Uint8ClampedArray> {
  const img = new Image();
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  img.src = url;
  await img.decode();
  URL.revokeObjectURL(url);
  const ctx = makeCanvas(W, H).getContext('2d', { alpha: false });
  if (!ctx) throw new Error('no Canvas 2D');
  ctx.drawImage(img, 0, 0, W, H);
  return ctx.getImageData(0, 0, W, H).data;
}

const listFor = (state: AppState): DisplayList => fillDisplayList(createDisplayList(), state, view);
const svgOf = (list: DisplayList) => sceneSvg(list, view, [], { title: 'test' });

function cpuPolyline(g: Geometry, list: DisplayList, n = 2000): Float64Array {
  const m = list.curves[0]?.basis;
  if (!m) throw new Error('the display list has no curve');
  const poly = new Float64Array(2 * (n + 1));
  for (let k = 0; k <= n; k++) {
    const [x, y] = worldToCss(view, curvePoint(g, k / n, m));
    poly[2 * k] = x;
    poly[2 * k + 1] = y;
  }
  return poly;
}

/** Curve ink: #1F2430 has red 31, darker than any grid line and the background. */
const inked = (px: Uint8ClampedArray, i: number, j: number) => (px[4 * (j * W + i)] ?? 255) < 55;

const rand = seededRandom(11);
const curves: Geometry[] = [sceneSegment(defaultScene()), ...Array.from({ length: 3 }, () => randomGeometry(rand))];

describe('the SVG figure in the browser', () => {
  for (const mode of ['hermite', 'linear'] as const satisfies readonly Mode[])
    for (const projector of [false, true])
      it(`${mode}${projector ? ', projector' : ''}: curve ink within 2 px of the CPU curve, no gaps`, async () => {
        for (const g of curves) {
          const list = listFor({ ...initialState(lectureScene(g, 0.5, mode)), projector });
          list.markCount = 0; // the curve alone
          const px = await rasterise(svgOf(list));
          const poly = cpuPolyline(g, list);
          const half = (list.curves[0]?.widthCss ?? 0) / 2;
          let ink = 0;
          let worst = 0;
          for (let j = 0; j < H; j++)
            for (let i = 0; i < W; i++) {
              if (!inked(px, i, j)) continue;
              ink++;
              worst = Math.max(worst, distanceToPolyline(i + 0.5, j + 0.5, poly) - half);
            }
          let gaps = 0;
          for (let k = 0; k < poly.length; k += 2) {
            const i = Math.floor(poly[k] ?? -1);
            const j = Math.floor(poly[k + 1] ?? -1);
            if (i >= 0 && j >= 0 && i < W && j < H && !inked(px, i, j)) gaps++;
          }
          expect(ink).toBeGreaterThan(20);
          expect(worst, 'farthest ink beyond the half-width, px').toBeLessThanOrEqual(2);
          expect(gaps).toBe(0);
        }
      });

  it('the full scene (grid, curve, target, arrows, handles, weights) matches the Canvas 2D renderer up to anti-aliasing', async () => {
    for (const extra of [
      {},
      { projector: true },
      { showWeights: true, hover: 'k0.out' as const },
      { exercise: 'match' as const },
    ]) {
      const list = listFor({ ...initialState(defaultScene()), ...extra });
      const a = await rasterise(svgOf(list));
      const ctx = makeCanvas(W, H).getContext('2d', { alpha: false });
      if (!ctx) throw new Error('no Canvas 2D');
      createCanvas2dRenderer(ctx).draw(list, view);
      const b = ctx.getImageData(0, 0, W, H).data;
      const far = farPixels(a, b);
      expect(far, `pixels differing by > 64 for ${JSON.stringify(extra)}`).toBeLessThan(W * H * 0.003);
    }
  });

  it('importSvg makes DOM nodes from the document (DOMParser + importNode) and refuses a broken one', () => {
    const node = importSvg(document, svgOf(listFor(initialState(defaultScene()))));
    expect(node?.querySelectorAll('path.curve').length).toBe(1);
    expect(node?.ownerDocument).toBe(document);
    expect(importSvg(document, '<svg xmlns="http://www.w3.org/2000/svg"><path></svg>')).toBeNull();
    expect(importSvg(document, '<html xmlns="http://www.w3.org/1999/xhtml"/>')).toBeNull();
  });
});
