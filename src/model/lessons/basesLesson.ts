/**
 * The third lesson's equations, "the same matrix, other bases" (its records are in basesSteps.ts), as TeX
 * with live slots and as the spoken twin, sentence for sentence. Every matrix is the registry's
 * exact one (basisTex.ts: ⅙ outside, never 0.1666…); every live number is a row of the segment
 * under u in the step's basis, converted from the stored Hermite segment (sceneBasis.ts rowsIn),
 * or a product of those rows with the basis's own end weights (basisSummary.ts) — so the typeset
 * p(0) of the B-spline step is computed, not asserted.
 *
 * Allocation convention: the rows of one segment in one basis are cached (one entry per basis),
 * so the slots of one frame share one conversion.
 */
import type { Geometry } from '../../math/hermite';
import { ratToNumber } from '../../math/rational';
import { type BasisChoice, choiceExact, HERMITE_CHOICE, registeredChoice } from '../bases/basisChoice';
import { exactConversion } from '../bases/basisForms';
import type { Rows } from '../bases/basisGeometry';
import { basisSummary } from '../bases/basisSummary';
import { matrixTex, rowNameTex } from '../bases/basisTex';
import type { AppState } from '../state/intents';
import { sceneSegment } from '../state/scene';
import { rowsIn } from '../state/sceneBasis';
import { type LectureTex, type SlotValue, slotter } from './lectureTex';
import type { Speech, SpeechLine, SpokenSlot } from './speechWords';

const BEZIER = registeredChoice('bezier');
const BSPLINE = registeredChoice('bspline');
const CATMULL = registeredChoice('catmull-rom');

const cache = new Map<string, { g: Geometry; entries: readonly string[]; rows: Rows }>();

/** The segment under u's rows in basis b (cached per basis on the segment's identity). */
function rowsFor(state: AppState, b: BasisChoice): Rows {
  const g = sceneSegment(state.scene);
  const hit = cache.get(b.id);
  if (hit && hit.g === g && hit.entries === b.entries) return hit.rows;
  const rows = rowsIn(g, b) ?? [g.p0, g.p1, g.dp0, g.dp1];
  cache.set(b.id, { g, entries: b.entries, rows });
  return rows;
}

/** The active basis when it is the step's (custom: the typed matrix), else the registry's. */
const stepChoice = (state: AppState, b: BasisChoice): BasisChoice =>
  state.scene.basis.id === b.id ? state.scene.basis : b;

const live = (name: string, read: (state: AppState) => number): SlotValue => ({ kind: 'live', name, read });

/** Row i's coordinate in basis b. */
const row = (b: BasisChoice | 'active', i: number, axis: 0 | 1): SlotValue =>
  live(`${b === 'active' ? 'active' : b.id}.${i}.${axis}`, (st) => {
    const choice = b === 'active' ? st.scene.basis : stepChoice(st, b);
    return rowsFor(st, choice)[i]?.[axis] ?? 0;
  });

/** Σ wᵢ Gᵢ of the active basis's rows with weights from its summary (p(0), p(1), p′(0), p′(1)). */
const end = (which: 0 | 1 | 2 | 3, axis: 0 | 1): SlotValue =>
  live(`end${which}.${axis}`, (st) => {
    const b = st.scene.basis;
    const w = endWeights(b)[which];
    const rows = rowsFor(st, b);
    let v = 0;
    for (let i = 0; i < 4; i++) v += (w?.[i] ?? 0) * (rows[i]?.[axis] ?? 0);
    return v;
  });

const weightsCache = new Map<readonly string[], readonly (readonly number[])[]>();
function endWeights(b: BasisChoice): readonly (readonly number[])[] {
  const hit = weightsCache.get(b.entries);
  if (hit) return hit;
  const w = basisSummary(b).weights.map((ws) => ws.map(ratToNumber));
  weightsCache.set(b.entries, w);
  return w;
}

/** A column of row names; the lecture's p0, p1, p′0, p′1 bold, as the lecture and the other steps write them. */
const colVec = (names: readonly string[]): string =>
  `\\begin{bmatrix} ${names.map((n) => rowNameTex(n).replace(/^p/, '\\mathbf{p}')).join(' \\\\ ')} \\end{bmatrix}`;

/** A rational matrix spoken: "one sixth times 4 by 4: row 1: minus 1, 3, minus 3, 1; …". */
export function spokenExactMatrix(b: BasisChoice): string {
  const den = b.denominator;
  const nums = b.numerators;
  if (!nums || den === null) return `4 by 4: ${b.entries.join(', ')}`;
  const word = (k: number) => (k < 0 ? `minus ${-k}` : String(k));
  const rows = [0, 1, 2, 3].map(
    (r) => `row ${r + 1}: ${[0, 1, 2, 3].map((c) => word(nums[r * 4 + c] ?? 0)).join(', ')}`,
  );
  const factor = den === 1 ? '' : `1 over ${den} times `;
  return `${factor}4 by 4: ${rows.join('; ')}`;
}

