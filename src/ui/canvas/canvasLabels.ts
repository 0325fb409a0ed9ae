/**
 * The canvas names things: p0, p1, p′0, p′1 beside their handles (in their colours), p(t) at the
 * moving point, and the grid's whole-unit numbers along the bottom and left edges. A DOM layer
 * over the canvas (so it works for any renderer and scales with CSS); aria-hidden, because the
 * handles carry the accessible names. A handle outside the view is labelled at the edge with an
 * arrow pointing to it. Positions come from labelPlacement (pure); sizes are measured once per
 * font change, never per frame.
 */
import { GEOMETRY_KEYS } from '../../math/hermite';
import { type View, visibleWorld, worldToCss, worldToCssInto } from '../../math/space';
import { vec2 } from '../../math/vec';
import { gridStep } from '../../model/canvas/camera';
import { knotLabel, type LabelId, labelAnchor, labelShown } from '../../model/canvas/labelAnchors';
import { type Box, type LabelAnchor, placeLabels, type Stroke } from '../../model/canvas/labelPlacement';
import { formatNumber } from '../../model/core/format';
import { featuresShown } from '../../model/derivatives/featureLabels';
import { casteljauShown } from '../../model/display/casteljauMarks';
import { type DisplayList, styleFor } from '../../model/display/display';
import { createMark, markAt, segmentRgb } from '../../model/display/displayMarks';
import { CANVAS_COLOR, ENTRY_COLOR } from '../../model/display/palette';
import type { AppState } from '../../model/state/intents';
import { otherBasis, sceneSegmentCount } from '../../model/state/scene';
import { entryLabelNodes, h, patchText, setHidden, translateTo } from '../kit/dom';
import { createMemo } from '../kit/memo';
import { createCasteljauLabels } from './casteljauLabels';
import { createFeatureLabels } from './featureLabels';

/** The one record the stroke pass decodes marks into (no allocation per mark or frame). */
const mark = createMark();
/** The label layer. */
export interface CanvasLabels {
  /** Lay the labels out for `state` in `view`; `list` is the frame's display list (its arrows are kept clear of). */
  update(state: AppState, view: View, list: DisplayList): void;
}

/** Handle disc radii in CSS px at scale 1 (as the marks shader draws them; see sceneMarks). */
/** Axis numbers: at most this many per axis (more would crowd a small canvas). */
const MAX_TICKS = 24;
/** How near (CSS px) to a label's anchor an arrow must come to be kept clear of the label. */
const NEAR_PX = 240;

/**
 * Build the layer inside `layer` (an element stacked over the canvas); `invalidate` asks for a
 * frame (the view bar or the note changed size: the axis numbers make way in the next one).
 */
