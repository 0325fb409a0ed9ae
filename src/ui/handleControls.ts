/**
 * Keyboard and assistive-technology access to the handles: one focusable element per handle,
 * laid over the canvas at the handle (so the focus ring is where the handle is). Each is a
 * role=slider whose value text gives both coordinates; ←/→ nudge x, ↑/↓ nudge y, Shift ×10,
 * Enter jumps to the exact-entry field.
 */
import { GEOMETRY_KEYS, type Geometry } from '../math/hermite';
import { clampToView, type View, worldToCss } from '../math/space';
import { formatNumber } from '../model/format';
import { type HandleId, handlePosition } from '../model/handles';
import { ENTRY_COLOR } from '../model/palette';
import { COORD_LIMIT, entriesFor, sceneSegment } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { ENTRY_DESCRIPTION, ENTRY_LABEL, h, patchAttr } from './dom';

/** World units per arrow press (Shift ×10): points move finely, tangents are ~10× longer. */
export const NUDGE_STEP: Readonly<Record<HandleId, number>> = { p0: 0.01, p1: 0.01, dp0: 0.1, dp1: 0.1 };

/** The overlay of focusable handles. */
export interface HandleControls {
  update(state: AppState, view: View): void;
  element(id: HandleId): HTMLElement;
}

const ORDER: readonly HandleId[] = GEOMETRY_KEYS;

/** Build the handle elements inside `layer`. */
export function createHandleControls(
  layer: HTMLElement,
  store: Store,
  hooks: { onNudge?(id: HandleId): void; onEnter?(id: HandleId): void } = {},
): HandleControls {
  const els = new Map<HandleId, HTMLElement>();
  // A burst of key presses on one handle is one edit (one undo step), like a drag: the handle is
  // "active" from the first press until 700 ms after the last, or until focus leaves.
  let burstTimer = 0;
  const endBurst = () => {
    clearTimeout(burstTimer);
    burstTimer = 0;
    if (store.state.active !== null) store.dispatch({ type: 'activate', handle: null });
  };
  for (const id of ORDER) {
    const el = h('div', {
      class: 'handle',
      role: 'slider',
      tabindex: '0',
      'aria-label': `${ENTRY_LABEL[id]}, ${ENTRY_DESCRIPTION[id]}`,
      'aria-valuemin': '-1000000',
      'aria-valuemax': '1000000',
      'aria-roledescription': '2D handle',
      'data-handle': id,
      'aria-describedby': 'handles-help',
    });
    el.style.setProperty('--c', ENTRY_COLOR[id]);
    el.addEventListener('keydown', (e) => {
      const step = NUDGE_STEP[id] * (e.shiftKey ? 10 : 1);
      const d: Record<string, [number, number]> = {
        ArrowLeft: [-step, 0],
        ArrowRight: [step, 0],
        ArrowUp: [0, step],
        ArrowDown: [0, -step],
      };
      const delta = d[e.key];
      if (delta) {
        e.preventDefault();
        e.stopPropagation(); // arrows here nudge; they do not step the lecture
        const v = sceneSegment(store.state.scene)[id];
        // Round to the step's decimals so repeated nudges stay exact on screen (0.1 + 0.2 …), and
        // stop at the limit rather than refusing the press (the store ignores values beyond it).
        const round = (x: number) => Math.max(-COORD_LIMIT, Math.min(COORD_LIMIT, Math.round(x * 1e6) / 1e6));
        if (store.state.active !== id) store.dispatch({ type: 'activate', handle: id });
        store.dispatch({ type: 'setEntry', key: id, value: [round(v[0] + delta[0]), round(v[1] + delta[1])] });
        clearTimeout(burstTimer);
        burstTimer = window.setTimeout(endBurst, 700);
        hooks.onNudge?.(id);
      } else if (e.key === 'Enter') {
        e.preventDefault();
        hooks.onEnter?.(id);
      }
    });
    el.addEventListener('focus', () => store.dispatch({ type: 'hover', handle: id }));
    el.addEventListener('blur', () => {
      endBurst();
      store.dispatch({ type: 'hover', handle: null });
    });
    layer.appendChild(el);
    els.set(id, el);
  }
  let lastGeometry: Geometry | null = null;
  let lastView: View | null = null;
  let lastMode = '';
  return {
    update(state, view) {
      const { scene } = state;
      if (sceneSegment(scene) === lastGeometry && view === lastView && scene.mode === lastMode) return;
      const previous = view === lastView && scene.mode === lastMode ? lastGeometry : null;
      lastGeometry = sceneSegment(scene);
      lastView = view;
      lastMode = scene.mode;
      const visible = entriesFor(scene.mode);
      for (const id of ORDER) {
        const el = els.get(id);
        if (!el) continue;
        // A tangent handle moves with its point; anything else unchanged keeps its place.
        const base = id === 'dp0' ? 'p0' : id === 'dp1' ? 'p1' : id;
        if (previous && previous[id] === sceneSegment(scene)[id] && previous[base] === sceneSegment(scene)[base])
          continue;
        const shown = visible.includes(id);
        el.hidden = !shown;
        if (!shown) continue;
        // Never outside the canvas: focusing an element there would scroll the stage away. A handle
        // off the view sits at the edge (its label points to where it is) and keeps working.
        const c = clampToView(view, worldToCss(view, handlePosition(scene, id)), 22);
        el.style.transform = `translate(${c[0].toFixed(1)}px, ${c[1].toFixed(1)}px)`;
        const [x, y] = sceneSegment(scene)[id];
        patchAttr(el, 'aria-valuenow', String(x));
        patchAttr(el, 'aria-valuetext', `x ${formatNumber(x)}, y ${formatNumber(y)}`);
      }
    },
    element(id) {
      const el = els.get(id);
      if (!el) throw new Error(`no handle ${id}`);
      return el;
    },
  };
}
