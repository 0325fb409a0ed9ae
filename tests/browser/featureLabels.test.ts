/**
 * The curve's features on the canvas (model/derivatives/featureLabels.ts): both renderers draw
 * their beads (dark disc, white centre) at the CPU feature points, and the app names them in the
 * label layer beside those points, clear of every other label, while the Derivatives workspace
 * shows — and not otherwise. Top-down pixels (readPixels is flipped).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { fitView, type View, worldToCss } from '../../src/math/space';
import { featurePoints } from '../../src/model/derivatives/featureLabels';
import { createDisplayList, fillDisplayList } from '../../src/model/display/display';
import type { AppState } from '../../src/model/state/intents';
import { presetById } from '../../src/model/state/presets';
import { lectureScene, WORLD_FRAME } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { createCanvas2dRenderer } from '../../src/render/canvas2d/renderer';
import { createGlRenderer } from '../../src/render/gl/renderer';
import { mountApp } from './appHarness';
import { makeCanvas, webgl2 } from './glHelpers';

afterEach(() => {
  document.body.replaceChildren();
});

const W = 480;
const H = 320;
const view: View = fitView(WORLD_FRAME, W, H, 1);
const cuspGeometry = () => {
  const g = presetById('cusp')?.geometry;
  if (!g) throw new Error('no Cusp preset');
  return g;
};
const cuspState = (): AppState => ({
  ...initialState(lectureScene(cuspGeometry(), 0.3, 'hermite')),
  workspace: 'derivatives',
});

function pixels(kind: 'gl' | '2d', state: AppState): Uint8ClampedArray {
  const list = fillDisplayList(createDisplayList(), state, view);
  // the features' beads only: they are the first marks (no construction), two per feature
  list.markCount = 2 * featurePoints(state).length;
  list.curveCount = 0;
  const canvas = makeCanvas(W, H);
  try {
    if (kind === 'gl') {
      const gl = webgl2(canvas);
      const r = createGlRenderer(gl);
      r.draw(list, view);
      const up = new Uint8Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, up);
      r.dispose();
      const out = new Uint8ClampedArray(W * H * 4);
      for (let j = 0; j < H; j++) out.set(up.subarray((H - 1 - j) * W * 4, (H - j) * W * 4), j * W * 4);
      return out;
    }
    const ctx = canvas.getContext('2d', { alpha: false });
    if (!ctx) throw new Error('no Canvas 2D');
    const r = createCanvas2dRenderer(ctx);
    r.draw(list, view);
    r.dispose();
    return ctx.getImageData(0, 0, W, H).data;
  } finally {
    canvas.remove();
  }
}

describe('feature beads, both renderers', () => {
  for (const kind of ['gl', '2d'] as const)
    it(`${kind}: a white centre in a dark disc at each CPU feature point`, () => {
      const state = cuspState();
      const points = featurePoints(state);
      expect(points.map((f) => f.kind)).toContain('cusp');
      const px = pixels(kind, state);
      const at = (x: number, y: number) => {
        const o = 4 * (Math.floor(y) * W + Math.floor(x));
        return [px[o] ?? 0, px[o + 1] ?? 0, px[o + 2] ?? 0];
      };
      for (const f of points) {
        const [x, y] = worldToCss(view, [f.x, f.y]);
        expect(Math.min(...at(x, y)), `${f.text} centre`).toBeGreaterThan(200);
        for (const [dx, dy] of [
          [3.5, 0],
          [-3.5, 0],
          [0, 3.5],
          [0, -3.5],
        ])
          expect(Math.max(...at(x + (dx ?? 0), y + (dy ?? 0))), `${f.text} disc`).toBeLessThan(90);
      }
    });
});

describe('feature labels in the app', () => {
  it('name each feature beside its point, clear of the other labels, only with the Derivatives workspace', async () => {
    const app = mountApp();
    try {
      app.store.dispatch({ type: 'setScene', scene: lectureScene(cuspGeometry(), 0.3, 'hermite') });
      app.store.dispatch({ type: 'setWorkspace', workspace: 'derivatives' });
      app.drawNow();
      await new Promise((r) => requestAnimationFrame(r));
      app.drawNow();
      const shown = () =>
        [...document.querySelectorAll<HTMLElement>('#canvas-labels .canvas-label')].filter((el) => !el.hidden);
      const features = shown().filter((el) => el.classList.contains('canvas-label--feature'));
      const points = featurePoints(app.store.state);
      expect(features.map((el) => el.textContent)).toEqual(points.map((f) => f.text));
      expect(features.map((el) => el.textContent)).toContain('cusp');
      const canvas = app.canvas.getBoundingClientRect();
      const others = shown().filter((el) => !features.includes(el));
      features.forEach((el, i) => {
        const f = points[i];
        if (!f) return;
        const [cx, cy] = worldToCss(app.view, [f.x, f.y]);
        const b = el.getBoundingClientRect();
        const x = cx + canvas.left;
        const y = cy + canvas.top;
        const dx = Math.max(b.left - x, 0, x - b.right);
        const dy = Math.max(b.top - y, 0, y - b.bottom);
        expect(Math.hypot(dx, dy), `${f.text} beside its point`).toBeLessThan(14);
        for (const o of [...others, ...features.filter((e) => e !== el)]) {
          const r = o.getBoundingClientRect();
          const w = Math.min(b.right, r.right) - Math.max(b.left, r.left);
          const h = Math.min(b.bottom, r.bottom) - Math.max(b.top, r.top);
          expect(w > 0.5 && h > 0.5, `${el.textContent} over ${o.textContent}`).toBe(false);
        }
      });
      app.store.dispatch({ type: 'setWorkspace', workspace: 'hermite' });
      app.drawNow();
      expect(shown().filter((el) => el.classList.contains('canvas-label--feature'))).toEqual([]);
    } finally {
      app.dispose();
    }
  });
});
