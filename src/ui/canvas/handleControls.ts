/**
 * Keyboard and assistive-technology access to the handles: one focusable element per handle,
 * laid over the canvas at the handle (so the focus ring is where the handle is). Each
 * is a role=slider whose value text gives both coordinates; ←/→ nudge x, ↑/↓ nudge y, Shift ×10,
 * Enter jumps to the exact-entry field (for the segment under u). Focusing one selects its knot.
 *
 * The list is built from the spline when its set of handles changes (knot count, closed, the
 * lecture's naming) and patched otherwise: per frame only handles whose position, value or role
 * in the segment under u changed are touched, so a drag on a 1000-knot spline writes a few nodes.
 * Events are delegated to the layer (no listeners per node).
 *
 * A long spline has elements only for some knots' handles (creating 3 000 of them cost a ~140 ms
 * forced layout on a 1 000-knot import): the first and last knot, WINDOW knots either side of the
 * focused, dragged or selected knot, the segment under u, and every knot on screen when at most
 * ON_SCREEN_KNOTS are. Tab order is unchanged: the focused handle's neighbours in the order are
 * always built, and focusing one moves the window at once (in the focusin handler, before the
 * next key press), so Tab and Shift+Tab still walk every knot's handles in order. Elements leaving
 * the window go to a pool and are reused.
 *
 * Names: the 2-knot lecture keeps its names (p0, start point; …) and its order (points, then
 * tangents); longer splines say "knot i", "knot i in-tangent", "knot i out-tangent" in knot order.
 * `data-handle` is the handle id (k0, k0.out, …); `data-entry` marks the segment under u's four
 * handles with the lecture's entries (p0, p1, dp0, dp1) — a stable selector for the lecture.
 */
