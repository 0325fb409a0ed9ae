/**
 * The scene's basis (docs/bases.md): switching keeps the curve (or the numbers, on request), a row
 * edit in another basis moves the curve as that basis says, links and files carry the basis, the
 * lecture's steps show Hermite, and a spline of many knots refuses other bases with a sentence.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvePoint, HERMITE_MATRIX } from '../../../../src/math/hermite';
import { fitView } from '../../../../src/math/space';
import { customChoice, HERMITE_CHOICE, readExact, registeredChoice } from '../../../../src/model/bases/basisChoice';
import { hermiteRows } from '../../../../src/model/bases/basisGeometry';
import { createDisplayList, fillDisplayList } from '../../../../src/model/display/display';
import { sceneLatex, sceneText } from '../../../../src/model/figures/exportText';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { sceneFromJson, sceneToJson } from '../../../../src/model/io/sceneFile';
import { knotOf } from '../../../../src/model/spline/spline';
import {
  defaultScene,
  drawMatrix,
  lectureScene,
  type Scene,
  sceneRows,
  sceneSegment,
  splineScene,
  WORLD_FRAME,
} from '../../../../src/model/state/scene';
import { oneSegmentProblem, sceneBasisRows, withBasis, withBasisRow } from '../../../../src/model/state/sceneBasis';
import { sceneEdit } from '../../../../src/model/state/sceneEdit';
import { createStore, initialState } from '../../../../src/model/state/store';
import { arbGeometry, arbT, expectClosePoint } from '../../helpers';

const BEZIER = registeredChoice('bezier');
const BSPLINE = registeredChoice('bspline');
const view = fitView(WORLD_FRAME, 1000, 700, 1);

const must = <T>(r: { ok: true; value: T } | { ok: false; errors: readonly string[] }): T => {
  if (!r.ok) throw new Error(r.errors.join(' '));
  return r.value;
};

/** p(t) of the scene as the shader would get it: the active basis's M times its rows. */
const drawn = (scene: Scene, t: number) => {
  const r = sceneRows(scene);
  return curvePoint({ p0: r[0], p1: r[1], dp0: r[2], dp1: r[3] }, t, drawMatrix(scene));
};

describe('switching the basis', () => {
  it('keeps every point of the curve (property over geometry, t and every registered basis)', () => {
    fc.assert(
      fc.property(
        arbGeometry,
        arbT,
        fc.constantFrom('bezier', 'bspline', 'catmull-rom', 'cardinal', 'monomial'),
        (g, t, id) => {
          const before = lectureScene(g, 0.3, 'hermite');
          const after = must(withBasis(before, registeredChoice(id), 'curve'));
          expect(after.basis.id).toBe(id);
          const size = Math.max(1, ...hermiteRows(g).flat().map(Math.abs));
          expectClosePoint(drawn(after, t), curvePoint(g, t, HERMITE_MATRIX), 1e-9 * size * 100);
          // The stored segment is the same Hermite segment (one source of truth).
          expect(sceneSegment(after)).toBe(sceneSegment(before));
        },
      ),
    );
  });

  it('keeping the numbers reads the same rows in the new basis (the curve moves)', () => {
    const before = defaultScene();
    const rows = sceneRows(before);
    const after = must(withBasis(before, BEZIER, 'numbers'));
    const now = sceneBasisRows(after);
    for (let i = 0; i < 4; i++) expectClosePoint(now[i] ?? [0, 0], rows[i] ?? [1, 1], 1e-12);
    // A Bézier curve with P0 = p0 … P3 = p′1 ends at p′1, not p1.
    expectClosePoint(drawn(after, 1), DEFAULT_DP1(), 1e-12);
  });

  it('in Bézier, the control points are p0, p0 + p′0/3, p1 − p′1/3, p1', () => {
    const s = must(withBasis(defaultScene(), BEZIER, 'curve'));
    const g = sceneSegment(s);
    const r = sceneRows(s);
    expectClosePoint(r[0], g.p0, 1e-12);
    expectClosePoint(r[1], [g.p0[0] + g.dp0[0] / 3, g.p0[1] + g.dp0[1] / 3], 1e-12);
    expectClosePoint(r[2], [g.p1[0] - g.dp1[0] / 3, g.p1[1] - g.dp1[1] / 3], 1e-12);
    expectClosePoint(r[3], g.p1, 1e-12);
  });

  it('a spline of three knots refuses other bases with a sentence, and Hermite is always fine', () => {
    const three = splineScene(
      {
        closed: false,
        rule: { kind: 'manual' },
        knots: [knotOf([0, 0], [1, 0]), knotOf([1, 1], [1, 0]), knotOf([2, 0], [1, 0])],
      },
      0.5,
      'hermite',
    );
    const r = withBasis(three, BEZIER, 'curve');
    expect(r.ok).toBe(false);
    expect(r.ok ? '' : r.errors[0]).toMatch(/3 knots.*B-spline/);
    expect(oneSegmentProblem(three)).not.toBeNull();
    expect(must(withBasis(three, HERMITE_CHOICE, 'curve'))).toBe(three);
  });
});

