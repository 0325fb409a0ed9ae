/**
 * Keyboard and assistive-technology access to the handles: one focusable element per handle of
 * every knot, laid over the canvas at the handle (so the focus ring is where the handle is). Each
 * is a role=slider whose value text gives both coordinates; ←/→ nudge x, ↑/↓ nudge y, Shift ×10,
 * Enter jumps to the exact-entry field (for the segment under u). Focusing one selects its knot.
 *
 * The list is built from the spline when its set of handles changes (knot count, closed, the
 * lecture's naming) and patched otherwise: per frame only handles whose position, value or role
 * in the segment under u changed are touched, so a drag on a 1000-knot spline writes a few nodes.
 * Events are delegated to the layer (no listeners per node).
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
  /** The element of handle `id` (throws when the spline has no such handle). */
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

/** The handles a spline has, in Tab order (mode aside: linear mode hides the tangents). */
function handleOrder(scene: Scene): { knot: number; role: KnotRole }[] {
  const hermite: Scene = scene.mode === 'hermite' ? scene : { ...scene, mode: 'hermite' };
  const out: { knot: number; role: KnotRole }[] = [];
  const n = scene.spline.knots.length;
  if (isLecture(scene.spline)) {
    for (const role of ['p', 'out', 'in'] as const)
      for (let k = 0; k < n; k++) if (hasHandle(hermite, k, role)) out.push({ knot: k, role });
    return out;
  }
  for (let k = 0; k < n; k++)
    for (const role of KNOT_ROLES) if (hasHandle(hermite, k, role)) out.push({ knot: k, role });
  return out;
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
  });
  layer.addEventListener('focusout', (e) => {
    if (!slotOf(e)) return;
    endBurst();
    store.dispatch({ type: 'hover', handle: null });
  });

  const build = (scene: Scene) => {
    const lecture = isLecture(scene.spline);
    // A rebuild under the focus (a knot deleted or added from the keyboard) keeps the focus on the
    // same knot's handle, or the nearest knot's point, instead of dropping it to the page.
    const active = document.activeElement;
    const had = active && layer.contains(active) ? parseHandle(active.getAttribute('data-handle') ?? '') : null;
    for (const s of slots) s.el.remove();
    slots = [];
    byId.clear();
    const frag = document.createDocumentFragment();
    for (const { knot, role } of handleOrder(scene)) {
      const id = handleId(knot, role);
      const el = h('div', {
        class: 'handle',
        role: 'slider',
        tabindex: '0',
        'aria-valuemin': '-1000000',
        'aria-valuemax': '1000000',
        'aria-roledescription': '2D handle',
        'data-handle': id,
        'data-knot': String(knot),
        'aria-describedby': 'handles-help',
      });
      if (!lecture) el.setAttribute('aria-label', `knot ${knot}${ROLE_NAME[role]}`);
      frag.append(el);
      const slot: Slot = {
        el,
        knot,
        role,
        x: Number.NaN,
        y: 0,
        vx: Number.NaN,
        vy: 0,
        entry: undefined,
        shown: undefined,
      };
      slots.push(slot);
      byId.set(id, slot);
    }
    layer.append(frag);
    if (had) {
      const knot = Math.min(had.knot, scene.spline.knots.length - 1);
      const slot = byId.get(handleId(knot, had.role)) ?? byId.get(handleId(knot, 'p'));
      slot?.el.focus({ preventScroll: true });
    }
  };

  return {
    update(state, view) {
      const { scene } = state;
      const spline = scene.spline;
      // The basis part of the key is rebuilt only when the basis or mode changes (not per frame).
      if (keyInputs.changed(scene.basis, scene.mode)) keyBasisText = basisKey(scene);
      const key = `${spline.knots.length}:${spline.closed}:${isLecture(spline)}:${keyBasisText}`;
      if (key !== builtFor) {
        build(scene);
        builtFor = key;
        // new slots: every one is written, and the rule's help goes on them
        frame.forget();
        context.forget();
        ruleKind.forget();
      }
      const segment = segmentIndex(scene); // the segment under u names four handles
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
        const describedBy = name ? 'handles-help handles-rule-help' : 'handles-help';
        for (const slot of slots) if (slot.role !== 'p') patchAttr(slot.el, 'aria-describedby', describedBy);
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
        if (sameKnot(knot)) continue;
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
}
