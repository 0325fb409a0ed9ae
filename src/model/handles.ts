/**
 * The draggable handles: p0 and p1 where they are; p′0 and p′1 on the equivalent Bézier control
 * points p0 + s·p′0 and p1 − s·p′1 (s = TANGENT_DISPLAY_SCALE = 1/3). Each tangent arrow points
 * the way the curve travels: out of p0 toward p0 + s·p′0, and from p1 − s·p′1 into p1.
 * Pure: positions, drags, hit tests.
 */
import type { GeometryKey } from '../math/hermite';
import { type CssPt, type View, type WorldPt, worldPt, worldToCss } from '../math/space';
import { entriesFor, type Scene, sceneSegment, TANGENT_DISPLAY_SCALE } from './scene';

/** A handle is named by the geometry entry it edits. */
export type HandleId = GeometryKey;

/** Smallest hit radius in CSS px: a 44 px target. */
export const HIT_RADIUS_CSS = 22;

/** Where a handle is drawn, in world coordinates. */
export function handlePosition(scene: Scene, id: HandleId): WorldPt {
  const g = sceneSegment(scene);
  switch (id) {
    case 'p0':
    case 'p1':
      return worldPt(g[id][0], g[id][1]);
    case 'dp0':
      return worldPt(g.p0[0] + TANGENT_DISPLAY_SCALE * g.dp0[0], g.p0[1] + TANGENT_DISPLAY_SCALE * g.dp0[1]);
    case 'dp1':
      return worldPt(g.p1[0] - TANGENT_DISPLAY_SCALE * g.dp1[0], g.p1[1] - TANGENT_DISPLAY_SCALE * g.dp1[1]);
  }
}

/**
 * The entry value that puts handle `id` at world position `at`. Points move to `at` (their
 * tangents are vectors, so the arrows come along); a tangent tip at `at` means p′ = (at − p)/s.
 */
export function entryForHandleAt(scene: Scene, id: HandleId, at: WorldPt): [number, number] {
  const g = sceneSegment(scene);
  if (id === 'p0' || id === 'p1') return [at[0], at[1]];
  if (id === 'dp0') return [(at[0] - g.p0[0]) / TANGENT_DISPLAY_SCALE, (at[1] - g.p0[1]) / TANGENT_DISPLAY_SCALE];
  return [(g.p1[0] - at[0]) / TANGENT_DISPLAY_SCALE, (g.p1[1] - at[1]) / TANGENT_DISPLAY_SCALE];
}

/**
 * The handle under a pointer at CSS position `q`: the nearest visible handle within `radius`
 * CSS px, or null. Ties go to the later handle in draw order (tangent tips sit on top).
 */
export function hitTest(scene: Scene, view: View, q: CssPt, radius = HIT_RADIUS_CSS): HandleId | null {
  let best: HandleId | null = null;
  let bestD = radius;
  for (const id of entriesFor(scene.mode)) {
    const c = worldToCss(view, handlePosition(scene, id));
    const d = Math.hypot(c[0] - q[0], c[1] - q[1]);
    if (d <= bestD) {
      best = id;
      bestD = d;
    }
  }
  return best;
}
