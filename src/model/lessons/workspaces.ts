/**
 * The side column's workspaces: it shows one at a time, chosen from a tab bar (docs/links.md:
 * `view=`). A workspace is the panels one purpose needs and nothing else; a lecture step shows
 * its own workspace (the one holding the panels it focuses), Explore the one the user chose.
 */

import type { Scene } from '../state/scene';
import type { LessonId, PanelId } from './lessonStep';
import type { WorkspaceId } from './workspaceId';

export type { WorkspaceId } from './workspaceId';

/** A panel of the side column (each is one section of index.html). */
export type SidePanel =
  | 'tools'
  | 'matrix'
  | 'coef'
  | 'spline'
  | 'bases'
  | 'custom'
  | 'forms'
  | 'shader'
  // de Casteljau's construction (casteljauPanel.ts)
  | 'casteljau'
  | 'derivatives';

/** One workspace: its link name, its tab's label and the panels it holds, in the page's order. */
export interface Workspace {
  readonly id: WorkspaceId;
  readonly label: string;
  readonly panels: readonly SidePanel[];
}

/**
 * The workspaces, in the tab bar's order. Presets and exercises (one short panel, two menus) sit
 * above the matrix form, so both are on the first screen; they change the curve the matrix shows
 * (the splines exercises too). Every workspace's column stays within two
 * screens at 1366×768, which is why the four forms (the tallest panel) are a workspace of their
 * own beside the Bases one (choose a basis or type M).
 */
export const WORKSPACES: readonly Workspace[] = [
  { id: 'hermite', label: 'Hermite', panels: ['tools', 'matrix', 'coef'] },
  { id: 'spline', label: 'Spline', panels: ['spline', 'tools', 'matrix'] },
  { id: 'bases', label: 'Bases', panels: ['bases', 'casteljau', 'custom'] },
  { id: 'forms', label: 'Forms', panels: ['forms'] },
  { id: 'shader', label: 'Shader', panels: ['shader'] },
  // the derivative views (docs/derivatives.md)
  { id: 'derivatives', label: 'Derivatives', panels: ['derivatives'] },
];

/** Every workspace id, in the tab bar's order (the `view=` link key takes these). */
export const WORKSPACE_IDS: readonly WorkspaceId[] = WORKSPACES.map((w) => w.id);

/** Explore's workspace when nothing asks for another. */
export const DEFAULT_WORKSPACE: WorkspaceId = 'hermite';

/** The workspace called `id` (the default one for an id that is none). */
export const workspaceById = (id: WorkspaceId): Workspace =>
  WORKSPACES.find((w) => w.id === id) ?? (WORKSPACES[0] as Workspace);

/** Lesson steps' panel ids that live in the side column, as the side column names them. */
const STEP_PANELS: Partial<Record<PanelId, SidePanel>> = {
  matrix: 'matrix',
  coef: 'coef',
  bases: 'bases',
  custom: 'custom',
  forms: 'forms',
  shader: 'shader',
  derivatives: 'derivatives',
};

/** Each lesson's own workspace, for steps that focus no side panel. */
const LESSON_WORKSPACE: Record<LessonId, WorkspaceId> = { hermite: 'hermite', splines: 'spline', bases: 'bases' };

/**
 * A lesson step's workspace: the first one holding every side panel the step focuses, else its
 * lesson's.
 */
export function stepWorkspace(lesson: LessonId, focus: readonly PanelId[]): WorkspaceId {
  const wanted = focus.flatMap((p) => {
    const side = STEP_PANELS[p];
    return side ? [side] : [];
  });
  if (wanted.length === 0) return LESSON_WORKSPACE[lesson];
  const home = WORKSPACES.find((w) => wanted.every((p) => w.panels.includes(p)));
  return home?.id ?? LESSON_WORKSPACE[lesson];
}

/**
 * The workspace a scene opens in when no link names one: anything but the lecture's segment (two
 * knots, hand-drawn tangents, open) is a spline, so its controls show; a segment in another
 * basis opens where that basis is chosen.
 */
export function defaultWorkspaceFor(scene: Pick<Scene, 'spline' | 'basis'>): WorkspaceId {
  const s = scene.spline;
  if (s.knots.length > 2 || s.closed || s.rule.kind !== 'manual') return 'spline';
  return scene.basis.id === 'hermite' ? DEFAULT_WORKSPACE : 'bases';
}

/**
 * The side panels shown for workspace `id`; in a lecture step (`inStep`) the spline and de
 * Casteljau panels stay hidden (the steps are the lecture's two knots; the step's maths carries the rest), and in
 * linear mode (`hermite` false) the coefficients A–D, which belong to the cubic.
 */
export function shownPanels(id: WorkspaceId, inStep: boolean, hermite: boolean): readonly SidePanel[] {
  // de Casteljau's panel too: a step's TeX carries its construction (casteljauLesson.ts)
  return workspaceById(id).panels.filter(
    (p) => !(inStep && (p === 'spline' || p === 'casteljau')) && (hermite || p !== 'coef'),
  );
}
