/**
 * The moving marks' layer over the WebGL canvas (docs/performance.md, "Where a t-scrub update
 * goes"): a small Canvas 2D canvas, moved with a CSS transform over the box of the marks that
 * move on their own (render/markSplit.ts decides which, and when), drawn by the Canvas 2D mark
 * painter. While it shows, the WebGL canvas holds the rest of the picture and is not drawn into,
 * so software compositing does not read the whole canvas back each frame.
 *
 * The osculating circle, when it moves with t (markSplit's `circle`), is an SVG ring between the
 * WebGL canvas and the layer, not pixels of the layer: a ring of radius 1/|κ| spans most of the
 * canvas near an inflection, and a layer canvas that large is cleared, redrawn and copied for the
 * compositor whole every frame (~1.3 ms of the main thread at 1920×1080). An SVG circle is three
 * numbers; the browser rasterises it off the main thread. The marks its ring reaches are in the
 * layer (markSplit), so they are painted over it, as in the list's paint order.
 *
 * Once the marks stop moving for SETTLE_MS the next frame draws the list whole into the WebGL
 * canvas again and the layer and the ring go, so the canvas on its own is the whole picture (Save
 * PNG reads it; `whole` in stage.ts does the same at once). One timer per pause, not one per frame.
 *
 * Allocation convention: the layer canvas grows to the largest box seen (in 64 px steps), then
 * is reused; a frame allocates only the transform's text when the box moved (the ring's numbers
 * are set through the SVG DOM's lengths, no text).
 */
import { type View, worldToCssInto } from '../../math/space';
import type { DisplayList } from '../../model/display/display';
import type { DisplayCircle } from '../../model/display/overlays';
import { cssColor } from '../../render/canvas2d/marks';
import { createMovingMarksPainter } from '../../render/canvas2d/movingMarks';
import { createMarkSplit } from '../../render/markSplit';
import { setHidden } from '../kit/dom';

/** Milliseconds without moving marks after which the WebGL canvas is drawn whole again. */
export const SETTLE_MS = 300;
/** The layer canvas grows in steps of this many device px (fewer reallocations). */
const GROW_PX = 64;

/** The layer of one WebGL canvas. */
export interface MarkLayer {
  /** The list the WebGL renderer draws this frame: `list` itself, or the base while the layer shows the moving marks. */
  split(list: DisplayList, view: View): DisplayList;
  /** After the WebGL renderer drew what `split` returned: show this frame's moving marks, or hide the layer. */
  show(list: DisplayList, view: View): void;
  /** Is the layer showing marks the WebGL canvas does not hold? */
  readonly on: boolean;
  /** The next split draws whole (the layer hides at the next `show`). */
  reset(): void;
  /** Reset and hide the layer now (nothing draws the canvas: the context is lost). */
  hide(): void;
  /** The layer canvas (null until first used); tests read its pixels. */
  readonly element: HTMLCanvasElement | null;
  /** The osculating circle's ring under it (null until first used); tests draw it. */
  readonly ring: SVGSVGElement | null;
  dispose(): void;
}

/**
 * Inline, so the layer and the ring need no stylesheet: over the WebGL canvas's top left corner,
 * never taking a pointer event. Returns `s`.
 */
function overCanvas(s: CSSStyleDeclaration): CSSStyleDeclaration {
  s.position = 'absolute';
  s.left = '0';
  s.top = '0';
  s.pointerEvents = 'none';
  return s;
}

