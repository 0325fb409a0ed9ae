/**
 * The lecture's equations as TeX, generated from the basis matrix (never hand-typed), with
 * numbered slots `\htmlId{hl-…}` where the live numbers go. Typeset once; the UI patches slots.
 */
import { basisPolynomial, entry, GEOMETRY_KEYS, hermiteConditions, type Mat4 } from '../../math/hermite';
import { ENTRY_COLOR } from '../display/palette';
import type { AppState } from '../state/intents';

/** What a slot shows: a named quantity the panel computes each frame. */
export type SlotValue =
  | { readonly kind: 'row'; readonly i: number } // [t³ t² t 1][i]
  | { readonly kind: 'entry'; readonly key: 'p0' | 'p1' | 'dp0' | 'dp1'; readonly axis: 0 | 1 }
  | { readonly kind: 'point'; readonly axis: 0 | 1 } // p(t)
  | { readonly kind: 'tangent'; readonly axis: 0 | 1 } // p′(t)
  | { readonly kind: 'basis'; readonly i: number } // Hᵢ(t)
  | { readonly kind: 'coef'; readonly i: number; readonly axis: 0 | 1 } // A..D
  | { readonly kind: 't' }
  /**
   * Any other live quantity of the state (the splines lesson's knots, joins and rule parameters),
   * named for tests and for the spoken twin's bookkeeping; `read` is pure.
   */
  | { readonly kind: 'live'; readonly name: string; readonly read: (state: AppState) => number };

/** A slot: its element id and what it shows, with how many decimals. */
export interface Slot {
  readonly id: string;
  readonly value: SlotValue;
  /** Decimals shown; −1 means "show only the sign as + or −" (for sums like a + b − c). */
  readonly digits: number;
  /** Show |value| (the sign is shown by a separate sign slot). */
  readonly abs: boolean;
}

/** TeX plus the slots it contains. */
export interface LectureTex {
  readonly tex: string;
  readonly slots: readonly Slot[];
  /**
   * The same equations in the same order and notation, with the same slots, broken onto more and
   * shorter lines: for a tall, narrow column. The panel typesets whichever of the two lets the
   * maths be larger in its room (the lecture's steps 1–4 in projector mode).
   */
  readonly narrow?: string;
}

const KEYS = GEOMETRY_KEYS;
const POINT_TEX = ['\\mathbf{p}_0', '\\mathbf{p}_1', "\\mathbf{p}'_0", "\\mathbf{p}'_1"];
const COORD_TEX = (axis: 0 | 1) => {
  const c = axis === 0 ? 'x' : 'y';
  return [`${c}_0`, `${c}_1`, `${c}'_0`, `${c}'_1`];
};
const COEF_NAMES = ['A', 'B', 'C', 'D'];

const colored = (i: number, tex: string) => `\\textcolor{${ENTRY_COLOR[KEYS[i] ?? 'p0']}}{${tex}}`;

/** A builder that hands out unique slot ids. */
export function slotter(prefix: string) {
  const slots: Slot[] = [];
  // width: 'n' and 't' boxes have a minimum width (matrix cells); 'i' is inline, no padding.
  const slot = (value: SlotValue, digits = 2, width: 'n' | 't' | 'i' = 'n', abs = false) => {
    const id = `${prefix}-${slots.length}`;
    slots.push({ id, value, digits, abs });
    return `\\htmlClass{hl-${width}}{\\htmlId{${id}}{0.00}}`;
  };
  /** "+ |v|" or "− |v|", patched live: a sum that reads like the lecture's. */
  const signed = (value: SlotValue, digits = 2) => {
    const id = `${prefix}-${slots.length}`;
    slots.push({ id, value, digits: -1, abs: false });
    return `\\mathbin{\\htmlId{${id}}{+}}${slot(value, digits, 'i', true)}`;
  };
  return { slots, slot, signed };
}

/** A matrix as a bmatrix, integers as written on the slide. */
export function matrixTex(m: Mat4): string {
  const rows: string[] = [];
  for (let r = 0; r < 4; r++) {
    rows.push([0, 1, 2, 3].map((c) => String(entry(m, r, c))).join(' & '));
  }
  return `\\begin{bmatrix}${rows.join(' \\\\ ')}\\end{bmatrix}`;
}

