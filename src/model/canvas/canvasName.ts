/**
 * The canvas's accessible name: what it shows, in words that fit the scene. The lecture's one
 * Hermite segment keeps index.html's sentence; a spline, the Linear step and another basis say
 * what they draw instead (a Bézier segment has control points, not tangent arrows).
 */

import { RULE_NAMES } from '../spline/splineText';
import { type Scene, sceneSegmentCount } from '../state/scene';

/** index.html's name for the canvas: the lecture's segment. */
export const LECTURE_CANVAS_NAME = 'Canvas: the curve p(t) from p0 to p1 with its tangent arrows, on a world grid';

/** The canvas's accessible name for `scene`. */
export function canvasName(scene: Scene): string {
  const n = sceneSegmentCount(scene);
  const knots = scene.spline.knots.length;
  if (n > 1 || scene.spline.closed) {
    const rule = RULE_NAMES[scene.spline.rule.kind].replace(/ \(.*\)$/, '');
    const shape = scene.spline.closed ? 'a closed spline' : 'a spline';
    return `Canvas: ${shape} of ${n} Hermite segments through knots 0 to ${knots - 1} (tangents: ${rule}), with the knots' tangent arrows, on a world grid`;
  }
  if (scene.mode === 'linear') return 'Canvas: the line p(t) = (1 − t)p0 + t p1 from p0 to p1, on a world grid';
  if (scene.basis.id !== 'hermite') {
    const rows = scene.basis.rows.join(', ');
    return `Canvas: the curve p(t) in the ${scene.basis.name} basis, with its four rows ${rows} as handles, on a world grid`;
  }
  return LECTURE_CANVAS_NAME;
}
