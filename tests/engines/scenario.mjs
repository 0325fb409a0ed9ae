// The cross-engine smoke scenario, one for every engine: it drives an adapter (firefox.mjs,
// webkit.mjs) through the app's own element names (the ones tests/e2e uses) and checks the numbers
// against formulas computed here, independently of the app's maths (docs: /work/shared/CURVES.md).

/** The link the scenario opens first: the lecture's step 3 with a curve of its own. */
const G = { p0: [-1.2, -0.4], p1: [1.3, 0.6], dp0: [1.5, 2.5], dp1: [2, -1.5] };
const LECTURE = `#p0=${G.p0}&p1=${G.p1}&dp0=${G.dp0}&dp1=${G.dp1}&t=0.3&step=3`;
/** A 4-knot manual spline: segment 1 is the Hermite segment [k1, k2, out1, in2]. */
const KNOTS = [
  [-1.5, -0.5],
  [-0.5, 0.6],
  [0.5, -0.4],
  [1.5, 0.5],
];
const TANGENTS = [
  [1, 1],
  [1.2, -0.3],
  [0.8, 0.9],
  [1, 0.2],
];
const pts = (ps) => ps.map((p) => p.join(',')).join(';');
const SPLINE = `#knots=${pts(KNOTS)}&rule=manual&in=${pts(TANGENTS)}&out=${pts(TANGENTS)}&u=1.25`;
/** The same kind of cubic in the Bézier basis: G is P0 … P3. */
const BEZIER = [
  [-1.5, -0.5],
  [-0.5, 1.2],
  [0.6, -1],
  [1.5, 0.4],
];
const BASES = `#basis=bezier&g=${pts(BEZIER)}&t=0.4`;

/** p(t) = H0 p0 + H1 p1 + H2 p′0 + H3 p′1, the lecture's cubic Hermite basis written out. */
export function hermite({ p0, p1, dp0, dp1 }, t) {
  const h0 = 2 * t ** 3 - 3 * t ** 2 + 1;
  const h1 = -2 * t ** 3 + 3 * t ** 2;
  const h2 = t ** 3 - 2 * t ** 2 + t;
  const h3 = t ** 3 - t ** 2;
  return [0, 1].map((i) => h0 * p0[i] + h1 * p1[i] + h2 * dp0[i] + h3 * dp1[i]);
}

/** The cubic Bézier through Bernstein polynomials. */
export function bezier([a, b, c, d], t) {
  const s = 1 - t;
  return [0, 1].map((i) => s ** 3 * a[i] + 3 * s * s * t * b[i] + 3 * s * t * t * c[i] + t ** 3 * d[i]);
}

/** "(−0.73, 0.14)" as the readouts print it (U+2212 minus) → numbers. */
const readPoint = (text) => {
  const m = /^\(([−-]?\d+\.\d+), ([−-]?\d+\.\d+)\)$/.exec(text ?? '');
  return m ? [Number(m[1].replace('−', '-')), Number(m[2].replace('−', '-'))] : null;
};

/** Does the readout show `exact` correctly rounded to its two decimals? */
const shows = (text, exact) => {
  const p = readPoint(text);
  return p?.every((v, i) => Math.abs(v - exact[i]) <= 0.005 + 1e-9) === true;
};

