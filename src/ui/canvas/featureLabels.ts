/**
 * The names of the curve's features on the canvas ("cusp", "inflection", "loop", "x extremum"),
 * beside their marks, in the curve's colour (model/derivatives/featureLabels.ts says which and
 * where). canvasLabels.ts places them with the other labels (labelPlacement.ts), so they overlap
 * none of them; this module owns their elements, sizes and anchors. aria-hidden like the layer:
 * the Derivatives workspace's features list is what a screen reader reads.
 *
 * Allocation convention: FEATURE_LABELS elements and anchor records made once and refilled; a
 * label's text is patched only when it changes; no allocation per frame.
 */
import type { FeatureKind } from '../../math/features';
import { type View, worldToCssInto } from '../../math/space';
import type { Box, LabelAnchor } from '../../model/canvas/labelPlacement';
import { FEATURE_LABELS, FEATURE_RADIUS, FEATURE_WORD, featurePoints } from '../../model/derivatives/featureLabels';
import { CANVAS_COLOR } from '../../model/display/palette';
import type { AppState } from '../../model/state/intents';
import { h, patchText, setHidden, translateTo } from '../kit/dom';

/** The features' labels. */
export interface FeatureLabels {
  /** How many labels there can be (boxes the placer needs). */
  readonly count: number;
  /** Measure each kind's name (after a font change). */
  measure(): void;
  /** Append the shown labels' anchors for `state` in `view`; returns how many. */
  anchors(state: AppState, view: View, scale: number, into: LabelAnchor[]): number;
  /** Move the labels to `out[from …]`, as placed (the `count` returned by `anchors`). */
  place(out: readonly Box[], from: number, count: number): void;
}

const KINDS = Object.keys(FEATURE_WORD) as FeatureKind[];

/** Make the labels' elements in `layer` (the canvas label layer). */
export function createFeatureLabels(layer: HTMLElement): FeatureLabels {
  const els = Array.from({ length: FEATURE_LABELS }, (_, i) => {
    const el = h('span', { class: 'canvas-label canvas-label--feature', 'data-label': `feature-${i}` });
    el.style.color = CANVAS_COLOR.curve;
    el.hidden = true;
    layer.append(el);
    return el;
  });
  const sizes = new Map<FeatureKind, { w: number; h: number }>(KINDS.map((k) => [k, { w: 60, h: 18 }]));
  const records = els.map(() => ({ x: 0, y: 0, r: 0, w: 0, h: 0 }));
  const css: [number, number] = [0, 0];
  let shown = 0;
  return {
    count: FEATURE_LABELS,
    measure() {
      const probe = els[0];
      if (!probe) return;
      const hidden = probe.hidden;
      const text = probe.textContent;
      probe.hidden = false;
      for (const k of KINDS) {
        probe.textContent = FEATURE_WORD[k];
        sizes.set(k, { w: probe.offsetWidth + 2, h: probe.offsetHeight });
      }
      probe.textContent = text;
      probe.hidden = hidden;
    },
    anchors(state, view, scale, into) {
      const points = featurePoints(state);
      for (let i = points.length; i < shown; i++) {
        const el = els[i];
        if (el) setHidden(el, true);
      }
      shown = points.length;
      for (let i = 0; i < points.length; i++) {
        const f = points[i];
        const a = records[i];
        const el = els[i];
        if (!f || !a || !el) continue;
        patchText(el, f.text);
        setHidden(el, false);
        const size = sizes.get(f.kind) ?? { w: 60, h: 18 };
        worldToCssInto(view, f.x, f.y, css);
        a.x = css[0];
        a.y = css[1];
        a.r = FEATURE_RADIUS * scale;
        a.w = size.w;
        a.h = size.h;
        into.push(a);
      }
      return points.length;
    },
    place(out, from, count) {
      for (let i = 0; i < count; i++) {
        const b = out[from + i];
        const el = els[i];
        if (b && el) translateTo(el, b.x, b.y);
      }
    },
  };
}
