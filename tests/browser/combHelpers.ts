/**
 * The comb tests' scene (tests/browser/combLong.test.ts and the comb cost counts under
 * tests/perf/render): 100 segments on a sine wave seen on a 1200 × 800 CSS px canvas — large
 * enough that a drag's damage (four segments and their 120 px teeth) is under half of it — with
 * the curvature comb on.
 */
import { fitView, type View } from '../../src/math/space';
import type { TangentRule } from '../../src/math/splineRules';
import { HERMITE_CHOICE } from '../../src/model/bases/basisChoice';
import { NO_OVERLAYS, withOverlays } from '../../src/model/derivatives/overlays';
import type { Spline } from '../../src/model/spline/spline';
import type { AppState } from '../../src/model/state/intents';
import { WORLD_FRAME } from '../../src/model/state/scene';
import { initialState } from '../../src/model/state/store';
import { makeSpline } from './splineHelpers';

type P = [number, number];

/** The comb tests' canvas, CSS px (one device px each). */
export const COMB_W = 1200;
export const COMB_H = 800;
/** The lecture's world frame on that canvas. */
export const COMB_VIEW: View = fitView(WORLD_FRAME, COMB_W, COMB_H, 1);

/** 101 knots across the frame, (−1.8 + 3.6 i/100, 0.6 sin(`frequency` · i)): a higher frequency, steeper teeth. */
export const wavePoints = (frequency: number): P[] =>
  Array.from({ length: 101 }, (_, i): P => [-1.8 + (3.6 * i) / 100, 0.6 * Math.sin(i * frequency)]);

/** The wave of `frequency` under `rule` (manual: every tangent `tangent`, in and out). */
export function combWave(frequency: number, rule: TangentRule, tangent: P = [0, 0]): Spline {
  const points = wavePoints(frequency);
  return makeSpline(
    points,
    rule,
    false,
    points.map((): [P, P] => [tangent, tangent]),
  );
}

/** `spline` in Hermite mode at u with the comb on, every other toggle off. */
export const combState = (spline: Spline, u = 0.5): AppState => ({
  ...initialState({ spline, u, mode: 'hermite', basis: HERMITE_CHOICE }),
  overlays: withOverlays(NO_OVERLAYS, { comb: true }),
});

/**
 * The comb cost counts' dense comb: 100 segments of the steep wave (frequency 0.9), knots 0.036
 * apart, so each comb reaches over many neighbours (the bench's scene is of this kind,
 * scripts/bench-spline.mjs) — hand-drawn tangents (0.05, 0.4), and centripetal Catmull-Rom.
 */
export const denseCombWaves = (): { manual: Spline; catmullRom: Spline } => ({
  manual: combWave(0.9, { kind: 'manual' }, [0.05, 0.4]),
  catmullRom: combWave(0.9, { kind: 'catmull-rom', alpha: 0.5 }),
});
