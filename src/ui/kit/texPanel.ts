/**
 * KaTeX panels, typeset once; live numbers are patched into their slots (textContent only), so
 * nothing is re-typeset while dragging. Numbers use fixed decimals and U+2212; slot boxes have a
 * minimum width (CSS .hl-n / .hl-t) so the layout does not jitter. Explore's and the lessons' maths
 * was typeset at build time (docs/performance.md, "Maths typeset at build time"): Explore's table
 * (virtual:tex-table) is here, the lessons' is a chunk (lessonTexTable.ts) that TeX missing from
 * Explore's waits for; KaTeX itself is loaded only for TeX in neither table.
 */
import 'katex/dist/katex.min.css';
import TEX_TABLE, { lessonKeys } from 'virtual:tex-table';
import { basisAt, basisDerivativeAt, coefficientsInto, combine } from '../../math/hermite';
import { vec2, vec4 } from '../../math/vec';
import { formatNumber, MINUS } from '../../model/core/format';
import { TEX_OPTIONS, texKey } from '../../model/core/texKey';
import type { LectureTex, SlotValue } from '../../model/lessons/lectureTex';
import type { AppState } from '../../model/state/intents';
import { basisFor, type Scene, sceneSegment, sceneT } from '../../model/state/scene';
import { patchText } from './dom';
import { lessonTexTable } from './lessonTexTable';
import { createMemo } from './memo';
import { boxSlot } from './slotBox';
import { bestLayout, FILL_GROW, fitSize, layoutFit, MAX_GROW, mathsWidth, type Room } from './texFit';

/** A typeset panel with live slots. */
export interface TexPanel {
  readonly element: HTMLElement;
  update(state: AppState): void;
  /** Size the maths to its room again (after the layout around it changed). */
  fit(): void;
  /** Stop observing and remove the element (a panel replaced by another basis's). */
  dispose(): void;
}

// Per-frame scratch, shared by all panels (updates run one after another).
const row = vec4();
const basis = vec4();
const cx = vec4();
const cy = vec4();
const p = vec2();
const dp = vec2();
const dbasis = vec4();

// The scene the shared scratch was last computed for: several panels update in one frame.
let scratchScene: Scene | null = null;

function computeScratch(scene: Scene): void {
  if (scene === scratchScene) return;
  scratchScene = scene;
  const t = sceneT(scene);
  const m = basisFor(scene.mode);
  row[0] = t * t * t;
  row[1] = t * t;
  row[2] = t;
  row[3] = 1;
  basisAt(t, m, basis);
  combine(sceneSegment(scene), basis, p);
  combine(sceneSegment(scene), basisDerivativeAt(t, m, dbasis), dp);
  coefficientsInto(sceneSegment(scene), m, cx, cy);
}

function slotValue(v: SlotValue, state: AppState): number {
  const g = sceneSegment(state.scene);
  switch (v.kind) {
    case 'row':
      return row[v.i] ?? 0;
    case 'entry':
      return g[v.key][v.axis];
    case 'point':
      return p[v.axis];
    case 'tangent':
      return dp[v.axis];
    case 'basis':
      return basis[v.i] ?? 0;
    case 'coef':
      return (v.axis === 0 ? cx : cy)[v.i] ?? 0;
    case 't':
      return sceneT(state.scene);
    case 'live':
      return v.read(state);
  }
}

/** A slot quantity's current value (the spoken equations read the very numbers typeset). */
export function slotNumber(v: SlotValue, state: AppState): number {
  computeScratch(state.scene);
  return slotValue(v, state);
}

type Katex = typeof import('katex').default;
let katexModule: Katex | null = null;
let katexLoading: Promise<void> | null = null;
const waiting = new Set<() => void>();
const listeners = new Set<() => void>();
const failures = new Set<() => void>();

