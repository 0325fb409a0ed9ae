/**
 * The splines lesson's equations (its records are in splineSteps.ts), as TeX with live slots and as the
 * spoken twin, sentence for sentence. Every number is read from the spline itself: the knot the
 * formulas are about is the selected knot if it is a join (an interior knot, or any knot of a
 * closed spline), else knot 1; its neighbours follow the rules' end convention (reflection past
 * the ends of an open spline, CURVES.md); the tangents are the rule's own (`knotTangents`) and
 * the join numbers are measured from the two segments' polynomials (`measureJoin`).
 *
 * Allocation convention: the per-spline quantities are computed once per spline object and knot
 * (a one-entry cache), so the many slots of one frame share one computation.
 */
import { derivativeRowAt } from '../../math/derivative';
import { HERMITE_MATRIX } from '../../math/hermite';
import { neighbourPoint, ruleParams } from '../../math/splineRules';
import type { Vec2 } from '../../math/vec';
import { vec2 } from '../../math/vec';
import { knotTangents, measureJoin, type Spline } from '../spline/spline';
import type { AppState } from '../state/intents';
import { sceneSegment, sceneT } from '../state/scene';
import { type LectureTex, type SlotValue, slotter } from './lectureTex';
import type { Speech, SpeechLine, SpokenSlot } from './speechWords';

/** The knot the lesson's formulas are about (see the module comment). */
export function lessonKnot(state: AppState): number {
  const s = state.scene.spline;
  const n = s.knots.length;
  const k = state.selectedKnot;
  if (s.closed || (k > 0 && k < n - 1)) return Math.min(k, n - 1);
  return Math.min(1, n - 1);
}

interface KnotFacts {
  /** Neighbours p_{j−1}, p_j, p_{j+1}, p_{j+2} (reflected past open ends). */
  readonly pts: readonly [Vec2, Vec2, Vec2, Vec2];
  readonly inT: Vec2;
  readonly outT: Vec2;
  /** out_{j−1} (starts the segment before) and in_{j+1} (ends the segment after). */
  readonly outPrev: Vec2;
  readonly inNext: Vec2;
  /** |p′(j⁺) − p′(j⁻)|, the angle in degrees (NaN without a direction), |p″ jump|. */
  readonly c1: number;
  readonly angle: number;
  readonly c2: number;
  /** Knot intervals d_{j−1}, d_j, d_{j+1} = |Δp|^α (α from a Catmull-Rom rule, else 0). */
  readonly d: readonly [number, number, number];
  readonly alpha: number;
  readonly tension: number;
}

const velocity = vec2();

let cacheSpline: Spline | null = null;
let cacheKnot = -1;
let cacheFacts: KnotFacts | null = null;

function facts(state: AppState): KnotFacts {
  const s = state.scene.spline;
  const j = lessonKnot(state);
  if (s === cacheSpline && j === cacheKnot && cacheFacts) return cacheFacts;
  const points = s.knots.map((k) => k.p);
  const at = (i: number): Vec2 => neighbourPoint(points, i, s.closed);
  const { ins, outs } = knotTangents(s);
  const m = measureJoin(s, j);
  const { alpha, tension } = ruleParams(s.rule);
  const interval = (a: Vec2, b: Vec2) => Math.hypot(b[0] - a[0], b[1] - a[1]) ** alpha;
  const pts: [Vec2, Vec2, Vec2, Vec2] = [at(j - 1), at(j), at(j + 1), at(j + 2)];
  cacheFacts = {
    pts,
    inT: ins[j] ?? [0, 0],
    outT: outs[j] ?? [0, 0],
    outPrev: outs[(j - 1 + s.knots.length) % s.knots.length] ?? [0, 0],
    inNext: ins[(j + 1) % s.knots.length] ?? [0, 0],
    c1: m?.c1 ?? 0,
    angle: m?.g1 == null ? Number.NaN : (m.g1 * 180) / Math.PI,
    c2: m?.c2 ?? 0,
    d: [interval(pts[0], pts[1]), interval(pts[1], pts[2]), interval(pts[2], pts[3])],
    alpha,
    tension,
  };
  cacheSpline = s;
  cacheKnot = j;
  return cacheFacts;
}