/** A polynomial given by [t³ t² t 1] weights, e.g. 2t^3 - 3t^2 + 1. */
export function polynomialTex(c: readonly number[]): string {
  const powers = ['t^3', 't^2', 't', ''];
  let out = '';
  for (let i = 0; i < 4; i++) {
    const k = c[i] ?? 0;
    if (k === 0) continue;
    const mag = Math.abs(k);
    const body = powers[i] === '' ? String(mag) : `${mag === 1 ? '' : mag}${powers[i]}`;
    out += out === '' ? (k < 0 ? `-${body}` : body) : k < 0 ? ` - ${body}` : ` + ${body}`;
  }
  return out === '' ? '0' : out;
}

/** A linear combination Σ cⱼ·symbolⱼ from one matrix row, e.g. 2x_0 - 2x_1 + x'_0 + x'_1. */
function rowCombination(m: Mat4, row: number, term: (j: number, coef: number) => string): string {
  let out = '';
  for (let j = 0; j < 4; j++) {
    const k = entry(m, row, j);
    if (k === 0) continue;
    const mag = Math.abs(k);
    const body = `${mag === 1 ? '' : mag}${term(j, k)}`;
    out += out === '' ? (k < 0 ? `-${body}` : body) : k < 0 ? ` - ${body}` : ` + ${body}`;
  }
  return out === '' ? '0' : out;
}

/** The same combination split after `first` terms: [the first terms, the rest with its sign]. */
function rowCombinationLines(
  m: Mat4,
  row: number,
  term: (j: number, coef: number) => string,
  first: number,
): [string, string] {
  const parts: string[] = [];
  for (let j = 0; j < 4; j++) {
    const k = entry(m, row, j);
    if (k === 0) continue;
    const mag = Math.abs(k);
    const body = `${mag === 1 ? '' : mag}${term(j, k)}`;
    parts.push(parts.length === 0 ? (k < 0 ? `-${body}` : body) : k < 0 ? `- ${body}` : `+ ${body}`);
  }
  return [parts.slice(0, first).join(' '), parts.slice(first).join(' ')];
}

