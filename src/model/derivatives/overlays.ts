/**
 * The Derivatives workspace's canvas overlays as state (docs/derivatives.md, "Overlays"): the
 * curvature comb and its scale, the osculating circle at t (u on a spline), the tight bounding
 * box. Views of the curve, not the scene: they travel in links and the autosave (`comb=1`,
 * `combScale=…`, `osc=1`, `bbox=1`; docs/links.md) and never in scene files. Pure.
 */

/** Which overlays are on, and the comb's scale. */
export interface DerivOverlays {
  /** The curvature comb. */
  readonly comb: boolean;
  /** A tooth is κ · combScale world units long (world units²), before the clamp. */
  readonly combScale: number;
  /** The osculating circle at the current t (u on a spline). */
  readonly osc: boolean;
  /** The curve's tight bounding box (from its extrema). */
  readonly bbox: boolean;
}

/** The comb scale's range and step (world units²), as the slider and the link read it. */
export const COMB_SCALE = Object.freeze({ min: 0.05, max: 4, step: 0.05, initial: 0.5 });

/** Everything off, the comb scale at its default. */
export const NO_OVERLAYS: DerivOverlays = Object.freeze({
  comb: false,
  combScale: COMB_SCALE.initial,
  osc: false,
  bbox: false,
});

/** Is `scale` a comb scale the app accepts (finite, within COMB_SCALE)? */
export const validCombScale = (scale: number): boolean =>
  Number.isFinite(scale) && scale >= COMB_SCALE.min && scale <= COMB_SCALE.max;

/** Is any overlay drawn? */
export const anyOverlay = (o: DerivOverlays): boolean => o.comb || o.osc || o.bbox;

/**
 * `o` with `change` applied: the same object when nothing changes, and an out-of-range or
 * non-finite comb scale clamped into COMB_SCALE (NaN keeps the old scale).
 */
export function withOverlays(o: DerivOverlays, change: Partial<DerivOverlays>): DerivOverlays {
  const raw = change.combScale ?? o.combScale;
  const combScale = Number.isNaN(raw) ? o.combScale : Math.min(COMB_SCALE.max, Math.max(COMB_SCALE.min, raw));
  const next = {
    comb: change.comb ?? o.comb,
    combScale,
    osc: change.osc ?? o.osc,
    bbox: change.bbox ?? o.bbox,
  };
  const same = next.comb === o.comb && next.combScale === o.combScale && next.osc === o.osc && next.bbox === o.bbox;
  return same ? o : Object.freeze(next);
}
