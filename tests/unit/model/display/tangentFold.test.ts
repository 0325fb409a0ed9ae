/**
 * A derived tangent too short to clear its knot's disc folds into the knot (model/canvas/handles.ts
 * tangentFolded): the display list draws its arrow but no tip disc, and the hit test gives a press
 * there to the knot — one rule for what is drawn and what is grabbed. The splines lesson's speed
 * step (cardinal, c = 0.8) is the case that needs it: its tips sat ~8 px from their knots. A manual
 * tangent never folds, so a zero one is still pulled out of its knot.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cssPt, fitView, type View, worldPt, worldToCss } from '../../../../src/math/space';
import { HERMITE_CHOICE } from '../../../../src/model/bases/basisChoice';
import {
  allHandles,
  entryHandle,
  HANDLE_DISC_CSS,
  handlePosition,
  hitTest,
  parseHandle,
  tangentFolded,
} from '../../../../src/model/canvas/handles';
import { LABEL_IDS, labelShown } from '../../../../src/model/canvas/labelAnchors';
import { createDisplayList, type DisplayList, fillDisplayList, styleFor } from '../../../../src/model/display/display';
import { createMark, markAt } from '../../../../src/model/display/displayMarks';
import { CANVAS_COLOR, rgb } from '../../../../src/model/display/palette';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import type { Spline } from '../../../../src/model/spline/spline';
import type { AppState } from '../../../../src/model/state/intents';
import { defaultScene, type Scene, TANGENT_DISPLAY_SCALE } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbComputedSpline } from '../spline/splineArbitraries';

const speedStep = (projector: boolean): AppState => {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step: stepNumber('slow-knots') ?? -1 });
  return { ...store.state, projector };
};

/** The canvas sizes (CSS px) the stage gets at 1024×768 and 1920×1080, roughly; projector on or off. */
const SIZES: readonly [number, number, boolean][] = [
  [554, 395, true],
  [554, 395, false],
  [1260, 560, true],
  [1260, 560, false],
];

interface Disc {
  readonly x: number;
  readonly y: number;
  /** Radius with the white outline, CSS px. */
  readonly r: number;
  readonly point: boolean;
}

/** The list's discs (a == b, no head, opaque) in CSS px; `point`: the moving point p(t). */
function discsOf(list: DisplayList, view: View): Disc[] {
  const m = createMark();
  const pointRgb = rgb(CANVAS_COLOR.point);
  const out: Disc[] = [];
  for (let i = 0; i < list.markCount; i++) {
    markAt(list.marks, i, m);
    if (m.ax !== m.bx || m.ay !== m.by || m.head !== 0 || m.alpha !== 1) continue;
    const c = worldToCss(view, worldPt(m.ax, m.ay));
    const point = [m.r, m.g, m.b].every((v, j) => Math.abs(v - (pointRgb[j] ?? -1)) < 1e-9);
    out.push({ x: c[0], y: c[1], r: m.radius + m.ring, point });
  }
  return out;
}

describe('the speed step’s short derived tangents fold into their knots', () => {
  it('no tangent tip disc overlaps its knot’s disc, at 1024×768 and 1920×1080, projector or not', () => {
    for (const [w, h, projector] of SIZES) {
      const state = speedStep(projector);
      const view = fitView(state.frame, w, h, 1);
      const list = fillDisplayList(createDisplayList(), state, view);
      const scale = styleFor(state).scale;
      const discs = discsOf(list, view).filter((d) => !d.point);
      const knotR = (HANDLE_DISC_CSS.knot + HANDLE_DISC_CSS.ring) * scale;
      const knots = discs.filter((d) => Math.abs(d.r - knotR) < 1e-9);
      const tips = discs.filter(
        (d) => d.r < knotR - 1e-9 && Math.abs(d.r - (HANDLE_DISC_CSS.tangent + HANDLE_DISC_CSS.ring) * scale) < 1e-9,
      );
      expect(knots.length, `${w}×${h}`).toBe(2);
      for (const t of tips)
        for (const k of knots)
          expect(Math.hypot(t.x - k.x, t.y - k.y), `${w}×${h} projector ${projector}`).toBeGreaterThanOrEqual(
            t.r + k.r,
          );
    }
  });

  it('a press on a folded tip takes its knot; the tip’s arrow is still drawn', () => {
    for (const [w, h, projector] of SIZES) {
      const state = speedStep(projector);
      const view = fitView(state.frame, w, h, 1);
      const scale = styleFor(state).scale;
      const { scene } = state;
      for (const key of ['dp0', 'dp1'] as const) {
        const id = entryHandle(scene, key);
        const q = worldToCss(view, handlePosition(scene, id));
        const ref = parseHandle(id);
        expect(hitTest(scene, view, cssPt(q[0], q[1]), undefined, scale), `${key} at ${w}×${h}`).toBe(`k${ref?.knot}`);
        // its arrow: a mark from the knot to the tip (p′0) or from the tip to the knot (p′1)
        const at = handlePosition(scene, id);
        const list = fillDisplayList(createDisplayList(), state, view);
        const m = createMark();
        let arrow = false;
        for (let i = 0; i < list.markCount; i++) {
          markAt(list.marks, i, m);
          const end = key === 'dp0' ? [m.bx, m.by] : [m.ax, m.ay];
          if (m.head > 0 && end[0] === at[0] && end[1] === at[1]) arrow = true;
        }
        expect(arrow, `${key}'s arrow`).toBe(true);
      }
    }
  });
});