/** The matrix form with live numbers, and the basis form (lecture steps 7 and 8). */
export function matrixFormTex(m: Mat4): LectureTex {
  const { slots, slot, signed } = slotter('mf');
  const G = `\\begin{bmatrix}${POINT_TEX.map((p, i) => colored(i, p)).join(' \\\\ ')}\\end{bmatrix}`;
  const row = `\\begin{bmatrix}${[0, 1, 2].map((i) => slot({ kind: 'row', i }, 3, 't')).join(' & ')} & 1\\end{bmatrix}`;
  const Gnum = `\\begin{bmatrix}${KEYS.map(
    (key, i) =>
      `${colored(i, slot({ kind: 'entry', key, axis: 0 }))} & ${colored(i, slot({ kind: 'entry', key, axis: 1 }))}`,
  ).join(' \\\\ ')}\\end{bmatrix}`;
  const result = `\\begin{bmatrix}${slot({ kind: 'point', axis: 0 })} & ${slot({ kind: 'point', axis: 1 })}\\end{bmatrix}`;
  const basis = KEYS.map((_, j) => `(${polynomialTex(basisPolynomial(j, m))})\\,${colored(j, POINT_TEX[j] ?? '')}`);
  const basisNum = KEYS.map(
    (_, j) =>
      `${j === 0 ? slot({ kind: 'basis', i: j }, 3, 'i') : signed({ kind: 'basis', i: j }, 3)}\\,${colored(j, POINT_TEX[j] ?? '')}`,
  );
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}(t) &= \\begin{bmatrix}t^3 & t^2 & t & 1\\end{bmatrix} \\underbrace{${matrixTex(m)}}_{M} \\, \\mathbf{G} \\\\[4pt]`,
    `\\mathbf{G} &= ${G} = ${Gnum} \\\\[4pt]`,
    `\\mathbf{p}(t) &= ${row}\\, M \\, \\mathbf{G} \\\\ &= ${result} \\\\[6pt]`,
    `\\mathbf{p}(t) &= ${basis[0]} + ${basis[1]} \\\\ &\\quad + ${basis[2]} + ${basis[3]} \\\\[4pt]`,
    `&= ${basisNum.join(' ')}`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/** The coefficients A–D = M·G and the lecture's "solve" formulas with numbers (steps 4–6). */
export function coefficientsTex(m: Mat4): LectureTex {
  const { slots, slot } = slotter('cf');
  const coef = `\\begin{bmatrix}${COEF_NAMES.map(
    (_, i) => `${slot({ kind: 'coef', i, axis: 0 })} & ${slot({ kind: 'coef', i, axis: 1 })}`,
  ).join(' \\\\ ')}\\end{bmatrix}`;
  const head = `\\begin{bmatrix}A_x & A_y \\\\ B_x & B_y \\\\ C_x & C_y \\\\ D_x & D_y\\end{bmatrix} = M \\begin{bmatrix}${KEYS.map((_, i) => colored(i, POINT_TEX[i] ?? '')).join(' \\\\ ')}\\end{bmatrix} = ${coef}`;
  const sym = COORD_TEX(0);
  const lines = COEF_NAMES.map((name, i) => {
    const symbolic = rowCombination(m, i, (j) => colored(j, sym[j] ?? ''));
    // A one-term row (C = x′0, D = x0) fits on one line; the others put the numbers underneath.
    const terms = [0, 1, 2, 3].filter((j) => entry(m, i, j) !== 0).length;
    if (terms <= 1) return `${name}_x &= ${symbolic} = ${slot({ kind: 'coef', i, axis: 0 }, 2, 'i')}`;
    const numeric = rowCombination(
      m,
      i,
      (j) => `(${colored(j, slot({ kind: 'entry', key: KEYS[j] ?? 'p0', axis: 0 }, 2, 'i'))})`,
    );
    return `${name}_x &= ${symbolic} \\\\ &= ${numeric} = ${slot({ kind: 'coef', i, axis: 0 }, 2, 'i')}`;
  });
  const tex = [`${head}`, '\\\\[8pt]', `\\begin{aligned}${lines.join(' \\\\ ')}\\end{aligned}`].join('\n');
  return { tex: `\\begin{gathered}${tex}\\end{gathered}`, slots };
}

/** Linear interpolation with live numbers (steps 1): p(t) = p0 + t(p1 − p0) = (1 − t)p0 + t p1. */
export function lerpTex(): LectureTex {
  const { slots, slot } = slotter('lp');
  const pt = (i: number, key: 'p0' | 'p1') => pointSlots(slot, key, i);
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}(t) &= ${colored(0, POINT_TEX[0] ?? '')} + t(${colored(1, POINT_TEX[1] ?? '')} - ${colored(0, POINT_TEX[0] ?? '')}) = ${colored(0, '(1-t)')}${colored(0, POINT_TEX[0] ?? '')} + ${colored(1, 't')}\\,${colored(1, POINT_TEX[1] ?? '')} \\\\[6pt]`,
    `&= (1 - ${slot({ kind: 't' }, 3, 'i')})\\,${pt(0, 'p0')} + ${slot({ kind: 't' }, 3, 'i')}\\,${pt(1, 'p1')} \\\\[4pt]`,
    `&= (${slot({ kind: 'point', axis: 0 }, 2, 'i')},\\ ${slot({ kind: 'point', axis: 1 }, 2, 'i')})`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/** A point entry as "(x, y)" with live slots, in its colour. */
function pointSlots(slot: ReturnType<typeof slotter>['slot'], key: (typeof KEYS)[number], i: number): string {
  return colored(
    i,
    `(${slot({ kind: 'entry', key, axis: 0 }, 2, 'i')},\\ ${slot({ kind: 'entry', key, axis: 1 }, 2, 'i')})`,
  );
}

/**
 * The seed lecture's steps' equations with live numbers, one function per step (lectureSteps.ts
 * names them in each step's record), in the slides' order and notation. Each step is
 * self-contained (in a lecture step the side column shows only the step), and no step writes a
 * symbol a later step introduces: M and G first appear in step 7, the basis polynomials in
 * step 8. `prefix` makes the step's slot ids unique on the page (lecture.ts hands it out).
 */
function stepKit(prefix: string) {
  const { slots, slot, signed } = slotter(prefix);
  const P = (i: number) => colored(i, POINT_TEX[i] ?? '');
  const coordSym = (axis: 0 | 1) => (i: number) => colored(i, COORD_TEX(axis)[i] ?? '');
  const X = coordSym(0);
  const num = (key: (typeof KEYS)[number], axis: 0 | 1, i: number) =>
    colored(i, slot({ kind: 'entry', key, axis }, 2, 'i'));
  const t = () => slot({ kind: 't' }, 3, 'i');
  return { slots, slot, signed, P, coordSym, X, num, t };
}

