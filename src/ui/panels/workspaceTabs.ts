/**
 * The side column's tab bar (the WAI-ARIA tabs pattern, automatic activation): one tab per
 * workspace (model/lessons/workspaces.ts), ←/→ (and ↑/↓) move between tabs as on a slider,
 * Home/End to the ends; PageDown/PageUp still step the lecture (keyboard.ts). The panels a
 * workspace does not hold are `hidden`, so they are not laid out at all; a lecture step shows its
 * own workspace (style.css hides the bar there), an embed the panels its link names (embedView.ts).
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
  derivatives: 'derivatives-panel',
};

/** The workspace on screen: a step's own, else the one chosen in Explore. */
export const workspaceShown = (state: AppState): WorkspaceId =>
  state.step > 0 ? stepWorkspace(lessonOf(state.step).id, stepAt(state.step).focus) : state.workspace;

/** The tab bar. */
export interface WorkspaceTabs {
  update(state: AppState): void;
}

/** Build the tabs into #workspace-tabs and bind them. */
export function createWorkspaceTabs(doc: Document, store: Store): WorkspaceTabs {
  const bar = byId(doc, 'workspace-tabs', HTMLElement);
  const panel = byId(doc, 'workspace', HTMLElement);
  const sections = Object.entries(PANEL_ELEMENT).map(([id, el]) => ({
    id: id as SidePanel,
    el: byId(doc, el, HTMLElement),
  }));
  const tabs = WORKSPACES.map((w) =>
    h(
      'button',
      { type: 'button', role: 'tab', class: 'workspace-tab', id: `tab-${w.id}`, 'aria-controls': 'workspace' },
      w.label,
    ),
  );
  bar.append(...tabs);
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
      for (const { id: p, el } of sections) el.hidden = !embed && !on.includes(p);
      WORKSPACES.forEach((w, i) => {
        const tab = tabs[i];
        if (!tab) return;
        const selected = w.id === id;
        tab.setAttribute('aria-selected', String(selected));
        tab.tabIndex = selected ? 0 : -1;
        if (selected) panel.setAttribute('aria-labelledby', tab.id);
      });
      panel.dataset.workspace = id;
    },
  };
}
