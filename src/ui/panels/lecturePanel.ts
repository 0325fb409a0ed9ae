/**
 * The lecture panel: "3 / 8 · Coordinate functions", what to say, the step's equations with live
 * numbers (typeset the first time the step is shown, then only patched), previous/next, and the
 * panels that matter highlighted (the others dimmed).
 */

import { LAST_STEP, LESSONS, lessonOf, type PanelId, stepAfter, stepAt, stepLabel } from '../../model/lessons/lecture';
import { lessonStepSpeech, lessonStepTex } from '../../model/lessons/lessonContent';
import { stepWorkspace } from '../../model/lessons/workspaces';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, patchText, setHidden } from '../kit/dom';
import { prefetchLessonTex } from '../kit/lessonTexTable';
import { createMemo } from '../kit/memo';
import type { Notice } from '../kit/notice';
import { createSpeechPanel, type SpeechPanel } from '../kit/speechPanel';
import { createTexPanel, type TexPanel } from '../kit/texPanel';
import { derivativesChunk } from './panelChunks';
import { createSplineParams } from './splineParams';

/** The lecture panel. */
export interface LecturePanel {
  update(state: AppState): void;
}

/**
 * Bind the lecture panel markup; `invalidate` asks for a frame (the spoken text's throttle);
 * `notice` explains a refused parameter value; `ahead` is told the step a clicker goes to next
 * when its maths is typeset ahead, at an idle moment.
 */
