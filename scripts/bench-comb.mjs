// The curvature comb's bench rows (docs/derivatives.md, "Overlays"; method: docs/performance.md):
// `npx vite build && node scripts/bench-comb.mjs`. The same browser and page size as the full
// bench (scripts/bench.mjs), on its own because the full bench takes both cores for minutes.
import { benchCombRows } from './bench-spline.mjs';
import { launchChromium, serveBuild } from './harness.mjs';

const server = await serveBuild();
const browser = await launchChromium(['--disable-gpu-compositing']);
try {
  const context = await browser.newContext({ viewport: { width: 1920, height: 1080 }, deviceScaleFactor: 1 });
  for (const [metric, value, target, met] of await benchCombRows(context, server.url))
    console.log(`${metric}: ${value}${target ? `  [${target}: ${met ? 'met' : 'MISSED'}]` : ''}`);
} finally {
  await browser.close();
  await server.close();
}