/** Step 1, linear interpolation: p(0), p(1), x(t) and y(t) by lerp. */
export function linearStepTex(_m: Mat4, prefix: string): LectureTex {
  const { slots, slot, P, coordSym, X, num, t } = stepKit(prefix);
  const head = [
    `\\mathbf{p}(0) &= ${P(0)} = ${pointSlots(slot, 'p0', 0)} \\\\`,
    `\\mathbf{p}(1) &= ${P(1)} = ${pointSlots(slot, 'p1', 1)} \\\\[4pt]`,
    `\\mathbf{p}(t) &= (x(t),\\ y(t)) \\\\`,
    `x(0) &= ${X(0)}, \\quad x(1) = ${X(1)} \\\\`,
    `y(0) &= ${coordSym(1)(0)}, \\quad y(1) = ${coordSym(1)(1)} \\\\[4pt]`,
  ];
  // each lerp line's parts once (their slots are shared by the wide and the narrow layout)
  const lerpParts = ([0, 1] as const).map((axis) => {
    const S = coordSym(axis);
    return [
      `${axis === 0 ? 'x' : 'y'}(t) &= ${S(0)} + t(${S(1)} - ${S(0)})`,
      `= (1-t)\\,${S(0)} + t\\,${S(1)}`,
      `= (1 - ${t()})(${num('p0', axis, 0)}) + ${t()}\\,(${num('p1', axis, 1)})`,
      `= ${slot({ kind: 'point', axis }, 2, 'i')}`,
    ] as const;
  });
  const [x, y] = lerpParts as [(typeof lerpParts)[0], (typeof lerpParts)[0]];
  const lerp = [`\\mathbf{p}(t) &= ${P(0)} + t(${P(1)} - ${P(0)})`, `= (1-t)\\,${P(0)} + t\\,${P(1)}`];
  const tex = [
    '\\begin{aligned}',
    ...head,
    `${lerp.join(' ')} \\\\[4pt]`,
    `${x[0]} ${x[1]} \\\\ &${x[2]} ${x[3]} \\\\[2pt]`,
    `${y[0]} ${y[1]} \\\\ &${y[2]} ${y[3]}`,
    '\\end{aligned}',
  ].join('\n');
  const narrow = [
    '\\begin{aligned}',
    ...head,
    `${lerp[0]} \\\\ &${lerp[1]} \\\\[4pt]`,
    `${x[0]} \\\\ &${x[1]} \\\\ &${x[2]} \\\\ &${x[3]} \\\\[2pt]`,
    `${y[0]} \\\\ &${y[1]} \\\\ &${y[2]} \\\\ &${y[3]}`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots, narrow };
}

/** Step 2, Hermite interpolation: the two points and two tangents. */
export function hermiteStepTex(_m: Mat4, prefix: string): LectureTex {
  const { slots, slot, P } = stepKit(prefix);
  const ends = ['\\mathbf{p}(0)', '\\mathbf{p}(1)', "\\mathbf{p}'(0)", "\\mathbf{p}'(1)"].map(
    (lhs, i) => [`${lhs} &= ${P(i)}`, `= ${pointSlots(slot, KEYS[i] ?? 'p0', i)}`] as const,
  );
  const tex = `\\begin{aligned}${ends.map(([a, b]) => `${a} ${b}`).join(' \\\\\n')}\\end{aligned}`;
  // each end's value under its name
  const narrow = `\\begin{aligned}${ends.map(([a, b]) => `${a} \\\\ &${b}`).join(' \\\\[6pt]\n')}\\end{aligned}`;
  return { tex, slots, narrow };
}