/** A link's values: "p0" → [x, y], "t" → number. */
const linkValue = (hash, key) => {
  const v = new URLSearchParams(hash.replace(/^#/, '')).get(key);
  if (v === null) return null;
  const parts = v.split(',').map(Number);
  return parts.length === 1 ? parts[0] : parts;
};

/** Poll `probe` in the page until `ok(value)`; the last value goes into the failure. */
async function until(b, what, probe, ok, timeout = 15_000, ...args) {
  const deadline = Date.now() + timeout;
  let last;
  for (;;) {
    last = await b.evaluate(probe, ...args);
    if (ok(last)) return last;
    if (Date.now() > deadline) throw new Error(`${what}: still ${JSON.stringify(last)} after ${timeout / 1000} s`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

const ready = (b) =>
  until(
    b,
    'the app is ready (slider "t" or "u", the GL view or its fallback, typeset maths)',
    () => {
      const slider = document.querySelector('input[type="range"][aria-label="t"], input[type="range"][aria-label="u"]');
      return {
        slider: slider?.getAttribute('aria-label') ?? null,
        warming: window.hermiteLab?.warming ?? null,
        katex: document.querySelector('#matrix-tex .katex') !== null,
      };
    },
    (s) => s.slider !== null && s.warming === false && s.katex,
    30_000,
  );

/** What the page shows: the toolbar's readouts and the link. */
const readouts = () => ({
  t: document.querySelector('input[type="range"]#t')?.value ?? null,
  tName: document.getElementById('t')?.getAttribute('aria-label') ?? null,
  tMax: document.getElementById('t')?.getAttribute('max') ?? null,
  tValue: document.getElementById('t-value')?.textContent ?? null,
  pt: document.querySelector('output[aria-label="p(t)"]')?.textContent ?? null,
  pu: document.querySelector('output[aria-label="p(u)"]')?.textContent ?? null,
  step: document.getElementById('step-indicator')?.textContent ?? null,
  hash: location.hash,
});

/** The renderer the page drew with, as the page tells it. */
const rendererState = () => {
  const note = document.getElementById('renderer-note');
  const c2d = document.getElementById('canvas-2d');
  const out = { note: note && !note.hidden ? note.textContent : null, canvas2d: c2d ? !c2d.hidden : false };
  if (out.note === null) {
    // the app's own context: asking a canvas for the type it already has returns that context
    const gl = document.getElementById('canvas')?.getContext('webgl2');
    out.version = gl ? gl.getParameter(gl.VERSION) : null;
    out.renderer = gl ? gl.getParameter(gl.RENDERER) : null;
  } else if (c2d instanceof HTMLCanvasElement) {
    // Canvas 2D drew something: pixels of more than the background's one colour
    const ctx = c2d.getContext('2d');
    const d = ctx?.getImageData(0, 0, c2d.width, c2d.height).data;
    const colours = new Set();
    for (let i = 0; d && i < d.length && colours.size < 50; i += 4 * 97)
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    out.colours = colours.size;
  }
  return out;
};

/** The box's scroll and client heights (a scrollbar when the first is larger). */
const boxHeights = (id) => {
  const el = document.getElementById(id);
  return el ? { scroll: el.scrollHeight, client: el.clientHeight } : null;
};

/**
 * Run the scenario on adapter `b` against the app at `url`; `expect.renderer` is '2d' or a
 * { version, renderer } pair of patterns. Returns the page's errors (filtered by the caller).
 */
export async function smoke(b, url, expect) {
  const errors = [];
  let loads = 0;
  const collect = async () => {
    const recorded = await b.evaluate(() =>
      Array.isArray(window.__engineErrors) ? window.__engineErrors.slice() : null,
    );
    if (recorded === null) throw new Error('the error recorder is not in the page (tests/engines/serve.mjs)');
    errors.push(
      ...recorded.map((text) => ({ source: 'page', text })),
      ...b.driverErrors().map((text) => ({ source: 'driver', text })),
    );
  };
  const open = async (hash) => {
    if (loads > 0) await collect();
    // a query of its own per load: a new document (a bare hash change is a link followed in place)
    await b.goto(`${url}?load=${++loads}${hash}`);
    await ready(b);
  };
  const check = (what, cond, seen) => {
    if (!cond) throw new Error(`${what}: ${JSON.stringify(seen)}`);
  };

  // 1. The link: p(t) is the Hermite formula at the link's t; the renderer is the one expected.
  await open(LECTURE);
  const r = await b.evaluate(rendererState);
  if (expect.renderer === '2d')
    check('Canvas 2D draws, with its note', r.note?.startsWith('GPU view off') && r.canvas2d && r.colours > 2, r);
  else
    check(
      'WebGL2 draws',
      r.note === null &&
        !r.canvas2d &&
        expect.renderer.version.test(r.version ?? '') &&
        expect.renderer.renderer.test(r.renderer ?? ''),
      r,
    );
  await until(b, 'p(t) on the link', readouts, (s) => s.tValue === '0.300' && shows(s.pt, hermite(G, 0.3)));

  // 2. ArrowRight on the t slider: t + 0.001, p(t) follows, and so does the link.
  await b.evaluate(() => document.querySelector('input[type="range"][aria-label="t"]')?.focus());
  await b.key('ArrowRight');
  await until(
    b,
    'ArrowRight on t',
    readouts,
    (s) =>
      s.t === '0.301' && s.tValue === '0.301' && shows(s.pt, hermite(G, 0.301)) && linkValue(s.hash, 't') === 0.301,
  );

  // 3. Drag p0 right and up (world y is up): the link's p0 moves so, p(t) is the formula's again.
  const from = await b.evaluate(() => {
    const el = document.querySelector('[role="slider"][data-entry="p0"]');
    const rect = el?.getBoundingClientRect();
    return rect ? [rect.left + rect.width / 2, rect.top + rect.height / 2] : null;
  });
  check('the p0 handle is on the page', from !== null, from);
  await b.drag(from, [from[0] + 60, from[1] - 40]);
  const dragged = await until(b, 'the drag of p0 reaches the link', readouts, (s) => {
    const p0 = linkValue(s.hash, 'p0');
    return Array.isArray(p0) && p0[0] > G.p0[0] + 0.05 && p0[1] > G.p0[1] + 0.05;
  });
  const moved = { ...G, p0: linkValue(dragged.hash, 'p0') };
  check('p(t) after the drag', shows(dragged.pt, hermite(moved, linkValue(dragged.hash, 't'))), { dragged, moved });
  const named = await b.evaluate(
    () => document.querySelector('[role="slider"][data-entry="p0"]')?.getAttribute('aria-valuetext') ?? null,
  );
  const fmt = (v) => (v < -0.005 ? `−${Math.abs(v).toFixed(2)}` : Math.abs(v).toFixed(2));
  check('the p0 handle names its new value', named === `x ${fmt(moved.p0[0])}, y ${fmt(moved.p0[1])}`, named);

  // 4. PageDown: the next step, whatever has focus (the clicker's key).
  await b.key('PageDown');
  // links name steps by their stable id (docs/links.md, "Step ids"): step 4 is `cubic`
  await until(
    b,
    'PageDown to step 4',
    readouts,
    (s) => s.step === '4 / 8' && new URLSearchParams(s.hash.replace(/^#/, '')).get('step') === 'cubic',
  );

  // 5. Projector on, by its button; the step's maths box must not scroll (a scrollbar in Firefox).
  const button = await b.evaluate(() => {
    const rect = document.getElementById('projector')?.getBoundingClientRect();
    return rect ? [rect.left + rect.width / 2, rect.top + rect.height / 2] : null;
  });
  check('the Projector button is on the page', button !== null, button);
  await b.click(button);
  await until(
    b,
    'projector mode',
    () => ({
      pressed: document.getElementById('projector')?.getAttribute('aria-pressed'),
      body: document.body.classList.contains('projector'),
      hash: location.hash,
    }),
    (s) => s.pressed === 'true' && s.body && linkValue(s.hash, 'projector') === 1,
  );
  await b.evaluate(() =>
    document.fonts.ready.then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))),
  );
  const box = await b.evaluate(boxHeights, 'step-tex');
  check("the step's maths fits its box in projector mode", box !== null && box.scroll <= box.client, box);

  // 6. A spline link: the slider is u over three segments; p(u) is segment 1's Hermite formula.
  await open(SPLINE);
  const seg = { p0: KNOTS[1], p1: KNOTS[2], dp0: TANGENTS[1], dp1: TANGENTS[2] };
  const spline = await until(
    b,
    'p(u) on the spline link',
    readouts,
    (s) => s.tName === 'u' && s.tMax === '3' && s.t === '1.25' && shows(s.pu, hermite(seg, 0.25)),
  );
  check(
    'the spline panel is shown',
    await b.evaluate(() => document.getElementById('spline-panel')?.hidden === false),
    spline,
  );

  // 7. A bases link: p(t) is the Bézier curve of the link's four points; the handles are named so.
  await open(BASES);
  await until(b, 'p(t) on the Bézier link', readouts, (s) => s.tValue === '0.400' && shows(s.pt, bezier(BEZIER, 0.4)));
  const p0Name = await b.evaluate(
    () => document.querySelector('[role="slider"][data-entry="p0"]')?.getAttribute('aria-label') ?? null,
  );
  check('the first handle is Bézier P0', /^P0, Bézier/.test(p0Name ?? ''), p0Name);

  await collect();
  return errors;
}