/** Create the layer for `canvas` (the WebGL one); `invalidate` asks for a frame. */
export function createMarkLayer(canvas: HTMLCanvasElement, invalidate: () => void): MarkLayer {
  const split = createMarkSplit();
  let layer: HTMLCanvasElement | null = null;
  let paint: ReturnType<typeof createMovingMarksPainter> | null = null;
  let left = Number.NaN;
  let top = Number.NaN;
  let cssDpr = Number.NaN;
  let lastOnAt = 0;
  let timer = 0;

  const settle = () => {
    timer = 0;
    const rest = SETTLE_MS - (performance.now() - lastOnAt);
    if (rest > 1) {
      timer = window.setTimeout(settle, rest);
      return;
    }
    split.reset();
    invalidate();
  };

  const create = (): HTMLCanvasElement | null => {
    const el = canvas.ownerDocument.createElement('canvas');
    const ctx = el.getContext('2d');
    if (!ctx) return null;
    el.setAttribute('aria-hidden', 'true');
    el.className = 'stage__marks';
    // moved by its transform only (no layout)
    overCanvas(el.style).transformOrigin = '0 0';
    el.width = 0;
    el.height = 0;
    (ring?.svg ?? canvas).after(el); // over the ring, if it came first
    paint = createMovingMarksPainter(ctx);
    return el;
  };

  // The ring: an SVG over the WebGL canvas's CSS box, under the layer (see the top).
  const SVG_NS = 'http://www.w3.org/2000/svg';
  let ring: { svg: SVGSVGElement; line: SVGCircleElement; dot: SVGCircleElement } | null = null;
  let ringColor = '';
  let ringW = Number.NaN;
  let ringH = Number.NaN;
  let ringWidth = Number.NaN; // the ring's stroke, CSS px, as last written (no text per frame)
  const at: [number, number] = [0, 0];
  const createRing = () => {
    const doc = canvas.ownerDocument;
    const svg = doc.createElementNS(SVG_NS, 'svg');
    svg.setAttribute('aria-hidden', 'true');
    svg.setAttribute('class', 'stage__ring');
    overCanvas(svg.style).overflow = 'hidden';
    const line = doc.createElementNS(SVG_NS, 'circle');
    line.setAttribute('fill', 'none');
    const dot = doc.createElementNS(SVG_NS, 'circle');
    dot.setAttribute('stroke', 'none');
    svg.append(line, dot);
    canvas.after(svg);
    return { svg, line, dot };
  };
  /** Show `o` (the list's circle, on) as the ring, in `view`'s CSS px. */
  const showRing = (o: DisplayCircle, view: View) => {
    ring ??= createRing();
    const { svg, line, dot } = ring;
    // (as attributes: the outer svg's lengths start as percentages, which `value` would keep)
    if (ringW !== view.cssWidth || ringH !== view.cssHeight) {
      ringW = view.cssWidth;
      ringH = view.cssHeight;
      svg.setAttribute('width', String(ringW));
      svg.setAttribute('height', String(ringH));
    }
    const color = cssColor(o.color[0], o.color[1], o.color[2], o.color[3]);
    if (color !== ringColor) {
      ringColor = color;
      line.setAttribute('stroke', color);
      dot.setAttribute('fill', color);
    }
    worldToCssInto(view, o.cx, o.cy, at);
    const set = (c: SVGCircleElement, r: number) => {
      if (c.cx.baseVal.value !== at[0]) c.cx.baseVal.value = at[0];
      if (c.cy.baseVal.value !== at[1]) c.cy.baseVal.value = at[1];
      if (c.r.baseVal.value !== r) c.r.baseVal.value = r;
    };
    set(line, o.r * view.cssPerUnit);
    set(dot, o.dotCss);
    if (ringWidth !== o.widthCss) {
      ringWidth = o.widthCss;
      line.style.strokeWidth = `${ringWidth}px`;
    }
    setHiddenSvg(svg, false);
  };
  // (no stylesheet needed, as for the layer: an SVG element has no `hidden` property)
  const setHiddenSvg = (svg: SVGSVGElement, hidden: boolean) => {
    const display = hidden ? 'none' : '';
    if (svg.style.display !== display) svg.style.display = display;
  };
  const hideRing = () => {
    if (ring) setHiddenSvg(ring.svg, true);
  };

  const hide = () => {
    if (layer) setHidden(layer, true);
    hideRing();
  };

  return {
    split(list, view) {
      return split.split(list, view);
    },
    show(list, view) {
      if (!split.on) {
        hide();
        return;
      }
      lastOnAt = performance.now();
      if (!timer) timer = window.setTimeout(settle, SETTLE_MS);
      const dpr = view.dpr;
      const b = split.box;
      const x0 = Math.max(0, Math.floor((b[0] ?? 0) * dpr));
      const y0 = Math.max(0, Math.floor((b[1] ?? 0) * dpr));
      const x1 = Math.min(canvas.width, Math.ceil((b[2] ?? 0) * dpr));
      const y1 = Math.min(canvas.height, Math.ceil((b[3] ?? 0) * dpr));
      if (!layer) layer = create();
      if (!layer || !paint) {
        split.reset(); // no 2D context: draw whole from the next frame
        invalidate();
        return;
      }
      // (the layer keeps the circle while it is hidden near an inflection, κ ≈ 0: no ring then)
      if (split.circle && list.overlays.osc.on) showRing(list.overlays.osc, view);
      else hideRing();
      if (x1 <= x0 || y1 <= y0) {
        setHidden(layer, true); // every moving mark is off the canvas
        return;
      }
      const w = x1 - x0;
      const h = y1 - y0;
      if (layer.width < w || layer.height < h || cssDpr !== dpr) {
        // One device px of the layer on one of the canvas's: its CSS size is its size / dpr.
        if (layer.width < w) layer.width = Math.ceil(w / GROW_PX) * GROW_PX;
        if (layer.height < h) layer.height = Math.ceil(h / GROW_PX) * GROW_PX;
        layer.style.width = `${layer.width / dpr}px`;
        layer.style.height = `${layer.height / dpr}px`;
        cssDpr = dpr;
      }
      if (x0 !== left || y0 !== top) {
        left = x0;
        top = y0;
        layer.style.transform = `translate(${x0 / dpr}px, ${y0 / dpr}px)`;
      }
      paint(list, split.moving, split.count, view, x0, y0);
      setHidden(layer, false);
    },
    get on() {
      return split.on;
    },
    reset() {
      split.reset();
    },
    hide() {
      split.reset();
      hide();
    },
    get element() {
      return layer;
    },
    get ring() {
      return ring?.svg ?? null;
    },
    dispose() {
      clearTimeout(timer);
      timer = 0;
      layer?.remove();
      layer = null;
      ring?.svg.remove();
      ring = null;
      paint = null;
    },
  };
}
