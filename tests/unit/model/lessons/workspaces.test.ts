import { describe, expect, it } from 'vitest';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { LESSONS, stepAt } from '../../../../src/model/lessons/lecture';
import {
  DEFAULT_WORKSPACE,
  defaultWorkspaceFor,
  shownPanels,
  stepWorkspace,
  WORKSPACE_IDS,
  WORKSPACES,
} from '../../../../src/model/lessons/workspaces';
import { defaultScene } from '../../../../src/model/state/scene';

describe('workspaces', () => {
  it('Explore opens on Hermite, which holds the matrix form; ids are unique', () => {
    expect(DEFAULT_WORKSPACE).toBe('hermite');
    expect(WORKSPACES[0]?.panels).toContain('matrix');
    expect(new Set(WORKSPACE_IDS).size).toBe(WORKSPACES.length);
  });

  it('only the Spline workspace holds the spline controls, and never in a step', () => {
    for (const w of WORKSPACES) expect(w.panels.includes('spline'), w.id).toBe(w.id === 'spline');
    expect(shownPanels('spline', false, true)).toContain('spline');
    expect(shownPanels('spline', true, true)).not.toContain('spline');
    expect(shownPanels('hermite', false, false)).not.toContain('coef');
  });

  it('every lesson step gets a workspace holding every side panel it focuses', () => {
    for (const lesson of LESSONS)
      for (let n = lesson.first; n <= lesson.last; n++) {
        const step = stepAt(n);
        const panels = WORKSPACES.find((w) => w.id === stepWorkspace(lesson.id, step.focus))?.panels ?? [];
        for (const p of step.focus)
          if (['matrix', 'coef', 'bases', 'custom', 'forms', 'shader'].includes(p))
            expect(panels, step.id).toContain(p);
      }
  });

  it('a spline (more knots, closed, a rule) opens on Spline, another basis on Bases', () => {
    const lone = defaultScene();
    expect(defaultWorkspaceFor(lone)).toBe('hermite');
    const knot = lone.spline.knots[0];
    if (!knot) throw new Error('no knot');
    expect(defaultWorkspaceFor({ ...lone, spline: { ...lone.spline, knots: [...lone.spline.knots, knot] } })).toBe(
      'spline',
    );
    expect(defaultWorkspaceFor({ ...lone, spline: { ...lone.spline, rule: { kind: 'natural' } } })).toBe('spline');
    expect(defaultWorkspaceFor({ ...lone, spline: { ...lone.spline, closed: true } })).toBe('spline');
    const bezier = registeredChoice('bezier');
    expect(defaultWorkspaceFor({ ...lone, basis: bezier })).toBe('bases');
  });
});