/**
 * KaTeX (~77 kB gzip) is its own chunk, loaded only when maths outside the build's table is to be
 * typeset (docs/performance.md, "Maths typeset at build time"): another basis, a typed matrix, a
 * spline formula. Each function waiting for it runs once when it has arrived.
 */
function loadKatex(): void {
  katexLoading ??= import('katex').then(
    (m) => {
      katexModule = m.default;
      for (const f of waiting) f();
      waiting.clear();
      for (const f of listeners) f();
    },
    (e: unknown) => {
      // A page that is being left aborts the chunk's fetch: that is no failure to report. A
      // document that has gone runs no more timers, so the report waits for one task.
      const left = (): boolean => {
        // kept to be asked again if the page comes back from the back-forward cache
        if (leaving) katexLoading = null;
        return leaving;
      };
      if (left()) return;
      // Firefox stops a page's loads when a navigation starts, before that page's pagehide:
      // wait a little for it, so an abort on the way out is not reported as a failure.
      setTimeout(() => {
        if (left()) return;
        // Never a blank panel: say what happened; the numbers stay in the readouts and the table.
        console.error('Hermite Lab: KaTeX failed to load', e);
        for (const f of failures) f();
      }, FAILURE_REPORT_MS);
    },
  );
}

/** How long a failed KaTeX load waits to be reported (ms): the page may be on its way out. */
const FAILURE_REPORT_MS = 1500;
let leaving = false;
if (typeof window !== 'undefined') {
  // beforeunload comes when a navigation starts (before its loads are stopped); if the page is
  // still here a while later the navigation did not happen after all.
  let stay = 0;
  window.addEventListener('beforeunload', () => {
    leaving = true;
    clearTimeout(stay);
    stay = window.setTimeout(() => {
      leaving = false;
    }, 2 * FAILURE_REPORT_MS);
  });
  window.addEventListener('pagehide', () => {
    clearTimeout(stay);
    leaving = true;
  });
  window.addEventListener('pageshow', () => {
    leaving = false;
    if (lessonWaiting.size > 0) loadLessons();
    if (waiting.size > 0) loadKatex();
  });
}

/** Run `f` once KaTeX has arrived, loading it if it is not on its way yet. */
function afterKatex(f: () => void): void {
  waiting.add(f);
  loadKatex();
}

// The lessons' table (lessonTexTable.ts): TeX it holds waits for it, so a lesson step shown before
// it has arrived never loads KaTeX; other TeX missing from Explore's asks for KaTeX at once.
const LESSON_KEYS = new Set(lessonKeys);
let lessonsLoading: Promise<void> | null = null;
let lessonsFailed = false;
const lessonWaiting = new Set<() => void>();

function loadLessons(): void {
  lessonsLoading ??= lessonTexTable.load().then(
    () => lessonsArrived(),
    (e: unknown) => {
      // a fetch aborted on the way out is asked again if the page comes back (bfcache)
      if (leaving) {
        lessonsLoading = null;
        return;
      }
      // Offline after an update, say: KaTeX typesets those steps instead (or its failure shows).
      console.warn("Hermite Lab: the lessons' typeset maths failed to load; KaTeX typesets it instead", e);
      lessonsFailed = true;
      lessonsArrived();
    },
  );
}

function lessonsArrived(): void {
  const fs = [...lessonWaiting];
  lessonWaiting.clear();
  for (const f of fs) f();
  for (const f of listeners) f();
}

/**
 * Run `f` once `tex`, which could not be typeset yet, can be: when the lessons' table has arrived
 * if it holds `tex`, else when KaTeX has.
 */
function afterMaths(tex: string, f: () => void): void {
  if (lessonTexTable.value === null && !lessonsFailed && LESSON_KEYS.has(texKey(tex))) {
    lessonWaiting.add(f);
    loadLessons();
  } else afterKatex(f);
}

/**
 * Run `f` every time maths that panels waited for arrives: the lessons' table or KaTeX (it never
 * loads either: the app redraws once maths was typeset late).
 */
