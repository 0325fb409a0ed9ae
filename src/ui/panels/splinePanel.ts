/**
 * The spline panel (the Spline workspace, in Explore only; see workspaceTabs.ts): the
 * tangent rule and its parameters, open/closed, the selected knot's join and Delete, the rule's
 * formula with the selected knot's live numbers, and every join's measured badge.
 *
 * The formula is typeset once per `formulaKey` (rule kind, knot, closure, knot count) and its
 * numbers are patched into slots (textContent) on every change; its spoken twin is rewritten when
 * a drag ends or at most every SPEECH_THROTTLE_MS. Refused edits are explained by the notice with
 * `sceneEdit`'s sentence.
 */
import { RULE_KINDS, type TangentRule } from '../../math/splineRules';
import { DEFAULT_ALPHA } from '../../model/io/splineLink';
import { JOIN_KINDS, type JoinKind, type Spline } from '../../model/spline/spline';
import { knotNumbers } from '../../model/spline/splineNumbers';
import { formulaKey, type RuleFormula, ruleFormula, slotText, speakRuleLine } from '../../model/spline/splineTex';
import {
  countText,
  JOINS_MANUAL_ONLY,
  type JoinTally,
  type JoinTallyWork,
  joinKnots,
  joinRow,
  joinTallyWork,
  RULE_NAMES,
  tallyPending,
  tallySummary,
} from '../../model/spline/splineText';
import type { AppState } from '../../model/state/intents';
import { type SplineEdit, sceneEdit } from '../../model/state/sceneEdit';
import type { Store } from '../../model/state/store';
import { byId, h, patchAttr, patchText, setHidden } from '../kit/dom';
import { createMemo } from '../kit/memo';
import type { Notice } from '../kit/notice';
import { SPEECH_THROTTLE_MS } from '../kit/speechPanel';
import { fitToWidth, typesetInto } from '../kit/texPanel';
import { createSplineParams } from './splineParams';

/** At most this many joins are listed; beyond, the selected knot's and a count of the badges. */
export const MAX_LISTED_JOINS = 20;
/**
 * The badge count measures at most this many joins inside a frame (a drag's few changed joins);
 * a longer count — a new long spline, an import — goes on in idle slices of JOINS_PER_SLICE after
 * the frame (docs/performance.md, "A 1 000-knot scene file").
 */
export const JOINS_IN_FRAME = 64;
/** Joins measured per idle slice (each a few ms: measureJoin sizes two segments' polynomials). */
export const JOINS_PER_SLICE = 200;

/** Run `fn` when the main thread is idle (soon in any case: the count is on screen). */
const whenIdle = (fn: () => void): void => {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(fn, { timeout: 250 });
  else setTimeout(fn, 0);
};

/** The spline panel. */
export interface SplinePanel {
  update(state: AppState): void;
}

/** A rule of `kind` with the parameters it had last (or the defaults). */
function ruleOfKind(kind: TangentRule['kind'], remembered: Map<string, TangentRule>): TangentRule {
  const r = remembered.get(kind);
  if (r) return r;
  switch (kind) {
    case 'catmull-rom':
      return { kind, alpha: DEFAULT_ALPHA };
    case 'cardinal':
      return { kind, tension: 0 };
    case 'kb':
      return { kind, tension: 0, bias: 0, continuity: 0 };
    default:
      return { kind };
  }
}

