/**
 * The Shader workspace's code, one chunk loaded when the shader panel first shows (panelChunks.ts):
 * the live vertex shader (shaderPanel.ts), its exercise (shaderExercisePanel.ts) and the code
 * box's fit to a projector's column (shaderFit.ts), updated together.
 */
import type { View } from '../../math/space';
import type { AppState } from '../../model/state/intents';
import type { Store } from '../../model/state/store';
import { byId } from '../kit/dom';
import { createShaderExercisePanel, type ShaderExerciseHooks, type ShaderExercisePanel } from './shaderExercisePanel';
import { attachShaderFit } from './shaderFit';
import { createShaderView } from './shaderPanel';

/** The workspace's panels. */
export interface ShaderWorkspace {
  /** Bring them up to `state`; `shown`: the shader panel is on screen and not dimmed. */
  update(state: AppState, view: View, shown: boolean): void;
  readonly exercise: ShaderExercisePanel;
}

/** Bind index.html's #shader-panel; `column` is the side column the code box fits into. */
export function createShaderWorkspace(
  doc: Document,
  store: Store,
  column: HTMLElement,
  hooks: ShaderExerciseHooks,
): ShaderWorkspace {
  const code = byId(doc, 'shader-code', HTMLElement);
  const view = createShaderView(doc, code, byId(doc, 'shader-values', HTMLElement));
  const exercise = createShaderExercisePanel(doc, store, hooks);
  const fit = attachShaderFit(doc, column, code);
  let fitKey = '';
  return {
    update(state, v, shown) {
      const key = `${state.step}|${state.projector}|${shown}`;
      if (key !== fitKey) {
        fitKey = key;
        fit.refit(shown);
      }
      view.update(state, shown);
      exercise.update(state, v, shown);
    },
    exercise,
  };
}
