/** Mount the real app (index.html's markup and styles) inside the test page. */
import indexHtml from '../../index.html?raw';
import '../../src/ui/style.css';
import { type App, type AppBoot, type AppOptions, bootApp, findElements, finishApp } from '../../src/app/compose';
import { lessonTexTable } from '../../src/ui/kit/lessonTexTable';
import { loadPanelChunks } from '../../src/ui/panels/panelChunks';

// The panels loaded when first shown (panelChunks.ts) and the lessons' typeset maths
// (lessonTexTable.ts) are here before any app mounts, so a test that shows one and reads it in the
// same frame sees it built, as on a page where it has loaded. tests/e2e/panelChunks.e2e.test.ts
// and tests/e2e/katexChunk.e2e.test.ts cover the loading itself, on the production build.
await Promise.all([loadPanelChunks(), lessonTexTable.load()]);

/** Replace the document body with index.html's body and start the app on it. */
export function mountApp(options: AppOptions = {}): App {
  return finishApp(mountBoot(options));
}

/** As mountApp, but only the first stage (main.ts's start): finishApp() builds the rest. */
export function mountBoot(options: AppOptions = {}): AppBoot {
  const doc = new DOMParser().parseFromString(indexHtml, 'text/html');
  for (const s of doc.body.querySelectorAll('script')) s.remove();
  const nodes = Array.from(doc.body.childNodes); // copy first: the NodeList is live
  document.body.replaceChildren(...nodes.map((n) => document.adoptNode(n)));
  return bootApp(findElements(document), options);
}

/** Frames until the layout settled (the plots' first sizes, the observers' first reports). */
export async function settleApp(app: App): Promise<void> {
  for (let i = 0; i < 6; i++) {
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 30)));
    app.drawNow();
  }
}

/**
 * The drawing calls (drawImage, stroke, fill, putImageData) made on each of the page canvases
 * `ids` while `run` runs.
 */
export function drawCallsOn<Id extends string>(ids: readonly Id[], run: () => void): Record<Id, number> {
  const proto = CanvasRenderingContext2D.prototype;
  const saved = {
    drawImage: proto.drawImage,
    stroke: proto.stroke,
    fill: proto.fill,
    putImageData: proto.putImageData,
  };
  const n = Object.fromEntries(ids.map((id) => [id, 0])) as Record<Id, number>;
  const counted = new Set<string>(ids);
  for (const key of Object.keys(saved) as (keyof typeof saved)[]) {
    const original = saved[key];
    Object.defineProperty(proto, key, {
      configurable: true,
      writable: true,
      value(this: CanvasRenderingContext2D, ...a: unknown[]) {
        const id = this.canvas.id;
        if (counted.has(id)) n[id as Id]++;
        return Reflect.apply(original, this, a);
      },
    });
  }
  try {
    run();
  } finally {
    Object.assign(proto, saved);
  }
  return n;
}