describe('no label names a folded tip', () => {
  it('the speed step labels p0 and p1 but not its folded p′0, p′1; the lecture’s long tangents keep theirs', () => {
    for (const [w, h, projector] of SIZES) {
      const state = speedStep(projector);
      const view = fitView(state.frame, w, h, 1);
      const scale = styleFor(state).scale;
      expect(LABEL_IDS.filter((id) => labelShown(state, id, view, scale))).toEqual(['p0', 'p1', 'pt']);
    }
    const lecture: AppState = { ...initialState(defaultScene()), projector: true };
    const view = fitView(lecture.frame, 554, 395, 1);
    expect(LABEL_IDS.filter((id) => labelShown(lecture, id, view, 1.5))).toEqual(['p0', 'p1', 'dp0', 'dp1', 'pt']);
  });
});

describe('what is drawn is what is grabbed', () => {
  it('a derived tangent of the segment under u is a target exactly when its tip disc is drawn', () => {
    fc.assert(
      fc.property(
        arbComputedSpline,
        fc.double({ min: 0, max: 12, noNaN: true }),
        fc.double({ min: 0.5, max: 400, noNaN: true }),
        fc.boolean(),
        (spline: Spline, u, zoom, projector) => {
          const scene = { ...defaultScene(), spline, u: Math.min(u, spline.knots.length - 1), basis: HERMITE_CHOICE };
          const state: AppState = { ...initialState(scene as Scene), projector };
          const view: View = { ...fitView(state.frame, 800, 500, 1), cssPerUnit: zoom };
          const list = fillDisplayList(createDisplayList(), state, view);
          const scale = styleFor(state).scale;
          const tipR = (HANDLE_DISC_CSS.tangent + HANDLE_DISC_CSS.ring) * scale;
          const m = createMark();
          for (const key of ['dp0', 'dp1'] as const) {
            const id = entryHandle(state.scene, key);
            if (!allHandles(state.scene).includes(id)) continue;
            const at = handlePosition(state.scene, id);
            let drawn = false;
            for (let i = 0; i < list.markCount; i++) {
              markAt(list.marks, i, m);
              if (m.ax === at[0] && m.ay === at[1] && m.ax === m.bx && m.ay === m.by && m.radius + m.ring === tipR)
                drawn = true;
            }
            const q = worldToCss(view, at);
            const hit = hitTest(state.scene, view, cssPt(q[0], q[1]), 1e-6, scale);
            // another handle drawn on the very same spot may win the tie; this one must not, when folded
            if (drawn) expect(hit).not.toBeNull();
            else expect(hit).not.toBe(id);
          }
        },
      ),
    );
  });

  it('a manual zero tangent never folds: its tip is drawn on its knot and a press there pulls it out', () => {
    const base = defaultScene();
    const zero: Scene = {
      ...base,
      spline: { ...base.spline, knots: base.spline.knots.map((k) => ({ ...k, in: [0, 0], out: [0, 0] })) },
    };
    const state: AppState = { ...initialState(zero), projector: true };
    const view = fitView(state.frame, 800, 500, 1);
    const q = worldToCss(view, handlePosition(zero, 'k0'));
    expect(hitTest(zero, view, cssPt(q[0], q[1]), undefined, 1.5)).toBe('k0.out');
    expect(tangentFolded(zero, 0, 0, view.cssPerUnit, 1.5)).toBe(false);
    const list = fillDisplayList(createDisplayList(), state, view);
    const discs = discsOf(list, view).filter((d) => !d.point && Math.hypot(d.x - q[0], d.y - q[1]) < 1e-9);
    expect(discs.length).toBe(2); // the knot's and, on top, its zero tangent's
  });

  it('folds below the two discs’ radii, scaled with the handles, and only a derived tangent', () => {
    const scene = speedStep(false).scene;
    const clear = (HANDLE_DISC_CSS.knot + HANDLE_DISC_CSS.tangent + 2 * HANDLE_DISC_CSS.ring) / TANGENT_DISPLAY_SCALE;
    expect(tangentFolded(scene, clear * 0.99, 0, 1, 1)).toBe(true);
    expect(tangentFolded(scene, clear * 1.01, 0, 1, 1)).toBe(false);
    expect(tangentFolded(scene, 0, clear * 1.01, 1, 1.5)).toBe(true);
    const manual: Scene = { ...scene, spline: { ...scene.spline, rule: { kind: 'manual' } } };
    expect(tangentFolded(manual, 0, 0, 1, 1)).toBe(false);
  });
});