const live = (name: string, read: (f: KnotFacts, state: AppState) => number): SlotValue => ({
  kind: 'live',
  name,
  read: (state) => read(facts(state), state),
});

/** The quantities the lesson's slots show. */
const Q = {
  /** Knot index j + offset (as the formulas name it; wrapped for closed splines). */
  index: (offset: number) =>
    live(`index${offset}`, (_f, st) => {
      const n = st.scene.spline.knots.length;
      const i = lessonKnot(st) + offset;
      return st.scene.spline.closed ? ((i % n) + n) % n : i;
    }),
  point: (offset: -1 | 0 | 1 | 2, axis: 0 | 1) => live(`p${offset}.${axis}`, (f) => f.pts[offset + 1]?.[axis] ?? 0),
  inT: (axis: 0 | 1) => live(`in.${axis}`, (f) => f.inT[axis]),
  outT: (axis: 0 | 1) => live(`out.${axis}`, (f) => f.outT[axis]),
  outPrev: (axis: 0 | 1) => live(`outPrev.${axis}`, (f) => f.outPrev[axis]),
  inNext: (axis: 0 | 1) => live(`inNext.${axis}`, (f) => f.inNext[axis]),
  c1: live('c1', (f) => f.c1),
  angle: live('angle', (f) => f.angle),
  c2: live('c2', (f) => f.c2),
  d: (i: 0 | 1 | 2) => live(`d${i}`, (f) => f.d[i]),
  alpha: live('alpha', (f) => f.alpha),
  tension: live('tension', (f) => f.tension),
  oneMinusC: live('1-c', (f) => 1 - f.tension),
  /** |m_j|: the speed at the knot (the lessons' splines are Hermite segments; t and u agree). */
  knotSpeed: live('knotSpeed', (f) => Math.hypot(f.outT[0], f.outT[1])),
  /** u and the speed |p′(u)| there (the segment under u's own derivative row). */
  u: live('u', (_f, st) => st.scene.u),
  speed: live('speed', (_f, st) => {
    const v = derivativeRowAt(sceneSegment(st.scene), HERMITE_MATRIX, sceneT(st.scene), velocity);
    return Math.hypot(v[0], v[1]);
  }),
};

/** The helpers a step's equations are written with: slots for the TeX, `say` for the speech. */
function splineKit(prefix: string) {
  const { slots, slot } = slotter(prefix);
  const lines: SpeechLine[] = [];
  const say = (...parts: (string | SpokenSlot)[]) => lines.push(parts);
  const s = (v: SlotValue, digits = 2): SpokenSlot => ({ value: v, digits });
  const idx = (offset: number) => slot(Q.index(offset), 0, 'i');
  const P = (offset: number) => `\\mathbf{p}_{${idx(offset)}}`;
  const pt = (offset: -1 | 0 | 1 | 2) => `(${slot(Q.point(offset, 0), 2, 'i')},\\ ${slot(Q.point(offset, 1), 2, 'i')})`;
  const vec = (f: (axis: 0 | 1) => SlotValue) => `(${slot(f(0), 2, 'i')},\\ ${slot(f(1), 2, 'i')})`;
  const spokenPt = (offset: -1 | 0 | 1 | 2): SpeechLine => [
    '(',
    s(Q.point(offset, 0)),
    ', ',
    s(Q.point(offset, 1)),
    ')',
  ];
  /** G as a 4 × 2 matrix of live numbers: knots j+a and j+b, then two tangents. */
  const col = (a: -1 | 0, b: 0 | 1, t0: (axis: 0 | 1) => SlotValue, t1: (axis: 0 | 1) => SlotValue) => {
    const row = (x: SlotValue, y: SlotValue) => `${slot(x, 2)} & ${slot(y, 2)}`;
    return `\\begin{bmatrix} ${row(Q.point(a, 0), Q.point(a, 1))} \\\\ ${row(Q.point(b, 0), Q.point(b, 1))} \\\\ ${row(t0(0), t0(1))} \\\\ ${row(t1(0), t1(1))} \\end{bmatrix}`;
  };
  const spokenVec = (f: (axis: 0 | 1) => SlotValue): SpeechLine => ['(', s(f(0)), ', ', s(f(1)), ')'];
  const knotWord = (offset: number): SpeechLine => ['p ', s(Q.index(offset), 0)];
  return { slots, slot, lines, say, s, idx, P, pt, vec, spokenPt, col, spokenVec, knotWord };
}

