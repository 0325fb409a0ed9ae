/**
 * Another basis's panels typeset ahead (ui/panels/basisPanels.ts `prepare`): the bases lesson's
 * clicker goes from a Hermite step to the Bézier one, whose matrix form, coefficients and forms
 * grid KaTeX typeset in that key's frame (~80 ms, docs/performance.md "The clicker"). Prepared at
 * an idle moment before, the step's update puts them in place and typesets nothing. KaTeX's
 * `render` is counted by a spy on the module the panels use.
 */
import katex from 'katex';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { registeredChoice } from '../../src/model/bases/basisChoice';
import { stepNumber } from '../../src/model/lessons/lecture';
import type { AppState } from '../../src/model/state/intents';
import { DEFAULT_GEOMETRY, lectureScene } from '../../src/model/state/scene';
import { initialState, reduce } from '../../src/model/state/store';
import { katexReady } from '../../src/ui/kit/texPanel';
import { type BasisPanelsShown, createBasisPanels, lecturePairs } from '../../src/ui/panels/basisPanels';
import { mountApp, settleApp } from './appHarness';

let app: ReturnType<typeof mountApp> | null = null;
afterEach(() => {
  vi.restoreAllMocks();
  app?.dispose();
  app = null;
  document.body.replaceChildren();
});

const ALL: BasisPanelsShown = {
  matrix: true,
  matrixInView: true,
  coef: true,
  coefInView: true,
  forms: true,
  formsInView: true,
};

function mount() {
  const host = () => document.body.appendChild(document.createElement('div'));
  const hosts = {
    matrixTex: host(),
    matrixText: host(),
    coefTex: host(),
    coefText: host(),
    formsTex: host(),
    formsText: host(),
  };
  const panels = createBasisPanels(
    hosts,
    () => {},
    lecturePairs(hosts, () => {}),
  );
  return { hosts, panels };
}

const atStep = (id: string): AppState => {
  const n = stepNumber(id);
  if (n === undefined) throw new Error(`no step ${id}`);
  return reduce(initialState(lectureScene(DEFAULT_GEOMETRY, 0.5, 'hermite')), { type: 'setStep', step: n });
};

/** Wait until KaTeX has loaded (a panel typeset before it puts its maths in when it comes). */
async function katexLoaded(): Promise<void> {
  const { panels } = mount();
  panels.prepare(registeredChoice('bspline'), 'lecture');
  await katexReady();
  document.body.replaceChildren();
}

/**
 * In the app (kept in `app`): the step before `id`, a few idle moments there (the typeset-ahead
 * runs in one, lecturePanel.ts), then the step change and its frame. KaTeX's renders during the
 * wait (`ahead`) and the TeX typeset in the change.
 */
async function stepAfterIdle(id: string): Promise<{ ahead: number; typeset: string[] }> {
  await katexLoaded();
  const a = mountApp();
  app = a;
  const n = stepNumber(id) ?? 0;
  expect(n, id).toBeGreaterThan(1);
  const render = vi.spyOn(katex, 'render');
  a.store.dispatch({ type: 'setStep', step: n - 1 });
  await settleApp(a);
  for (let i = 0; i < 4; i++) await new Promise((r) => requestIdleCallback(r, { timeout: 2000 }));
  const ahead = render.mock.calls.length;
  render.mockClear();
  a.store.dispatch({ type: 'setStep', step: n });
  a.drawNow();
  return { ahead, typeset: render.mock.calls.map((c) => String(c[0]).slice(0, 60)) };
}

describe('another basis’s panels typeset ahead', () => {
  it('the Bézier step after prepare: its panels in place, the numbers patched, and KaTeX runs for none of them', async () => {
    await katexLoaded();
    const { hosts, panels } = mount();
    const before = atStep('other-bases');
    const bezier = atStep('bezier');
    expect(bezier.scene.basis.id).toBe('bezier');
    panels.update(before, 'lecture', true, ALL);
    const render = vi.spyOn(katex, 'render');
    panels.prepare(bezier.scene.basis, 'lecture');
    const typesetAhead = render.mock.calls.length;
    expect(typesetAhead, 'the matrix form, the coefficients and the forms grid').toBeGreaterThanOrEqual(3);
    render.mockClear();
    panels.update(bezier, 'lecture', true, ALL);
    expect(render, 'nothing typeset in the step’s own frame').not.toHaveBeenCalled();
    for (const h of [hosts.matrixTex, hosts.coefTex, hosts.formsTex])
      expect(h.querySelector('div:not([hidden]) .katex'), 'typeset maths shown').not.toBeNull();
    // the live numbers are the step's: the Bézier P1 of the default curve, p0 + p′0/3
    expect(hosts.matrixText.textContent).toContain('Bézier');
  });

  it('without prepare the same update typesets them (the spy sees KaTeX)', async () => {
    await katexLoaded();
    const { panels } = mount();
    panels.update(atStep('other-bases'), 'lecture', true, ALL);
    const render = vi.spyOn(katex, 'render');
    panels.update(atStep('bezier'), 'lecture', true, ALL);
    expect(render.mock.calls.length).toBeGreaterThanOrEqual(3);
  });

  it('a prepared basis the clicker does not go to is dropped for the next one, and the one shown is never prepared again', async () => {
    await katexLoaded();
    const { panels } = mount();
    const bezier = atStep('bezier');
    panels.update(bezier, 'lecture', true, ALL);
    const render = vi.spyOn(katex, 'render');
    panels.prepare(bezier.scene.basis, 'lecture');
    expect(render, 'the shown basis').not.toHaveBeenCalled();
    panels.prepare(registeredChoice('bspline'), 'lecture');
    panels.prepare(registeredChoice('catmull-rom'), 'lecture');
    render.mockClear();
    const cr = atStep('catmull-rom');
    panels.update(cr, 'lecture', true, ALL);
    expect(render, 'the last prepared is used').not.toHaveBeenCalled();
  });

  it('in the app: on the step before the Bézier one, the idle moment typesets its panels, and the step change typesets nothing', async () => {
    const { ahead, typeset } = await stepAfterIdle('bezier');
    expect(ahead, 'the Bézier panels typeset ahead').toBeGreaterThanOrEqual(3);
    // the step's own maths was typeset ahead too (lecturePanel.ts): nothing is left for the key's frame
    expect(typeset, 'typeset in the step change').toEqual([]);
    expect(
      document.querySelector('#matrix-tex div:not([hidden]) .katex'),
      'the Bézier matrix form shown',
    ).not.toBeNull();
  });

  it('in the app: on the step before "Type your own matrix", its typed M (the current matrix) is typeset ahead, and the step change typesets nothing', async () => {
    // (the wait on the step before typesets that step's own Catmull-Rom panels too: only the change is counted)
    const { typeset } = await stepAfterIdle('custom-matrix');
    expect(app?.store.state.scene.basis.id).toBe('custom');
    expect(typeset, 'typeset in the step change').toEqual([]);
    expect(
      document.querySelector('#matrix-tex div:not([hidden]) .katex'),
      'the typed matrix’s form shown',
    ).not.toBeNull();
  });
});
