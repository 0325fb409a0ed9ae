/**
 * The Derivatives workspace's exercise on a feature (docs/derivatives.md): "move p′1 until the
 * loop closes into a cusp". It starts from the Cusp preset's curve with p′1 pulled out to a real
 * loop, and passes exactly when the features list names a cusp: the same test with the same
 * tolerance (CUSP_TOLERANCE, src/math/features.ts) as the list and Make a cusp. Pure.
 */
import { arcLengthOf } from '../../math/arcLength';
import { CUSP_TOLERANCE, cuspsOf, loopOf } from '../../math/features';
import type { Geometry, GeometryKey } from '../../math/hermite';
import { formatNumber, formatPoint } from '../core/format';
import { basisFor, type Scene, sceneSegment } from '../state/scene';

/** The shape exercises.ts's Exercise takes (declared here: exercises.ts imports this file). */
interface FeatureExercise {
  readonly id: 'close-loop';
  readonly title: string;
  readonly instructions: string;
  readonly start: Geometry;
  readonly step: number;
  readonly edits: readonly GeometryKey[];
  check(scene: Scene): { pass: boolean; message: string };
}

/**
 * The start: the Cusp preset (p′0 + p′1 = 6(p1 − p0), so p′(½) = 0) with p′1's x grown from 6 to
 * 9, which opens the cusp into a loop. p′1 back at (6, −4.5) is the cusp exactly.
 */
const START: Geometry = { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [9, -4.5] };

/** Move p′1 until the loop closes into a cusp. */
export const CLOSE_LOOP: FeatureExercise = {
  id: 'close-loop',
  title: 'Close the loop into a cusp',
  instructions:
    'Move only p′1 until the loop shrinks to nothing and closes into a cusp: a point where the curve stops and turns back (the Derivatives workspace names it on the canvas).',
  start: START,
  step: 2,
  edits: ['dp1'],
  check(scene) {
    const g = sceneSegment(scene);
    const m = basisFor(scene.mode);
    const a = arcLengthOf(g, m);
    const cusp = cuspsOf(a)[0];
    if (cusp !== undefined)
      return {
        pass: true,
        message: `A cusp at t = ${formatNumber(cusp, 3)}: the loop has closed (p′1 = ${formatPoint(g.dp1)}).`,
      };
    const loop = loopOf(a.d);
    const need = formatNumber(CUSP_TOLERANCE * 100, 0);
    return {
      pass: false,
      message: loop
        ? `Still a loop, from t = ${formatNumber(loop[0], 3)} to ${formatNumber(loop[1], 3)}: shrink it. Hint: p′(½) = 1.5(p1 − p0) − 0.25(p′0 + p′1) is zero when p′0 + p′1 = 6(p1 − p0).`
        : `No loop and no cusp: the curve turns without stopping (a cusp needs the speed under ${need}% of its mean with the curve turning back). Bring p′1 back towards the loop.`,
    };
  },
};
