/**
 * The splines lesson's step "A zero tangent makes a cusp" (its record is in splineSteps.ts): the
 * velocity p′(t) = [3t² 2t 1 0] · M · G at t = ½ as a combination of p0, p1, p′0, p′1, the
 * condition that makes it zero, and the speed at t, as TeX with live slots and as the spoken
 * twin, sentence for sentence. The weights come from the matrix M the app passes (the lecture's
 * Hermite matrix: p′(½) = 3/2 (p1 − p0) − 1/4 (p′0 + p′1)), never typed here; the live numbers
 * are the segment under u's own p0, p1, p′0, p′1 (the seed's notation, one segment).
 *
 * Allocation convention: the slots read the scene's segment and write into one scratch vector;
 * the TeX and the sentences are built once per step.
 */
import { derivativeRowAt } from '../../math/derivative';
import { basisDerivativeAt, type Mat4 } from '../../math/hermite';
import { vec2 } from '../../math/vec';
import type { AppState } from '../state/intents';
import { sceneSegment, sceneT } from '../state/scene';
import { type LectureTex, type SlotValue, slotter } from './lectureTex';
import type { Speech, SpeechLine, SpokenSlot } from './speechWords';

const scratch = vec2();

/** A weight w as a fraction n/d with d ≤ 12 (the Hermite weights at ½ are halves and quarters). */
function fraction(w: number): { n: number; d: number } {
  for (let d = 1; d <= 12; d++) if (Math.abs(w * d - Math.round(w * d)) < 1e-9) return { n: Math.round(w * d), d };
  return { n: w, d: 1 };
}

/** |w| as TeX: 3/2 → \tfrac{3}{2}, 1 → empty (a coefficient of 1 is not written). */
function magnitudeTex(w: number): string {
  const { n, d } = fraction(Math.abs(w));
  if (d === 1) return n === 1 ? '' : String(n);
  return `\\tfrac{${n}}{${d}}`;
}

/** |w| as words: 3/2 → "3 halves", 1/4 → "one quarter", 1 → "" . */
function magnitudeWords(w: number): string {
  const { n, d } = fraction(Math.abs(w));
  if (d === 1) return n === 1 ? '' : `${n} `;
  const one = n === 1;
  if (d === 2) return one ? 'one half ' : `${n} halves `;
  if (d === 4) return one ? 'one quarter ' : `${n} quarters `;
  return `${n} over ${d}, times `;
}

const SYMBOL_TEX = ['\\mathbf{p}_0', '\\mathbf{p}_1', "\\mathbf{p}'_0", "\\mathbf{p}'_1"] as const;
const SYMBOL_WORDS = ['p zero', 'p one', 'p prime zero', 'p prime one'] as const;

/** Σ wⱼ · symbolⱼ, as TeX and as words, skipping zero weights. */
function combination(w: readonly number[]): { tex: string; words: string } {
  let tex = '';
  let words = '';
  w.forEach((k, j) => {
    if (Math.abs(k) < 1e-12) return;
    const first = tex === '';
    tex += `${first ? (k < 0 ? '-' : '') : k < 0 ? ' - ' : ' + '}${magnitudeTex(k)}\\,${SYMBOL_TEX[j]}`;
    words += `${first ? (k < 0 ? 'minus ' : '') : k < 0 ? ', minus ' : ', plus '}${magnitudeWords(k)}${SYMBOL_WORDS[j]}`;
  });
  return tex === '' ? { tex: '0', words: '0' } : { tex, words };
}

/** The segment under u's entries, live. */
const live = (name: string, read: (state: AppState) => number): SlotValue => ({
  kind: 'live',
  name: `cusp.${name}`,
  read,
});

