/**
 * The Derivatives workspace's spoken twins (docs/derivatives.md, "Spoken twins"): the readouts at
 * the parameter, and each plot's value there, as sentences a screen reader says well — the very
 * numbers the outputs show (the same `formatNumber`), with U+2212 said as "minus". Pure.
 *
 * Allocation convention: fresh strings per call; the panel calls these at most twice a second
 * (ui/kit/speechThrottle.ts), never per frame.
 */
import { curvatureAt, speedAt, velocityAt } from '../../math/derivative';
import { vec2 } from '../../math/vec';
import { spokenNumber } from '../lessons/speechWords';
import { type Scene, sceneSegmentCount, sceneT, segmentIndex } from '../state/scene';
import type { Readouts } from './derivativeViews';
import { sceneDerivatives } from './derivativeViews';

const v = vec2();
const say = (x: number) => spokenNumber(x, 3);
const kappaWords = (k: number) => (Number.isFinite(k) ? say(k) : 'undefined, because p′ is 0 there');

/** The parameter as spoken: "t = 0.300", or on a spline "u = 1.250". */
export function paramWords(scene: Scene): string {
  const u = segmentIndex(scene) + sceneT(scene);
  return sceneSegmentCount(scene) > 1 ? `u = ${say(u)}` : `t = ${say(sceneT(scene))}`;
}

/** The four readouts in one sentence: "At t = 0.300: speed 2.345, arc length s 0.812 of length 3.104, curvature κ 0.512." */
export function readoutsSpeech(scene: Scene, r: Readouts): string {
  return `At ${paramWords(scene)}: speed |p′| ${say(r.speed)}, arc length s ${say(r.s)} of length ${say(r.length)}, curvature κ ${kappaWords(r.kappa)}.`;
}

/** Each plot's value at the parameter, spoken after its description of the whole curve. */
export function plotsNowSpeech(scene: Scene): { hodograph: string; speed: string; kappa: string } {
  const piece = sceneDerivatives(scene).arc.pieces[segmentIndex(scene)];
  const at = paramWords(scene);
  if (!piece) return { hodograph: '', speed: '', kappa: '' };
  const t = sceneT(scene);
  velocityAt(piece.d, t, v);
  return {
    hodograph: `Now, at ${at}, the arrow p′ is (${say(v[0])}, ${say(v[1])}).`,
    speed: `Now, at ${at}, the speed is ${say(speedAt(piece.d, t))}.`,
    kappa: `Now, at ${at}, κ is ${kappaWords(curvatureAt(piece.d, t))}.`,
  };
}