export const onKatexLoaded = (f: () => void): void => {
  listeners.add(f);
};

/**
 * Resolves once no maths waits for the lessons' table or KaTeX: at once when every panel was
 * typeset from a table here, else once what they wait for has loaded (and they have typeset).
 */
export const katexReady = async (): Promise<void> => {
  await lessonsLoading;
  await katexLoading;
};

/** Whether KaTeX's chunk has been asked for (tests: the lecture never needs it). */
export const katexRequested = (): boolean => katexLoading !== null;

// Each table entry's markup parsed once, on first use: a step change or a refit that typesets
// again clones the parsed tree instead of parsing the HTML again.
const parsedTable = new Map<string, HTMLTemplateElement>();

/**
 * A fresh copy of the build's typesetting of `tex` for `doc` (null when neither Explore's table
 * nor the lessons', if it has arrived, has it). The markup is KaTeX's own for the app's own TeX,
 * made at build time: no user data is in it.
 */
export function tableTex(doc: Document, tex: string): DocumentFragment | null {
  const key = texKey(tex);
  let template = parsedTable.get(key);
  if (template === undefined) {
    const html = TEX_TABLE[key] ?? lessonTexTable.value?.[key];
    if (html === undefined) return null;
    template = doc.createElement('template');
    template.innerHTML = html;
    parsedTable.set(key, template);
  }
  return doc.importNode(template.content, true);
}

/**
 * Put the typeset `tex` into `host`: the build's rendering when a table has it, else KaTeX's
 * (once it is loaded). False while the lessons' table or KaTeX is still loading; the host is left
 * as it was.
 */
function renderTex(host: HTMLElement, tex: string): boolean {
  const fromTable = tableTex(host.ownerDocument, tex);
  if (fromTable !== null) {
    host.replaceChildren(fromTable);
    return true;
  }
  if (!katexModule) return false;
  katexModule.render(tex, host, TEX_OPTIONS);
  return true;
}

/** While KaTeX loads, the panel shows its TeX as text: never a blank panel or a half-typeset one. */
function showSource(host: HTMLElement, tex: string): void {
  host.replaceChildren(host.ownerDocument.createElement('code'));
  const code = host.firstElementChild;
  if (code) {
    code.className = 'tex-source';
    code.textContent = tex;
  }
}

/**
 * Typeset `tex` into `host` now, with the panels' options, and fit it to the host's width (the
 * spline panel's formula, typeset once per rule or knot). False when it needs the lessons' table
 * or KaTeX, still loading: the host shows the TeX as text meanwhile and `later` runs once that is
 * here (and may be told false again: the lessons' table lacked it, KaTeX is next).
 */
export function typesetInto(host: HTMLElement, tex: string, later: () => void): boolean {
  if (!renderTex(host, tex)) {
    showSource(host, tex);
    afterMaths(tex, later);
    return false;
  }
  fitSize(host);
  return true;
}

/** Fit typeset maths in `host` to its width again (its numbers grew, its column changed). */
export const fitToWidth = (host: HTMLElement): void => {
  fitSize(host);
};