import type { GeometryKey } from '../../math/hermite';
import type { View } from '../../math/space';
import type { MutVec2, Vec2 } from '../../math/vec';
import type { HandleId } from '../../model/canvas/handleId';
import {
  handleEntry,
  handleId,
  handleIntent,
  handlePositionInto,
  handleRow,
  hasHandle,
  KNOT_ROLES,
  type KnotRole,
  knotValue,
  nudgeSign,
  parseHandle,
} from '../../model/canvas/handles';
import { formatNumber } from '../../model/core/format';
import { CANVAS_COLOR, ENTRY_COLOR } from '../../model/display/palette';
import { type Knot, knotTangents, type Spline } from '../../model/spline/spline';
import type { AppState } from '../../model/state/intents';
import { COORD_LIMIT, otherBasis, type Scene, segmentIndex, TANGENT_DISPLAY_SCALE } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { ENTRY_DESCRIPTION, ENTRY_LABEL, h, patchAttr, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** World units per arrow press (Shift ×10): points move finely, tangents are ~10× longer. */
export const NUDGE_STEP: Readonly<Record<KnotRole, number>> = { p: 0.01, in: 0.1, out: 0.1 };

/** The overlay of focusable handles. */
export interface HandleControls {
  update(state: AppState, view: View): void;
  /** The element of handle `id` (throws when it is not built: a long spline builds a window of them). */
  element(id: HandleId): HTMLElement;
}

/** One built handle and what was last written to it (so unchanged ones are skipped). */
interface Slot {
  readonly el: HTMLElement;
  readonly knot: number;
  readonly role: KnotRole;
  x: number;
  y: number;
  vx: number;
  vy: number;
  entry: GeometryKey | null | undefined;
  shown: boolean | undefined;
}

/** Knots either side of the focused (else dragged, else selected) knot whose handles are built. */
export const WINDOW = 8;
/** A spline of at most this many knots, or a view showing at most this many, has all of them built. */
export const ON_SCREEN_KNOTS = 100;
/** Detached elements kept for reuse. */
const POOL_SIZE = 3 * (2 * WINDOW + 5);

// The lecture's entry a handle is when its knot starts or ends the segment under u.
const ENTRY_AT_START: Readonly<Record<KnotRole, GeometryKey | null>> = { p: 'p0', in: null, out: 'dp0' };
const ENTRY_AT_END: Readonly<Record<KnotRole, GeometryKey | null>> = { p: 'p1', in: 'dp1', out: null };

const NONE: readonly never[] = []; // no knots written yet

const ROLE_NAME: Readonly<Record<KnotRole, string>> = { p: '', in: ' in-tangent', out: ' out-tangent' };
const RULE_NAME: Readonly<Record<string, string>> = {
  'catmull-rom': 'Catmull-Rom',
  cardinal: 'cardinal',
  kb: 'Kochanek–Bartels',
  natural: 'natural',
};

/** What the handle names depend on: the basis (its rows are the handles' names) in the Hermite mode. */
const basisKey = (scene: Scene): string =>
  otherBasis(scene) ? scene.basis.entries.join(',') + scene.basis.id : 'hermite';

/**
 * The accessible name of one of the one segment's handles: "p0, start point" in Hermite; in
 * another basis its row's name and role, "P1, Bézier (Bernstein) control point 1".
 */
export function handleName(scene: Scene, knot: number, role: KnotRole, entry: GeometryKey): string {
  const row = handleRow(scene, knot, role);
  if (row === null) return `${ENTRY_LABEL[entry]}, ${ENTRY_DESCRIPTION[entry]}`;
  const name = scene.basis.rows[row] ?? `G${row}`;
  const what = scene.basis.roles[row] === 'vector' ? 'vector, drawn at a third of its length' : 'control point';
  return `${name}, ${scene.basis.name} ${what}`;
}

/** Is this the lecture's one segment (named p0, p1, p′0, p′1 and ordered as the lecture has it)? */
const isLecture = (s: Spline): boolean => s.knots.length === 2 && !s.closed;

/**
 * The handles of knots `knots` (ascending), in Tab order (mode aside: linear mode hides the
 * tangents). The lecture's one segment: all of them, points first.
 */
function handleOrder(scene: Scene, knots: readonly number[]): { knot: number; role: KnotRole }[] {
  const hermite: Scene = scene.mode === 'hermite' ? scene : { ...scene, mode: 'hermite' };
  const out: { knot: number; role: KnotRole }[] = [];
  const n = scene.spline.knots.length;
  if (isLecture(scene.spline)) {
    for (const role of ['p', 'out', 'in'] as const)
      for (let k = 0; k < n; k++) if (hasHandle(hermite, k, role)) out.push({ knot: k, role });
    return out;
  }
  for (const k of knots) for (const role of KNOT_ROLES) if (hasHandle(hermite, k, role)) out.push({ knot: k, role });
  return out;
}

/**
 * The knots whose handles are built (ascending): see the module comment. `anchor` is the focused,
 * dragged or selected knot; `segment` the segment under u. The view is scanned only for a long
 * spline (numbers only, once per change of view or shape).
 */
export function builtKnots(spline: Spline, view: View, anchor: number, segment: number): number[] {
  const n = spline.knots.length;
  if (n <= ON_SCREEN_KNOTS) return Array.from({ length: n }, (_, k) => k);
  const want = new Set<number>([0, n - 1, segment, (segment + 1) % n]);
  for (let k = Math.max(0, anchor - WINDOW); k <= Math.min(n - 1, anchor + WINDOW); k++) want.add(k);
  const seen: number[] = [];
  const halfW = view.cssWidth / 2 / view.cssPerUnit;
  const halfH = view.cssHeight / 2 / view.cssPerUnit;
  for (let k = 0; k < n && seen.length <= ON_SCREEN_KNOTS; k++) {
    const p = (spline.knots[k] as Knot).p;
    if (Math.abs(p[0] - view.centerX) <= halfW && Math.abs(p[1] - view.centerY) <= halfH) seen.push(k);
  }
  if (seen.length <= ON_SCREEN_KNOTS) for (const k of seen) want.add(k);
  return [...want].sort((a, b) => a - b);
}

/** Build the handle elements inside `layer`. */
export function createHandleControls(
  layer: HTMLElement,
  store: Store,
  hooks: { onNudge?(id: HandleId): void; onEnter?(key: GeometryKey): void } = {},
): HandleControls {
  // Tangents under a computed rule say that moving one makes the spline manual.
  const ruleHelp = h('span', { id: 'handles-rule-help', hidden: '' });
  layer.append(ruleHelp);
  let slots: Slot[] = [];
  const byId = new Map<HandleId, Slot>();
  let builtFor = '';
  // What the slots were written for; a frame with the same inputs writes nothing.
  const frame = createMemo<[Spline, View, Scene['mode'], number, Scene['basis']]>();
  // Everything but the spline's knots and tangents: while it holds, a frame whose spline differs
  // only in some knots' points or tangents (a drag) rewrites only those knots' slots.
  const context = createMemo<[View, Scene['mode'], number, Scene['basis'], Spline['rule'], boolean]>();
  // What the slots were last written from, compared knot by knot.
  const written = createMemo<[readonly Knot[], readonly Vec2[], readonly Vec2[]]>();
  const ruleKind = createMemo<[Spline['rule']['kind']]>();
  // What the built window follows (the view only for a spline long enough to be windowed by it).
  const window_ = createMemo<[number, number, View | null]>();
  const keyInputs = createMemo<[Scene['basis'], Scene['mode']]>();
  let keyBasisText = '';
  const at: MutVec2 = [0, 0];

  // A burst of key presses on one handle is one edit (one undo step), like a drag: the handle is
  // "active" from the first press until 700 ms after the last, or until focus leaves.
  let burstTimer = 0;
  const endBurst = () => {
    clearTimeout(burstTimer);
    burstTimer = 0;
    if (store.state.active !== null) store.dispatch({ type: 'activate', handle: null });
  };
  const slotOf = (e: Event): Slot | null => {
    const el = e.target instanceof Element ? e.target.closest('[data-handle]') : null;
    const id = el?.getAttribute('data-handle') ?? '';
    return parseHandle(id) ? (byId.get(id as HandleId) ?? null) : null;
  };

  layer.addEventListener('keydown', (e) => {
    const slot = slotOf(e);
    if (!slot) return;
    const id = handleId(slot.knot, slot.role);
    // the handle moves the way the arrow points, whichever way its value then changes
    const step = NUDGE_STEP[slot.role] * (e.shiftKey ? 10 : 1) * nudgeSign(store.state.scene, slot.knot, slot.role);
    const dx = e.key === 'ArrowLeft' ? -step : e.key === 'ArrowRight' ? step : 0;
    const dy = e.key === 'ArrowDown' ? -step : e.key === 'ArrowUp' ? step : 0;
    if (dx !== 0 || dy !== 0) {
      e.preventDefault();
      e.stopPropagation(); // arrows here nudge; they do not step the lecture
      const v = knotValue(store.state.scene, slot.knot, slot.role);
      // Round to the step's decimals so repeated nudges stay exact on screen (0.1 + 0.2 …), and
      // stop at the limit rather than refusing the press (the store ignores values beyond it).
      const round = (x: number) => Math.max(-COORD_LIMIT, Math.min(COORD_LIMIT, Math.round(x * 1e6) / 1e6));
      if (store.state.active !== id) store.dispatch({ type: 'activate', handle: id });
      const value: [number, number] = [round(v[0] + dx), round(v[1] + dy)];
      store.dispatch(handleIntent(store.state.scene, slot.knot, slot.role, value));
      clearTimeout(burstTimer);
      burstTimer = window.setTimeout(endBurst, 700);
      hooks.onNudge?.(id);
    } else if (e.key === 'Enter') {
      const entry = handleEntry(store.state.scene, slot.knot, slot.role);
      if (entry === null) return;
      e.preventDefault();
      hooks.onEnter?.(entry);
    }
  });
  layer.addEventListener('focusin', (e) => {
    const slot = slotOf(e);
    if (!slot) return;
    store.dispatch({ type: 'selectKnot', knot: slot.knot });
    store.dispatch({ type: 'hover', handle: handleId(slot.knot, slot.role) });
    // The window follows the focus now, not at the next frame: a Tab pressed before it must find
    // the next handle in order already built. (Only this layer's nodes are written here.)
    if (lastView) api.update(store.state, lastView);
  });
  layer.addEventListener('focusout', (e) => {
    if (!slotOf(e)) return;
    endBurst();
    store.dispatch({ type: 'hover', handle: null });
  });

  // Elements out of the window, kept for reuse (their attributes are rewritten when taken).
  const pool: HTMLElement[] = [];
  let builtList = ''; // the knots built, as a key
  let lastView: View | null = null;
  const describedBy = (role: KnotRole, rule: Spline['rule']['kind']): string =>
    role !== 'p' && RULE_NAME[rule] ? 'handles-help handles-rule-help' : 'handles-help';
  const release = (slot: Slot) => {
    slot.el.remove();
    if (pool.length < POOL_SIZE) pool.push(slot.el);
  };
  const take = (scene: Scene, knot: number, role: KnotRole, lecture: boolean): Slot => {
    const id = handleId(knot, role);
    const el =
      pool.pop() ??
      h('div', {
        class: 'handle',
        role: 'slider',
        tabindex: '0',
        'aria-valuemin': '-1000000',
        'aria-valuemax': '1000000',
        'aria-roledescription': '2D handle',
      });
    el.setAttribute('data-handle', id);
    el.setAttribute('data-knot', String(knot));
    el.setAttribute('aria-describedby', describedBy(role, scene.spline.rule.kind));
    el.removeAttribute('data-entry');
    el.removeAttribute('aria-valuenow');
    el.removeAttribute('aria-valuetext');
    if (lecture) el.removeAttribute('aria-label');
    else el.setAttribute('aria-label', `knot ${knot}${ROLE_NAME[role]}`);
    return { el, knot, role, x: Number.NaN, y: 0, vx: Number.NaN, vy: 0, entry: undefined, shown: undefined };
  };

  /**
   * Make the built slots those of `knots`, in Tab order: kept slots keep their element (the
   * focused one is never moved, so it keeps the focus), new ones are inserted in place. Returns
   * the slots that are new (every one of their attributes is to be written).
   */
  const sync = (scene: Scene, knots: readonly number[]): Set<Slot> => {
    const lecture = isLecture(scene.spline);
    const next: Slot[] = [];
    const fresh = new Set<Slot>();
    const keep = new Set<Slot>();
    for (const { knot, role } of handleOrder(scene, knots)) {
      const old = byId.get(handleId(knot, role));
      if (old) {
        keep.add(old);
        next.push(old);
      } else {
        const slot = take(scene, knot, role, lecture);
        fresh.add(slot);
        next.push(slot);
      }
    }
    for (const slot of slots) if (!keep.has(slot)) release(slot);
    // kept elements are in order already: walk them, inserting the new ones before the next kept
    let ref: ChildNode | null = ruleHelp.nextSibling;
    for (const slot of next) {
      if (slot.el === ref) ref = slot.el.nextSibling;
      else layer.insertBefore(slot.el, ref);
    }
    slots = next;
    byId.clear();
    for (const slot of slots) byId.set(handleId(slot.knot, slot.role), slot);
    return fresh;
  };

  /** The knot the window follows: the focused handle's, else the dragged one's, else the selected. */
  const anchorOf = (state: AppState): number => {
    const active = document.activeElement;
    const focused = active && layer.contains(active) ? parseHandle(active.getAttribute('data-handle') ?? '') : null;
    const dragged = state.active !== null ? parseHandle(state.active) : null;
    return focused?.knot ?? dragged?.knot ?? state.selectedKnot;
  };

  // A new shape (knot count, closed, the lecture's naming, the basis) rebuilds every slot. A
  // rebuild under the focus (a knot deleted or added from the keyboard) keeps the focus on the
  // same knot's handle, or the nearest knot's point, instead of dropping it to the page.
  const rebuild = (scene: Scene, view: View, anchor: number, segment: number): Set<Slot> => {
    const active = document.activeElement;
    const had = active && layer.contains(active) ? parseHandle(active.getAttribute('data-handle') ?? '') : null;
    for (const slot of slots) release(slot);
    slots = [];
    byId.clear();
    const n = scene.spline.knots.length;
    const knots = builtKnots(scene.spline, view, Math.min(had?.knot ?? anchor, n - 1), segment);
    builtList = knots.join(',');
    const fresh = sync(scene, knots);
    if (had) {
      const knot = Math.min(had.knot, n - 1);
      const slot = byId.get(handleId(knot, had.role)) ?? byId.get(handleId(knot, 'p'));
      slot?.el.focus({ preventScroll: true });
    }
    return fresh;
  };

  const api: HandleControls = {
    update(state, view) {
      const { scene } = state;
      const spline = scene.spline;
      // The basis part of the key is rebuilt only when the basis or mode changes (not per frame).
      if (keyInputs.changed(scene.basis, scene.mode)) keyBasisText = basisKey(scene);
      const key = `${spline.knots.length}:${spline.closed}:${isLecture(spline)}:${keyBasisText}`;
      const segment = segmentIndex(scene); // the segment under u names four handles
      lastView = view;
      let fresh: Set<Slot> | null = null;
      if (key !== builtFor) {
        // marked built first: the rebuild's refocus runs focusin, which updates again, and must
        // find the slots built rather than rebuild them under itself (until the stack ran out)
        builtFor = key;
        fresh = rebuild(scene, view, anchorOf(state), segment);
        // new slots: every one is written, and the rule's help goes on them
        frame.forget();
        context.forget();
        ruleKind.forget();
      } else if (window_.changed(anchorOf(state), segment, spline.knots.length > ON_SCREEN_KNOTS ? view : null)) {
        const knots = builtKnots(spline, view, anchorOf(state), segment);
        const list = knots.join(',');
        if (list !== builtList) {
          builtList = list;
          fresh = sync(scene, knots);
          frame.forget();
        }
      }
      if (!frame.changed(spline, view, scene.mode, segment, scene.basis)) return;
      // Only the spline's knots or tangents changed (same rule, shape, view, mode, segment, basis):
      // the other knots' slots are as they were. (In another basis a vector row's handle hangs
      // from another knot's point: every slot is written.)
      const onlyValues =
        !context.changed(view, scene.mode, segment, scene.basis, spline.rule, spline.closed) && !otherBasis(scene);
      const rule = spline.rule.kind;
      if (ruleKind.changed(rule)) {
        const name = RULE_NAME[rule];
        patchText(ruleHelp, name ? `Its tangents follow the ${name} rule: moving one makes the spline manual.` : '');
        for (const slot of slots) patchAttr(slot.el, 'aria-describedby', describedBy(slot.role, rule));
      }
      const lecture = isLecture(spline);
      // Per-frame loop over every slot: numbers only (no allocation), DOM writes only for changes.
      const { knots } = spline;
      const { ins, outs } = knotTangents(spline);
      const next = (segment + 1) % knots.length;
      const ts = TANGENT_DISPLAY_SCALE;
      const m = 22; // the focus target's half-size: it stays wholly on the canvas
      const xMax = Math.max(m, view.cssWidth - m);
      const yMax = Math.max(m, view.cssHeight - m);
      const wasKnots = written.last(0) ?? NONE;
      const wasIns = written.last(1) ?? NONE;
      const wasOuts = written.last(2) ?? NONE;
      const sameKnot = (k: number) =>
        onlyValues && knots[k] === wasKnots[k] && ins[k] === wasIns[k] && outs[k] === wasOuts[k];
      written.remember(knots, ins, outs);
      for (const slot of slots) {
        const { el, knot, role } = slot;
        if (sameKnot(knot) && !fresh?.has(slot)) continue;
        const entry: GeometryKey | null =
          knot === segment ? ENTRY_AT_START[role] : knot === next ? ENTRY_AT_END[role] : null;
        if (entry !== slot.entry) {
          slot.entry = entry;
          if (entry) el.setAttribute('data-entry', entry);
          else el.removeAttribute('data-entry');
          el.style.setProperty('--c', entry ? ENTRY_COLOR[entry] : CANVAS_COLOR.knot);
          if (lecture && entry) el.setAttribute('aria-label', handleName(scene, knot, role, entry));
        }
        const shown = hasHandle(scene, knot, role);
        if (shown !== slot.shown) {
          slot.shown = shown;
          setHidden(el, !shown);
        }
        if (!shown) continue;
        let v: Vec2;
        if (handleRow(scene, knot, role) !== null) {
          // Another basis: the handle is a row of G (a control point, or a vector from the anchor).
          handlePositionInto(scene, knot, role, at);
          v = knotValue(scene, knot, role);
        } else {
          const p = (knots[knot] as Knot).p;
          v = role === 'p' ? p : ((role === 'in' ? ins[knot] : outs[knot]) ?? p);
          const k = role === 'p' ? 0 : role === 'out' ? ts : -ts;
          at[0] = p[0] + k * v[0];
          at[1] = p[1] + k * v[1];
        }
        // Never outside the canvas: focusing an element there would scroll the stage away. A handle
        // off the view sits at the edge (its label points to where it is) and keeps working.
        const cx = view.cssWidth / 2 + (at[0] - view.centerX) * view.cssPerUnit;
        const cy = view.cssHeight / 2 - (at[1] - view.centerY) * view.cssPerUnit;
        const x = Math.min(Math.max(cx, m), xMax);
        const y = Math.min(Math.max(cy, m), yMax);
        if (x !== slot.x || y !== slot.y) {
          slot.x = x;
          slot.y = y;
          el.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
        }
        if (v[0] !== slot.vx || v[1] !== slot.vy) {
          slot.vx = v[0];
          slot.vy = v[1];
          el.setAttribute('aria-valuenow', String(v[0]));
          el.setAttribute('aria-valuetext', `x ${formatNumber(v[0])}, y ${formatNumber(v[1])}`);
        }
      }
    },
    element(id) {
      const slot = byId.get(id);
      if (!slot) throw new Error(`no handle ${id}`);
      return slot.el;
    },
  };
  return api;
}