/** The cusp step's equations from matrix `m` (slot ids from `prefix`). */
export function cuspStep(m: Mat4, prefix: string): { tex: LectureTex; speech: Speech } {
  const { slots, slot } = slotter(prefix);
  const lines: SpeechLine[] = [];
  const say = (...parts: (string | SpokenSlot)[]) => lines.push(parts);
  const w = Array.from(basisDerivativeAt(0.5, m));
  const [w0 = 0, w1 = 0, w2 = 0, w3 = 0] = w;
  const velocityHalf = (axis: 0 | 1) =>
    live(`v.${axis}`, (st) => derivativeRowAt(sceneSegment(st.scene), m, 0.5, scratch)[axis]);
  const speed = live('speed', (st) => {
    const v = derivativeRowAt(sceneSegment(st.scene), m, sceneT(st.scene), scratch);
    return Math.hypot(v[0], v[1]);
  });
  // The lecture's matrix weighs the two tangents alike and the two points oppositely, so p′(½) = 0
  // reads p′0 + p′1 = k (p1 − p0); another matrix gets its condition as the combination = 0.
  const symmetric = Math.abs(w2 - w3) < 1e-12 && Math.abs(w0 + w1) < 1e-12 && Math.abs(w2) > 1e-12;
  const k = symmetric ? w1 / -w2 : 0;
  const tangents = (axis: 0 | 1) =>
    live(`tangents.${axis}`, (st) => {
      const g = sceneSegment(st.scene);
      return g.dp0[axis] + g.dp1[axis];
    });
  const chord = (axis: 0 | 1) =>
    live(`chord.${axis}`, (st) => {
      const g = sceneSegment(st.scene);
      return k * (g.p1[axis] - g.p0[axis]);
    });
  const pair = (f: (axis: 0 | 1) => SlotValue) => `(${slot(f(0), 2, 'i')},\\ ${slot(f(1), 2, 'i')})`;
  const spokenPair = (f: (axis: 0 | 1) => SlotValue): SpeechLine => [
    '(',
    { value: f(0), digits: 2 },
    ', ',
    { value: f(1), digits: 2 },
    ')',
  ];
  const sum = combination(w);
  const kTex = magnitudeTex(k) || '1';
  const condition = symmetric
    ? `\\mathbf{p}'_0 + \\mathbf{p}'_1 = ${kTex}\\,(\\mathbf{p}_1 - \\mathbf{p}_0)`
    : `${sum.tex} = \\mathbf{0}`;
  const body = [
    `\\mathbf{p}'(\\tfrac12) &= [\\tfrac34\\ \\ 1\\ \\ 1\\ \\ 0]\\; M\\; \\mathbf{G} \\\\`,
    `&= ${sum.tex} \\\\`,
    `&= ${pair(velocityHalf)}, \\quad |\\mathbf{p}'(t)| = ${slot(speed, 2, 'i')} \\text{ at } t = ${slot({ kind: 't' }, 3, 'i')} \\\\[4pt]`,
    `\\mathbf{p}'(\\tfrac12) = \\mathbf{0} &\\iff ${condition}${symmetric ? ' \\\\' : ''}`,
    // the step's sentence says what p′ = 0 does (the column stays within one projector screen)
    ...(symmetric ? [`&\\phantom{\\iff}\\ ${pair(tangents)} = ${pair(chord)}`] : []),
  ];
  say(
    'p prime of one half equals the row 3 quarters, 1, 1, 0, times M, times G, equals ',
    sum.words,
    '; equals ',
    ...spokenPair(velocityHalf),
  );
  say('the speed, the length of p prime of t, is ', { value: speed, digits: 2 }, ', at t equal to ', {
    value: { kind: 't' },
    digits: 3,
  });
  if (symmetric) {
    const kWords =
      magnitudeWords(k)
        .replace(/, times $/, '')
        .trim() || '1';
    say(
      `so p prime of one half is zero exactly when p prime zero plus p prime one equals ${kWords} times p one minus p zero`,
    );
    say(
      'here p prime zero plus p prime one is ',
      ...spokenPair(tangents),
      `, and ${kWords} times p one minus p zero is `,
      ...spokenPair(chord),
    );
  } else {
    say('so p prime of one half is zero exactly when ', sum.words, ' is zero');
  }
  say(
    'where p prime is zero the point stops, and the curve can turn back: a cusp; the hodograph passes through the origin there',
  );
  const tex = ['\\begin{aligned}', ...body, '\\end{aligned}'].join('\n');
  return { tex: { tex, slots }, speech: { lines } };
}
