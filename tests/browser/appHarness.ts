/** Mount the real app (index.html's markup and styles) inside the test page. */
import indexHtml from '../../index.html?raw';
import '../../src/ui/style.css';
import { type App, type AppBoot, type AppOptions, bootApp, findElements, finishApp } from '../../src/app/compose';
import { loadPanelChunks } from '../../src/ui/panels/panelChunks';

// The panels loaded when first shown (panelChunks.ts) are here before any app mounts, so a test
// that shows one and reads it in the same frame sees it built, as on a page where it has loaded.
// tests/e2e/panelChunks.e2e.test.ts covers the loading itself, on the production build.
await loadPanelChunks();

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
