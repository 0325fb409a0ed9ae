/**
 * The names of de Casteljau's construction on the canvas: Q0 … Q2 (level 1) and R0, R1 (level 2)
 * in their level's colour; p(t) and the handles (P0 … P3 in the Bézier basis) keep their own
 * labels. canvasLabels.ts places them with the other labels (labelPlacement.ts), so they overlap
 * none of them; this module owns their elements, sizes and anchors.
 *
 * Allocation convention: the anchors are records made once and refilled; no allocation per frame.
 */
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../math/casteljau';
import { type View, worldToCssInto } from '../../math/space';
import { CASTELJAU_NAMES } from '../../model/bases/casteljauText';
import type { Box, LabelAnchor } from '../../model/canvas/labelPlacement';
import { CASTELJAU_COLOR, casteljauCollapsed, casteljauShown } from '../../model/display/casteljauMarks';
import type { AppState } from '../../model/state/intents';
import { drawMatrix, sceneRowsGeometry, sceneT } from '../../model/state/scene';
import { h, setHidden, translateTo } from '../kit/dom';

/** Labelled points: float index in a construction, name, colour, disc radius (CSS px at scale 1). */
const LABELLED: readonly { readonly at: number; readonly name: string; readonly color: string }[] = [
  ...[0, 1, 2].map((i) => ({ at: 8 + 2 * i, name: CASTELJAU_NAMES[1]?.[i] ?? '', color: CASTELJAU_COLOR.level1 })),
  ...[0, 1].map((i) => ({ at: 14 + 2 * i, name: CASTELJAU_NAMES[2]?.[i] ?? '', color: CASTELJAU_COLOR.level2 })),
];
/** The construction's level discs' radius, CSS px at scale 1 (casteljauMarks.ts). */
const DISC_RADIUS = 5;

/** The construction's labels. */
export interface CasteljauLabels {
  /** How many labels there can be (boxes the placer needs). */
  readonly count: number;
  /** Measure the labels' sizes (after a font change). */
  measure(): void;
  /** Append the shown labels' anchors for `state` in `view`; returns how many (0 when the construction is off). */
  anchors(state: AppState, view: View, scale: number, into: LabelAnchor[]): number;
  /** Move the labels to `out[from …]`, as placed (the `count` returned by `anchors`). */
  place(out: readonly Box[], from: number, count: number): void;
}

/** Make the labels' elements in `layer` (the canvas label layer). */
export function createCasteljauLabels(layer: HTMLElement): CasteljauLabels {
  const els = LABELLED.map(({ name, color }) => {
    const m = /^(.*?)(\d+)$/.exec(name);
    const el = h('span', { class: 'canvas-label canvas-label--casteljau', 'data-label': `casteljau-${name}` });
    el.append(m?.[1] ?? name, h('sub', {}, m?.[2] ?? ''));
    el.style.color = color;
    el.hidden = true;
    layer.append(el);
    return el;
  });
  const sizes = LABELLED.map(() => ({ w: 24, h: 18 }));
  const records = LABELLED.map(() => ({ x: 0, y: 0, r: 0, w: 0, h: 0 }));
  const k = new Float64Array(CASTELJAU_FLOATS);
  const css: [number, number] = [0, 0];
  return {
    count: LABELLED.length,
    measure() {
      els.forEach((el, i) => {
        const hidden = el.hidden;
        el.hidden = false;
        const s = sizes[i];
        if (s) {
          s.w = el.offsetWidth + 2;
          s.h = el.offsetHeight;
        }
        el.hidden = hidden;
      });
    },
    anchors(state, view, scale, into) {
      // Collapsed on an end point (t = 0 or 1), the levels are one point: no names to pile up there.
      const on = casteljauShown(state) && !casteljauCollapsed(state.scene);
      for (const el of els) setHidden(el, !on);
      if (!on) return 0;
      const s = state.scene;
      casteljauOfBasis(sceneRowsGeometry(s), drawMatrix(s), sceneT(s), k);
      LABELLED.forEach(({ at }, i) => {
        const a = records[i];
        const size = sizes[i];
        if (!a || !size) return;
        worldToCssInto(view, k[at] ?? 0, k[at + 1] ?? 0, css);
        a.x = css[0];
        a.y = css[1];
        a.r = DISC_RADIUS * scale;
        a.w = size.w;
        a.h = size.h;
        into.push(a);
      });
      return LABELLED.length;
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