export function createCanvasLabels(
  layer: HTMLElement,
  note: HTMLElement,
  viewbar: HTMLElement,
  invalidate: () => void = () => {},
): CanvasLabels {
  const ids: readonly LabelId[] = [...GEOMETRY_KEYS, 'pt'];
  const els = new Map<LabelId, { el: HTMLElement; arrow: HTMLElement }>();
  // p(t) on one segment, p(u) on a spline: the toolbar's readouts' name for the same point
  const ptText = document.createTextNode('p(t)');
  for (const id of ids) {
    const el = h('span', { class: 'canvas-label', 'data-label': id });
    if (id === 'pt') el.append(ptText);
    else el.append(...entryLabelNodes(id));
    const arrow = h('span', { class: 'canvas-label__arrow' });
    el.append(arrow);
    el.style.color = id === 'pt' ? CANVAS_COLOR.pointText : ENTRY_COLOR[id];
    layer.append(el);
    els.set(id, { el, arrow });
  }
  // The selected knot's name ("k3") when it is outside the segment under u (see knotLabel).
  const knotEl = h('span', { class: 'canvas-label', 'data-label': 'knot' });
  const knotText = document.createTextNode('');
  const knotArrow = h('span', { class: 'canvas-label__arrow' });
  knotEl.append(knotText, knotArrow);
  knotEl.style.color = CANVAS_COLOR.knot;
  knotEl.hidden = true;
  layer.append(knotEl);
  // de Casteljau's construction's names, placed with the others (casteljauLabels.ts)
  const casteljau = createCasteljauLabels(layer);
  // the curve's features' names while the Derivatives workspace shows (featureLabels.ts)
  const features = createFeatureLabels(layer);
  const xTicks: HTMLElement[] = [];
  const yTicks: HTMLElement[] = [];
  const tick = (pool: HTMLElement[], i: number): HTMLElement => {
    let el = pool[i];
    if (!el) {
      el = h('span', { class: 'axis-label' });
      layer.append(el);
      pool[i] = el;
    }
    return el;
  };
  const measure = document.createElement('canvas').getContext('2d');

  // Sizes, measured when the font changes (projector mode, resize); reused boxes otherwise.
  let fontKey = '';
  const size = new Map<LabelId, { w: number; h: number }>();
  let tickH = 14;
  let tickFont = '';
  const anchors: LabelAnchor[] = [];
  const out: Box[] = [...ids, 'knot', ...Array.from({ length: casteljau.count + features.count }, () => '')].map(
    () => ({
      x: 0,
      y: 0,
      w: 0,
      h: 0,
    }),
  );
  const obstacles: Box[] = [];
  const fixed: Box[] = []; // the axis numbers, the note, the view bar: laid out per view, not per frame
  const _pt = vec2();
  // The arrows the canvas draws (the display list's marks, which the renderers draw), as strokes
  // labels avoid: one stroke pool, reused every frame.
  const strokes: { x0: number; y0: number; x1: number; y1: number; w: number }[] = [];
  const drawn: Stroke[] = [];
  const ca: [number, number] = [0, 0];
  const cb: [number, number] = [0, 0];
  const coloured = createMemo<[ReturnType<typeof segmentRgb>]>();
  // A t-scrub moves only p(t)'s label: the others' transforms are not written again (translateTo).
  const place = (el: HTMLElement, b: Box) => translateTo(el, b.x, b.y);
  // What the labels were placed for, and what their fixed layout (axis numbers, note, view bar) was.
  // (the last: which of de Casteljau's construction (1) and the features (2) are shown)
  const placed = createMemo<[AppState['scene'], View, number, boolean, number, number]>();
  const laidOut = createMemo<[View, number, boolean, AppState['scene']['mode'], AppState['scene']['basis']]>();

  // The view bar's and the note's boxes (offset px in the stage), read when one of them or the
  // layer changes size: in a ResizeObserver's callback layout is clean, while read in the frame
  // (after the panels' writes, a step change's) each read was a forced layout of the page.
  let barBox: Box | null = null;
  let noteRead: Box | null = null;
  let boxesRead = false;
  const readBoxes = () => {
    barBox = viewbar.offsetParent
      ? { x: viewbar.offsetLeft, y: viewbar.offsetTop, w: viewbar.offsetWidth, h: viewbar.offsetHeight }
      : null;
    noteRead =
      !note.hidden && note.offsetParent !== null
        ? { x: note.offsetLeft, y: note.offsetTop, w: note.offsetWidth, h: note.offsetHeight }
        : null;
    boxesRead = true;
  };
  const boxes = new ResizeObserver(() => {
    const before = `${JSON.stringify(barBox)}|${JSON.stringify(noteRead)}`;
    readBoxes();
    if (`${JSON.stringify(barBox)}|${JSON.stringify(noteRead)}` === before) return;
    laidOut.forget();
    placed.forget();
    invalidate();
  });
  for (const el of [layer, note, viewbar]) boxes.observe(el);

  // The handles' names: the lecture's p0, p1, p′0, p′1, or the active basis's rows (P0 … P3, A … D).
  let namedFor = 'hermite';
  const rename = (scene: AppState['scene']) => {
    const other = otherBasis(scene);
    const key = other ? `${scene.basis.id}:${scene.basis.rows.join(',')}` : 'hermite';
    if (key === namedFor) return;
    namedFor = key;
    GEOMETRY_KEYS.forEach((id, row) => {
      const e = els.get(id);
      if (!e) return;
      const name = scene.basis.rows[row] ?? id;
      const m = /^(.*?)(\d+)$/.exec(name);
      const nodes = !other
        ? entryLabelNodes(id)
        : m
          ? [document.createTextNode(m[1] ?? ''), h('sub', {}, m[2] ?? '')]
          : [document.createTextNode(name)];
      e.el.replaceChildren(...nodes, e.arrow);
    });
    fontKey = ''; // the new names have new sizes
  };

  const remeasure = (state: AppState, view: View) => {
    rename(state.scene);
    const key = `${state.projector}:${view.cssWidth}x${view.cssHeight}`;
    if (key === fontKey) return;
    fontKey = key;
    for (const id of ids) {
      const e = els.get(id);
      if (!e) continue;
      const hidden = e.el.hidden;
      e.el.hidden = false;
      size.set(id, { w: e.el.offsetWidth + 2, h: e.el.offsetHeight });
      e.el.hidden = hidden;
    }
    casteljau.measure();
    features.measure();
    const probe = tick(xTicks, 0);
    const cs = getComputedStyle(probe);
    tickFont = `${cs.fontSize} ${cs.fontFamily}`;
    tickH = Math.ceil(Number.parseFloat(cs.fontSize) * 1.25);
  };

  const textWidth = (s: string) => {
    if (!measure) return s.length * tickH * 0.6;
    measure.font = tickFont;
    return measure.measureText(s).width + 4;
  };

  return {
    update(state, view, list) {
      const extras = (casteljauShown(state) ? 1 : 0) | (featuresShown(state) ? 2 : 0);
      if (!placed.changed(state.scene, view, state.step, state.projector, state.selectedKnot, extras)) return;
      const sameFrame = !laidOut.changed(view, state.step, state.projector, state.scene.mode, state.scene.basis);
      const W = view.cssWidth;
      const H = view.cssHeight;
      // A drag changes only the scene: the axis numbers, the note and the view bar stay where they
      // are, so they are laid out (and the layout read) only when the view, step, mode or projector
      // changes — never per drag frame.
      if (!sameFrame) layoutFixed(state, view);
      const ptName = sceneSegmentCount(state.scene) > 1 ? 'p(u)' : 'p(t)';
      if (ptText.data !== ptName) ptText.data = ptName;
      // The labels take the segment's entry colours (knot colours in a spline, as the panels do).
      const rgbs = segmentRgb(state.scene);
      if (coloured.changed(rgbs)) {
        for (const key of GEOMETRY_KEYS) {
          const e = els.get(key);
          const c = rgbs[key];
          if (e)
            e.el.style.color = `rgb(${Math.round(c[0] * 255)}, ${Math.round(c[1] * 255)}, ${Math.round(c[2] * 255)})`;
        }
      }
      obstacles.length = 0;
      for (const o of fixed) obstacles.push(o);
      placeMovable(state, view, W, H, list);
    },
  };

  function layoutFixed(state: AppState, view: View): void {
    remeasure(state, view);
    const W = view.cssWidth;
    const H = view.cssHeight;
    const obstacles = fixed;
    obstacles.length = 0;
    {
      // Axis numbers at the major grid lines (every 4th line: 1, 2 or 5 × 10ⁿ), along the bottom
      // and the left edge, clear of the view bar.
      const major = 4 * gridStep(view);
      const digits = Math.max(0, -Math.floor(Math.log10(major) + 1e-9));
      const vis = visibleWorld(view);
      if (!boxesRead) readBoxes(); // the first frame, before any observation
      const bar = barBox;
      if (bar) obstacles.push(bar);
      // the arrows note, when it shows, wraps onto two lines on a narrow canvas (1024 px windows);
      // hidden since its box was read: no box (shown since: its box comes with the next frame)
      const noteBox = note.hidden ? null : noteRead;
      let nx = 0;
      let ny = 0;
      const yColumn = textWidth(formatNumber(-88, digits)) + 4;
      for (let i = Math.ceil(vis.xMin / major); i * major <= vis.xMax && nx < MAX_TICKS; i++) {
        const k = i * major;
        const text = formatNumber(k, digits);
        const w = textWidth(text);
        const x = worldToCss(view, [k, 0])[0] - w / 2;
        if (x < yColumn || x + w > W - 2) continue; // the corner belongs to the y numbers
        const el = tick(xTicks, nx++);
        el.hidden = false;
        patchText(el, text);
        el.style.transform = `translate(${x.toFixed(1)}px, ${(H - tickH - 2).toFixed(1)}px)`;
        obstacles.push({ x, y: H - tickH - 2, w, h: tickH });
      }
      for (let i = Math.ceil(vis.yMin / major); i * major <= vis.yMax && ny < MAX_TICKS; i++) {
        const k = i * major;
        const text = formatNumber(k, digits);
        const y = worldToCss(view, [0, k])[1] - tickH / 2;
        if (y < 2 || y + tickH > H - tickH - 4) continue; // clear of the x numbers' row
        if (bar && y < bar.y + bar.h && y + tickH > bar.y && 4 < bar.x + bar.w) continue;
        if (noteBox && y < noteBox.y + noteBox.h && y + tickH > noteBox.y && 4 < noteBox.x + noteBox.w) continue;
        const el = tick(yTicks, ny++);
        el.hidden = false;
        patchText(el, text);
        el.style.transform = `translate(4px, ${y.toFixed(1)}px)`;
        obstacles.push({ x: 4, y, w: textWidth(text), h: tickH });
      }
      for (let i = nx; i < xTicks.length; i++) (xTicks[i] as HTMLElement).hidden = true;
      for (let i = ny; i < yTicks.length; i++) (yTicks[i] as HTMLElement).hidden = true;
      if (noteBox) obstacles.push(noteBox);
    }
  }

  /**
   * The drawn arrows' shafts in CSS px (a mark whose two ends differ is an arrow; a disc's do
   * not) that come within NEAR_PX of a label's anchor: a label is placed next to its anchor, so
   * a long spline's far arrows never matter (and testing each label against thousands cost ~1 ms
   * a frame at 1 000 knots).
   */
  function arrowStrokes(view: View, near: readonly { x: number; y: number }[], list: DisplayList): readonly Stroke[] {
    const marks = list.marks;
    const n = list.markCount;
    drawn.length = 0;
    let nx0 = Number.POSITIVE_INFINITY;
    let ny0 = Number.POSITIVE_INFINITY;
    let nx1 = Number.NEGATIVE_INFINITY;
    let ny1 = Number.NEGATIVE_INFINITY;
    for (const a of near) {
      nx0 = Math.min(nx0, a.x - NEAR_PX);
      ny0 = Math.min(ny0, a.y - NEAR_PX);
      nx1 = Math.max(nx1, a.x + NEAR_PX);
      ny1 = Math.max(ny1, a.y + NEAR_PX);
    }
    // The same box in world units (y up), so the far marks of a long spline are passed over
    // without converting them to CSS px.
    const wx0 = view.centerX + (nx0 - view.cssWidth / 2) / view.cssPerUnit;
    const wx1 = view.centerX + (nx1 - view.cssWidth / 2) / view.cssPerUnit;
    const wy0 = view.centerY - (ny1 - view.cssHeight / 2) / view.cssPerUnit;
    const wy1 = view.centerY - (ny0 - view.cssHeight / 2) / view.cssPerUnit;
    for (let i = 0; i < n; i++) {
      const { ax, ay, bx, by, radius } = markAt(marks, i, mark);
      if (ax === bx && ay === by) continue;
      if (Math.max(ax, bx) < wx0 || Math.min(ax, bx) > wx1 || Math.max(ay, by) < wy0 || Math.min(ay, by) > wy1)
        continue;
      worldToCssInto(view, ax, ay, ca);
      worldToCssInto(view, bx, by, cb);
      let st = strokes[drawn.length];
      if (!st) {
        st = { x0: 0, y0: 0, x1: 0, y1: 0, w: 0 };
        strokes.push(st);
      }
      st.x0 = ca[0];
      st.y0 = ca[1];
      st.x1 = cb[0];
      st.y1 = cb[1];
      st.w = 2 * radius + 2; // the shaft's width (twice its radius) and a pixel each side
      drawn.push(st);
    }
    return drawn;
  }

  function placeMovable(state: AppState, view: View, W: number, H: number, list: DisplayList): void {
    {
      // Handle and p(t) labels, in order: points, tangents, then p(t).
      const scale = styleFor(state).scale; // the marks' scale (display.ts): labels keep their distance from the discs
      anchors.length = 0;
      const shown: LabelId[] = [];
      for (const id of ids) {
        const e = els.get(id);
        if (!e) continue;
        const on = labelShown(state, id, view, scale);
        setHidden(e.el, !on);
        if (!on) continue;
        const a = labelAnchor(state, view, id, scale);
        patchText(e.arrow, a.arrow ? ` ${a.arrow}` : '');
        const s = size.get(id) ?? { w: 30, h: 18 };
        const arrowW = a.arrow ? s.h : 0;
        anchors.push({ x: a.x, y: a.y, r: a.r, w: s.w + arrowW, h: s.h });
        shown.push(id);
      }
      // the construction's names after the handles' and p(t)'s, before the knot's (the last)
      const castFrom = anchors.length;
      const castCount = casteljau.anchors(state, view, scale, anchors);
      const featureFrom = anchors.length;
      const featureCount = features.anchors(state, view, scale, anchors);
      const k = knotLabel(state, view, scale);
      setHidden(knotEl, k === null);
      if (k) {
        patchText(knotText, k.text);
        patchText(knotArrow, k.arrow ? ` ${k.arrow}` : '');
        // a short name: sized from the p0 label's box per character rather than read from layout
        const s = size.get('p0') ?? { w: 30, h: 18 };
        const w = Math.ceil((s.w * (k.text.length + (k.arrow ? 2 : 0))) / 2);
        anchors.push({ x: k.x, y: k.y, r: k.r, w, h: s.h });
      }
      placeLabels(anchors, obstacles, W, H, out, undefined, arrowStrokes(view, anchors, list));
      casteljau.place(out, castFrom, castCount);
      features.place(out, featureFrom, featureCount);
      const kb = k ? out[anchors.length - 1] : undefined;
      if (kb) place(knotEl, kb);
      for (let i = 0; i < shown.length; i++) {
        const e = els.get(shown[i] as LabelId);
        const b = out[i];
        if (e && b) place(e.el, b);
      }
    }
  }
}