type Kit = ReturnType<typeof splineKit>;

/** The TeX and the speech of one step, built side by side from its body (the TeX lines; `say` fills the speech). */
function build(prefix: string, body: (k: Kit) => string[]): { tex: LectureTex; speech: Speech } {
  const k = splineKit(prefix);
  const { slots, lines } = k;
  const texLines = body(k);
  const tex = ['\\begin{aligned}', ...texLines, '\\end{aligned}'].join('\n');
  return { tex: { tex, slots }, speech: { lines } };
}

/** Joining two segments: G of the segments either side of the knot. */
export const joinStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { say, s, idx, P, pt, spokenPt, col, spokenVec, knotWord } = k;
    const body = [
      `\\mathbf{p}(u) &= [t^3\\ t^2\\ t\\ 1]\\; M\\; \\mathbf{G}_i, \\quad i = \\lfloor u \\rfloor,\\ t = u - i \\\\[4pt]`,
      `\\mathbf{G}_{${idx(-1)}} &= \\begin{bmatrix} ${P(-1)} \\\\ ${P(0)} \\\\ \\mathrm{out}_{${idx(-1)}} \\\\ \\mathrm{in}_{${idx(0)}} \\end{bmatrix} = ${col(-1, 0, Q.outPrev, Q.inT)} \\\\[4pt]`,
      `\\mathbf{G}_{${idx(0)}} &= \\begin{bmatrix} ${P(0)} \\\\ ${P(1)} \\\\ \\mathrm{out}_{${idx(0)}} \\\\ \\mathrm{in}_{${idx(1)}} \\end{bmatrix} = ${col(0, 1, Q.outT, Q.inNext)} \\\\[4pt]`,
      `\\text{join: } ${P(0)} &= ${pt(0)}`,
    ];
    say(
      'p of u equals the row t cubed, t squared, t, 1, times M, times G i, where i is the whole part of u and t is u minus i',
    );
    say(
      'segment ',
      s(Q.index(-1), 0),
      ' has G equal to ',
      ...knotWord(-1),
      ', ',
      ...knotWord(0),
      ', out ',
      s(Q.index(-1), 0),
      ', in ',
      s(Q.index(0), 0),
      '; equals ',
      ...spokenPt(-1),
      ', ',
      ...spokenPt(0),
      ', ',
      ...spokenVec(Q.outPrev),
      ', ',
      ...spokenVec(Q.inT),
    );
    say(
      'segment ',
      s(Q.index(0), 0),
      ' has G equal to ',
      ...knotWord(0),
      ', ',
      ...knotWord(1),
      ', out ',
      s(Q.index(0), 0),
      ', in ',
      s(Q.index(1), 0),
      '; equals ',
      ...spokenPt(0),
      ', ',
      ...spokenPt(1),
      ', ',
      ...spokenVec(Q.outT),
      ', ',
      ...spokenVec(Q.inNext),
    );
    say('the join ', ...knotWord(0), ' equals ', ...spokenPt(0), ', the end of one segment and the start of the next');
    return body;
  });

