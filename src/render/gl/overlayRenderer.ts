/**
 * The curvature overlays of a display list on the GPU (docs/derivatives.md, "Overlays"): the comb
 * (combRenderer.ts), the osculating circle with its centre and the bounding box
 * (shapeRenderer.ts), drawn over the curves and under the marks. `damage` tells the GL renderer
 * where the overlays changed, so that a partial redraw (damage.ts) is taken when it can: the
 * comb's segments that changed (a knot drag) damage their old and new places, and the comb is
 * drawn only where the frame redraws; any other change (a toggle, the comb's scale, the circle
 * at a new t, the box) makes the frame draw whole.
 *
 * Allocation convention: everything is made once; `damage` and `draw` allocate nothing.
 */
import type { DisplayOverlays } from '../../model/display/overlays';
import { createCombRenderer } from './combRenderer';
import type { DeferredPaint } from './coverageMask';
import type { DamageRect } from './damage';
import { createShapeRenderer } from './shapeRenderer';

/** The overlays renderer. */
export interface OverlayRenderer {
  /**
   * Grow `damage` by where `o` (in the view `worldToClip`, at `dpr`) differs from the overlays
   * drawn last time; false when the frame must be drawn whole. Remembers them for the next call.
   */
  damage(o: DisplayOverlays, worldToClip: Float32Array, dpr: number, damage: DamageRect): boolean;
  /**
   * Draw the overlays that are on (the comb only where it reaches into `clip`, device px; null:
   * everywhere); returns the comb's segment bytes uploaded. `under`: a curve's paint deferred to
   * the comb's (only while the comb is on), painted with it (combLayers.ts).
   */
  draw(
    o: DisplayOverlays,
    worldToClip: Float32Array,
    dpr: number,
    clip: DamageRect | null,
    under?: DeferredPaint | null,
  ): number;
  /**
   * Draw each overlay's pipelines transparent onto `target` (a 1 px framebuffer of the canvas's
   * kind): the shapes now, the comb in a piece of its own (`comb` true) — renderer.ts `warm`.
   */
  warm(target: WebGLFramebuffer, comb: boolean): void;
  /** Vertices the comb's last draw ran. */
  readonly combVertices: number;
  dispose(): void;
}

const TRANSPARENT = Object.freeze([0, 0, 0, 0] as const);

/** Numbers compared frame to frame (flags, the comb's scalars, the circle, the box, the view). */
const SEEN = 24;

/** Create the overlays renderer. */
export function createOverlayRenderer(gl: WebGL2RenderingContext): OverlayRenderer {
  const comb = createCombRenderer(gl);
  const shapes = createShapeRenderer(gl);
  const seen = new Float64Array(SEEN).fill(Number.NaN);

  // World → device px, bottom-up, from the clip map: ((world · s + o) · ½ + ½) · size.
  const pxX = (wx: number, m: Float32Array) => ((wx * (m[0] ?? 0) + (m[2] ?? 0)) * 0.5 + 0.5) * gl.drawingBufferWidth;
  const pxY = (wy: number, m: Float32Array) => ((wy * (m[1] ?? 0) + (m[3] ?? 0)) * 0.5 + 0.5) * gl.drawingBufferHeight;

  return {
    get combVertices() {
      return comb.drawnVertices;
    },
    damage(o, m, dpr, rect) {
      const c = o.comb;
      let same = true;
      let k = 0;
      const put = (v: number) => {
        if (seen[k] !== v) same = false;
        seen[k++] = v;
      };
      put(c.on ? 1 : 0);
      put(o.osc.on ? 1 : 0);
      put(o.bbox.on ? 1 : 0);
      if (c.on) {
        if (!comb.damage(c, m, dpr, rect)) same = false;
        put(c.samples);
        put(c.scale);
        put(c.maxTooth);
        put(c.toothWidthCss);
        put(c.outlineWidthCss);
      }
      if (o.osc.on) {
        put(o.osc.cx);
        put(o.osc.cy);
        put(o.osc.r);
        put(o.osc.widthCss);
      }
      if (o.bbox.on) {
        put(o.bbox.x0);
        put(o.bbox.y0);
        put(o.bbox.x1);
        put(o.bbox.y1);
        put(o.bbox.widthCss);
      }
      if (c.on || o.osc.on || o.bbox.on) {
        put(dpr);
        for (let i = 0; i < 4; i++) put(m[i] ?? 0);
      }
      return same;
    },
    draw(o, m, dpr, clip, under = null) {
      let uploaded = 0;
      if (o.comb.on) uploaded = comb.draw(o.comb, m, dpr, clip, under);
      const b = o.bbox;
      if (b.on) shapes.rect(pxX(b.x0, m), pxY(b.y0, m), pxX(b.x1, m), pxY(b.y1, m), (b.widthCss * dpr) / 2, b.color);
      const c = o.osc;
      if (c.on) {
        const cx = pxX(c.cx, m);
        const cy = pxY(c.cy, m);
        // The view is isotropic: one world unit is the same number of px on both axes.
        const r = c.r * Math.abs((m[0] ?? 0) * 0.5 * gl.drawingBufferWidth);
        shapes.ring(cx, cy, r, (c.widthCss * dpr) / 2, c.color);
        shapes.disc(cx, cy, c.dotCss * dpr, c.color);
      }
      return uploaded;
    },
    warm(target, combPiece) {
      if (combPiece) {
        comb.warm(target);
        return;
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, target);
      shapes.ring(0, 0, 1, 0.5, TRANSPARENT);
      shapes.disc(0, 0, 1, TRANSPARENT);
      shapes.rect(0, 0, 1, 1, 0.5, TRANSPARENT);
    },
    dispose() {
      comb.dispose();
      shapes.dispose();
    },
  };
}