/** The helpers a step's equations are written with: slots for the TeX, `say` for the speech. */
function basesKit(prefix: string) {
  const { slots, slot } = slotter(prefix);
  const lines: SpeechLine[] = [];
  const say = (...parts: (string | SpokenSlot)[]) => lines.push(parts);
  const s = (v: SlotValue, digits = 2): SpokenSlot => ({ value: v, digits });
  const pair = (b: BasisChoice | 'active', i: number) =>
    `(${slot(row(b, i, 0), 2, 'i')},\\ ${slot(row(b, i, 1), 2, 'i')})`;
  const spokenPair = (b: BasisChoice | 'active', i: number): SpeechLine => [
    '(',
    s(row(b, i, 0)),
    ', ',
    s(row(b, i, 1)),
    ')',
  ];
  const endPair = (w: 0 | 1 | 2 | 3) => `(${slot(end(w, 0), 2, 'i')},\\ ${slot(end(w, 1), 2, 'i')})`;
  const spokenEnd = (w: 0 | 1 | 2 | 3): SpeechLine => ['(', s(end(w, 0)), ', ', s(end(w, 1)), ')'];
  const power = '[t^3\\ t^2\\ t\\ 1]';
  const mTex = (b: BasisChoice) => matrixTex(choiceExact(b));
  return { slots, slot, lines, say, s, pair, spokenPair, endPair, spokenEnd, power, mTex };
}

type Kit = ReturnType<typeof basesKit>;

/** The TeX and the speech of one step, built side by side from its body (the TeX lines; `say` fills the speech). */
function build(prefix: string, body: (k: Kit) => string[]): { tex: LectureTex; speech: Speech } {
  const k = basesKit(prefix);
  const { slots, lines } = k;
  const texLines = body(k);
  const tex = `\\begin{aligned} ${texLines.join(' ')} \\end{aligned}`;
  return { tex: { tex, slots }, speech: { lines } };
}

/** One cubic, many bases: G_b = M_b⁻¹ · M · G, with Bézier as the example. */
export const manyBasesStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, pair, spokenPair, power } = k;
    const c = exactConversion(choiceExact(HERMITE_CHOICE), choiceExact(BEZIER));
    const body = [
      `\\mathbf{p}(t) &= ${power}\\, M\\, \\mathbf{G} = ${power}\\, M_b\\, \\mathbf{G}_b \\\\[4pt]`,
      `\\mathbf{G}_b &= M_b^{-1} M\\, \\mathbf{G} \\\\[4pt]`,
      `${colVec(BEZIER.rows)} &= ${c ? matrixTex(c) : ''} ${colVec(HERMITE_CHOICE.rows)} \\\\[4pt]`,
      `P_1 &= ${pair(BEZIER, 1)}, \\quad P_2 = ${pair(BEZIER, 2)}`,
    ];
    say('p of t equals the row t cubed, t squared, t, 1, times M, times G; and equally times M b, times G b');
    say('so G b equals M b inverse, times M, times G');
    say(
      'for Bézier: P zero is p zero; P one is p zero plus one third p prime zero; P two is p one minus one third p prime one; P three is p one',
    );
    say('P one is ', ...spokenPair(BEZIER, 1), ', P two is ', ...spokenPair(BEZIER, 2));
    return body;
  });

/** Bézier: its matrix, its Bernstein form and why P1 = p0 + p′0/3. */
export const bezierStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, pair, spokenPair, mTex } = k;
    const body = [
      `M_B &= ${mTex(BEZIER)} \\\\[4pt]`,
      `\\mathbf{p}(t) &= (1-t)^3 P_0 + 3t(1-t)^2 P_1 \\\\ &\\quad + 3t^2(1-t) P_2 + t^3 P_3 \\\\[4pt]`,
      `\\mathbf{p}'(0) &= 3(P_1 - P_0) = \\mathbf{p}'_0 \\\\`,
      `\\Rightarrow P_1 &= \\mathbf{p}_0 + \\tfrac{1}{3}\\mathbf{p}'_0 \\\\[2pt]`,
      `P_1 &= ${pair(BEZIER, 1)} \\\\`,
      `P_2 &= \\mathbf{p}_1 - \\tfrac{1}{3}\\mathbf{p}'_1 = ${pair(BEZIER, 2)}`,
    ];
    say(`the Bézier matrix M B is ${spokenExactMatrix(BEZIER)}`);
    say(
      'p of t equals 1 minus t cubed P zero, plus 3 t times 1 minus t squared P one, plus 3 t squared times 1 minus t P two, plus t cubed P three',
    );
    say(
      'p prime of 0 equals 3 times P one minus P zero, which is p prime zero; so P one is p zero plus one third p prime zero',
    );
    say(
      'P one is ',
      ...spokenPair(BEZIER, 1),
      '; P two is p one minus one third p prime one, ',
      ...spokenPair(BEZIER, 2),
    );
    return body;
  });

