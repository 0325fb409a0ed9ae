/**
 * What the page shows of the GL canvas is what the GL drew: the compositor puts the drawing buffer
 * on screen pixel for pixel (the canvas is sized to its box × devicePixelRatio, compose.ts, and
 * drawn unfiltered, style.css `.stage__canvas`), at a size whose layout box is not whole pixels.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type E2E, openApp, startE2E } from './harness';

let e: E2E;
beforeAll(async () => {
  e = await startE2E();
});
afterAll(async () => {
  await e.close();
});

describe('the GL canvas on screen', () => {
  // 1920×1080: the stage is 1267.2 × 707.03 CSS px (the grid's fractions), the buffer 1267 × 707
  for (const viewport of [
    { width: 1920, height: 1080 },
    { width: 1366, height: 768 },
  ]) {
    it(`${viewport.width}×${viewport.height}: a screenshot of its box is its drawing buffer, byte for byte`, async () => {
      const page = await openApp(e, '', viewport);
      // only the canvas: the labels, handles and marks' layers over it are hidden
      const box = await page.evaluate(() => {
        const canvas = document.getElementById('canvas') as HTMLCanvasElement;
        for (const el of canvas.parentElement?.children ?? [])
          if (el !== canvas) (el as HTMLElement).style.visibility = 'hidden';
        const r = canvas.getBoundingClientRect();
        return { x: r.left, y: r.top, cssWidth: r.width, width: canvas.width, height: canvas.height };
      });
      expect(box.width, 'the buffer is the box rounded to device px').toBe(Math.round(box.cssWidth));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const png = await page.screenshot({ clip: { x: box.x, y: box.y, width: box.width, height: box.height } });
      // compared in the page: the screenshot decoded, the buffer read through a 2D canvas
      const diff = await page.evaluate(async (b64) => {
        const read = (src: CanvasImageSource, w: number, h: number) => {
          const c = new OffscreenCanvas(w, h);
          const ctx = c.getContext('2d');
          if (!ctx) throw new Error('no 2D context');
          ctx.drawImage(src, 0, 0);
          return ctx.getImageData(0, 0, w, h).data;
        };
        const gl = document.getElementById('canvas') as HTMLCanvasElement;
        const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const img = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const a = read(gl, gl.width, gl.height);
        const b = read(img, img.width, img.height);
        let differ = 0;
        let largest = 0;
        for (let i = 0; i < Math.min(a.length, b.length); i++) {
          const d = Math.abs((a[i] ?? 0) - (b[i] ?? 0));
          if (d > 0) differ++;
          if (d > largest) largest = d;
        }
        return { shot: [img.width, img.height], buffer: [gl.width, gl.height], differ, largest };
      }, png.toString('base64'));
      expect(diff.shot).toEqual(diff.buffer);
      expect({ differ: diff.differ, largest: diff.largest }).toEqual({ differ: 0, largest: 0 });
      await page.context().close();
    });
  }
});
