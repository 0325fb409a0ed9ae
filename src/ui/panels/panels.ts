/** All DOM panels, updated together once per frame from the state. */

import { fitView, type View } from '../../math/space';
import type { DisplayList } from '../../model/display/display';
import { stepAt } from '../../model/lessons/lecture';
import { lerpSpeech } from '../../model/lessons/lectureSpeech';
import { lerpTex } from '../../model/lessons/lectureTex';
import { segmentName } from '../../model/spline/splineText';
import type { AppState } from '../../model/state/intents';
import { otherBasis, sceneSegmentCount, segmentIndex, WORLD_FRAME } from '../../model/state/scene';
import { type Store, stepBasisChoice } from '../../model/state/store';
import { createCanvasLabels } from '../canvas/canvasLabels';
import { createCanvasName } from '../canvas/canvasName';
import { createHandleControls } from '../canvas/handleControls';
import { byId, patchText, setHidden } from '../kit/dom';
import { lazyPanel } from '../kit/lazy';
import { attachMenuButton } from '../kit/menuButton';
import type { Notice } from '../kit/notice';
import { createOnScreen } from '../kit/onScreen';
import { createSpeechPanel } from '../kit/speechPanel';
import { createTexPanel } from '../kit/texPanel';
import { createBasisPlot } from '../plots/basisPlot';
import { createCoordPlot } from '../plots/coordPlot';
import { attachFigureExport } from '../session/figureExport';
import type { SafeStorage } from '../session/storage';
import { createToolsPanel, type ToolsPanel } from '../session/toolsPanel';
import { createBasisPanel } from './basisPanel';
import { type BasisPanelsShown, createBasisPanels, lecturePairs } from './basisPanels';
import { createCasteljauPanel } from './casteljauPanel';
import { createCoordsPanel } from './coordsPanel';
import { createCustomMatrix } from './customMatrix';
import { createDotsControls } from './dotsControls';
import { createLecturePanel } from './lecturePanel';
import { derivativesChunk, shaderChunk, splineChunk } from './panelChunks';
import type { ShaderExercisePanel } from './shaderExercisePanel';
import { createToolbar } from './toolbar';
import { createWorkspaceTabs } from './workspaceTabs';

/** The parts of an update, in order (the bench times each; see PanelsObserver). */
export const PANEL_PARTS = [
  'toolbar',
  'basis plot',
  'coord plot',
  'table',
  'handles',
  'TeX + lecture + tools',
] as const;

/**
 * The panels whose per-frame work depends on being on screen: a section of a workspace not shown
 * does none, and the plots and typeset maths scrolled out of view are not repainted (each catches
 * up when it shows; docs/performance.md, "Only what is on screen").
 */
export const GATED_PANELS = [
  'basis plot',
  'coord plot',
  'matrix',
  'coef',
  'forms',
  'tools',
  'bases',
  'custom',
] as const;

/** One of GATED_PANELS. */
export type GatedPanel = (typeof GATED_PANELS)[number];

/**
 * Told where each update has got to, so timing can be attached from outside (the bench's frame
 * recorder, app/frameRecorder.ts); the panels themselves keep no clocks.
 */
export interface PanelsObserver {
  /** Part `part` of PANEL_PARTS starts now; `PANEL_PARTS.length`: the update is done. */
  part(part: number): void;
  /** This update asked `panel` to do its work (`ran`), or skipped it because it is not on screen. */
  gated?(panel: GatedPanel, ran: boolean): void;
  /** This update's `panel` did work (`worked`), or found its inputs those of its last frame (tests/perf). */
  memo?(panel: MemoPanel, worked: boolean): void;
}

/** The panels memoised on their inputs as a whole: a frame with nothing new for them does no work. */
export type MemoPanel = 'casteljau' | 'derivatives';

/** The panels. */
export interface Panels {
  /** Update every panel for `state`; `list` is the frame's display list (what the canvas draws). */
  update(state: AppState, view: View, list: DisplayList): void;
  /** Watch every update's parts (null: stop). */
  observe(observer: PanelsObserver | null): void;
  /** The exercise tools (their verdict, for the embed). */
  readonly tools: ToolsPanel;
  /** The shader exercise (its verdict, for tests). */
  readonly shaderExercise: ShaderExercisePanel;
  /** The plots' label boxes in page (client) CSS px, for tests that prove no two labels overlap. */
  labelBoxes(): { text: string; left: number; top: number; width: number; height: number }[];
  /** Each plot's label size and thinnest curve stroke, CSS px (projector legibility tests). */
  plotStyles(): { name: string; shown: boolean; fontPx: number; strokePx: number }[];
  /** The coordinate plot's x(t) and y(t) rectangles in page (client) CSS px (layout tests: each strip's usable height). */
  coordAreas(): { left: number; top: number; width: number; height: number }[];
}

