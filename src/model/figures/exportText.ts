/**
 * The matrix form and the coefficients as copyable LaTeX and plain text, numbers filled in — in
 * the active basis (its M, exactly, and its rows G; linear mode: the lerp matrix and p0, p1), so
 * an export always prints what the canvas draws.
 */
import { basisAt, coefficients, curvePoint, GEOMETRY_KEYS } from '../../math/hermite';
import { choiceExact, exactDisplay } from '../bases/basisChoice';
import { matrixTex as exactMatrixTex } from '../bases/basisTex';
import { matrixTex } from '../lessons/lectureTex';
import { drawMatrix, entriesFor, otherBasis, type Scene, sceneRowsGeometry, sceneT } from '../state/scene';

const n = (v: number, d = 4): string => {
  const s = v.toFixed(d);
  return Number(s) === 0 ? (0).toFixed(d) : s;
};

/** The rows' names in plain text (p'0 with an ASCII prime) and how many rows the mode uses. */
function rowNames(scene: Scene): string[] {
  const names = otherBasis(scene) ? [...scene.basis.rows] : ['p0', 'p1', "p'0", "p'1"];
  return names.map((x) => x.replace(/′/g, "'")).slice(0, entriesFor(scene.mode).length);
}

/** LaTeX (ASCII minus signs, so it pastes into any document). */
export function sceneLatex(scene: Scene): string {
  const g = sceneRowsGeometry(scene);
  const t = sceneT(scene);
  const m = drawMatrix(scene);
  const c = coefficients(g, m);
  const p = curvePoint(g, t, m);
  const G = GEOMETRY_KEYS.map((k) => `${n(g[k][0])} & ${n(g[k][1])}`).join(' \\\\ ');
  const C = [0, 1, 2, 3].map((i) => `${n(c.x[i] ?? 0)} & ${n(c.y[i] ?? 0)}`).join(' \\\\ ');
  const other = otherBasis(scene);
  const M = other ? exactMatrixTex(choiceExact(scene.basis)).replace(/\\tfrac/g, '\\frac') : matrixTex(m);
  return [
    `% Hermite Lab (${other ? scene.basis.name : scene.mode}): p(t) = [t^3 t^2 t 1] M G (the lecture's layout), G = [${rowNames(scene).join(' ')}]`,
    `\\mathbf{p}(t) = \\begin{bmatrix}t^3 & t^2 & t & 1\\end{bmatrix} ${M} \\begin{bmatrix}${G}\\end{bmatrix}`,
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
  const g = sceneRowsGeometry(scene);
  const m = drawMatrix(scene);
  const c = coefficients(g, m);
  const names = rowNames(scene);
  const h = basisAt(sceneT(scene), m).slice(0, names.length);
  const p = curvePoint(g, sceneT(scene), m);
  const other = otherBasis(scene);
  // A registered or typed basis prints its exact entries (1/6, not 0.1666…); Hermite and lerp their integers.
  const entries = other
    ? choiceExact(scene.basis).map((r) => exactDisplay(r).replace(/−/g, '-'))
    : m.map((v) => String(v));
  const width = Math.max(2, ...entries.map((e) => e.length));
  const rows = [0, 1, 2, 3].map(
    (r) => `  [${[0, 1, 2, 3].map((col) => (entries[r * 4 + col] ?? '').padStart(width)).join(' ')}]`,
  );
  const linear = scene.mode === 'linear';
  const pairs = GEOMETRY_KEYS.slice(0, names.length).map((k, i) => `${names[i]} = (${n(g[k][0])}, ${n(g[k][1])})`);
  return [
    linear
      ? "Hermite Lab, linear interpolation — p(t) = (1 - t) p0 + t p1 = [t^3 t^2 t 1] · L · [p0 p1 p'0 p'1]^T"
      : other
        ? `Hermite Lab, ${scene.basis.name} basis — p(t) = [t^3 t^2 t 1] · M · [${names.join(' ')}]^T`
        : "Hermite Lab — p(t) = [t^3 t^2 t 1] · M · [p0 p1 p'0 p'1]^T",
    linear ? 'L =' : 'M =',
    ...rows,
    pairs.slice(0, 2).join('   '),
    ...(pairs.length > 2 ? [pairs.slice(2).join('   ')] : []),
    `x(t) = ${cubicText(c.x)}`,
    `y(t) = ${cubicText(c.y)}`,
    `t = ${n(sceneT(scene), 3)}: ${other ? 'b' : 'H'} = (${h.map((v) => n(v)).join(', ')}), p(t) = (${n(p[0])}, ${n(p[1])})`,
  ].join('\n');
}