export function createLecturePanel(
  doc: Document,
  store: Store,
  invalidate: () => void,
  notice: Notice,
  ahead: (next: number) => void = () => {},
): LecturePanel {
  const indicator = byId(doc, 'step-indicator', HTMLElement);
  const title = byId(doc, 'step-title', HTMLElement);
  const say = byId(doc, 'step-say', HTMLElement);
  const host = byId(doc, 'step-tex', HTMLElement);
  const prev = byId(doc, 'step-prev', HTMLButtonElement);
  const next = byId(doc, 'step-next', HTMLButtonElement);
  const explore = byId(doc, 'step-explore', HTMLButtonElement);
  const reset = byId(doc, 'step-reset', HTMLButtonElement);
  // The spline panel's parameter control, again, for the steps that talk about c or α (the
  // side column shows only the step then): the lecturer moves it live.
  const paramsHost = byId(doc, 'step-params', HTMLElement);
  const params = createSplineParams(paramsHost, store, notice, 'step-param');
  const panels = Array.from(doc.querySelectorAll<HTMLElement>('[data-panel]'));
  const app = byId(doc, 'app', HTMLElement);
  const typeset = new Map<number, TexPanel>();
  // The step's equations as sentences, after the title and the sentence in reading order (the
  // typeset maths is aria-hidden); "Read the equation" announces them on request.
  const speechHost = byId(doc, 'step-text', HTMLElement);
  const read = byId(doc, 'step-read', HTMLButtonElement);
  const announce = byId(doc, 'step-announce', HTMLElement);
  const spoken = new Map<number, SpeechPanel>();
  read.addEventListener('click', () => {
    const text = spoken.get(store.state.step)?.text(store.state) ?? '';
    // emptied first, so asking twice for the same equation announces it twice
    announce.textContent = '';
    setTimeout(() => {
      announce.textContent = text;
    }, 50);
  });

  prev.addEventListener('click', () => store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, -1) }));
  next.addEventListener('click', () => store.dispatch({ type: 'setStep', step: stepAfter(store.state.step, 1) }));
  explore.addEventListener('click', () => store.dispatch({ type: 'setStep', step: 0 }));
  // The lessons' typeset maths (a chunk, lessonTexTable.ts) is fetched once a step shows (below);
  // on Explore already when the pointer or focus reaches "Start the lecture": its first step's
  // maths is in Explore's table, the steps after it are not.
  next.addEventListener('pointerenter', prefetchLessonTex, { once: true });
  next.addEventListener('focus', prefetchLessonTex, { once: true });
  // For a lecturer after a rehearsal: one intent, so one undo step (session.ts records it).
  reset.addEventListener('click', () => store.dispatch({ type: 'resetLesson' }));

  // The side column, and the height the step's maths may take in it: all of it but what the
  // rest of the column needs. In projector mode nothing may scroll, so the maths also shrinks
  // (to its legibility floor) to fit; in normal mode it only grows into free room.
  const column = host.closest<HTMLElement>('.panels');
  // The column's height and the height of what else is in it, as the last fit saw them: a panel
  // built after the step's maths was fitted (a chunk that landed, ui/kit/lazy.ts) changes the
  // room as a resize does (the observer below), but the new step's own panels, which the step's
  // fit already measured, do not (that refit, in the next frame, laid the page out twice more).
  const seen = createMemo<[number, number]>();
  const others = column
    ? Array.from(column.children).filter((c): c is HTMLElement => c instanceof HTMLElement && !c.contains(host))
    : [];
  const othersHeight = () => others.reduce((sum, c) => sum + c.offsetHeight, 0);
  const room = (el: HTMLElement) => {
    // a step's maths typeset ahead, not yet in the page: nothing to measure (it fits when shown)
    if (!column || !el.isConnected) return { height: 0, shrink: doc.body.classList.contains('projector') };
    // the column's content height (its scrollHeight is never less than its own height)
    let bottom = 0;
    for (const c of column.children)
      if (c instanceof HTMLElement && c.offsetParent) bottom = Math.max(bottom, c.offsetTop + c.offsetHeight);
    const others = bottom + Number.parseFloat(getComputedStyle(column).paddingBottom) - el.offsetHeight;
    // (read where the fit reads: its layout is clean)
    seen.remember(column.clientHeight, othersHeight());
    return { height: column.clientHeight - others - 16, shrink: doc.body.classList.contains('projector') };
  };
  // Whether the column is scrolled, kept by its scroll events (read there, layout is clean).
  let columnScrolled = false;
  column?.addEventListener(
    'scroll',
    () => {
      columnScrolled = column.scrollTop > 0;
    },
    { passive: true },
  );
  if (column) {
    // in the next frame: a fit inside the observer's callback is a "ResizeObserver loop" error
    let frame = 0;
    const observer = new ResizeObserver(() => {
      if (!seen.changed(column.clientHeight, othersHeight()) || frame !== 0) return;
      frame = requestAnimationFrame(() => {
        frame = 0;
        typeset.get(shownStep.last(0) ?? -1)?.fit();
      });
    });
    observer.observe(column);
    for (const c of others) observer.observe(c);
  }

  /**
   * Typeset step n's maths and its spoken twin, off the page: a step's first showing then only
   * puts them in and fits them (typesetting a step took tens of ms of the clicker's frame).
   */
  const build = (n: number) => {
    if (n <= 0 || typeset.has(n)) return;
    const el = doc.createElement('div');
    typeset.set(
      n,
      createTexPanel(el, lessonStepTex(n), () => room(el)),
    );
    spoken.set(n, createSpeechPanel(doc.createElement('div'), lessonStepSpeech(n), invalidate));
  };
  // The step a clicker goes to next is typeset while the lecturer talks (when the page is idle):
  // the step after the one shown when the idle time comes.
  let aheadIdle = 0;
  const typesetAhead = () => {
    if (aheadIdle !== 0) return;
    const run = () => {
      aheadIdle = 0;
      const next = stepAfter(shownStep.last(0) ?? 0, 1);
      build(next);
      ahead(next); // what other panels typeset for it (panels.ts: another basis's)
      // and the code of a workspace it shows that has not loaded yet (panelChunks.ts): its first
      // showing then builds the panel in the key's frame instead of "Loading…" and a later frame
      if (next > 0 && stepWorkspace(lessonOf(next).id, stepAt(next).focus) === 'derivatives')
        void derivativesChunk.load().catch(() => {}); // a failure is retried when the panel shows
    };
    aheadIdle =
      typeof requestIdleCallback === 'function'
        ? requestIdleCallback(run, { timeout: 2000 })
        : window.setTimeout(run, 200);
  };

  const shownStep = createMemo<[number]>();
  return {
    update(state) {
      const n = state.step;
      const changed = shownStep.changed(n);
      if (changed) {
        const step = stepAt(n);
        patchText(indicator, stepLabel(n));
        patchText(title, step.title);
        patchText(say, step.say);
        prev.disabled = n <= 1;
        next.disabled = n >= LAST_STEP;
        // A lesson's last step leads on to the next lesson.
        const following = n > 0 && n === lessonOf(n).last ? LESSONS.find((l) => l.first === n + 1) : undefined;
        patchText(next, n === 0 ? 'Start the lecture ▶' : following ? `Next: ${following.title} ▶` : 'Next ▶');
        explore.hidden = n === 0;
        reset.hidden = n === 0;
        paramsHost.hidden = step.ruleControl !== true;
        // the steps after this one need the lessons' maths (the first step's is Explore's)
        if (n > 0) prefetchLessonTex();
        build(n);
        const tex = typeset.get(n)?.element;
        if (tex && !tex.isConnected) host.appendChild(tex);
        const sentences = spoken.get(n)?.element;
        if (sentences && !sentences.isConnected) speechHost.appendChild(sentences);
        for (const [k, p] of typeset) setHidden(p.element, k !== n);
        for (const [k, p] of spoken) setHidden(p.element, k !== n);
        read.hidden = n === 0;
        announce.textContent = '';
        app.classList.toggle('lecture', n > 0);
        app.dataset.step = String(n);
        const focus: readonly PanelId[] = step.focus;
        for (const p of panels) {
          const id = p.dataset.panel as PanelId;
          p.classList.toggle('is-focus', n > 0 && focus.includes(id));
          p.classList.toggle('is-dim', n > 0 && !focus.includes(id));
        }
        // A new step starts at the top of the side column (its title and maths), its maths as
        // large as the column's free room allows.
        // (only when it is scrolled: scrollTo lays the page out first, a forced layout per step)
        if (column && columnScrolled) column.scrollTo({ top: 0 });
        typesetAhead();
      }
      typeset.get(n)?.update(state);
      // Fitted with its numbers in (a step typeset ahead has none yet), once, after the rest of
      // the frame's panels (a workspace built in this frame changes the room): a microtask.
      if (changed)
        queueMicrotask(() => {
          if (shownStep.last(0) === n) typeset.get(n)?.fit();
        });
      spoken.get(n)?.update(state);
      if (!paramsHost.hidden) params.update(state.scene.spline.rule);
    },
  };
}