/** Bind index.html's #spline-panel. */
export function createSplinePanel(doc: Document, store: Store, notice: Notice, invalidate: () => void): SplinePanel {
  const root = byId(doc, 'spline-panel', HTMLElement);
  const count = byId(doc, 'spline-count', HTMLElement);
  const ruleSelect = byId(doc, 'spline-rule', HTMLSelectElement);
  const closed = byId(doc, 'spline-closed', HTMLInputElement);
  const knotInput = byId(doc, 'spline-knot', HTMLInputElement);
  const join = byId(doc, 'spline-join', HTMLSelectElement);
  const del = byId(doc, 'spline-delete', HTMLButtonElement);
  const joinNote = byId(doc, 'spline-join-note', HTMLElement);
  const badge = byId(doc, 'spline-badge', HTMLElement);
  const formulaTitle = byId(doc, 'spline-formula-title', HTMLElement);
  const texHost = byId(doc, 'spline-tex', HTMLElement);
  const textHost = byId(doc, 'spline-text', HTMLElement);
  const note = byId(doc, 'spline-note', HTMLElement);
  const list = byId(doc, 'spline-joins', HTMLUListElement);
  const summary = byId(doc, 'spline-joins-summary', HTMLElement);
  const params = createSplineParams(byId(doc, 'spline-params', HTMLElement), store, notice);
  patchText(joinNote, JOINS_MANUAL_ONLY);
  for (const kind of RULE_KINDS) ruleSelect.append(h('option', { value: kind }, RULE_NAMES[kind]));

  /** Apply an edit, or say why it was refused (the store would silently keep the scene). */
  const edit = (e: SplineEdit) => {
    const r = sceneEdit(store.state.scene, e);
    if (!r.ok) notice.show(r.errors.join(' '), 'error');
    else store.dispatch({ type: 'spline', edit: e });
  };
  const remembered = new Map<string, TangentRule>();
  ruleSelect.addEventListener('change', () => {
    const kind = RULE_KINDS.find((k) => k === ruleSelect.value) ?? 'manual';
    edit({ type: 'setRule', rule: ruleOfKind(kind, remembered) });
  });
  closed.addEventListener('change', () => edit({ type: 'setClosed', closed: closed.checked }));
  knotInput.addEventListener('change', () => {
    const k = Math.round(knotInput.valueAsNumber);
    const n = store.state.scene.spline.knots.length;
    if (!Number.isFinite(k) || k < 0 || k >= n) {
      // A number field holds '' for what it cannot read (1e400, letters): no value to name.
      notice.show(
        knotInput.value === ''
          ? `That is not a knot number: knots are 0 … ${n - 1}.`
          : `There is no knot ${knotInput.value} (knots are 0 … ${n - 1}).`,
        'error',
      );
      knotInput.value = String(store.state.selectedKnot);
      return;
    }
    store.dispatch({ type: 'selectKnot', knot: k });
  });
  knotInput.addEventListener('keydown', (e) => e.stopPropagation()); // typing never steps the lecture
  join.addEventListener('change', () => {
    const kind = JOIN_KINDS.find((j) => j === join.value);
    if (kind) edit({ type: 'setJoin', knot: store.state.selectedKnot, join: kind });
  });
  del.addEventListener('click', () => edit({ type: 'deleteKnot', knot: store.state.selectedKnot }));

  // The formula: typeset per key; slots found once per typesetting.
  let formula: RuleFormula | null = null;
  let typesetKey = '';
  let slotEls: { el: Element; last: string }[] = [];
  const paragraphs: HTMLParagraphElement[] = [];
  const spoken = createMemo<[Spline, number]>(); // the spline and knot the formula was spoken for
  let lastSpoken = Number.NEGATIVE_INFINITY;
  let speechDue = false;
  let dirty = false; // KaTeX arrived: typeset at the next frame even if nothing else changed
  // A formula is not in the build's table (its knot numbers vary): it waits for KaTeX once.
  const katexArrived = () => {
    typesetKey = '';
    dirty = true;
    invalidate();
  };

  const typeset = (s: Spline, knot: number) => {
    formula = ruleFormula(s, knot);
    spoken.forget();
    if (!typesetInto(texHost, formula.tex, katexArrived)) {
      slotEls = [];
      return false;
    }
    slotEls = formula.slots.map((slot) => {
      const el = texHost.querySelector(`[id="${slot.id}"]`) ?? doc.createElement('span');
      el.textContent = '';
      return { el, last: '' };
    });
    return true;
  };

  const writeSpeech = (s: Spline, knot: number) => {
    if (!formula) return;
    spoken.remember(s, knot);
    lastSpoken = performance.now();
    const k = knotNumbers(s, knot);
    while (paragraphs.length < formula.speech.length) paragraphs.push(textHost.appendChild(doc.createElement('p')));
    paragraphs.forEach((p, i) => {
      const line = formula?.speech[i];
      setHidden(p, !line);
      if (line) patchText(p, `${speakRuleLine(line, k)}.`);
    });
  };

  // Join rows, rebuilt when the number of joins changes (a knot added or removed, closed toggled).
  let rows: { li: HTMLLIElement; badge: HTMLElement; numbers: HTMLElement; spoken: HTMLElement }[] = [];
  const buildRows = (first: number, last: number) => {
    list.replaceChildren();
    rows = [];
    for (let i = first; i <= last; i++) {
      const li = h('li', { class: 'join' });
      const name = h('span', { class: 'join__knot', 'aria-hidden': 'true' }, `knot ${i}`);
      const b = h('span', { class: 'join__badge', 'aria-hidden': 'true' });
      const numbers = h('span', { class: 'join__numbers', 'aria-hidden': 'true' });
      const spoken = h('span', { class: 'sr-only' });
      li.append(name, b, numbers, spoken);
      list.append(li);
      rows.push({ li, badge: b, numbers, spoken });
    }
  };

  const shown = createMemo<[Spline, number]>(); // the spline and knot the panel shows
  const summaryFor = createMemo<[Spline]>();
  // The badge count: the work under way, its finished tally, the one on screen, the one to start
  // the next count from (a drag's spline is counted from its predecessor's).
  let tallying: JoinTallyWork | null = null;
  let counted: JoinTally | null = null;
  let summarised: JoinTally | null = null;
  let lastTally: JoinTally | null = null;
  const measureLater = (work: JoinTallyWork) =>
    whenIdle(() => {
      if (work !== tallying) return; // another spline's count replaced it
      const tally = work.step(JOINS_PER_SLICE);
      if (!tally) measureLater(work);
      else {
        counted = tally;
        invalidate(); // written by the next frame, as everything the panel shows
      }
    });
  return {
    update(state) {
      // workspaceTabs.ts shows it (Spline workspace, Explore only: the steps are the lecture's 2 knots)
      if (root.hidden) return;
      const s = state.scene.spline;
      const knot = state.selectedKnot;
      const settled = state.active === null;
      // Another spline or knot (a frame that moves only t changes neither), or KaTeX arrived.
      if (shown.changed(s, knot) || dirty) {
        dirty = false;
        const manual = s.rule.kind === 'manual';
        if (s.rule.kind !== 'manual') remembered.set(s.rule.kind, s.rule);
        patchText(count, countText(s));
        if (ruleSelect.value !== s.rule.kind) ruleSelect.value = s.rule.kind;
        if (closed.checked !== s.closed) closed.checked = s.closed;
        params.update(s.rule);
        patchAttr(knotInput, 'max', String(s.knots.length - 1));
        if (doc.activeElement !== knotInput && knotInput.value !== String(knot)) knotInput.value = String(knot);
        const kj: JoinKind = s.knots[knot]?.join ?? 'C0';
        if (join.value !== kj) join.value = kj;
        if (join.disabled !== !manual) join.disabled = !manual;
        setHidden(joinNote, manual);
        patchText(formulaTitle, `Tangents at knot ${knot}: ${RULE_NAMES[s.rule.kind]}`);
        const key = formulaKey(s, knot);
        if (key !== typesetKey && typeset(s, knot)) typesetKey = key;
        if (formula) {
          patchText(note, formula.note);
          const k = knotNumbers(s, knot);
          let longer = false;
          formula.slots.forEach((slot, i) => {
            const entry = slotEls[i];
            if (!entry) return;
            const text = slotText(slot, k);
            if (text === entry.last) return;
            if (entry.last !== '' && text.length > entry.last.length) longer = true;
            entry.last = text;
            patchText(entry.el, text);
          });
          if (longer) fitToWidth(texHost); // a number grew a digit: rare, reads layout
        }
        // The selected knot's join, prominently.
        const own = joinRow(s, knot);
        patchText(
          badge,
          own ? `Knot ${knot}: ${own.badge} · ${own.numbers}` : `Knot ${knot} is an end of the open curve: no join.`,
        );
        patchAttr(badge, 'data-badge', own?.badge ?? 'end');
        patchAttr(badge, 'aria-label', own ? own.spoken : `Knot ${knot} is an end of the open curve: no join.`);
        const { first, last } = joinKnots(s);
        const joins = Math.max(0, last - first + 1);
        const listed = joins <= MAX_LISTED_JOINS;
        setHidden(list, !listed || joins === 0);
        if (listed) {
          if (rows.length !== joins || (rows.length > 0 && rows[0]?.li.dataset.knot !== String(first))) {
            buildRows(first, last);
            rows.forEach((r, j) => {
              r.li.dataset.knot = String(first + j);
            });
          }
          rows.forEach((r, j) => {
            const row = joinRow(s, first + j);
            if (!row) return;
            patchText(r.badge, row.badge);
            patchAttr(r.badge, 'data-badge', row.badge);
            patchText(r.numbers, row.numbers);
            patchText(r.spoken, row.spoken);
            patchAttr(r.li, 'aria-current', String(first + j === knot));
          });
          patchText(summary, joins === 0 ? 'One segment: no joins.' : '');
        }
      }
      // Many joins: the count of each badge measures every join, so it is written when a drag ends,
      // not per frame; a drag measures only the few joins it changed (from the last tally), a new
      // long spline all of them, in idle slices after this frame ("measuring…" meanwhile).
      const { first, last } = joinKnots(s);
      if (last - first + 1 > MAX_LISTED_JOINS && settled && summaryFor.changed(s)) {
        tallying = joinTallyWork(s, lastTally);
        const tally = tallying.step(JOINS_IN_FRAME);
        if (tally) counted = tally;
        else {
          patchText(summary, tallyPending(s));
          measureLater(tallying);
        }
      }
      if (counted && counted.spline === s && counted !== summarised) {
        summarised = counted;
        lastTally = counted;
        patchText(summary, tallySummary(counted));
      }
      // The spoken formula: when a drag ends, or at most every SPEECH_THROTTLE_MS.
      if (formula && spoken.differs(s, knot) && settled) {
        const wait = lastSpoken + SPEECH_THROTTLE_MS - performance.now();
        if (wait <= 0) writeSpeech(s, knot);
        else if (!speechDue) {
          speechDue = true;
          setTimeout(() => {
            speechDue = false;
            invalidate();
          }, wait);
        }
      }
    },
  };
}
