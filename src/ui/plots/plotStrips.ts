/**
 * Partial redraws of a plot by vertical strips of device pixels (for splines: a knot drag of a
 * 1 000-segment spline changes a few pixel columns of the coordinate plot, not the whole line).
 * The canvas is cut into strips STRIP_PX device px wide, and what a strip shows is a function of
 * the plot's state and that strip alone: `paint` draws on the strip cleared to white and clipped
 * to it (an integer device-px rectangle, so every pixel is in exactly one strip, wholly), and
 * draws a line only through its points near the strip. A frame that changed some columns paints
 * the strips over them; a whole redraw draws what it can once over the whole canvas (text, long
 * straight lines: clipped to a strip they keep their pixels) and the rest strip by strip as
 * `paint` does (a part of a dense line is another path than the whole; a small disc is not
 * always drawn clipped as unclipped). No state is carried from one strip or frame to the next,
 * so both give the same pixels (tests/browser/coordPlot.test.ts compares them byte for byte).
 */
import type { PlotSurface } from './plotCanvas';

/** Strip width, device px: about twice what a local knot drag changes of a 1 000-segment plot (~16 px), and few enough strips (~13 on a 400-px plot) that a whole redraw costs what one pass did. */
export const STRIP_PX = 32;

/** The dirty strips of one plot surface. */
export interface Strips {
  /** Mark the strips over CSS-px x ∈ [a, b] (clamped to the canvas) to be painted. */
  mark(a: number, b: number): void;
  /** Mark every strip. */
  markAll(): void;
  /**
   * Paint the marked strips — each cleared to white and clipped, `paint(x0, x1)` with the strip's
   * CSS-px x-range, the context's transform CSS px → device px — and copy them onto the page's
   * canvas; clear the marks. When every strip is marked, `whole()` paints the canvas instead: it
   * must give the pixels `paint` gives every strip (with `each` for what differs per strip).
   * Returns how many strips were painted.
   */
  flush(paint: (x0: number, x1: number) => void, whole: () => void): number;
  /** Call `paint(x0, x1)` for every strip, the context clipped to it (not cleared). */
  each(paint: (x0: number, x1: number) => void): void;
  /** How many strips the canvas has now. */
  readonly count: number;
}

/** Strips over `surface` (sized from its canvas at each call). */
export function createStrips(surface: PlotSurface): Strips {
  let dirty = new Uint8Array(0);
  let all = false;
  const runs: number[] = [];
  const count = () => Math.ceil(surface.canvas.width / STRIP_PX);
  const sized = () => {
    const n = count();
    if (dirty.length !== n) {
      dirty = new Uint8Array(n);
      all = true; // a new size: nothing drawn before is kept
    }
    return n;
  };
  /** Save the context and clip it to strip s (whole device px); returns its device-px x-range. */
  const clipTo = (s: number): [number, number] => {
    const { ctx } = surface;
    const x0 = s * STRIP_PX;
    const x1 = Math.min(surface.canvas.width, x0 + STRIP_PX);
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    ctx.rect(x0, 0, x1 - x0, surface.canvas.height);
    ctx.clip();
    return [x0, x1];
  };
  return {
    mark(a, b) {
      const n = sized();
      const dpr = surface.dpr;
      const first = Math.max(0, Math.floor((a * dpr) / STRIP_PX));
      const last = Math.min(n - 1, Math.floor((b * dpr) / STRIP_PX));
      for (let s = first; s <= last; s++) dirty[s] = 1;
    },
    markAll() {
      sized();
      all = true;
    },
    flush(paint, whole) {
      const n = sized();
      runs.length = 0;
      let painted = 0;
      for (let s = 0; s < n; s++) if (all || dirty[s]) painted++;
      if (painted === n) whole();
      else
        for (let s = 0; s < n; s++) {
          if (!dirty[s]) continue;
          const [x0, x1] = clipTo(s);
          const { ctx } = surface;
          ctx.setTransform(1, 0, 0, 1, 0, 0);
          ctx.fillStyle = '#fff';
          ctx.fillRect(x0, 0, x1 - x0, surface.canvas.height);
          ctx.setTransform(surface.dpr, 0, 0, surface.dpr, 0, 0);
          paint(x0 / surface.dpr, x1 / surface.dpr);
          ctx.restore();
          const end = runs.length - 1;
          if (end > 0 && runs[end] === x0) runs[end] = x1;
          else runs.push(x0, x1);
        }
      if (painted === n) surface.present();
      else if (painted > 0) surface.present(runs);
      dirty.fill(0);
      all = false;
      return painted;
    },
    each(paint) {
      const n = sized();
      for (let s = 0; s < n; s++) {
        const [x0, x1] = clipTo(s);
        surface.ctx.setTransform(surface.dpr, 0, 0, surface.dpr, 0, 0);
        paint(x0 / surface.dpr, x1 / surface.dpr);
        surface.ctx.restore();
      }
    },
    get count() {
      return count();
    },
  };
}
