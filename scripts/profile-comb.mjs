// Diagnostic (not part of npm run bench): where a comb-on knot drag frame of the 100-segment wave
// goes (docs/performance.md, "The comb during a drag"). Synthetic drag frames of knot 50
// (state, display list, panels, draw calls), each timed three ways:
// - JS: the app's frame, no GPU wait;
// - the frame then a 1-pixel readback (what the bench's frames end in);
// - per GL call, each between two 1-pixel readbacks, timed and summed by the program in use (its
//   shader's first comment line) — the GPU's share of each pass, serialised.
// `npx vite build --outDir /tmp/hermite-prof` then `node scripts/profile-comb.mjs /tmp/hermite-prof`
// (default dist/); PROFILE_COMB=0 profiles the same drag with the comb off, PROFILE_RENDERER=2d
// the Canvas 2D renderer (JS and readback only); PROFILE_SPLIT=1 also times each draw call again
// with the rasteriser off (RASTERIZER_DISCARD: its vertex work alone).
import { preview } from 'vite';
import { open } from './bench-spline.mjs';
import { launchChromium } from './harness.mjs';

const dir = process.argv[2] ?? 'dist';
const FRAMES = Number(process.env.PROFILE_FRAMES ?? 60);
const comb = process.env.PROFILE_COMB !== '0';
const renderer2d = process.env.PROFILE_RENDERER === '2d';

const server = await preview({
  build: { outDir: dir },
  preview: { host: '127.0.0.1', port: 0, strictPort: false },
  logLevel: 'silent',
});
const url = server.resolvedUrls?.local?.[0];
const browser = await launchChromium(['--disable-gpu-compositing']);
try {
  const context = await browser.newContext({ viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 });
  const page = await open(context, url, 100, renderer2d, comb ? { comb: true } : null);
  const out = await page.evaluate(
    ({ frames, instrument, split }) => {
      const app = window.hermiteLab;
      const gl = app.gl;
      const knots = app.store.state.scene.spline.knots;
      const k = 50;
      const p = knots[k].p;
      let i = 0;
      const step = () => {
        const a = (i++ / 60) * Math.PI * 2;
        app.store.dispatch({
          type: 'spline',
          edit: { type: 'setKnot', knot: k, role: 'p', value: [p[0] + 0.05 * Math.cos(a), p[1] + 0.05 * Math.sin(a)] },
        });
      };
      const px = new Uint8Array(4);
      const sync = () => {
        if (gl) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        else app.stage?.sync?.();
      };
      const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] ?? Number.NaN;
      for (let w = 0; w < 10; w++) {
        step();
        app.drawNow();
        sync();
      }
      const js = [];
      const synced = [];
      for (let f = 0; f < frames; f++) {
        step();
        const t0 = performance.now();
        app.drawNow();
        const t1 = performance.now();
        sync();
        const t2 = performance.now();
        js.push(t1 - t0);
        synced.push(t2 - t0);
      }
      const result = { js: median(js), synced: median(synced), passes: {} };
      if (!instrument || !gl) return result;
      // Label programs by their vertex shader's first comment line.
      const labels = new Map();
      let current = 'none';
      const useProgram = gl.useProgram.bind(gl);
      gl.useProgram = (prog) => {
        if (prog && !labels.has(prog)) {
          const shaders = gl.getAttachedShaders(prog) ?? [];
          const src = shaders.map((s) => gl.getShaderSource(s) ?? '').join('\n');
          // (the build strips the app's shader comments but curve.vert's: name the rest by their uniforms)
          const line = src.split('\n').find((l) => l.startsWith('//'));
          const uniforms = [...src.matchAll(/uniform\s+\w+\s+(\w+)/g)].map((m) => m[1]).slice(0, 4);
          labels.set(prog, line ? line.slice(3, 60) : `uniforms ${uniforms.join(' ')}`);
        }
        current = prog ? labels.get(prog) : 'none';
        useProgram(prog);
      };
      const sums = {};
      const counts = {};
      const wrap = (name) => {
        const f = gl[name].bind(gl);
        gl[name] = (...args) => {
          // gl.finish() returns at once in Chrome: a 1-pixel readback of what is bound waits instead.
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          const t = performance.now();
          f(...args);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          const key = `${name}${name.startsWith('draw') ? ` [${current}]` : ''}`;
          sums[key] = (sums[key] ?? 0) + performance.now() - t;
          // Vertices (drawArrays*: its count) or indices (drawElements*: its count, args[1]; args[2]
          // is the index type) per call, times the instances.
          const n = name.startsWith('drawElements') ? (args[1] ?? 0) : (args[2] ?? 0);
          const instances = name === 'drawArraysInstanced' ? args[3] : name === 'drawElementsInstanced' ? args[4] : 1;
          counts[key] = (counts[key] ?? 0) + (name.startsWith('draw') ? n * (instances ?? 1) : 1);
          if (split && name.startsWith('draw')) {
            // The same call again with the rasteriser off: its vertex work alone (a repeat draws
            // the same coverage, so with MAX blending or an opaque paint the frame is unchanged).
            gl.enable(gl.RASTERIZER_DISCARD);
            const tv = performance.now();
            f(...args);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
            const kv = `${key} — vertices only`;
            sums[kv] = (sums[kv] ?? 0) + performance.now() - tv;
            counts[kv] = counts[key];
            gl.disable(gl.RASTERIZER_DISCARD);
          }
        };
      };
      for (const name of [
        'drawArrays',
        'drawArraysInstanced',
        'drawElements',
        'drawElementsInstanced',
        'blitFramebuffer',
        'clear',
      ])
        if (gl[name]) wrap(name);
      let readback = 0;
      for (let f = 0; f < frames; f++) {
        step();
        app.drawNow();
        const t = performance.now();
        sync();
        readback += performance.now() - t;
      }
      for (const key of Object.keys(sums))
        result.passes[key] = `${(sums[key] / frames).toFixed(3)} ms, ${(counts[key] / frames).toFixed(0)} per frame`;
      result.passes['readback at the end of the frame'] = `${(readback / frames).toFixed(3)} ms`;
      return result;
    },
    { frames: FRAMES, instrument: !renderer2d, split: process.env.PROFILE_SPLIT === '1' },
  );
  console.log(`${renderer2d ? 'Canvas 2D' : 'GL'}, comb ${comb ? 'on' : 'off'}, ${FRAMES} synthetic drag frames:`);
  console.log(`  JS (drawNow) median ${out.js.toFixed(3)} ms; with the readback ${out.synced.toFixed(3)} ms`);
  for (const [k, v] of Object.entries(out.passes)) console.log(`  ${k}: ${v}`);
} finally {
  await browser.close();
  await server.close();
}
