/** Keep both canvases' accessible name (model/canvasName.ts) in step with what they show. */
import { canvasName } from '../../model/canvas/canvasName';
import type { AppState } from '../../model/state/intents';
import { byId, patchAttr } from '../kit/dom';

/** The name depends only on these; a drag changes none of them, so no string is built per frame. */
export function createCanvasName(doc: Document): { update(state: AppState): void } {
  const canvases = [byId(doc, 'canvas', HTMLCanvasElement), byId(doc, 'canvas-2d', HTMLCanvasElement)];
  let knots = -1;
  let closed = false;
  let rule = '';
  let mode = '';
  let basis = '';
  return {
    update(state) {
      const { spline, mode: m, basis: b } = state.scene;
      if (
        spline.knots.length === knots &&
        spline.closed === closed &&
        spline.rule.kind === rule &&
        m === mode &&
        b.name === basis
      )
        return;
      knots = spline.knots.length;
      closed = spline.closed;
      rule = spline.rule.kind;
      mode = m;
      basis = b.name;
      const name = canvasName(state.scene);
      for (const c of canvases) patchAttr(c, 'aria-label', name);
    },
  };
}