describe('editing a row in another basis', () => {
  it('moving a Bézier control point P1 changes p′0 by 3·ΔP1 and nothing else', () => {
    const s = must(withBasis(defaultScene(), BEZIER, 'curve'));
    const before = sceneSegment(s);
    const r = sceneRows(s);
    const moved = must(withBasisRow(s, 1, [r[1][0] + 0.1, r[1][1] - 0.2]));
    const after = sceneSegment(moved);
    expectClosePoint(after.dp0, [before.dp0[0] + 0.3, before.dp0[1] - 0.6], 1e-12);
    expectClosePoint(after.p0, before.p0, 1e-12);
    expectClosePoint(after.p1, before.p1, 1e-12);
    expectClosePoint(after.dp1, before.dp1, 1e-12);
  });

  it('refuses rows that would put the curve beyond the limits, keeping the scene', () => {
    const s = must(withBasis(defaultScene(), BSPLINE, 'curve'));
    expect(withBasisRow(s, 0, [5e8, 0]).ok).toBe(false);
    expect(withBasisRow(s, 0, [Number.NaN, 0]).ok).toBe(false);
    expect(withBasisRow(s, 4, [0, 0]).ok).toBe(false);
  });

  it('in Hermite, a row edit is the spline edit of that entry (joins followed, the other knots kept)', () => {
    const s = defaultScene();
    const moved = must(withBasisRow(s, 2, [0.5, 0.5]));
    expect(sceneSegment(moved).dp0).toEqual([0.5, 0.5]);
  });
});

describe('the basis in links and files', () => {
  it('a Bézier scene round-trips through its link as basis=bezier&g=…&t=…, the same curve', () => {
    const s = must(withBasis(defaultScene(), BEZIER, 'curve'));
    const hash = linkFor({ scene: s, step: 0, projector: false, exercise: null });
    expect(hash).toMatch(/^basis=bezier&g=[^&]+&t=0\.3&mode=hermite$/);
    const back = must(parseLink(hash)).scene;
    expect(back.basis.id).toBe('bezier');
    for (const t of [0, 0.25, 0.5, 1]) expectClosePoint(drawn(back, t), drawn(s, t), 1e-12);
  });

  it('a link in another basis reads and writes back to the same text (rows tidied, no rounding noise)', () => {
    for (const hash of [
      'basis=bspline&g=-1.5,-0.8;-0.5,0.9;0.5,-0.9;1.5,0.8&t=0.3&mode=hermite',
      'basis=monomial&g=1,0;-1,0;1.5,1;-1,-0.2&t=0.3&mode=hermite',
      'basis=catmull-rom&g=-1.7,0.3;-1,-0.2;1.1,0.7;1.9,-0.1&t=0.5&mode=hermite',
    ])
      expect(linkFor({ scene: must(parseLink(hash)).scene, step: 0, projector: false, exercise: null })).toBe(hash);
  });

  it('custom and cardinal links carry M and s exactly', () => {
    const m = must(
      customChoice(
        ['-1/2', '3/2', '-3/2', '1/2', '1', '-5/2', '2', '-1/2', '-1/2', '0', '1/2', '0', '0', '1', '0', '0'].map((x) =>
          must(readExact(x, { min: -1000, max: 1000 })),
        ),
      ),
    );
    const s = must(withBasis(defaultScene(), m, 'curve'));
    const hash = linkFor({ scene: s, step: 0, projector: false, exercise: null });
    expect(hash).toContain('basis=custom&M=-0.5,1.5,-1.5,0.5,1,-2.5,2,-0.5,-0.5,0,0.5,0,0,1,0,0&g=');
    expect(must(parseLink(hash)).scene.basis.entries).toEqual(m.entries);
    const card = must(parseLink('basis=cardinal&s=1/3&g=0,0;1,1;2,0;3,1&t=0.5')).scene;
    expect(card.basis.s).toEqual({ num: 1, den: 3 });
  });

  it('refuses g together with the spline keys, and rows whose curve is beyond the limits', () => {
    const both = parseLink('basis=bezier&g=0,0;1,1;2,0;3,1&p0=1,1');
    expect(both.ok).toBe(false);
    expect(both.ok ? '' : both.errors.join(' ')).toMatch(/g gives the segment.*p0/);
    const far = parseLink('basis=monomial&g=1e9,0;0,0;0,0;0,0');
    expect(far.ok).toBe(false);
  });

  it('old links without basis stay Hermite and are written as before', () => {
    const hash = 'p0=0,0&p1=1,1&dp0=1,0&dp1=0,1&t=0.25&mode=hermite';
    const s = must(parseLink(hash)).scene;
    expect(s.basis.id).toBe('hermite');
    expect(linkFor({ scene: s, step: 0, projector: false, exercise: null })).toBe(hash);
  });

  it('a scene file keeps its basis; a file without one is Hermite; a bad basis is a sentence', () => {
    const s = must(withBasis(defaultScene(), registeredChoice('catmull-rom'), 'curve'));
    const back = must(sceneFromJson(sceneToJson(s)));
    expect(back.basis.id).toBe('catmull-rom');
    expect(sceneSegment(back)).toEqual(sceneSegment(s));
    const plain = JSON.parse(sceneToJson(defaultScene()));
    expect(plain.basis).toBeUndefined();
    const bad = sceneFromJson(JSON.stringify({ ...plain, basis: { basis: 'nurbs' } }));
    expect(bad.ok ? '' : bad.errors.join(' ')).toMatch(/basis must be one of/);
  });
});

