/**
 * The live vertex shader (docs/shader.md): the source of src/render/gl/curve.vert — the very file the curve
 * renderer compiles, imported the same way — highlighted, with the values its uniforms have now:
 * u_basis as the active 4×4 matrix (row-major as the lecture writes M, and by column as GLSL
 * stores it) and G of the segment under u. The code is built once; a frame only patches the text
 * nodes of numbers that changed (nothing at all while the uniforms are the same objects).
 */

import { GEOMETRY_KEYS } from '../../math/hermite';
import { formatNumber } from '../../model/core/format';
import { ENTRY_COLOR } from '../../model/display/palette';
import { type GlslToken, tokenizeGlsl, type UniformDeclaration, uniformDeclarations } from '../../model/shader/glsl';
import { type ShaderUniforms, shaderUniforms } from '../../model/shader/shaderUniforms';
import type { AppState } from '../../model/state/intents';
import curveVertexSource from '../../render/gl/curve.vert?raw';
import { h, patchText } from '../kit/dom';
import { createMemo } from '../kit/memo';

/** The uniform the panel prints as the basis matrix. */
const BASIS_UNIFORM = 'u_basis';

/** The shader panel's live part. */
export interface ShaderView {
  /** Patch the numbers (no-op while hidden or unchanged). */
  update(state: AppState, shown: boolean): void;
}

/** A matrix entry as the slide prints it: integers bare, else up to four decimals. */
const formatEntry = (x: number): string =>
  Number.isInteger(x) ? formatNumber(x, 0) : formatNumber(x, 4).replace(/0+$/, '').replace(/\.$/, '');

/** The highlighted source as lines of DOM (token spans; plain text for identifiers and punctuation). */
function codeLines(doc: Document, tokens: readonly GlslToken[], uniforms: ReadonlySet<string>): HTMLElement {
  const code = doc.createElement('code');
  let lineNo = 0;
  let line: HTMLElement = doc.createElement('span');
  let text: HTMLElement = line;
  const newLine = () => {
    lineNo++;
    line = h('span', { class: 'glsl__line' });
    line.append(h('span', { class: 'glsl__ln', 'aria-hidden': 'true' }, String(lineNo)));
    text = line.appendChild(h('span', { class: 'glsl__text' }));
    code.append(line);
  };
  newLine();
  for (const t of tokens) {
    const kind =
      t.kind === 'identifier' && uniforms.has(t.text)
        ? 'uniform'
        : t.kind === 'space' || t.kind === 'identifier' || t.kind === 'punctuation'
          ? null
          : t.kind;
    if (t.text === BASIS_UNIFORM) line.classList.add('glsl__line--basis');
    const parts = t.text.split('\n');
    parts.forEach((part, i) => {
      if (i > 0) {
        text.append('\n');
        newLine();
      }
      if (part === '') return;
      text.append(kind ? h('span', { class: `tok tok--${kind}` }, part) : doc.createTextNode(part));
    });
  }
  return code;
}