/** C0, G1, C1: the tangents either side of the join, measured. */
export const continuityStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { slot, say, s, idx, vec, spokenVec } = k;
    const body = [
      `\\mathbf{p}'(u^-) &= \\mathrm{in}_{${idx(0)}} = ${vec(Q.inT)} \\\\`,
      `\\mathbf{p}'(u^+) &= \\mathrm{out}_{${idx(0)}} = ${vec(Q.outT)} \\\\[4pt]`,
      `|\\mathbf{p}'(u^+) - \\mathbf{p}'(u^-)| &= ${slot(Q.c1, 3, 'i')} \\\\`,
      `\\angle(\\mathrm{in}, \\mathrm{out}) &= ${slot(Q.angle, 1, 'i')}^\\circ, \\quad |\\Delta \\mathbf{p}''| = ${slot(Q.c2, 2, 'i')} \\\\[4pt]`,
      `\\text{C0: } & \\mathbf{p}(u^-) = \\mathbf{p}(u^+) \\text{ (always)} \\\\`,
      `\\text{G1: } & \\angle = 0^\\circ \\qquad \\text{C1: } \\mathrm{in} = \\mathrm{out}`,
    ];
    say(
      'at knot ',
      s(Q.index(0), 0),
      ', p prime from the left is in equals ',
      ...spokenVec(Q.inT),
      '; from the right, out equals ',
      ...spokenVec(Q.outT),
    );
    say(
      'the jump in p prime is ',
      s(Q.c1, 3),
      '; the angle between them is ',
      s(Q.angle, 1),
      ' degrees; the jump in p double prime is ',
      s(Q.c2, 2),
    );
    say('C0: the segments meet, always. G1: the angle is 0 degrees. C1: in equals out');
    return body;
  });

/** Catmull-Rom and cardinal: the tangent from the neighbours (cardinal: times 1 − c). */
const neighbourStep =
  (cardinal: boolean) =>
  (prefix: string): { tex: LectureTex; speech: Speech } =>
    build(prefix, (k) => {
      const { slot, say, s, idx, P, pt, vec, spokenPt, spokenVec, knotWord } = k;
      const factor = cardinal ? `(1 - ${slot(Q.tension, 2, 'i')})` : '';
      const body = [
        `\\mathbf{m}_{${idx(0)}} &= ${cardinal ? '(1 - c)\\,' : ''}\\tfrac{1}{2}\\,(${P(1)} - ${P(-1)}) \\\\`,
        ...(cardinal
          ? [`&= ${factor}\\tfrac{1}{2}\\,[\\,${pt(1)} \\\\ &\\qquad - ${pt(-1)}\\,] \\\\`]
          : [`&= \\tfrac{1}{2}\\,(${pt(1)} - ${pt(-1)}) \\\\`]),
        `&= ${vec(Q.outT)} = \\mathrm{in}_{${idx(0)}} = \\mathrm{out}_{${idx(0)}}`,
        ...(cardinal
          ? [
              `\\\\[4pt] c &= ${slot(Q.tension, 2, 'i')} \\\\ c = 0 &: \\text{Catmull-Rom}, \\quad c = 1: \\mathbf{m} = 0`,
            ]
          : []),
      ];
      say(
        'm ',
        s(Q.index(0), 0),
        cardinal ? ' equals 1 minus c, times one half of ' : ' equals one half of ',
        ...knotWord(1),
        ' minus ',
        ...knotWord(-1),
      );
      say(
        'equals ',
        ...(cardinal ? ['1 minus ', s(Q.tension), ', times '] : []),
        'one half of ',
        ...spokenPt(1),
        ' minus ',
        ...spokenPt(-1),
        '; equals ',
        ...spokenVec(Q.outT),
        ', the in and the out tangent',
      );
      if (cardinal) say('c equals ', s(Q.tension), '; c equal to 0 is Catmull-Rom; c equal to 1 gives zero tangents');
      return body;
    });

