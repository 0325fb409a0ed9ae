import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { registeredChoice } from '../../../../src/model/bases/basisChoice';
import { canvasName, LECTURE_CANVAS_NAME } from '../../../../src/model/canvas/canvasName';
import type { Spline } from '../../../../src/model/spline/spline';
import { defaultScene, splineScene } from '../../../../src/model/state/scene';
import { withBasis } from '../../../../src/model/state/sceneBasis';

const knot = (x: number, y: number) => ({
  p: [x, y] as const,
  in: [1, 0] as const,
  out: [1, 0] as const,
  join: 'C1' as const,
});

describe('the canvas accessible name', () => {
  it('is index.html’s sentence for the lecture’s Hermite segment (one copy of the words)', () => {
    const html = readFileSync(new URL('../../../../index.html', import.meta.url), 'utf8');
    const names = [...html.matchAll(/<canvas id="canvas(?:-2d)?"[^>]*?aria-label="([^"]*)"/gs)].map((m) => m[1]);
    expect(names.length).toBe(2);
    for (const n of names) expect(n).toBe(LECTURE_CANVAS_NAME);
    expect(canvasName(defaultScene())).toBe(LECTURE_CANVAS_NAME);
  });

  it('says line in the Linear step, with no tangent arrows', () => {
    const name = canvasName({ ...defaultScene(), mode: 'linear' });
    expect(name).toContain('the line p(t) = (1 − t)p0 + t p1');
    expect(name).not.toContain('tangent');
  });

  it('names another basis and its rows, not tangent arrows', () => {
    const r = withBasis(defaultScene(), registeredChoice('bezier'), 'curve');
    if (!r.ok) throw new Error(r.errors.join(' '));
    const name = canvasName(r.value);
    expect(name).toContain('Bézier (Bernstein) basis');
    expect(name).toContain(r.value.basis.rows.join(', '));
    expect(name).not.toContain('tangent');
  });

  it('counts a spline’s segments and knots and names its tangent rule; closed says so', () => {
    const spline: Spline = {
      closed: false,
      rule: { kind: 'catmull-rom', alpha: 0.5 },
      knots: [knot(0, 0), knot(1, 1), knot(2, 0)],
    };
    const open = canvasName(splineScene(spline, 0.5, 'hermite'));
    expect(open).toBe(
      "Canvas: a spline of 2 Hermite segments through knots 0 to 2 (tangents: Catmull-Rom), with the knots' tangent arrows, on a world grid",
    );
    const closed = canvasName(splineScene({ ...spline, closed: true }, 0.5, 'hermite'));
    expect(closed).toContain('a closed spline of 3 Hermite segments through knots 0 to 2');
  });
});
