// Screenshots for looking at the app: every lecture step × {normal, projector} × viewport sizes.
// Usage: node scripts/shots.mjs [outDir] [filter]   (builds nothing: run `vite build` first)
import { mkdirSync } from 'node:fs';
import { launchChromium, serveBuild } from './harness.mjs';

const out = process.argv[2] ?? 'tests/artifacts/shots';
const filter = process.argv[3] ?? '';
mkdirSync(out, { recursive: true });
const sizes = [
  [1920, 1080],
  [1366, 768],
  [1024, 768],
];
const server = await serveBuild();
const browser = await launchChromium();
try {
  for (const [w, h] of sizes) {
    for (const projector of [false, true]) {
      const context = await browser.newContext({ viewport: { width: w, height: h } });
      const page = await context.newPage();
      page.on('pageerror', (e) => console.error('pageerror', e.message));
      for (let step = 0; step <= 8; step++) {
        const name = `${w}x${h}-${projector ? 'proj' : 'norm'}-step${step}`;
        if (filter && !name.includes(filter)) continue;
        await page.goto(`${server.url}#step=${step}${projector ? '&projector=1' : ''}`);
        await page.waitForFunction(
          () => Number.isFinite(window.hermiteLab?.firstCurveFrameAt) && !window.hermiteLab.warming,
        );
        await page.waitForSelector('#matrix-tex .katex', { state: 'attached' });
        await page.waitForTimeout(150);
        await page.screenshot({ path: `${out}/${name}.png` });
      }
      await context.close();
    }
  }
} finally {
  await browser.close();
  await server.close();
}
console.log(`screenshots in ${out}`);
