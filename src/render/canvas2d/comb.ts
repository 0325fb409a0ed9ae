/**
 * The curvature comb in Canvas 2D (docs/performance.md, "The comb during a drag"), kept as the GL
 * renderer keeps its own (render/gl/combLayers.ts), in two transparent layer canvases kept
 * between frames: `rest` holds every segment's comb but the few a drag is changing (the hot
 * ones), `all` is `rest` with the hot ones stroked over it. A drag frame copies `rest` into `all`
 * over the hot segments' old and new places and strokes only them there; the frame gets the
 * layer with one drawImage. Before, every segment's 128 teeth were sampled and stroked every
 * frame (12 900 teeth for 100 segments).
 *
 * Each segment's teeth are one stroke and its outline another (square caps, miter joins), so the
 * layer does not depend on which segments were stroked when: the comb is one opaque colour, and
 * source-over of one colour gives the same pixels in any order (to 8-bit rounding). Strokes land
 * only in the layers, never on the frame: Chrome anti-aliases a stroke on the opaque canvas
 * differently from one in a transparent canvas (bytes up to 54 apart where teeth cross). The
 * layers are redrawn whole when anything but the segments changes (the view, the canvas, the
 * comb's style); when the hot set changes (a drag starts, another knot is dragged) `rest` only
 * round the places of the segments entering or leaving it, clipped there. Which segment reaches
 * where is render/gl/combBoxes.ts (the same boxes, device px bottom-up, turned y down here).
 *
 * Allocation convention: the layer canvases, the per-segment arrays and the teeth buffer are
 * made at first use and again only when the canvas's size, the segment count or the sample
 * count grows; a frame allocates nothing.
 */
import { type View, worldToClipParams } from '../../math/space';
import { createCombHotSet } from '../../model/display/combHotSet';
import { COMB_SAMPLE_FLOATS, combSegmentInto, type DisplayComb } from '../../model/display/overlays';
import { createCombBoxes } from '../gl/combBoxes';
import { addBox, clearRect, createRect, scissorBox } from '../gl/damage';
import { cssColor } from './marks';

/** Canvas 2D's default miter limit: a miter joint reaches this × half the width past the tip. */
const MITER_LIMIT = 10;
/** Device px of slack round a segment's box (anti-aliasing, the canvas's rounding of its size). */
const PAD_PX = 2;

type Context2d = CanvasRenderingContext2D;

/** The Canvas 2D comb. */
export interface CombDrawer {
  /** Draw `c` (on) onto the frame in `view`, through its layers. */
  draw(c: DisplayComb, view: View): void;
  /** The comb is not drawn this frame (off): the next draw starts the layer afresh. */
  skip(): void;
  /** Segments whose teeth the last draw sampled and stroked (into either layer). */
  readonly strokedSegments: number;
  /** Of those, the hot segments (stroked into `all`). */
  readonly hotSegments: number;
}

