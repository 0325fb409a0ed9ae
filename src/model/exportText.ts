/** The matrix form and the coefficients as copyable LaTeX and plain text, numbers filled in. */
import { basisAt, coefficients, curvePoint, GEOMETRY_KEYS } from '../math/hermite';
import { matrixTex } from './lectureTex';
import { basisFor, entriesFor, type Scene, sceneSegment, sceneT } from './scene';

const n = (v: number, d = 4): string => {
  const s = v.toFixed(d);
  return Number(s) === 0 ? (0).toFixed(d) : s;
};

/** LaTeX (ASCII minus signs, so it pastes into any document). */
export function sceneLatex(scene: Scene): string {
  const g = sceneSegment(scene);
  const t = sceneT(scene);
  const m = basisFor(scene.mode);
  const c = coefficients(g, m);
  const p = curvePoint(g, t, m);
  const G = GEOMETRY_KEYS.map((k) => `${n(g[k][0])} & ${n(g[k][1])}`).join(' \\\\ ');
  const C = [0, 1, 2, 3].map((i) => `${n(c.x[i] ?? 0)} & ${n(c.y[i] ?? 0)}`).join(' \\\\ ');
  return [
    `% Hermite Lab (${scene.mode}): p(t) = [t^3 t^2 t 1] M G (the lecture's layout)`,
    `\\mathbf{p}(t) = \\begin{bmatrix}t^3 & t^2 & t & 1\\end{bmatrix} ${matrixTex(m)} \\begin{bmatrix}${G}\\end{bmatrix}`,
    `\\begin{bmatrix}A_x & A_y \\\\ B_x & B_y \\\\ C_x & C_y \\\\ D_x & D_y\\end{bmatrix} = \\begin{bmatrix}${C}\\end{bmatrix}`,
    `\\mathbf{p}(${n(t, 3)}) = (${n(p[0])}, ${n(p[1])})`,
  ].join('\n');
}

/** A cubic a t^3 + b t^2 + c t + d with proper signs ("… - 1.5000", never "+ -1.5000"). */
function cubicText(c: readonly number[]): string {
  const terms = ['t^3', 't^2', 't', ''];
  return terms
    .map((power, i) => {
      const v = c[i] ?? 0;
      const body = `${n(Math.abs(v))}${power ? ` ${power}` : ''}`;
      return i === 0 ? `${v < 0 ? '-' : ''}${body}` : `${v < 0 ? '-' : '+'} ${body}`;
    })
    .join(' ');
}

/** Plain text, one fact per line. */
export function sceneText(scene: Scene): string {
  const g = sceneSegment(scene);
  const m = basisFor(scene.mode);
  const c = coefficients(g, m);
  const h = basisAt(sceneT(scene), m).slice(0, entriesFor(scene.mode).length);
  const p = curvePoint(g, sceneT(scene), m);
  const rows = [0, 1, 2, 3].map(
    (r) => `  [${[0, 1, 2, 3].map((col) => String(m[r * 4 + col]).padStart(2)).join(' ')}]`,
  );
  const linear = scene.mode === 'linear';
  return [
    linear
      ? "Hermite Lab, linear interpolation — p(t) = (1 - t) p0 + t p1 = [t^3 t^2 t 1] · L · [p0 p1 p'0 p'1]^T"
      : "Hermite Lab — p(t) = [t^3 t^2 t 1] · M · [p0 p1 p'0 p'1]^T",
    linear ? 'L =' : 'M =',
    ...rows,
    `p0 = (${n(g.p0[0])}, ${n(g.p0[1])})   p1 = (${n(g.p1[0])}, ${n(g.p1[1])})`,
    ...(linear ? [] : [`p'0 = (${n(g.dp0[0])}, ${n(g.dp0[1])})   p'1 = (${n(g.dp1[0])}, ${n(g.dp1[1])})`]),
    `x(t) = ${cubicText(c.x)}`,
    `y(t) = ${cubicText(c.y)}`,
    `t = ${n(sceneT(scene), 3)}: H = (${h.map((v) => n(v)).join(', ')}), p(t) = (${n(p[0])}, ${n(p[1])})`,
  ].join('\n');
}