/** Build every panel on index.html's markup. */
export function createPanels(
  doc: Document,
  store: Store,
  /**
   * `canvas`: the canvas on screen (GL or the Canvas 2D fallback), for PNG export; `gl`: the WebGL2
   * context while the GPU view draws (the shader exercise runs there); `storage`: where the shader
   * exercise keeps its text (null: not kept).
   */
  hooks: {
    onCommit?(): void;
    invalidate?(): void;
    notice: Notice;
    canvas: () => HTMLCanvasElement;
    gl?: () => WebGL2RenderingContext | null;
    storage?: SafeStorage | null;
  },
): Panels {
  const invalidate = () => hooks.invalidate?.();
  const toolbar = createToolbar(doc, store);
  const basisCanvas = byId(doc, 'basis-plot', HTMLCanvasElement);
  const coordCanvas = byId(doc, 'coord-plot', HTMLCanvasElement);
  const basisPlot = createBasisPlot(basisCanvas, store, invalidate);
  const coordPlot = createCoordPlot(coordCanvas, store, invalidate);
  // the thinnest curve each plot draws, in units of its stroke scale (see basisPlot, coordPlot)
  const plots = [
    { name: 'basis', plot: basisPlot, canvas: basisCanvas, thinnest: 3 },
    { name: 'coordinate', plot: coordPlot, canvas: coordCanvas, thinnest: 2.5 },
  ];
  const coords = createCoordsPanel(
    byId(doc, 'coords', HTMLTableElement).tBodies[0] ?? doc.createElement('tbody'),
    byId(doc, 'coords-error', HTMLElement),
    store,
    hooks,
  );
  const handles = createHandleControls(byId(doc, 'handles', HTMLElement), store, {
    onEnter: (id) => coords.focus(id),
    onNudge: () => hooks.onCommit?.(),
  });
  const matrixHost = byId(doc, 'matrix-tex', HTMLElement);
  const coefPanel = byId(doc, 'coef-panel', HTMLElement);
  // The same equations as sentences for screen readers (the typeset maths is aria-hidden).
  const matrixText = byId(doc, 'matrix-text', HTMLElement);
  const texHosts = {
    matrixTex: matrixHost,
    matrixText,
    coefTex: byId(doc, 'coef-tex', HTMLElement),
    coefText: byId(doc, 'coef-text', HTMLElement),
  };
  // The lecture's Hermite panels, and the other bases' (typeset per basis and convention).
  const lecturePanels = lecturePairs(texHosts, invalidate);
  const lerp = createTexPanel(doc.createElement('div'), lerpTex());
  matrixHost.append(lerp.element);
  const lerpSpeechPanel = createSpeechPanel(matrixText.appendChild(doc.createElement('div')), lerpSpeech(), invalidate);
  const bases = createBasisPanels(
    { ...texHosts, formsTex: byId(doc, 'forms-tex', HTMLElement), formsText: byId(doc, 'forms-text', HTMLElement) },
    invalidate,
    lecturePanels,
  );
  const basisPanel = createBasisPanel(doc, store, invalidate);
  const customMatrix = createCustomMatrix(
    byId(doc, 'custom-grid', HTMLElement),
    byId(doc, 'custom-error', HTMLElement),
    store,
  );
  const coefSame = byId(doc, 'coef-same', HTMLElement);
  const matrixTitle = byId(doc, 'matrix-title', HTMLElement);
  const note = byId(doc, 'scale-note', HTMLElement);
  const canvasLabels = createCanvasLabels(
    byId(doc, 'canvas-labels', HTMLElement),
    note,
    doc.querySelector<HTMLElement>('.viewbar') ?? doc.createElement('div'),
    invalidate,
  );
  // The clicker's next step in another basis (the bases lesson): its panels typeset ahead with
  // the step's own maths — for "Type your own matrix" ('custom') the current M typed, as the step
  // will show it (store.ts stepBasisChoice); a matrix typed before the key is typeset then.
  const lecture = createLecturePanel(doc, store, invalidate, hooks.notice, (next) => {
    const choice = stepBasisChoice(store.state.scene, stepAt(next).basis);
    if (choice && choice.id !== 'hermite') bases.prepare(choice, basisPanel.convention);
  });
  // de Casteljau's construction: its toggles, its list and its canvas labels (Bases workspace)
  const casteljau = createCasteljauPanel(doc, store, invalidate, hooks.notice);
  // A spline's segment under u, named where the panels teach one segment; its G rows coloured by
  // the knot they come from (style.css: .by-knot). One segment keeps the lecture's look.
  const segmentNotes = [byId(doc, 'matrix-segment', HTMLElement), byId(doc, 'coef-segment', HTMLElement)];
  const side = byId(doc, 'panels', HTMLElement);
  const basisTitle = byId(doc, 'basis-title', HTMLElement);
  const basisSegment = doc.createElement('span');
  basisSegment.className = 'plot__segment';
  basisTitle.append(basisSegment);
  let namedSegment = '';
  const nameSegment = (state: AppState) => {
    const n = sceneSegmentCount(state.scene);
    const i = segmentIndex(state.scene);
    const key = `${n}|${i}|${state.scene.spline.knots.length}`;
    if (key === namedSegment) return;
    namedSegment = key;
    const which = n > 1 ? segmentName(i, state.scene.spline.knots.length) : '';
    for (const el of segmentNotes) {
      setHidden(el, n <= 1);
      patchText(
        el,
        n > 1
          ? `${which[0]?.toUpperCase()}${which.slice(1)}: p0, p′0 from knot ${i}; p1, p′1 from knot ${(i + 1) % state.scene.spline.knots.length}`
          : '',
      );
    }
    patchText(basisSegment, n > 1 ? ` · ${which}` : '');
    side.classList.toggle('by-knot', n > 1);
    side.classList.toggle('by-knot--odd', n > 1 && i % 2 === 1);
  };
  // Click any coordinate of G in the typeset maths to type its exact value.
  byId(doc, 'panels', HTMLElement).addEventListener('click', (e) => {
    const target = e.target instanceof Element ? e.target.closest('[data-edit]') : null;
    const [key, axis] = (target?.getAttribute('data-edit') ?? '').split('.');
    if (key === 'p0' || key === 'p1' || key === 'dp0' || key === 'dp1') coords.focus(key, axis === 'y' ? 1 : 0);
  });
  // The figures are drawn in the view of the last frame (the lecture's until the first one).
  let lastView: View = fitView(WORLD_FRAME, 960, 640, 1);
  const tools = createToolsPanel(
    doc,
    store,
    hooks.canvas,
    hooks.notice,
    () => lastView,
    () => {
      basisPlot.update(store.state);
      coordPlot.update(store.state);
    },
  );
  const workspaces = createWorkspaceTabs(doc, store);
  attachMenuButton(byId(doc, 'export-button', HTMLButtonElement), byId(doc, 'export-menu', HTMLElement));
  // The Spline, Shader and Derivatives workspaces' code loads when each first shows (panelChunks.ts).
  const splineSection = byId(doc, 'spline-panel', HTMLElement);
  const spline = lazyPanel(
    splineChunk,
    splineSection,
    (m) => m.createSplinePanel(doc, store, hooks.notice, invalidate),
    invalidate,
  );
  // The live vertex shader and its exercise: shown in Explore and in steps that focus 'shader'
  // (lecturePanel sets is-dim), or in an embed that asks for it (embedView sets is-embedded).
  const shaderPanel = byId(doc, 'shader-panel', HTMLElement);
  const shader = lazyPanel(
    shaderChunk,
    shaderPanel,
    (m) =>
      m.createShaderWorkspace(doc, store, side, {
        gl: hooks.gl ?? (() => null),
        storage: hooks.storage ?? null,
        invalidate,
      }),
    invalidate,
  );
  // What tests and the app hold of the exercise, before and after its chunk has arrived.
  const shaderExercise: ShaderExercisePanel = {
    update: (state, view, shown) => shader.panel?.exercise.update(state, view, shown),
    check: () => shader.want()?.exercise.check(),
    get verdict() {
      return shader.panel?.exercise.verdict ?? '';
    },
    dispose: () => shader.panel?.exercise.dispose(),
  };
  const shaderShown = () =>
    doc.body.classList.contains('embed')
      ? shaderPanel.classList.contains('is-embedded')
      : !shaderPanel.hidden && !shaderPanel.classList.contains('is-dim');
  attachFigureExport(doc, store, hooks.notice, () => lastView);
  let observer: PanelsObserver | null = null;
  const canvasName = createCanvasName(doc);
  // What is on screen: the workspace's sections (workspaceTabs.ts sets \`hidden\`, in this frame)
  // and, among those, what is scrolled into view (an observer, reported after layout).
  const section = (id: string) => byId(doc, id, HTMLElement);
  const matrixSection = section('matrix-panel');
  const formsSection = section('forms-panel');
  const toolsSection = section('tools-panel');
  const basesSection = section('basis-panel');
  const customSection = section('custom-panel');
  const scrolled = createOnScreen(invalidate);
  for (const el of [basisCanvas, coordCanvas, matrixSection, coefPanel, formsSection]) scrolled.watch(el);
  const gate = (panel: GatedPanel, on: boolean): boolean => {
    observer?.gated?.(panel, on);
    return on;
  };
  // One object, refilled each frame (no allocation per frame).
  const basisShown: BasisPanelsShown = {
    matrix: true,
    matrixInView: true,
    coef: true,
    coefInView: true,
    forms: true,
    formsInView: true,
  };
  const derivativesSection = section('derivatives-panel');
  const derivatives = lazyPanel(
    derivativesChunk,
    derivativesSection,
    (m) => m.createDerivativesPanel(doc, store, invalidate),
    invalidate,
  );
  const dotsControls = createDotsControls(doc, store, hooks.notice);

  return {
    update(state, view, list) {
      observer?.part(0);
      lastView = view;
      const hermite = state.scene.mode === 'hermite';
      // first: it decides which sections show, which the panels below skip the work of
      workspaces.update(state);
      toolbar.update(state);
      observer?.part(1);
      if (gate('basis plot', scrolled.shown(basisCanvas))) basisPlot.update(state);
      observer?.part(2);
      if (gate('coord plot', scrolled.shown(coordCanvas))) coordPlot.update(state);
      observer?.part(3);
      coords.update(state);
      observer?.part(4);
      handles.update(state, view);
      // before the labels, which lay themselves out around the note when it shows
      setHidden(note, !hermite || otherBasis(state.scene)); // no tangent arrows: linear, or another basis's rows
      canvasLabels.update(state, view, list);
      canvasName.update(state);
      const castWorked = casteljau.update(state); // called first: `observer?.` would skip its argument
      observer?.memo?.('casteljau', castWorked);
      observer?.part(5);
      setHidden(lerp.element, hermite);
      setHidden(lerpSpeechPanel.element, hermite);
      // else workspaceTabs.ts
      if (doc.body.classList.contains('embed'))
        setHidden(coefPanel, !hermite || !coefPanel.classList.contains('is-embedded'));
      const other = otherBasis(state.scene);
      setHidden(coefSame, !other);
      patchText(
        matrixTitle,
        !hermite
          ? 'Linear interpolation'
          : other
            ? `Matrix form and basis functions: ${state.scene.basis.name}`
            : 'Matrix form and basis functions',
      );
      if (gate('bases', !basesSection.hidden)) basisPanel.update(state);
      if (gate('custom', !customSection.hidden)) customMatrix.update(state);
      basisShown.matrix = !matrixSection.hidden;
      basisShown.matrixInView = gate('matrix', basisShown.matrix && scrolled.shown(matrixSection));
      basisShown.coef = !coefPanel.hidden;
      basisShown.coefInView = gate('coef', basisShown.coef && scrolled.shown(coefPanel));
      basisShown.forms = !formsSection.hidden;
      basisShown.formsInView = gate('forms', basisShown.forms && scrolled.shown(formsSection));
      bases.update(state, basisPanel.convention, hermite, basisShown);
      if (!hermite && basisShown.matrix) {
        if (basisShown.matrixInView) lerp.update(state);
        lerpSpeechPanel.update(state);
      }
      nameSegment(state);
      lecture.update(state);
      if (gate('tools', !toolsSection.hidden)) tools.update(state);
      // after workspaces.update, which hides the sections not shown: a hidden one loads nothing
      (splineSection.hidden ? spline.panel : spline.want())?.update(state);
      // after lecture.update: it sets the classes that say whether the panel shows
      const shaderOn = shaderShown();
      // a dimmed panel is on screen too, so its code is wanted (no blank panel)
      (shaderPanel.hidden && !shaderOn ? shader.panel : shader.want())?.update(state, view, shaderOn);
      // after workspaces.update: it skips its work while hidden
      const derivWorked = (derivativesSection.hidden ? derivatives.panel : derivatives.want())?.update(state) ?? false;
      observer?.memo?.('derivatives', derivWorked);
      dotsControls.update(state); // after workspaces.update too: Play's option shows with the workspace
      observer?.part(PANEL_PARTS.length);
    },
    observe(o) {
      observer = o;
    },
    tools,
    shaderExercise,
    labelBoxes() {
      return plots.flatMap(({ plot, canvas }) => {
        if (canvas.getClientRects().length === 0) return [];
        const r = canvas.getBoundingClientRect();
        return plot.labels.map((b) => ({ ...b, left: r.left + b.left, top: r.top + b.top }));
      });
    },
    coordAreas() {
      if (coordCanvas.getClientRects().length === 0) return [];
      const r = coordCanvas.getBoundingClientRect();
      return coordPlot.areas.map((a) => ({ ...a, left: r.left + a.left, top: r.top + a.top }));
    },
    plotStyles() {
      return plots.map(({ name, plot, canvas, thinnest }) => ({
        name,
        shown: canvas.getClientRects().length > 0,
        fontPx: plot.style.fontPx,
        strokePx: thinnest * plot.style.stroke,
      }));
    },
  };
}
