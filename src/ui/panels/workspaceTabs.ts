/**
 * The side column's tab bar (the WAI-ARIA tabs pattern, automatic activation): one tab per
 * workspace (model/lessons/workspaces.ts), ←/→ (and ↑/↓) move between tabs as on a slider,
 * Home/End to the ends; PageDown/PageUp still step the lecture (keyboard.ts). Each workspace is
 * one `tabpanel` (labelled by its tab, which controls it); a panel two workspaces share (the
 * tools, the matrix form) is moved into the one shown, in the page's order, and the panels it
 * does not hold are `hidden`, so they are not laid out at all. A lecture step shows its own
 * workspace (style.css hides the bar there), an embed the panels its link names (embedView.ts).
 */
import { lessonOf, stepAt } from '../../model/lessons/lecture';
import {
  type SidePanel,
  shownPanels,
  stepWorkspace,
  WORKSPACES,
  type WorkspaceId,
} from '../../model/lessons/workspaces';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId, h } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** Each side panel's section in index.html (ids tests and links rely on: never renamed). */
const PANEL_ELEMENT: Record<SidePanel, string> = {
  tools: 'tools-panel',
  matrix: 'matrix-panel',
  coef: 'coef-panel',
  spline: 'spline-panel',
  bases: 'basis-panel',
  custom: 'custom-panel',
  forms: 'forms-panel',
  shader: 'shader-panel',
  casteljau: 'casteljau-panel',
  derivatives: 'derivatives-panel',
};

/** The workspace on screen: a step's own, else the one chosen in Explore. */
export const workspaceShown = (state: AppState): WorkspaceId =>
  state.step > 0 ? stepWorkspace(lessonOf(state.step).id, stepAt(state.step).focus) : state.workspace;

/** Whether `el` takes focus from the keyboard by itself. */
const isFocusable = (el: HTMLElement): boolean =>
  el.matches(
    'a[href], button:not([disabled]), input:not([disabled]), select:not([disabled]), textarea, [tabindex="0"]',
  );

/** The tab bar. */
export interface WorkspaceTabs {
  update(state: AppState): void;
}

/** Build the tabs into #workspace-tabs and bind them. */
export function createWorkspaceTabs(doc: Document, store: Store): WorkspaceTabs {
  const bar = byId(doc, 'workspace-tabs', HTMLElement);
  const holder = byId(doc, 'workspace', HTMLElement);
  // In the page's order (index.html), which is every workspace's order too.
  const sections = Object.entries(PANEL_ELEMENT)
    .map(([id, el]) => ({ id: id as SidePanel, el: byId(doc, el, HTMLElement) }))
    .sort((a, b) => (a.el.compareDocumentPosition(b.el) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
  const tabs = WORKSPACES.map((w) =>
    h(
      'button',
      { type: 'button', role: 'tab', class: 'workspace-tab', id: `tab-${w.id}`, 'aria-controls': `workspace-${w.id}` },
      w.label,
    ),
  );
  bar.append(...tabs);
  const tabpanels = WORKSPACES.map((w) =>
    h('div', {
      role: 'tabpanel',
      class: 'workspace__panel',
      id: `workspace-${w.id}`,
      'aria-labelledby': `tab-${w.id}`,
    }),
  );
  for (const p of tabpanels) p.hidden = true;
  holder.append(...tabpanels);
  const choose = (i: number) => {
    const n = tabs.length;
    const k = ((i % n) + n) % n;
    const w = WORKSPACES[k];
    if (!w) return;
    tabs[k]?.focus();
    store.dispatch({ type: 'setWorkspace', workspace: w.id });
  };
  tabs.forEach((tab, i) => {
    tab.addEventListener('click', () => choose(i));
  });
  bar.addEventListener('keydown', (e) => {
    const at = tabs.indexOf(doc.activeElement as HTMLButtonElement);
    if (at < 0) return;
    const to =
      e.key === 'ArrowRight' || e.key === 'ArrowDown'
        ? at + 1
        : e.key === 'ArrowLeft' || e.key === 'ArrowUp'
          ? at - 1
          : e.key === 'Home'
            ? 0
            : e.key === 'End'
              ? tabs.length - 1
              : null;
    if (to === null) return;
    e.preventDefault();
    choose(to);
  });

  const shown = createMemo<[WorkspaceId, boolean, boolean, boolean]>();
  return {
    update(state) {
      const id = workspaceShown(state);
      // An embed shows the panels its link asks for, whatever the workspace (embedView.ts).
      const embed = doc.body.classList.contains('embed');
      const hermite = state.scene.mode === 'hermite';
      if (!shown.changed(id, state.step > 0, embed, hermite)) return;
      const on = shownPanels(id, state.step > 0, hermite);
      const k = WORKSPACES.findIndex((w) => w.id === id);
      const target = tabpanels[k];
      if (!target) return;
      // Every section lives in the panel on screen (hidden when it is not this workspace's), so
      // moving them never leaves one behind in a hidden panel, and an embed can show any of them.
      const focused = doc.activeElement;
      for (const { id: p, el } of sections) {
        // An embed shows the panels its link names (embedView.ts marks them is-embedded) and
        // hides the others, so the panels' gates (which read `hidden`) skip their work there too;
        // a section without data-panel (tools: an open exercise) is laid out by style.css.
        el.hidden = embed ? el.dataset.panel !== undefined && !el.classList.contains('is-embedded') : !on.includes(p);
        target.append(el);
      }
      // Moving a node blurs what had focus in it (a step change from the clicker, say): put it back.
      if (focused instanceof HTMLElement && focused !== doc.activeElement && target.contains(focused))
        focused.focus({ preventScroll: true });
      const first = target.querySelector<HTMLElement>('section:not([hidden]) > *');
      // The APG tabs pattern: a panel whose first content is not focusable takes the focus itself.
      target.tabIndex = first && isFocusable(first) ? -1 : 0;
      tabs.forEach((tab, i) => {
        const tabpanel = tabpanels[i];
        if (!tabpanel) return;
        const selected = i === k;
        tab.setAttribute('aria-selected', String(selected));
        tab.tabIndex = selected ? 0 : -1;
        tabpanel.hidden = !selected;
        if (!selected) tabpanel.removeAttribute('tabindex');
      });
      holder.dataset.workspace = id;
    },
  };
}
