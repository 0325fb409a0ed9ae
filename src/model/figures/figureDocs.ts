/**
 * The figures only a button asks for: the canvas view as TikZ and the plots as SVG, each from
 * the same display list as the SVG figure (figures.ts). Pure; its own chunk (ui/session/figureExport.ts).
 */
import type { View } from '../../math/space';
import type { AppState } from '../state/intents';
import { figureList, figureMeta } from './figures';
import { figureTexts } from './figureText';
import { sceneTikz } from './figureTikz';
import { plotsSvg } from './plotSvg';

/** The canvas view of `state` in `view` as a standalone TikZ document. */
export const stateTikz = (state: AppState, view: View): string =>
  sceneTikz(figureList(state, view), view, figureTexts(state, view), figureMeta(state));

/** The basis and coordinate plots of `state` as a standalone SVG document. */
export const statePlotsSvg = (state: AppState): string => plotsSvg(state.scene, `${figureMeta(state).title} — plots`);
