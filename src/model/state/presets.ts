/** Ready-made curves, each showing one idea, with the sentence that says which. */
import type { Geometry } from '../../math/hermite';
import type { WorkspaceId } from '../lessons/workspaceId';

/** A named geometry. */
export interface Preset {
  readonly id: string;
  readonly name: string;
  readonly says: string;
  readonly geometry: Geometry;
  /** In Explore, the workspace the preset opens (a lecturer's one-click demo); absent: it stays. */
  readonly workspace?: WorkspaceId;
  /** The preset turns the equal-t and equal-distance dots on (its point is how far equal steps of t go). */
  readonly dots?: true;
}

/** The presets, in the order the menu lists them. */
export const PRESETS: readonly Preset[] = [
  {
    id: 's-curve',
    name: 'S-curve',
    says: 'Both tangents point up and right, so the curve rises, turns back and rises again.',
    geometry: { p0: [-1.5, -0.2], p1: [1.5, 0.2], dp0: [1.5, 3], dp1: [1.5, 3] },
  },
  {
    id: 'line',
    name: 'Straight line',
    says: 'Tangents along the chord (p′0 = p′1 = p1 − p0): the cubic terms cancel and p(t) is linear, A = B = 0.',
    geometry: { p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [3, 1], dp1: [3, 1] },
  },
  {
    id: 'zero',
    name: 'Zero tangents',
    says: 'p′0 = p′1 = 0: a straight path that eases in and out, with speed 0 at both ends.',
    geometry: { p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [0, 0], dp1: [0, 0] },
  },
  {
    id: 'loop',
    name: 'Loop',
    says: 'Tangents that cross over each other make the curve cross itself.',
    geometry: { p0: [-0.6, -0.6], p1: [0.6, -0.6], dp0: [6, 6], dp1: [6, -6] },
  },
  {
    id: 'cusp',
    name: 'Cusp',
    says: 'With p′0 + p′1 = 6(p1 − p0) the velocity p′(½) is exactly zero: the curve stops and turns back.',
    geometry: { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] },
  },
  {
    id: 'overshoot',
    name: 'Overshoot',
    says: 'A tangent that arrives backwards (x′1 < 0) carries the curve past p1 before it turns back to it: x(t) goes beyond x1.',
    geometry: { p0: [-1, 0], p1: [1, 0], dp0: [4, 4], dp1: [-4, 4] },
  },
  {
    id: 'reversed',
    name: 'Reversed tangents',
    says: 'Tangents pointing backwards: the curve leaves p0 going away from p1 and arrives at p1 from beyond it.',
    geometry: { p0: [-1, 0], p1: [1, 0], dp0: [-3, 2], dp1: [-3, 2] },
  },
  // The Derivatives workspace's one-click demos (docs/derivatives.md): each opens the workspace,
  // whose plots, features list and canvas labels then show the point.
  {
    id: 'zero-velocity',
    name: 'Zero velocity makes a cusp',
    says: 'p′(½) = 1.5(p1 − p0) − 0.25(p′0 + p′1) = 0: the hodograph passes through the origin, the speed drops to 0 and the curve stops and turns back — a cusp, named on the canvas.',
    geometry: { p0: [-1, -0.5], p1: [1, -0.5], dp0: [6, 4.5], dp1: [6, -4.5] },
    workspace: 'derivatives',
  },
  {
    id: 'uneven-speed',
    name: 'Equal t is not equal distance',
    says: 'A short p′0 and a long p′1: the point crawls away from p0 and races into p1, so equal steps of t cover very unequal lengths (the speed plot rises from 0.5 to 8).',
    geometry: { p0: [-1.5, -0.5], p1: [1.5, 0.5], dp0: [0.5, 0], dp1: [8, 0] },
    workspace: 'derivatives',
    dots: true,
  },
];

/** A preset by id. */
export const presetById = (id: string): Preset | undefined => PRESETS.find((p) => p.id === id);