/** Step 3, coordinate functions: each axis's four end conditions. */
export function coordinatesStepTex(_m: Mat4, prefix: string): LectureTex {
  const { slots, coordSym, num } = stepKit(prefix);
  // per axis its four conditions x(0), x(1), x′(0), x′(1), in the slide's order
  const conds = ([0, 1] as const).map((axis) => {
    const c = axis === 0 ? 'x' : 'y';
    const S = coordSym(axis);
    return ['(0)', '(1)', "'(0)", "'(1)"].map((at, i) => `${c}${at} &= ${S(i)} = ${num(KEYS[i] ?? 'p0', axis, i)}`);
  });
  // two columns: x(0) | x(1) over x′(0) | x′(1); narrow: one column, the same order
  const pairs = conds.map((q) => `${q[0]} & ${q[1]} \\\\\n${q[2]} & ${q[3]}`);
  const tex = `\\begin{aligned}${pairs[0]} \\\\[6pt] ${pairs[1]}\\end{aligned}`;
  const narrow = `\\begin{aligned}${conds.map((q) => q.join(' \\\\\n')).join(' \\\\[6pt]\n')}\\end{aligned}`;
  return { tex, slots, narrow };
}

/** Step 4, a cubic is needed: x(t) = At³ + Bt² + Ct + D and x′(t), live. */
export function cubicStepTex(_m: Mat4, prefix: string): LectureTex {
  const { slots, slot, t } = stepKit(prefix);
  const c = (i: number) => slot({ kind: 'coef', i, axis: 0 }, 2, 'i');
  const head = [`x(t) &= At^3 + Bt^2 + Ct + D \\\\`, `x'(t) &= 3At^2 + 2Bt + C \\\\[6pt]`];
  const xt = `x(t) &= (${c(0)})\\,t^3 + (${c(1)})\\,t^2 \\\\ &\\quad + (${c(2)})\\,t + (${c(3)}) \\\\`;
  const dx = [`x'(t) &= 3(${c(0)})\\,t^2`, `+ 2(${c(1)})\\,t + (${c(2)})`] as const;
  const at = [
    `x(${t()}) &= ${slot({ kind: 'point', axis: 0 }, 2, 'i')},`,
    `x'(${t()}) = ${slot({ kind: 'tangent', axis: 0 }, 2, 'i')}`,
  ] as const;
  const tex = [
    '\\begin{aligned}',
    ...head,
    xt,
    `${dx[0]} ${dx[1]} \\\\[6pt]`,
    `${at[0]} \\quad ${at[1]}`,
    '\\end{aligned}',
  ].join('\n');
  // x′(t) after its first term, and x and x′ at t on lines of their own, aligned apart (the
  // wider x′(0.300) would push the equations above to the right)
  const narrow = [
    '\\begin{gathered}\\begin{aligned}',
    ...head,
    xt,
    `${dx[0]} \\\\ &\\quad ${dx[1]}`,
    '\\end{aligned} \\\\[10pt] \\begin{aligned}',
    `${at[0]} \\\\ ${at[1].replace(' = ', ' &= ')}`,
    '\\end{aligned}\\end{gathered}',
  ].join('\n');
  return { tex, slots, narrow };
}

/** Step 5, solve for A, B, C, D: the conditions matrix and the solve formulas. */
export function solveStepTex(m: Mat4, prefix: string): LectureTex {
  const { slots, slot, X, num } = stepKit(prefix);
  const cond = hermiteConditions();
  const lhs = `\\begin{bmatrix}${[0, 1, 2, 3].map(X).join(' \\\\ ')}\\end{bmatrix}`;
  const conds = "\\begin{matrix}x(0) \\\\ x(1) \\\\ x'(0) \\\\ x'(1)\\end{matrix}";
  const system = `${conds} \\;\\; ${lhs} = ${matrixTex(cond)} \\begin{bmatrix}A \\\\ B \\\\ C \\\\ D\\end{bmatrix}`;
  const lines = COEF_NAMES.map((name, i) => {
    const symbolic = rowCombination(m, i, (j) => X(j));
    const value = slot({ kind: 'coef', i, axis: 0 }, 2, 'i');
    const terms = [0, 1, 2, 3].filter((j) => entry(m, i, j) !== 0).length;
    if (terms <= 1) return `${name} &= ${symbolic} = ${value}`;
    // the numbers substituted, two terms a line, so the step fits a projector's column
    const [first, rest] = rowCombinationLines(m, i, (j) => `(${num(KEYS[j] ?? 'p0', 0, j)})`, 2);
    return `${name} &= ${symbolic} \\\\ &= ${first} \\\\ &\\quad ${rest} = ${value}`;
  });
  const tex = `\\begin{gathered}${system} \\\\[10pt] \\begin{aligned}${lines.join(' \\\\ ')}\\end{aligned}\\end{gathered}`;
  return { tex, slots };
}