/** Centripetal: the knot intervals |Δp|^α and the non-uniform tangent. */
export const centripetalStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { slot, say, s, idx, P, vec, spokenVec } = k;
    const body = [
      `d_k &= |\\mathbf{p}_{k+1} - \\mathbf{p}_k|^{\\alpha}, \\quad \\alpha = ${slot(Q.alpha, 2, 'i')} \\\\`,
      `d_{${idx(-1)}} &= ${slot(Q.d(0), 3, 'i')},\\ \\ d_{${idx(0)}} = ${slot(Q.d(1), 3, 'i')},\\ \\ d_{${idx(1)}} = ${slot(Q.d(2), 3, 'i')} \\\\[4pt]`,
      `\\mathbf{m}_{${idx(0)}} &= \\frac{${P(0)} - ${P(-1)}}{d_{${idx(-1)}}} - \\frac{${P(1)} - ${P(-1)}}{d_{${idx(-1)}} + d_{${idx(0)}}} + \\frac{${P(1)} - ${P(0)}}{d_{${idx(0)}}} \\\\[4pt]`,
      `\\mathrm{out}_{${idx(0)}} &= d_{${idx(0)}}\\,\\mathbf{m}_{${idx(0)}} = ${vec(Q.outT)} \\\\`,
      `\\alpha &= 0 \\text{ uniform},\\ \\ 1 \\text{ chordal} \\\\`,
      `\\alpha &= \\tfrac12 \\text{ centripetal: no loops}`,
    ];
    say('d k equals the distance from p k to p k plus 1, to the power alpha; alpha equals ', s(Q.alpha));
    say(
      'd ',
      s(Q.index(-1), 0),
      ' equals ',
      s(Q.d(0), 3),
      ', d ',
      s(Q.index(0), 0),
      ' equals ',
      s(Q.d(1), 3),
      ', d ',
      s(Q.index(1), 0),
      ' equals ',
      s(Q.d(2), 3),
    );
    say(
      'the tangent over the knot parameter, m, is the difference quotient to the left over d before, minus the chord over both intervals, plus the difference quotient to the right',
    );
    say('out ', s(Q.index(0), 0), ' equals d times m, equals ', ...spokenVec(Q.outT));
    say('alpha 0 is uniform, one half is centripetal, which never loops within a segment, 1 is chordal');
    return body;
  });

/** Catmull-Rom: the tangent from the neighbours. */
export const catmullRomStep = neighbourStep(false);

/** Cardinal splines: the same tangent times 1 − c. */
export const cardinalStep = neighbourStep(true);

/**
 * The speed step: the point moves at |p′|, so equal steps of u cover |p′| Δu each; the cardinal
 * tangent (1 − c)·½(p_{j+1} − p_{j−1}) is the speed at the knot, and c → 1 stops the point there.
 */
export const speedStep = (prefix: string): { tex: LectureTex; speech: Speech } =>
  build(prefix, (k) => {
    const { slot, say, s, idx, P } = k;
    const body = [
      `\\Delta s &\\approx |\\mathbf{p}'(u)|\\,\\Delta u \\\\`,
      `|\\mathbf{p}'(u)| &= ${slot(Q.speed, 2, 'i')}, \\quad u = ${slot(Q.u, 3, 'i')} \\\\[4pt]`,
      `\\mathbf{p}'(${idx(0)}) &= \\mathbf{m}_{${idx(0)}} = (1 - c)\\,\\tfrac{1}{2}\\,(${P(1)} - ${P(-1)}) \\\\`,
      `|\\mathbf{m}_{${idx(0)}}| &= ${slot(Q.knotSpeed, 2, 'i')}, \\quad c = ${slot(Q.tension, 2, 'i')} \\\\[4pt]`,
      `c \\to 1 &: \\mathbf{m} \\to 0, \\ \\text{a corner}`,
    ];
    say('the arc length covered, delta s, is about the speed, the length of p prime of u, times delta u');
    say('the speed is ', s(Q.speed), ', at u equal to ', s(Q.u, 3));
    say(
      'p prime at knot ',
      s(Q.index(0), 0),
      ' is m ',
      s(Q.index(0), 0),
      ', 1 minus c, times one half of p ',
      s(Q.index(1), 0),
      ' minus p ',
      s(Q.index(-1), 0),
    );
    say('its length is ', s(Q.knotSpeed), '; c equals ', s(Q.tension));
    say('as c goes to 1, m goes to 0: the point stops at the knot, and the curve can turn a corner there');
    return body;
  });
