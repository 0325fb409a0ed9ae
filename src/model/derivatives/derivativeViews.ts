/**
 * The Derivatives workspace's numbers (docs/derivatives.md): the readouts at the scene's t (or u
 * on a spline), the features list as sentences, and the arc length over the whole curve. Pure.
 *
 * The parameter is t for the lecture's one segment and u ∈ [0, n] for a spline of n > 1 segments
 * (as the toolbar's p(u)); speed and κ on u are the segment's at its local t (d/du = d/dt there).
 *
 * Allocation convention: the arc length and the features are built once per (segments, basis
 * matrix) pair — each segment's once per (segment, matrix) — and memoised by their identities (segments are shared and frozen per spline, the
 * matrices are frozen constants), so a frame that only moves t allocates nothing; `readoutsInto`
 * writes into a caller's record.
 */
import { type ArcLength, arcLengthAt, arcLengthOf } from '../../math/arcLength';
import { curvatureAt, speedAt } from '../../math/derivative';
import { type Feature, type FeatureKind, segmentFeatures } from '../../math/features';
import type { Geometry, Mat4 } from '../../math/hermite';
import { type SplineArc, type SplineFeature, splineArcFrom, splineFeaturesFrom } from '../../math/splineArc';
import { formatNumber } from '../core/format';
import { segments } from '../spline/spline';
import { basisFor, type Scene, sceneSegmentCount, sceneT, segmentIndex } from '../state/scene';

/** What the workspace knows about one curve: its arc length and its features. */
export interface CurveDerivatives {
  readonly arc: SplineArc;
  readonly features: readonly SplineFeature[];
  /** One sentence per feature, in order of u: "cusp, t = 0.500" (with the segment on a spline). */
  readonly items: readonly string[];
}

const memo = new WeakMap<readonly Geometry[], WeakMap<Mat4, CurveDerivatives>>();

/** One segment's arc length and features. */
interface SegmentDerivatives {
  readonly arc: ArcLength;
  readonly features: readonly Feature[];
}

// By the segment's identity too: a knot drag makes a new segment list every frame but new
// segments only where it changed them (four under a local rule), so the quadrature and the root
// finding run for those alone, not for every segment of a long spline.
const bySegment = new WeakMap<Geometry, WeakMap<Mat4, SegmentDerivatives>>();

function segmentDerivatives(g: Geometry, m: Mat4): SegmentDerivatives {
  let byMatrix = bySegment.get(g);
  const hit = byMatrix?.get(m);
  if (hit) return hit;
  const arc = arcLengthOf(g, m);
  const made: SegmentDerivatives = { arc, features: segmentFeatures(g, m, arc) };
  if (!byMatrix) {
    byMatrix = new WeakMap();
    bySegment.set(g, byMatrix);
  }
  byMatrix.set(m, made);
  return made;
}

/** The curve's derivatives for segments `segs` drawn with basis m (memoised). */
export function curveDerivatives(segs: readonly Geometry[], m: Mat4): CurveDerivatives {
  let byMatrix = memo.get(segs);
  const hit = byMatrix?.get(m);
  if (hit) return hit;
  const each = segs.map((g) => segmentDerivatives(g, m));
  const arc = splineArcFrom(each.map((d) => d.arc));
  const features = splineFeaturesFrom(each.map((d) => d.features));
  const items = Object.freeze(features.map((f) => featureItem(f, segs.length > 1)));
  const made = Object.freeze({ arc, features, items });
  if (!byMatrix) {
    byMatrix = new WeakMap();
    memo.set(segs, byMatrix);
  }
  byMatrix.set(m, made);
  return made;
}

/** The scene's curve derivatives (its spline's segments, in its mode's matrix). */
export const sceneDerivatives = (scene: Scene): CurveDerivatives =>
  curveDerivatives(segments(scene.spline), basisFor(scene.mode));

const KIND_WORD: Readonly<Record<FeatureKind, string>> = {
  cusp: 'cusp',
  inflection: 'inflection',
  loop: 'loop',
  'x-extremum': 'x extremum',
  'y-extremum': 'y extremum',
};

/** A feature as the list says it: "loop, t = 0.211 and 0.789"; on a spline "cusp, segment 1, t = 0.500". */
export function featureItem(f: SplineFeature, spline: boolean): string {
  const at = `t = ${formatNumber(f.t, 3)}${f.t2 === undefined ? '' : ` and ${formatNumber(f.t2, 3)}`}`;
  return `${KIND_WORD[f.kind]}, ${spline ? `segment ${f.segment}, ` : ''}${at}`;
}

/** The readouts at the scene's parameter. */
export interface Readouts {
  /** 't' for one segment, 'u' on a spline of several. */
  param: 't' | 'u';
  /** |p′| (world units per unit t or u). */
  speed: number;
  /** s from the start to the parameter (world units). */
  s: number;
  /** The whole length (world units). */
  length: number;
  /** Signed κ (1 / world units); NaN where p′ = 0 (undefined). */
  kappa: number;
}

/** A fresh readouts record (for a panel to fill every frame). */
export const emptyReadouts = (): Readouts => ({ param: 't', speed: 0, s: 0, length: 0, kappa: 0 });

/** Fill `out` with the scene's readouts and return it. */
export function readoutsInto(scene: Scene, out: Readouts): Readouts {
  const d = sceneDerivatives(scene);
  const i = segmentIndex(scene);
  const t = sceneT(scene);
  const piece: ArcLength | undefined = d.arc.pieces[i];
  out.param = sceneSegmentCount(scene) > 1 ? 'u' : 't';
  out.length = d.arc.length;
  if (!piece) {
    out.speed = 0;
    out.s = 0;
    out.kappa = Number.NaN;
    return out;
  }
  out.speed = speedAt(piece.d, t);
  out.s = (d.arc.cumulative[i] ?? 0) + arcLengthAt(piece, t);
  out.kappa = curvatureAt(piece.d, t);
  return out;
}

/** κ as the output says it: a number, or the sentence for where p′ = 0. */
export const kappaText = (kappa: number): string =>
  Number.isFinite(kappa) ? formatNumber(kappa, 3) : 'undefined (p′ = 0)';