// KaTeX's web fonts arrive after the first typesetting and change every width: each panel is
// told, and refits (in the next frame, or when it is shown again: panels in a hidden step or
// workspace are many, and each fit reads layout).
const refits = new Set<() => void>();
if (typeof document !== 'undefined' && document.fonts) {
  document.fonts.addEventListener('loadingdone', (e) => {
    // only KaTeX's own faces change the maths (the shader step's code font does not)
    const faces = (e as FontFaceSetLoadEvent).fontfaces;
    if (faces && !faces.some((f) => f.family.replace(/["']/g, '').startsWith('KaTeX'))) return;
    for (const f of refits) f();
  });
}

/**
 * Typeset `content` into `host` (from the build's table, else once KaTeX is loaded; its TeX as
 * text meanwhile) and patch its numbers. Given `room`
 * and a narrow layout, the fit shows whichever layout lets the maths be larger (re-typesetting
 * only when that changes: on a step's first fit, a resize, a web font's arrival).
 */
export function createTexPanel(host: HTMLElement, content: LectureTex, room?: () => Room): TexPanel {
  const layouts = content.narrow === undefined ? [content.tex] : [content.tex, content.narrow];
  let shown = 0;
  let ready = false; // typeset (from the build's table or by KaTeX)
  // Only the scene and the selected knot (the splines lesson's formulas) are on a TeX panel.
  const filled = createMemo<[Scene, number]>();
  let lastState: AppState | null = null; // what the numbers were filled from, for new slots
  // The host's width the last fit measured (CSS px): a resize notification of that same width
  // (the first one after the host is put in the page, already fitted) is no news.
  let fittedWidth = -1;
  // Refits run in the next frame, never inside the observer's callback: a refit changes layout,
  // and a change made there is a "ResizeObserver loop" error in WebKit and Chromium.
  let refitFrame = 0;
  const refitSoon = () => {
    if (refitFrame === 0)
      refitFrame = requestAnimationFrame(() => {
        refitFrame = 0;
        refit();
      });
  };
  const sized = new ResizeObserver(() => {
    const w = host.clientWidth;
    if (w > 0 && Math.abs(w - fittedWidth) > 0.5) refitSoon();
  });
  sized.observe(host);
  // The maths' own boxes change width when a web font arrives (or a number grows): refit then,
  // but not for the change a fit itself made, so this cannot loop. The width a fit left is read
  // here, in the observer's callback, where layout is clean (read at the end of the fit it was a
  // layout forced after the fit's writes): the first notification after a fit, in the fit's own
  // frame, adopts it; one frame later a notification is news again.
  let fitted = -1;
  let adopt = false;
  let adoptions = 0;
  /** The notifications of this frame are the fit's (or a new observation's) own: adopt them. */
  const adoptThisFrame = () => {
    adopt = true;
    const n = ++adoptions;
    requestAnimationFrame(() => {
      if (n === adoptions) adopt = false;
    });
  };
  const own = new ResizeObserver(() => {
    const w = mathsWidth(host);
    if (adopt) {
      fitted = w;
      return;
    }
    if (w > 0 && Math.abs(w - fitted) > 0.5) refitSoon();
  });
  let slots: { el: Element; slot: LectureTex['slots'][number]; last: number; chars: number }[] = [];
  let renders = 0; // typesettings so far: only the latest one's line boxes are watched

  /** Patch the slots' numbers; true when one grew longer than it has been (the fit may change). */
  const fill = (state: AppState): boolean => {
    computeScratch(state.scene);
    let longer = false;
    for (const entry of slots) {
      const { el, slot } = entry;
      const v = slotValue(slot.value, state);
      if (v === entry.last) continue; // unchanged numbers cost nothing
      entry.last = v;
      // A sign slot shows + or − for the |value| slot after it (−0.000 counts as +).
      const text =
        slot.digits < 0
          ? formatNumber(v, 3).startsWith(MINUS)
            ? MINUS
            : '+'
          : formatNumber(slot.abs ? Math.abs(v) : v, slot.digits);
      patchText(el, text);
      boxSlot(el, text);
      if (entry.chars > 0 && text.length > entry.chars) longer = true;
      entry.chars = Math.max(entry.chars, text.length);
    }
    return longer;
  };

  /**
   * Typeset layout `i` (both layouts hold the same slots) with the current numbers; false when
   * that needs the lessons' table or KaTeX, still loading (the host keeps what it showed).
   */
  const typesetLayout = (i: number): boolean => {
    const tex = layouts[i] ?? content.tex;
    if (!renderTex(host, tex)) {
      afterMaths(tex, refitSoon);
      return false;
    }
    shown = i;
    slots = content.slots.map((s) => {
      const el = host.querySelector(`[id="${s.id}"]`);
      if (!el) throw new Error(`Hermite Lab: TeX slot ${s.id} did not render`);
      // The placeholder "0.00" was typeset as separate glyph spans; one text node replaces them.
      el.textContent = '';
      // A coordinate of G can be clicked to type its exact value (see panels.ts).
      if (s.value.kind === 'entry') {
        el.setAttribute('data-edit', `${s.value.key}.${s.value.axis === 0 ? 'x' : 'y'}`);
        el.setAttribute('title', 'Click to type an exact value');
      }
      return { el, slot: s, last: Number.NaN, chars: 0 };
    });
    if (lastState) fill(lastState);
    own.disconnect();
    // Watched from the next frame: a layout chosen inside a resize callback must not add
    // observations to the loop delivering it ("ResizeObserver loop completed with undelivered
    // notifications"); the first notification then finds the fitted width and does nothing.
    const render = ++renders;
    requestAnimationFrame(() => {
      if (render !== renders) return;
      for (const b of host.querySelectorAll('.katex-display .katex-html > *')) own.observe(b);
      adoptThisFrame(); // a first observation notifies at once, with the width already fitted
    });
    return true;
  };

  const refit = () => {
    // Maths with a narrow layout was written to fill a projector's column (room that must not
    // scroll): there it may grow further and take either layout; elsewhere it keeps the wide one.
    const fill = layouts.length > 1 && room?.().shrink === true;
    const grow = fill ? FILL_GROW : MAX_GROW;
    if (ready && !fill && shown !== 0) typesetLayout(0);
    if (ready && room && fill && host.clientWidth > 0) {
      // how large each layout could be set here, and which fills the room best
      const before = shown;
      const fitsOf = layouts.map((_, i) => {
        if (i !== shown && !typesetLayout(i)) return null;
        return layoutFit(host, room, grow);
      });
      const best = bestLayout(fitsOf, before);
      if (best !== shown) typesetLayout(best);
    }
    fittedWidth = fitSize(host, room, grow);
    adoptThisFrame();
  };
  // A web font arrived. A panel inside a hidden element (another step's maths, a hidden
  // workspace's) has no layout to fit to: it forgets its fitted width instead, so its host's
  // resize notification when it is shown again refits it. (Refitting every panel in the event,
  // each a layout read after a write, laid the page out once per typeset step.)
  const fontArrived = () => {
    if (host.closest('[hidden]') !== null) fittedWidth = -1;
    else refitSoon();
  };
  refits.add(fontArrived);
  /** Typeset the wide layout and fit it; false while that waits for KaTeX. */
  const typeset = (): boolean => {
    if (!typesetLayout(0)) return false;
    ready = true;
    filled.forget(); // new slots: the next update must fill them
    refit();
    // Fonts this typesetting asks for arrive later: the `loadingdone` listener above refits then.
    // (Not `document.fonts.ready`: reading it lays out the whole page, a forced layout for every
    // panel made in a frame.)
    return true;
  };
  // Until the lessons' table (and, for TeX outside it, KaTeX) is here: its TeX as text.
  const typesetLater = () => {
    if (!typeset()) afterMaths(content.tex, typesetLater);
  };
  if (!typeset()) {
    showSource(host, content.tex);
    failures.add(() => {
      host.textContent =
        'The typeset maths could not be loaded; the live numbers are in the readouts and the Geometry table.';
    });
    afterMaths(content.tex, typesetLater);
  }
  return {
    element: host,
    fit: () => refit(),
    dispose() {
      sized.disconnect();
      own.disconnect();
      refits.delete(fontArrived);
      host.remove();
    },
    update(state) {
      if (!filled.changed(state.scene, state.selectedKnot)) return;
      lastState = state;
      // A number grew a digit (9.99 → 10.00): make the maths fit again (rare; reads layout).
      if (fill(state)) refit();
    },
  };
}