/** Create the comb drawer for the frames of `ctx`. */
export function createCombDrawer(ctx: CanvasRenderingContext2D): CombDrawer {
  const boxes = createCombBoxes();
  const rest = createLayer();
  const all = createLayer();
  let valid = false;
  // What the layer was drawn with besides the segments: view, canvas, comb style.
  const seen = new Float64Array(17).fill(Number.NaN);
  // Which segments changed and which are hot (model/display/combHotSet.ts, as combRenderer.ts).
  const hotSet = createCombHotSet();
  let teeth = new Float64Array(0);
  const m = new Float32Array(4);
  const region = createRect();
  const extent = createRect(); // what the layer holds, device px bottom-up
  const hitRect = createRect();
  const box = new Int32Array(4);
  let stroked = 0;
  let hotStroked = 0;
  // The view under way (world → device px, y down), for the strokes.
  let view: View | null = null;
  const px = (wx: number) => (view ? (view.cssWidth / 2 + (wx - view.centerX) * view.cssPerUnit) * view.dpr : 0);
  const py = (wy: number) => (view ? (view.cssHeight / 2 - (wy - view.centerY) * view.cssPerUnit) * view.dpr : 0);

  /** Both layers at the canvas's size (false: no 2D context for them). */
  const sized = (w: number, h: number): boolean => {
    if (!rest.size(w, h)) valid = false;
    if (!all.size(w, h)) valid = false;
    return rest.ctx !== null && all.ctx !== null;
  };

  /** Segment `i`'s teeth, then its outline through their tips, stroked on `g` (style set). */
  const strokeSegment = (g: Context2d, c: DisplayComb, i: number, dpr: number) => {
    const per = c.samples + 1;
    if (teeth.length < COMB_SAMPLE_FLOATS * per) teeth = new Float64Array(COMB_SAMPLE_FLOATS * per);
    combSegmentInto(c, i, teeth, 0);
    g.lineWidth = c.toothWidthCss * dpr;
    g.beginPath();
    for (let k = 0; k < per; k++) {
      const f = k * COMB_SAMPLE_FLOATS;
      g.moveTo(px(teeth[f] ?? 0), py(teeth[f + 1] ?? 0));
      g.lineTo(px(teeth[f + 2] ?? 0), py(teeth[f + 3] ?? 0));
    }
    g.stroke();
    g.lineWidth = c.outlineWidthCss * dpr;
    g.beginPath();
    for (let k = 0; k < per; k++) {
      const f = k * COMB_SAMPLE_FLOATS;
      if (k === 0) g.moveTo(px(teeth[f + 2] ?? 0), py(teeth[f + 3] ?? 0));
      else g.lineTo(px(teeth[f + 2] ?? 0), py(teeth[f + 3] ?? 0));
    }
    g.stroke();
    stroked++;
  };

  const style = (g: Context2d, c: DisplayComb) => {
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.globalAlpha = 1;
    g.globalCompositeOperation = 'source-over';
    g.strokeStyle = cssColor(c.color[0], c.color[1], c.color[2], c.color[3]);
    g.lineCap = 'square';
    g.lineJoin = 'miter';
    g.miterLimit = MITER_LIMIT;
  };

  /** `box` (bottom-up, whole px) as a y-down rectangle: x, top, width, height. */
  const top = (h: number) => h - (box[1] ?? 0) - (box[3] ?? 0);

  return {
    get strokedSegments() {
      return stroked;
    },
    get hotSegments() {
      return hotStroked;
    },
    skip() {
      valid = false;
    },
    draw(c, v) {
      view = v;
      stroked = 0;
      hotStroked = 0;
      const W = ctx.canvas.width;
      const H = ctx.canvas.height;
      const ok = sized(W, H);
      const g = rest.ctx;
      const a = all.ctx;
      if (!ok || !g || !a || !rest.canvas || !all.canvas) {
        // No 2D context for the layers: every segment onto the frame, each frame.
        style(ctx, c);
        for (let i = 0; i < c.segments.length; i++) strokeSegment(ctx, c, i, v.dpr);
        return;
      }
      // The boxes in the view's own device px (its centre where x and y put it).
      const w = v.cssWidth * v.dpr;
      const h = v.cssHeight * v.dpr;
      worldToClipParams(v, m);
      const reach = (MITER_LIMIT * Math.max(c.toothWidthCss, c.outlineWidthCss) * v.dpr) / 2 + PAD_PX;
      const n = c.segments.length;
      if (hotSet.ensure(n)) valid = false;
      clearRect(region);
      if (!boxes.sync(c, region, m, w, h, reach, hotSet.dirty)) valid = false;
      let k = 0;
      const put = (x: number) => {
        if (seen[k] !== x) valid = false;
        seen[k++] = x;
      };
      put(W);
      put(H);
      put(v.dpr);
      put(v.cssWidth);
      put(v.cssHeight);
      put(v.cssPerUnit);
      put(v.centerX);
      put(v.centerY);
      put(c.samples);
      put(c.scale);
      put(c.maxTooth);
      put(c.toothWidthCss);
      put(c.outlineWidthCss);
      for (let j = 0; j < 4; j++) put(c.color[j] ?? 0);
      if (!valid) {
        // Every segment into the layer, none hot.
        hotSet.clear();
        style(g, c);
        g.clearRect(0, 0, W, H);
        clearRect(extent);
        for (let i = 0; i < n; i++) {
          strokeSegment(g, c, i, v.dpr);
          boxes.add(extent, i, m, w, h, reach);
        }
        valid = true;
      } else {
        const changed = hotSet.scan(n);
        if (changed > 0 && hotSet.steady) {
          // The same few again (a drag's frames): `rest` is right; `all` is `rest` again over
          // their old and new places, with them stroked there.
          copyRest(a, W, H, region);
          strokeHot(a, c, n, v, w, h, reach, H);
        } else if (changed > 0) {
          // The segments leaving the hot set go back into `rest`, at their places now.
          for (let i = 0; i < n; i++) if (hotSet.leaving(i)) boxes.add(region, i, m, w, h, reach);
          hotSet.promote(n, changed);
          redrawRegion(g, c, v, n, w, h, reach, W, H);
          if (hotSet.count > 0) {
            // `all` afresh: `rest` everywhere it holds anything, the hot segments over it.
            copyRest(a, W, H, extent);
            strokeHot(a, c, n, v, w, h, reach, H);
          }
        }
      }
      hotSet.settle(n);
      // The layer onto the frame, over what it holds (texel for texel: no smoothing).
      const from = hotSet.count > 0 ? all.canvas : rest.canvas;
      if (scissorBox(extent, PAD_PX, W, H, box) > 0) {
        ctx.imageSmoothingEnabled = false;
        const y0 = top(H);
        ctx.drawImage(from, box[0] ?? 0, y0, box[2] ?? 0, box[3] ?? 0, box[0] ?? 0, y0, box[2] ?? 0, box[3] ?? 0);
      }
      // The frame's stroke style is the comb's afterwards, as when the comb was stroked on it
      // (the circle's open arc after it takes its caps).
      style(ctx, c);
    },
  };

  /** `all` = `rest` over `r` (device px bottom-up): cleared there, then `rest`'s pixels drawn in. */
  function copyRest(a: Context2d, W: number, H: number, r: Float64Array): void {
    if (!rest.canvas || scissorBox(r, PAD_PX, W, H, box) <= 0) return;
    a.setTransform(1, 0, 0, 1, 0, 0);
    a.globalAlpha = 1;
    a.globalCompositeOperation = 'source-over';
    a.imageSmoothingEnabled = false;
    const y0 = top(H);
    a.clearRect(box[0] ?? 0, y0, box[2] ?? 0, box[3] ?? 0);
    a.drawImage(rest.canvas, box[0] ?? 0, y0, box[2] ?? 0, box[3] ?? 0, box[0] ?? 0, y0, box[2] ?? 0, box[3] ?? 0);
  }

  /** Stroke into `all`, clipped to `box` (copyRest's), every hot segment that reaches into it. */
  function strokeHot(a: Context2d, c: DisplayComb, n: number, v: View, w: number, h: number, reach: number, H: number) {
    if ((box[2] ?? 0) <= 0 || (box[3] ?? 0) <= 0) return;
    hitRect[0] = box[0] ?? 0;
    hitRect[1] = box[1] ?? 0;
    hitRect[2] = (box[0] ?? 0) + (box[2] ?? 0);
    hitRect[3] = (box[1] ?? 0) + (box[3] ?? 0);
    style(a, c);
    a.save();
    a.beginPath();
    a.rect(box[0] ?? 0, top(H), box[2] ?? 0, box[3] ?? 0);
    a.clip();
    const hot = hotSet.hot;
    for (let i = 0; i < n; i++) {
      if (hot[i] !== 1 || !boxes.hits(i, hitRect, m, w, h, reach)) continue;
      strokeSegment(a, c, i, v.dpr);
      hotStroked++;
    }
    a.restore();
  }

  /** Clear the layer round `region` and stroke again there every segment outside the hot set that reaches in. */
  function redrawRegion(
    g: Context2d,
    c: DisplayComb,
    v: View,
    n: number,
    w: number,
    h: number,
    reach: number,
    W: number,
    H: number,
  ): void {
    if (scissorBox(region, PAD_PX, W, H, box) <= 0) return;
    addBox(extent, region[0] ?? 0, region[1] ?? 0, region[2] ?? 0, region[3] ?? 0);
    // Segments are tested against the whole pixels the clip lets through.
    hitRect[0] = box[0] ?? 0;
    hitRect[1] = box[1] ?? 0;
    hitRect[2] = (box[0] ?? 0) + (box[2] ?? 0);
    hitRect[3] = (box[1] ?? 0) + (box[3] ?? 0);
    style(g, c);
    g.save();
    g.beginPath();
    g.rect(box[0] ?? 0, top(H), box[2] ?? 0, box[3] ?? 0);
    g.clip();
    g.clearRect(box[0] ?? 0, top(H), box[2] ?? 0, box[3] ?? 0);
    const hot = hotSet.hot;
    for (let i = 0; i < n; i++) {
      if (hot[i] === 1 || !boxes.hits(i, hitRect, m, w, h, reach)) continue;
      strokeSegment(g, c, i, v.dpr);
    }
    g.restore();
  }
}

/** A transparent layer canvas, sized on demand. */
function createLayer() {
  let canvas: HTMLCanvasElement | null = null;
  let ctx: CanvasRenderingContext2D | null = null;
  return {
    get canvas() {
      return canvas;
    },
    get ctx() {
      return ctx;
    },
    /** At `w` × `h` device px; false when it was (re)made, its pixels then cleared. */
    size(w: number, h: number): boolean {
      if (canvas && canvas.width === w && canvas.height === h) return true;
      // A canvas as the frame's own (not an OffscreenCanvas): drawn onto it texel for texel.
      canvas ??= document.createElement('canvas');
      ctx ??= canvas.getContext('2d');
      canvas.width = w;
      canvas.height = h;
      return false;
    },
  };
}
