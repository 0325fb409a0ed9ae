/**
 * A plot's t marker (the current t's line and dots), drawn on the page's canvas over the plot's
 * static picture, which lives on a canvas outside the document. Moving t puts the picture back
 * where the last marker was (its box of device px, copied from the static canvas) and draws
 * the new marker: the curves, axes and labels are not drawn again (docs/performance.md, "Where
 * a t-scrub update goes"). A marker draws paths only: text on a canvas in the document makes the
 * browser compute the document's style first (see plotCanvas.ts), paths and colours do not.
 *
 * Allocation convention: none per update.
 */
import type { PlotSurface } from './plotCanvas';

/** The marker layer of one plot surface. */
export interface PlotMarker {
  /**
   * The page's canvas context, transform CSS px → device px, clipped to the marker's box: draw
   * the marker here after `begin`, then call `end`.
   */
  readonly ctx: CanvasRenderingContext2D;
  /**
   * Start a marker in the CSS-px box [x0, x1] × [y0, y1] (what it draws and a pixel of
   * anti-aliasing; clipped to it): puts the static picture back over the last marker's box
   * (unless `fresh`: the page's canvas was just copied whole from the static picture).
   */
  begin(x0: number, y0: number, x1: number, y1: number, fresh: boolean): void;
  /** Finish the marker begun last. */
  end(): void;
  /** The box the marker covers now, device px [x0, x1) × [y0, y1) (none when empty). */
  readonly box: { readonly x0: number; readonly x1: number; readonly y0: number; readonly y1: number };
  /** Markers drawn so far (tests count them against the static picture's draws). */
  readonly drawn: number;
}

/**
 * The marker of `surface`'s page canvas; `picture` is the canvas holding what is under the marker
 * (device px, the page canvas's size).
 */
export function createPlotMarker(surface: PlotSurface, picture: () => HTMLCanvasElement): PlotMarker {
  const page = surface.canvas.getContext('2d', { willReadFrequently: true });
  if (!page) throw new Error('Hermite Lab: no 2D canvas context for the plots');
  const box = { x0: 0, x1: 0, y0: 0, y1: 0 };
  let drawn = 0;
  return {
    ctx: page,
    begin(x0, y0, x1, y1, fresh) {
      const { dpr, canvas } = surface;
      page.setTransform(1, 0, 0, 1, 0, 0);
      page.globalCompositeOperation = 'source-over';
      // the last box, clamped to the canvas as it is now
      const w = Math.min(canvas.width, box.x1) - box.x0;
      const h = Math.min(canvas.height, box.y1) - box.y0;
      // drawn 1:1 in whole device px from an opaque picture: the same pixels as put back by
      // getImageData/putImageData, which cost more (an ImageData each time)
      if (!fresh && w > 0 && h > 0) {
        page.imageSmoothingEnabled = false;
        page.drawImage(picture(), box.x0, box.y0, w, h, box.x0, box.y0, w, h);
      }
      box.x0 = Math.max(0, Math.floor(x0 * dpr));
      box.x1 = Math.min(canvas.width, Math.ceil(x1 * dpr));
      box.y0 = Math.max(0, Math.floor(y0 * dpr));
      box.y1 = Math.min(canvas.height, Math.ceil(y1 * dpr));
      page.save();
      page.beginPath();
      page.rect(box.x0, box.y0, Math.max(0, box.x1 - box.x0), Math.max(0, box.y1 - box.y0));
      page.clip();
      page.setTransform(dpr, 0, 0, dpr, 0, 0);
    },
    end() {
      page.restore();
      drawn++;
    },
    box,
    get drawn() {
      return drawn;
    },
  };
}
