/**
 * A state's canvas view as an SVG document, from a display list filled from the state (the same
 * list the renderers draw), and what every figure shares (its title, its list). Pure. The TikZ
 * and plots documents are in figureDocs.ts: only their buttons need them, so the page loads them
 * when those are about to be used (ui/session/figureExport.ts).
 */
import type { View } from '../../math/space';
import { createDisplayList, fillDisplayList } from '../display/display';
import { exerciseById } from '../exercises/exercises';
import { stepAt, stepHeading } from '../lessons/lecture';
import type { AppState } from '../state/intents';
import { sceneSegmentCount, sceneT } from '../state/scene';
import { type FigureMeta, sceneSvg } from './figureSvg';
import { figureTexts } from './figureText';

/** A parameter as the t readout writes it (three decimals): Play leaves t at values like 0.92917499…98. */
const decimals = (x: number): string => x.toFixed(3);

/** The figure's title: the step (and the exercise, if one is open). */
export function figureMeta(state: AppState): FigureMeta {
  const n = state.step;
  const step = n === 0 ? 'Explore' : `${stepHeading(n)}: ${stepAt(n).title}`;
  const exercise = exerciseById(state.exercise);
  return {
    title: `Hermite Lab — ${step}${exercise ? ` — exercise: ${exercise.title}` : ''}`,
    desc: `${sceneSegmentCount(state.scene) > 1 ? `u = ${decimals(state.scene.u)}` : `t = ${decimals(sceneT(state.scene))}`}; ${
      state.scene.mode === 'linear'
        ? 'linear interpolation'
        : sceneSegmentCount(state.scene) > 1
          ? `a spline of ${sceneSegmentCount(state.scene)} cubic Hermite segments`
          : 'cubic Hermite curve'
    }`,
  };
}

/** A fresh display list of `state` in `view` (a figure's; the frame's own list is reused in place). */
export const figureList = (state: AppState, view: View) => fillDisplayList(createDisplayList(), state, view);

/** The canvas view of `state` in `view` as a standalone SVG document. */
export const stateSvg = (state: AppState, view: View): string =>
  sceneSvg(figureList(state, view), view, figureTexts(state, view), figureMeta(state));
