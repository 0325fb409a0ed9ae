// Screenshot the built app: node scripts/screenshot.mjs [out.png] [width] [height] [hash]
import { launchChromium, serveBuild } from './harness.mjs';

const [out = 'tests/artifacts/app.png', w = '1920', h = '1080', hash = ''] = process.argv.slice(2);
const server = await serveBuild();
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
  page.on('console', (m) => console.log(`[page] ${m.text()}`));
  page.on('pageerror', (e) => console.log(`[page error] ${e.message}`));
  await page.goto(`${server.url}${hash}`);
  await page.waitForFunction(() => Number.isFinite(window.hermiteLab?.firstCurveFrameAt));
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
