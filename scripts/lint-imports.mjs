// No file under src/ imports itself through a circle, type imports included (docs/architecture.md).
// Reads every import/export specifier of src/**/*.ts with the TypeScript scanner's own rules
// (comments and strings are not imports), resolves relative ones, and reports each strongly
// connected component of more than one file (Tarjan) with one circle through it.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import ts from 'typescript';

/** Every .ts file under `dir`, as paths relative to the repository root. */
function tsFiles(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return tsFiles(p);
    return /\.ts$/.test(e.name) && !/\.d\.ts$/.test(e.name) ? [p] : [];
  });
}

/** The relative module specifiers a file imports or re-exports (static and dynamic). */
export function specifiers(text) {
  const info = ts.preProcessFile(text, true, true);
  return info.importedFiles.map((f) => f.fileName).filter((s) => s.startsWith('.'));
}

/** The graph: file → the src files it imports. Non-TS targets (?raw shaders, CSS) are not nodes. */
export function importGraph(root) {
  const files = tsFiles(root);
  const known = new Set(files);
  const graph = new Map();
  for (const f of files) {
    const out = [];
    for (const spec of specifiers(readFileSync(f, 'utf8'))) {
      const base = normalize(join(dirname(f), spec.split('?')[0] ?? ''));
      const hit = [base, `${base}.ts`, join(base, 'index.ts')].find((c) => known.has(c));
      if (hit) out.push(hit);
    }
    graph.set(f, out);
  }
  return graph;
}

/** Strongly connected components with more than one file (or a file importing itself). */
export function circles(graph) {
  let index = 0;
  const idx = new Map();
  const low = new Map();
  const stack = [];
  const on = new Set();
  const found = [];
  const visit = (v) => {
    idx.set(v, index);
    low.set(v, index);
    index++;
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v), low.get(w)));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v), idx.get(w)));
    }
    if (low.get(v) === idx.get(v)) {
      const comp = [];
      let w;
      do {
        w = stack.pop();
        on.delete(w);
        comp.push(w);
      } while (w !== v);
      if (comp.length > 1 || (graph.get(v) ?? []).includes(v)) found.push(comp.sort());
    }
  };
  for (const v of graph.keys()) if (!idx.has(v)) visit(v);
  return found;
}

/** One concrete circle inside a component, for the message: a → b → … → a. */
function oneCircle(graph, comp) {
  const inComp = new Set(comp);
  const start = comp[0];
  const prev = new Map([[start, null]]);
  const queue = [start];
  while (queue.length) {
    const v = queue.shift();
    for (const w of graph.get(v) ?? []) {
      if (!inComp.has(w)) continue;
      if (w === start) {
        const path = [v];
        for (let p = prev.get(v); p; p = prev.get(p)) path.unshift(p);
        return [...path, start];
      }
      if (!prev.has(w)) {
        prev.set(w, v);
        queue.push(w);
      }
    }
  }
  return comp;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const graph = importGraph('src');
  const found = circles(graph);
  for (const comp of found) {
    console.error(
      `import circle among ${comp.length} files:\n  ${oneCircle(graph, comp)
        .map((f) => relative('.', f))
        .join('\n  → ')}`,
    );
  }
  if (found.length) process.exit(1);
  console.log(`imports: ${graph.size} files, no circles`);
}
