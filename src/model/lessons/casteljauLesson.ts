/**
 * The bases lesson's step "Bézier as repeated lerp" (its record is in basesSteps.ts): de
 * Casteljau's construction as TeX with live slots and as its spoken twin, sentence for sentence.
 * Level 1 is the lecture's step 1, (1 − t)a + t b, three times; level 2 twice; level 3 once, and
 * it lands on p(t); the outer points are the two halves. Every live number is a point of the
 * construction of the segment under u at its t (math/casteljau.ts), in the scene's basis.
 *
 * Allocation convention: the construction is computed once per scene (memoised on its
 * identity), so the slots of one frame share it.
 */
import { CASTELJAU_FLOATS, casteljauOfBasis } from '../../math/casteljau';
import type { AppState } from '../state/intents';
import { drawMatrix, sceneRowsGeometry, sceneT } from '../state/scene';
import { type LectureTex, type SlotValue, slotter } from './lectureTex';
import type { Speech, SpeechLine, SpokenSlot } from './speechWords';

const construction = new Float64Array(CASTELJAU_FLOATS);
let builtFor: AppState['scene'] | null = null;

/** Float `i` of the construction of `state`'s segment under u at its t. */
function at(state: AppState, i: number): number {
  if (builtFor !== state.scene) {
    const s = state.scene;
    casteljauOfBasis(sceneRowsGeometry(s), drawMatrix(s), sceneT(s), construction);
    builtFor = s;
  }
  return construction[i] ?? 0;
}

const coord = (name: string, i: number): SlotValue => ({
  kind: 'live',
  name: `casteljau.${name}`,
  read: (state) => at(state, i),
});

/** The named points and where they start in a construction (math/casteljau.ts's layout). */
const Q = [8, 10, 12] as const;
const R = [14, 16] as const;
const S = 18;

/** De Casteljau's construction at t, the lecture's lerp three times over. */
export const repeatedLerpStep = (prefix: string): { tex: LectureTex; speech: Speech } => {
  const { slots, slot } = slotter(prefix);
  const lines: SpeechLine[] = [];
  const say = (...parts: (string | SpokenSlot)[]) => lines.push(parts);
  const pair = (name: string, o: number) =>
    `(${slot(coord(`${name}.x`, o), 2, 'i')},\\ ${slot(coord(`${name}.y`, o + 1), 2, 'i')})`;
  const spoken = (name: string, o: number): SpeechLine => [
    '(',
    { value: coord(`${name}.x`, o), digits: 2 },
    ', ',
    { value: coord(`${name}.y`, o + 1), digits: 2 },
    ')',
  ];
  const t = slot({ kind: 't' }, 3, 'i');
  const body = [
    `\\text{step 1:}\\ \\mathbf{p}(t) &= (1-t)\\,\\mathbf{p}_0 + t\\,\\mathbf{p}_1, \\quad t = ${t} \\\\[4pt]`,
    `Q_i &= (1-t)\\,P_i + t\\,P_{i+1} \\\\`,
    `Q_0 &= ${pair('Q0', Q[0])},\\ Q_1 = ${pair('Q1', Q[1])} \\\\ Q_2 &= ${pair('Q2', Q[2])} \\\\[4pt]`,
    `R_i &= (1-t)\\,Q_i + t\\,Q_{i+1} \\\\`,
    `R_0 &= ${pair('R0', R[0])},\\ R_1 = ${pair('R1', R[1])} \\\\[4pt]`,
    `\\mathbf{p}(t) &= (1-t)\\,R_0 + t\\,R_1 = ${pair('p', S)} \\\\[4pt]`,
    `\\text{halves:}\\ & P_0\\,Q_0\\,R_0\\,\\mathbf{p}(t) \\ \\text{and}\\ \\mathbf{p}(t)\\,R_1\\,Q_2\\,P_3`,
  ];
  say("step 1's lerp: p of t equals 1 minus t times p zero, plus t times p one; here t is ", {
    value: { kind: 't' },
    digits: 3,
  });
  say('level 1: Q i equals 1 minus t times P i, plus t times P i plus 1: the same lerp, three times');
  say('Q zero is ', ...spoken('Q0', Q[0]), ', Q one is ', ...spoken('Q1', Q[1]), ', Q two is ', ...spoken('Q2', Q[2]));
  say('level 2: R i equals 1 minus t times Q i, plus t times Q i plus 1');
  say('R zero is ', ...spoken('R0', R[0]), ', R one is ', ...spoken('R1', R[1]));
  say('level 3: p of t equals 1 minus t times R zero, plus t times R one, equals ', ...spoken('p', S));
  say(
    'the two halves: P zero, Q zero, R zero, p of t; and p of t, R one, Q two, P three: each a Bézier curve of its own, together the whole curve',
  );
  const tex = `\\begin{aligned} ${body.join(' ')} \\end{aligned}`;
  return { tex: { tex, slots }, speech: { lines } };
};