/** Build the panel's code view and uniform values into `host` (code) and `values` (the live numbers). */
export function createShaderView(doc: Document, code: HTMLElement, values: HTMLElement): ShaderView {
  // the file's final line break would only add an empty numbered line
  const tokens = tokenizeGlsl(curveVertexSource.replace(/\s+$/, ''));
  const declared: UniformDeclaration[] = uniformDeclarations(tokens);
  code.replaceChildren(codeLines(doc, tokens, new Set(declared.map((d) => d.name))));
  // A scrolling box must be reachable from the keyboard (WCAG 2.1.1), so it is a named, focusable region.
  code.setAttribute('role', 'region');
  code.setAttribute('aria-label', 'Source of curve.vert, the vertex shader');
  code.tabIndex = 0;

  // u_basis: the 4×4 grid, row by row as the lecture writes M, then by column as GLSL stores it.
  const basisDecl = declared.find((d) => d.name === BASIS_UNIFORM);
  // Each table is named by the line above it (a <caption> would be only as wide as the table).
  const block = (id: string, caption: string, table: HTMLTableElement) => {
    table.setAttribute('aria-labelledby', id);
    const div = h('div', { class: 'shader-values__block' });
    div.append(h('p', { class: 'shader-values__caption', id }, caption), table);
    return div;
  };
  const matrix = h('table', { class: 'shader-matrix' });
  const cells: Text[] = [];
  for (let r = 0; r < 4; r++) {
    const tr = matrix.appendChild(h('tr'));
    for (let c = 0; c < 4; c++) {
      const node = doc.createTextNode('');
      tr.appendChild(h('td')).append(node);
      cells.push(node);
    }
  }
  const columnsNote = h('p', { class: 'shader-values__note' });
  const columns = doc.createTextNode('');
  columnsNote.append(
    'GLSL stores a mat4 by column: ',
    h('code', {}, `${BASIS_UNIFORM}[j]`),
    ' is column j, so row i, column j is ',
    h('code', {}, `${BASIS_UNIFORM}[j][i]`),
    '. In memory: ',
    columns,
  );

  // G of the segment under u, coloured by entry as everywhere in the app.
  const geometry = h('table', { class: 'shader-geometry' });
  const gCells: Text[] = [];
  const rowNames: Text[] = [];
  for (const key of GEOMETRY_KEYS) {
    const tr = geometry.appendChild(h('tr'));
    const th = tr.appendChild(h('th', { scope: 'row', class: `shader-geometry__key shader-geometry__key--${key}` }));
    rowNames.push(th.appendChild(doc.createTextNode('')));
    th.style.color = ENTRY_COLOR[key];
    for (let i = 0; i < 2; i++) {
      const node = doc.createTextNode('');
      tr.appendChild(h('td')).append(node);
      gCells.push(node);
    }
  }

  // The other uniforms: declared here, set by the renderer for each draw (their comments say what).
  const others = declared.filter((d) => d.name !== BASIS_UNIFORM);
  const otherList = h('ul', {
    class: 'shader-others',
    'aria-label': 'The other uniforms, set by the renderer per draw',
  });
  for (const d of others) {
    const li = otherList.appendChild(h('li'));
    li.append(h('code', { class: 'tok tok--uniform' }, d.name), ` ${d.type}`, d.comment ? `: ${d.comment}` : '');
  }
  values.replaceChildren(
    block(
      'shader-basis-caption',
      basisDecl
        ? `uniform ${basisDecl.type} ${BASIS_UNIFORM} = M, by rows as on the slide:`
        : `M (this shader declares no ${BASIS_UNIFORM}):`,
      matrix,
    ),
    block('shader-g-caption', 'G of the segment under u:', geometry),
    columnsNote,
    ...(others.length > 0
      ? [
          h('p', { class: 'shader-values__note shader-values__note--others' }, 'Set by the renderer for each draw:'),
          otherList,
        ]
      : []),
  );

  // The numbers on screen, to patch only what changed.
  const shownBasis = new Float64Array(16).fill(Number.NaN);
  const shownG = new Float64Array(8).fill(Number.NaN);
  const uniforms = createMemo<[ShaderUniforms]>();

  return {
    update(state, shown) {
      if (!shown) {
        uniforms.forget(); // shown again: compare afresh
        return;
      }
      const u = shaderUniforms(state);
      if (!uniforms.changed(u)) return;
      let basisChanged = false;
      for (let i = 0; i < 16; i++) {
        const v = u.basis[i] ?? 0;
        if (Object.is(v, shownBasis[i])) continue;
        shownBasis[i] = v;
        basisChanged = true;
        const cell = cells[i];
        if (cell) patchText(cell, formatEntry(v));
      }
      if (basisChanged) {
        const cols: string[] = [];
        for (let c = 0; c < 4; c++)
          cols.push(`(${[0, 1, 2, 3].map((r) => formatEntry(u.basis[r * 4 + c] ?? 0)).join(', ')})`);
        patchText(columns, `${cols.join(', ')}.`);
      }
      for (let k = 0; k < 4; k++) {
        const name = rowNames[k];
        if (name) patchText(name, u.rows[k] ?? '');
      }
      const g = u.geometry;
      for (let k = 0; k < 4; k++) {
        const p = g[GEOMETRY_KEYS[k] ?? 'p0'];
        for (let i = 0; i < 2; i++) {
          const v = p[i] ?? 0;
          if (Object.is(v, shownG[2 * k + i])) continue;
          shownG[2 * k + i] = v;
          const cell = gCells[2 * k + i];
          if (cell) patchText(cell, formatNumber(v));
        }
      }
    },
  };
}
