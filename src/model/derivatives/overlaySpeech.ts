/**
 * The canvas overlays' spoken twins (docs/derivatives.md, "Spoken twins"): what the curvature
 * comb, the osculating circle, the tight bounding box and the dots show, in a sentence each, for
 * a screen reader — the comb's sides and its largest |κ|, the circle's radius and centre at the
 * parameter, the box's extent, the dots' count. Numbers as the other twins say them (three
 * decimals, U+2212 said as "minus"). Pure.
 *
 * Allocation convention: fresh strings per call (the panel asks at most twice a second while t
 * is scrubbed, ui/kit/speechThrottle.ts); the comb's and the box's sentences are memoised per
 * curve, as they do not depend on t.
 */
import { osculatingCircleInto } from '../../math/comb';
import { curvatureAt } from '../../math/derivative';
import { inflectionsOf, tightBoundsInto } from '../../math/features';
import { COMB_SAMPLES } from '../display/overlays';
import { spokenNumber } from '../lessons/speechWords';
import { dotsShown, overlaysShown } from '../lessons/stepViews';
import type { AppState } from '../state/intents';
import { type Scene, sceneSegmentCount, sceneT, segmentIndex } from '../state/scene';
import { type CurveDerivatives, sceneDerivatives } from './derivativeViews';

const say = (x: number) => spokenNumber(x, 3);
/** Sides named before the rest is summed up as "and changes side N more times". */
const MAX_RUNS = 5;

type Side = 'left' | 'right' | 'straight';
const sideOf = (k: number): Side => (k > 0 ? 'left' : k < 0 ? 'right' : 'straight');

/**
 * "Curvature comb on: the curve bends left from t = 0 to 0.519, right after; largest |κ| 3.100 at
 * t = 0.500." The sides come from the inflections (roots of x′y″ − y′x″, exact) and the joins of
 * a spline, κ's sign between them; the largest |κ| is over the comb's own teeth (t = k/128).
 */
export function combSpeech(d: CurveDerivatives, spline: boolean): string {
  const p = spline ? 'u' : 't';
  const pieces = d.arc.pieces;
  // Runs of one side over the whole parameter [0, n]: [side, from] in order.
  const runs: [Side, number][] = [];
  const cuts: number[] = [];
  pieces.forEach((piece, i) => {
    cuts.length = 0;
    cuts.push(0, ...inflectionsOf(piece.d), 1);
    for (let j = 0; j + 1 < cuts.length; j++) {
      const a = cuts[j] ?? 0;
      const b = cuts[j + 1] ?? 1;
      // κ's sign between two cuts is the sign in the middle (undefined only at a cusp's point).
      const side = sideOf(curvatureAt(piece.d, (a + b) / 2) || 0);
      if (runs[runs.length - 1]?.[0] !== side) runs.push([side, i + a]);
    }
  });
  let largest = 0;
  let at = 0;
  pieces.forEach((piece, i) => {
    for (let k = 0; k <= COMB_SAMPLES; k++) {
      const kappa = Math.abs(curvatureAt(piece.d, k / COMB_SAMPLES));
      if (kappa > largest) {
        largest = kappa;
        at = i + k / COMB_SAMPLES;
      }
    }
  });
  const cusp = d.features.find((f) => f.kind === 'cusp');
  const n = pieces.length;
  const words = (side: Side) => (side === 'straight' ? 'is straight' : `bends ${side}`);
  let sides: string;
  if (runs.length <= 1) sides = `the curve ${words(runs[0]?.[0] ?? 'straight')} all along`;
  else {
    const parts = runs.slice(0, MAX_RUNS).map(([side, from], r) => {
      const next = runs[r + 1];
      const lead = r === 0 ? `the curve ${words(side)}` : side === 'straight' ? 'straight' : side;
      if (!next) return `${lead} after`;
      return r === 0 ? `${lead} from ${p} = ${say(from)} to ${say(next[1])}` : `${lead} to ${say(next[1])}`;
    });
    sides = parts.join(', ');
    if (runs.length > MAX_RUNS) sides += `, and changes side ${runs.length - MAX_RUNS} more times`;
  }
  const most = cusp
    ? `|κ| grows without bound at the cusp, ${p} = ${say(cusp.segment + cusp.t)}`
    : `largest |κ| ${say(largest)} at ${p} = ${say(at)}`;
  return `Curvature comb on: ${sides}; ${most}${n > 1 ? `, over ${n} segments` : ''}.`;
}

const circle = new Float64Array(3);

/** "Osculating circle at t = 0.400: radius 1.250, centre (0.310, minus 0.220)." — or why there is none. */
export function circleSpeech(scene: Scene): string {
  const spline = sceneSegmentCount(scene) > 1;
  const i = segmentIndex(scene);
  const t = sceneT(scene);
  const at = `Osculating circle at ${spline ? `u = ${say(i + t)}` : `t = ${say(t)}`}`;
  const piece = sceneDerivatives(scene).arc.pieces[i];
  if (!piece) return `${at}: none.`;
  if (osculatingCircleInto(piece.d, t, piece.length, circle))
    return `${at}: radius ${say(circle[2] ?? 0)}, centre (${say(circle[0] ?? 0)}, ${say(circle[1] ?? 0)}).`;
  return Number.isFinite(curvatureAt(piece.d, t))
    ? `${at}: none, the curve is straight there (κ is about 0).`
    : `${at}: none, p′ is 0 there (κ is undefined).`;
}

const box = new Float64Array(4);
/** "Bounding box: x from minus 1.000 to 1.000, y from minus 0.500 to 0.320." (the tight box, as drawn). */
export function boxSpeech(d: CurveDerivatives): string {
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = Number.NEGATIVE_INFINITY;
  for (const piece of d.arc.pieces) {
    tightBoundsInto(piece.d, box);
    x0 = Math.min(x0, box[0] ?? 0);
    y0 = Math.min(y0, box[1] ?? 0);
    x1 = Math.max(x1, box[2] ?? 0);
    y1 = Math.max(y1, box[3] ?? 0);
  }
  if (!(x0 <= x1)) return 'Bounding box: none.';
  return `Bounding box: x from ${say(x0)} to ${say(x1)}, y from ${say(y0)} to ${say(y1)}.`;
}

const combMemo = new WeakMap<CurveDerivatives, string>();
const boxMemo = new WeakMap<CurveDerivatives, string>();

/** The overlays' sentences for `state`, those that are on, in the toggles' order ('' when none is). */
export function overlaysSpeech(state: AppState): string {
  const o = overlaysShown(state);
  if (!o.comb && !o.osc && !o.bbox) return '';
  const d = sceneDerivatives(state.scene);
  const out: string[] = [];
  if (o.comb) {
    let s = combMemo.get(d);
    if (s === undefined) {
      s = combSpeech(d, sceneSegmentCount(state.scene) > 1);
      combMemo.set(d, s);
    }
    out.push(s);
  }
  if (o.osc) out.push(circleSpeech(state.scene));
  if (o.bbox) {
    let s = boxMemo.get(d);
    if (s === undefined) {
      s = boxSpeech(d);
      boxMemo.set(d, s);
    }
    out.push(s);
  }
  return out.join(' ');
}

/** "16 equal-t dots and 16 equal-distance dots on the curve." ('' when the dots are off). */
export function dotsSpeech(state: AppState): string {
  const dots = dotsShown(state);
  if (!dots.on) return '';
  const n = dots.count;
  return `${n} equal-t dots and ${n} equal-distance dots on the curve: equal steps of ${sceneSegmentCount(state.scene) > 1 ? 'u' : 't'} bunch where the point is slow, equal arc length never does.`;
}
