/**
 * A state's figures, ready to save: the canvas view as SVG or TikZ, and the plots as SVG — each
 * from a display list filled from the state (the same list the renderers draw). Pure.
 */
import type { View } from '../../math/space';
import { createDisplayList, fillDisplayList } from '../display/display';
import { exerciseById } from '../exercises/exercises';
import { stepAt, stepLabel } from '../lessons/lecture';
import type { AppState } from '../state/intents';
import { sceneSegmentCount, sceneT } from '../state/scene';
import { type FigureMeta, sceneSvg } from './figureSvg';
import { figureTexts } from './figureText';
import { sceneTikz } from './figureTikz';
import { plotsSvg } from './plotSvg';

/** The figure's title: the step (and the exercise, if one is open). */
export function figureMeta(state: AppState): FigureMeta {
  const n = state.step;
  const step = n === 0 ? 'Explore' : `Step ${stepLabel(n)}: ${stepAt(n).title}`;
  const exercise = exerciseById(state.exercise);
  return {
    title: `Hermite Lab — ${step}${exercise ? ` — exercise: ${exercise.title}` : ''}`,
    desc: `${sceneSegmentCount(state.scene) > 1 ? `u = ${state.scene.u}` : `t = ${sceneT(state.scene)}`}; ${
      state.scene.mode === 'linear'
        ? 'linear interpolation'
        : sceneSegmentCount(state.scene) > 1
          ? `a spline of ${sceneSegmentCount(state.scene)} cubic Hermite segments`
          : 'cubic Hermite curve'
    }`,
  };
}

const listFor = (state: AppState, view: View) => fillDisplayList(createDisplayList(), state, view);

/** The canvas view of `state` in `view` as a standalone SVG document. */
export const stateSvg = (state: AppState, view: View): string =>
  sceneSvg(listFor(state, view), view, figureTexts(state, view), figureMeta(state));

/** The canvas view of `state` in `view` as a standalone TikZ document. */
export const stateTikz = (state: AppState, view: View): string =>
  sceneTikz(listFor(state, view), view, figureTexts(state, view), figureMeta(state));

/** The basis and coordinate plots of `state` as a standalone SVG document. */
export const statePlotsSvg = (state: AppState): string => plotsSvg(state.scene, `${figureMeta(state).title} — plots`);
