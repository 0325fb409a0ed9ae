// Diagnostic (not part of npm run bench): what the GPU does in the frame that first draws an
// imported 1 000-knot spline, against later whole redraws of the same scene (a pan by 0.001 world
// units, drawNow + sync) in the same page. Every drawArrays and clear is timed alone, between two
// 1-pixel readPixels (so the time is that call's GPU work), and named by program, count, stencil,
// scissor and target (fb=1: a framebuffer, here the coverage mask). PRE=<knots> first draws a
// spline of that many knots (a manual warm-up). Run on a built dist/. docs/performance.md, the
// import section, has what it found.
import { manualSceneFile } from './bench-spline.mjs';
import { benchContext, launchChromium, openAppPage, serveBuild } from './harness.mjs';

const server = await serveBuild();
const browser = await launchChromium(['--disable-gpu-compositing']);
try {
  const context = await benchContext(browser);
  const page = await openAppPage(context, server.url);
  page.on('console', (m) => {
    if (m.type() === 'error') console.error('[console]', m.text());
  });
  await page.waitForTimeout(1500);
  console.log('warmed:', await page.evaluate(() => performance.getEntriesByName('hermite:gl-warmed').length));
  await page.evaluate(() => {
    const gl = window.hermiteLab.gl;
    const px = new Uint8Array(4);
    const names = new Map();
    let prog = null;
    window.__draws = null;
    const origUse = gl.useProgram.bind(gl);
    gl.useProgram = (p) => {
      prog = p;
      origUse(p);
    };
    const wrap = (name) => {
      const orig = gl[name].bind(gl);
      gl[name] = (...a) => {
        if (!window.__draws) return orig(...a);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        const t = performance.now();
        orig(...a);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        if (!names.has(prog)) names.set(prog, `prog${names.size}`);
        window.__draws.push([
          `${name} ${names.get(prog)} n=${a[2] ?? ''} st=${gl.isEnabled(gl.STENCIL_TEST) ? 1 : 0} sc=${gl.isEnabled(gl.SCISSOR_TEST) ? 1 : 0} fb=${gl.getParameter(gl.FRAMEBUFFER_BINDING) ? 1 : 0}`,
          performance.now() - t,
        ]);
      };
    };
    wrap('drawArrays');
    wrap('clear');
    window.__frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));
  });
  if (process.env.PRE) {
    const pre = await page.evaluate(async (k) => {
      const app = window.hermiteLab;
      const knots = Array.from({ length: k }, (_, i) => ({
        p: [-2 + (4 * i) / (k - 1), 0.3 * Math.sin(i)],
        in: [1, 0],
        out: [1, 0],
        join: 'C1',
      }));
      window.__draws = [];
      app.store.dispatch({
        type: 'setScene',
        scene: {
          spline: { closed: false, rule: { kind: 'manual' }, knots },
          u: 0.5,
          mode: 'hermite',
          basis: app.store.state.scene.basis,
        },
      });
      app.drawNow();
      app.sync();
      const d = window.__draws;
      window.__draws = null;
      return d;
    }, Number(process.env.PRE));
    console.log('pre draws:');
    for (const [k, v] of pre) console.log(`   ${v.toFixed(1).padStart(8)} ms ${k}`);
    await page.waitForTimeout(1500);
  }
  // import, recording draws of every frame
  await page.evaluate(() => {
    window.__draws = [];
    window.__frames = [];
    window.hermiteLabRecorder.start(true);
  });
  await page.setInputFiles('#import-file', manualSceneFile(1000));
  await page.waitForFunction(() => window.hermiteLab.store.state.scene.spline.knots.length === 1000);
  await page.waitForTimeout(2500);
  const importDraws = await page.evaluate(() => {
    const d = window.__draws;
    window.__draws = null;
    return d;
  });
  const rec = await page.evaluate(() => window.hermiteLabRecorder.stop());
  console.log(
    'import frames (frame/draw ms):',
    rec.frameMs.map((x, i) => `${x.toFixed(0)}/${rec.drawMs[i].toFixed(0)}`).join(' '),
  );
  const show = (d) => {
    const m = new Map();
    for (const [k, v] of d) {
      const e = m.get(k) ?? [0, 0];
      e[0]++;
      e[1] += v;
      m.set(k, e);
    }
    for (const [k, [c, v]] of m) console.log(`   ${v.toFixed(1).padStart(8)} ms  ×${c}  ${k}`);
  };
  console.log('import draws:');
  show(importDraws);
  for (let r = 0; r < 3; r++) {
    const out = await page.evaluate(async (r) => {
      const app = window.hermiteLab;
      const f = app.store.state.frame;
      const dx = 0.001 * (r + 1);
      window.__draws = [];
      app.store.dispatch({
        type: 'setFrame',
        frame: { xMin: f.xMin + dx, xMax: f.xMax + dx, yMin: f.yMin, yMax: f.yMax },
      });
      const t = performance.now();
      app.drawNow();
      app.sync();
      const ms = performance.now() - t;
      const d = window.__draws;
      window.__draws = null;
      return { ms, d };
    }, r);
    console.log(`full redraw ${r + 1}: ${out.ms.toFixed(0)} ms`);
    show(out.d);
  }
} finally {
  await browser.close();
  await server.close();
}