/** Step 6, the polynomial in the points. */
export function polynomialStepTex(m: Mat4, prefix: string): LectureTex {
  const { slots, slot, P, t } = stepKit(prefix);
  const powers = ['t^3', 't^2', 't', '(1)'];
  const terms = COEF_NAMES.map((_, i) => {
    const comb = rowCombination(m, i, (j) => P(j));
    const single = [0, 1, 2, 3].filter((j) => entry(m, i, j) !== 0).length === 1;
    return `${single ? comb : `(${comb})`}\\,${powers[i]}`;
  });
  const nums = COEF_NAMES.map(
    (_, i) =>
      `(${slot({ kind: 'coef', i, axis: 0 }, 2, 'i')},\\ ${slot({ kind: 'coef', i, axis: 1 }, 2, 'i')})\\,${powers[i]}`,
  );
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}(t) &= ${terms[0]} \\\\ &+ ${terms[1]} \\\\ &+ ${terms[2]} + ${terms[3]} \\\\[6pt]`,
    `&= ${nums[0]} \\\\ &+ ${nums[1]} \\\\ &+ ${nums[2]} \\\\ &+ ${nums[3]} \\\\[4pt]`,
    `\\mathbf{p}(${t()}) &= (${slot({ kind: 'point', axis: 0 }, 2, 'i')},\\ ${slot({ kind: 'point', axis: 1 }, 2, 'i')})`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/** Step 7, the matrix form [t³ t² t 1] · M · G. */
export function matrixStepTex(m: Mat4, prefix: string): LectureTex {
  const { slots, slot, P, t } = stepKit(prefix);
  const G = `\\begin{bmatrix}${[0, 1, 2, 3].map(P).join(' \\\\ ')}\\end{bmatrix}`;
  const row = `\\begin{bmatrix}${[0, 1, 2].map((i) => slot({ kind: 'row', i }, 3, 't')).join(' & ')} & 1\\end{bmatrix}`;
  const Gnum = `\\begin{bmatrix}${KEYS.map(
    (key, i) =>
      `${colored(i, slot({ kind: 'entry', key, axis: 0 }))} & ${colored(i, slot({ kind: 'entry', key, axis: 1 }))}`,
  ).join(' \\\\ ')}\\end{bmatrix}`;
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}(t) &= \\begin{bmatrix}t^3 & t^2 & t & 1\\end{bmatrix} M \\, \\mathbf{G} \\\\[6pt]`,
    `M &= ${matrixTex(m)} \\\\ &= ${matrixTex(hermiteConditions())}^{-1} \\\\[6pt]`,
    `\\mathbf{G} &= ${G} = ${Gnum} \\\\[6pt]`,
    `\\mathbf{p}(${t()}) &= ${row}\\, M \\, \\mathbf{G} \\\\ &= (${slot({ kind: 'point', axis: 0 }, 2, 'i')},\\ ${slot({ kind: 'point', axis: 1 }, 2, 'i')})`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}

/** Step 8, the basis functions Hᵢ(t). */
export function basisStepTex(m: Mat4, prefix: string): LectureTex {
  const { slots, slot, signed, P, t } = stepKit(prefix);
  const basis = KEYS.map((_, j) => `(${polynomialTex(basisPolynomial(j, m))})\\,${P(j)}`);
  const h = (j: number) =>
    `${j === 0 ? slot({ kind: 'basis', i: j }, 3, 'i') : signed({ kind: 'basis', i: j }, 3)}\\,${P(j)}`;
  const tex = [
    '\\begin{aligned}',
    `\\mathbf{p}(t) &= ${basis[0]} \\\\ &+ ${basis[1]} \\\\ &+ ${basis[2]} \\\\ &+ ${basis[3]} \\\\[6pt]`,
    `&= H_0(t)\\,${P(0)} + H_1(t)\\,${P(1)} \\\\ &+ H_2(t)\\,${P(2)} + H_3(t)\\,${P(3)} \\\\[6pt]`,
    `\\mathbf{p}(${t()}) &= ${h(0)} ${h(1)} \\\\ &\\quad ${h(2)} ${h(3)}`,
    '\\end{aligned}',
  ].join('\n');
  return { tex, slots };
}