describe('the store and the lecture', () => {
  it('setBasis and setBasisRow are store intents; refused ones change nothing', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setBasis', basis: BEZIER, keep: 'curve' });
    expect(store.state.scene.basis.id).toBe('bezier');
    const before = store.state;
    store.dispatch({ type: 'setBasisRow', row: 0, value: [Number.POSITIVE_INFINITY, 0] });
    expect(store.state).toBe(before);
  });

  it('the seed lecture and the splines lesson show Hermite: entering a step turns another basis back (same curve)', () => {
    const store = createStore(initialState(defaultScene()));
    store.dispatch({ type: 'setBasis', basis: BSPLINE, keep: 'curve' });
    const g = sceneSegment(store.state.scene);
    store.dispatch({ type: 'setStep', step: 7 });
    expect(store.state.scene.basis.id).toBe('hermite');
    expect(sceneSegment(store.state.scene)).toBe(g);
  });

  it('the display list gives the shader the active basis and the rows in it', () => {
    const s = must(withBasis(defaultScene(), BSPLINE, 'curve'));
    const list = fillDisplayList(createDisplayList(), initialState(s), view);
    const c = list.curves[0];
    expect(c?.basis).toBe(BSPLINE.matrix);
    expect(c?.segments[0]?.p0).toEqual(sceneRows(s)[0]);
  });
});

function DEFAULT_DP1(): [number, number] {
  const d = sceneSegment(defaultScene()).dp1;
  return [d[0], d[1]];
}

describe('spline edits in another basis', () => {
  it('adding, inserting or closing is refused with a sentence while the basis is not Hermite', () => {
    const s = must(withBasis(defaultScene(), BEZIER, 'curve'));
    for (const edit of [
      { type: 'addKnot', at: [1, 1] },
      { type: 'insertKnot', segment: 0, t: 0.5 },
      { type: 'setClosed', closed: true },
    ] as const) {
      const r = sceneEdit(s, edit);
      expect(r.ok, edit.type).toBe(false);
      expect(r.ok ? '' : r.errors[0]).toMatch(/switch the basis to Hermite/);
    }
    expect(sceneEdit(defaultScene(), { type: 'addKnot', at: [1, 1] }).ok).toBe(true);
  });
});

describe('exports print the active basis', () => {
  it('Copy as text in B-spline: its exact matrix (1/6 …), its rows P0 … P3, and the same p(t)', () => {
    const s = must(withBasis(defaultScene(), BSPLINE, 'curve'));
    const text = sceneText(s);
    expect(text).toContain('Uniform cubic B-spline basis');
    expect(text).toContain('-1/6');
    expect(text).toContain('2/3');
    const r = sceneRows(s);
    expect(text).toContain(`P0 = (${r[0][0].toFixed(4)}, ${r[0][1].toFixed(4)})`);
    const p = curvePoint(sceneSegment(s), 0.3, HERMITE_MATRIX);
    expect(text).toContain(`p(t) = (${p[0].toFixed(4)}, ${p[1].toFixed(4)})`);
    expect(sceneLatex(s)).toContain('\\frac{1}{6}\\begin{bmatrix}');
    // Hermite exports are as before: the lecture's names and integers.
    expect(sceneText(defaultScene())).toContain("p'0 = (1.5000, 3.0000)");
  });
});

describe('editing a row in another basis keeps that basis', () => {
  it.each(['bezier', 'bspline', 'catmull-rom', 'cardinal', 'monomial'] as const)(
    '%s: each row typed or dragged stays a row of the same basis, with the value given',
    (id) => {
      const shown = withBasis(defaultScene(), registeredChoice(id), 'curve');
      if (!shown.ok) throw new Error(shown.errors.join(' '));
      let scene = shown.value;
      for (let row = 0; row < 4; row++) {
        const value: [number, number] = [0.25 * row - 0.5, 0.125 * row];
        const r = withBasisRow(scene, row, value);
        if (!r.ok) throw new Error(r.errors.join(' '));
        scene = r.value;
        expect(scene.basis.id, `after row ${row}`).toBe(id);
        expectClosePoint(sceneBasisRows(scene)[row] ?? [Number.NaN, 0], value, 1e-9);
      }
    },
  );
});
