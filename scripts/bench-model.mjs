// Bench rows for the pure model (npm run bench, or `node scripts/bench-model.mjs` alone): what a
// drag costs in src/model code, run in Node through Vite's module runner (the same TypeScript the
// tests load). These were test assertions; a wall-clock bound belongs in the bench, where a loaded
// machine gives a MISSED row instead of a red test (docs: ARCHITECTURE.md, "tests/perf").
// Each row is the best of several runs: single runs on 2 shared cores spike from GC and other
// processes, the minimum does not.
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const load = async (path) =>
  (await runnerImport(`${root}${path}`, { configFile: false, logLevel: 'silent', root })).module;

/** The best (smallest) ms of `runs` calls of `f`, each on what `setup` makes. */
function best(runs, setup, f) {
  let ms = Number.POSITIVE_INFINITY;
  for (let k = 0; k < runs; k++) {
    const x = setup();
    const t0 = performance.now();
    f(x);
    ms = Math.min(ms, performance.now() - t0);
  }
  return ms;
}

/** All rows: [metric, value, target, met]. */
export async function benchModel() {
  const { MAX_KNOTS, segments } = await load('src/model/spline/spline.ts');
  const { hitTest } = await load('src/model/canvas/handles.ts');
  const { cssPt, fitView } = await load('src/math/space.ts');
  const { WORLD_FRAME } = await load('src/model/state/scene.ts');
  const { HERMITE_CHOICE } = await load('src/model/bases/basisChoice.ts');
  const { validateBody } = await load('src/model/shader/shaderExercise.ts');
  const f = (x) => (Number.isFinite(x) ? x.toFixed(3) : '—');

  // 1 000 knots' segments from scratch, every rule, open and closed: the cost of one real edit of a
  // non-local rule (a fresh spline object each run: the memo is per object).
  const knots = Array.from({ length: MAX_KNOTS }, (_, i) => ({
    p: [Math.cos(i * 0.1) * (1 + i / 100), Math.sin(i * 0.37)],
    in: [1, 0],
    out: [1, 0],
    join: 'C1',
  }));
  const rules = [
    ['manual', { kind: 'manual' }],
    ['catmull-rom α=0.5', { kind: 'catmull-rom', alpha: 0.5 }],
    ['cardinal', { kind: 'cardinal', tension: 0.3 }],
    ['kb', { kind: 'kb', tension: 0.1, bias: 0.2, continuity: -0.3 }],
    ['natural', { kind: 'natural' }],
  ];
  let worst = { ms: 0, name: '' };
  for (const closed of [false, true])
    for (const [name, rule] of rules) {
      const ms = best(10, () => ({ closed, knots, rule }), segments);
      if (ms >= worst.ms) worst = { ms, name: `${name}${closed ? ' closed' : ''}` };
    }

  // A pointer move's hit test over 1 000 knots (their tangents memoised, as during a drag).
  const view = fitView(WORLD_FRAME, 1200, 800, 2);
  const hitKnots = Array.from({ length: 1000 }, (_, i) => ({
    p: [Math.cos(i) * 2, Math.sin(i * 1.3)],
    in: [0.3, 0.1],
    out: [0.3, 0.1],
    join: 'C1',
  }));
  const scene = {
    spline: { closed: false, rule: { kind: 'catmull-rom', alpha: 0.5 }, knots: hitKnots },
    u: 0,
    mode: 'hermite',
    basis: HERMITE_CHOICE,
  };
  hitTest(scene, view, cssPt(10, 10));
  const hitMs =
    best(
      5,
      () => scene,
      (s) => {
        for (let i = 0; i < 20; i++) hitTest(s, view, cssPt(i * 7, i * 5));
      },
    ) / 20;

  // A megabyte pasted into the shader exercise is refused by the length check, before any tokenizing.
  const mega = 'a'.repeat(1_000_000);
  const megaMs = best(5, () => mega, validateBody);

  return [
    ['MODEL (Node, best of several runs)', '', ''],
    ['  1 000-knot segments from scratch, slowest rule: ms', `${f(worst.ms)} (${worst.name})`, '≤ 50', worst.ms <= 50],
    ['  pointer-move hit test over 1 000 knots: ms', f(hitMs), '≤ 2', hitMs <= 2],
    ['  shader exercise: a 1 MB body refused: ms', f(megaMs), '≤ 50', megaMs <= 50],
  ];
}

if (process.argv[1] === fileURLToPath(import.meta.url))
  for (const r of await benchModel())
    console.log(`| ${r[0]} | ${r[1]} | ${r[2]} | ${r[2] === '' ? '' : r[3] ? 'met' : 'MISSED'} |`);