/** B-spline: its matrix and its ends, near but not through P1 and P2. */
export const bsplineStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, pair, spokenPair, endPair, spokenEnd, mTex } = k;
    const body = [
      `M_{BS} &= ${mTex(BSPLINE)} \\\\[4pt]`,
      `\\mathbf{p}(0) &= \\tfrac{1}{6}(P_0 + 4P_1 + P_2) = ${endPair(0)} \\\\`,
      `\\mathbf{p}(1) &= \\tfrac{1}{6}(P_1 + 4P_2 + P_3) = ${endPair(1)} \\\\[4pt]`,
      `P_1 &= ${pair(BSPLINE, 1)} \\neq \\mathbf{p}(0)`,
    ];
    say(`the B-spline matrix is ${spokenExactMatrix(BSPLINE)}`);
    say('p of 0 equals one sixth of P zero plus 4 P one plus P two, equals ', ...spokenEnd(0));
    say('p of 1 equals one sixth of P one plus 4 P two plus P three, equals ', ...spokenEnd(1));
    say('P one is ', ...spokenPair(BSPLINE, 1), ', which is not p of 0: the curve passes near its points');
    return body;
  });

/** Catmull-Rom: its matrix, through P1 and P2 with the neighbours’ tangents. */
export const catmullRomBasisStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, pair, spokenPair, endPair, spokenEnd, mTex } = k;
    const body = [
      `M_{CR} &= ${mTex(CATMULL)} \\\\[4pt]`,
      `\\mathbf{p}(0) &= P_1 = ${pair(CATMULL, 1)} \\\\`,
      `\\mathbf{p}(1) &= P_2 = ${pair(CATMULL, 2)} \\\\`,
      `\\mathbf{p}'(0) &= \\tfrac{1}{2}(P_2 - P_0) = ${endPair(2)} \\\\`,
      `\\mathbf{p}'(1) &= \\tfrac{1}{2}(P_3 - P_1) = ${endPair(3)}`,
    ];
    say(`the Catmull-Rom matrix is ${spokenExactMatrix(CATMULL)}`);
    say('p of 0 is P one, ', ...spokenPair(CATMULL, 1), '; p of 1 is P two, ', ...spokenPair(CATMULL, 2));
    say('p prime of 0 is one half of P two minus P zero, ', ...spokenEnd(2));
    say('p prime of 1 is one half of P three minus P one, ', ...spokenEnd(3));
    return body;
  });

/** A typed matrix: its ends and end tangents from the rows of M. */
export const customMatrixStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, endPair, spokenEnd, power } = k;
    const body = [
      `\\mathbf{p}(t) &= ${power}\\, M\\, \\mathbf{G}, \\quad \\det M \\neq 0 \\\\[4pt]`,
      `\\mathbf{p}(0) &= [0\\ 0\\ 0\\ 1]\\, M\\, \\mathbf{G} = ${endPair(0)} \\\\`,
      `\\mathbf{p}(1) &= [1\\ 1\\ 1\\ 1]\\, M\\, \\mathbf{G} = ${endPair(1)} \\\\`,
      `\\mathbf{p}'(0) &= [0\\ 0\\ 1\\ 0]\\, M\\, \\mathbf{G} = ${endPair(2)} \\\\`,
      `\\mathbf{p}'(1) &= [3\\ 2\\ 1\\ 0]\\, M\\, \\mathbf{G} = ${endPair(3)}`,
    ];
    say('p of t equals the row t cubed, t squared, t, 1, times M, times G, for any M whose determinant is not 0');
    say('p of 0 is the row 0, 0, 0, 1 times M times G, equals ', ...spokenEnd(0));
    say('p of 1 is the row 1, 1, 1, 1 times M times G, equals ', ...spokenEnd(1));
    say('p prime of 0 is the row 0, 0, 1, 0 times M times G, equals ', ...spokenEnd(2));
    say('p prime of 1 is the row 3, 2, 1, 0 times M times G, equals ', ...spokenEnd(3));
    return body;
  });

/** The vertex shader: T · u_basis · G, with the active basis’s rows. */
export const vertexShaderStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, pair, spokenPair } = k;
    const body = [
      `\\texttt{T} &= (t^3,\\ t^2,\\ t,\\ 1) \\\\`,
      `\\mathbf{p} &= \\texttt{T} \\cdot \\texttt{u\\_basis} \\cdot \\mathbf{G} \\\\[4pt]`,
      `\\mathbf{G}_0 &= ${pair('active', 0)}, \\quad \\mathbf{G}_1 = ${pair('active', 1)} \\\\`,
      `\\mathbf{G}_2 &= ${pair('active', 2)}, \\quad \\mathbf{G}_3 = ${pair('active', 3)}`,
    ];
    say('per vertex, T is t cubed, t squared, t, 1');
    say('p equals T times u basis times G');
    say('G zero is ', ...spokenPair('active', 0), ', G one is ', ...spokenPair('active', 1));
    say('G two is ', ...spokenPair('active', 2), ', G three is ', ...spokenPair('active', 3));
    return body;
  });
