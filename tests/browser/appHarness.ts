/** Mount the real app (index.html's markup and styles) inside the test page. */
import indexHtml from '../../index.html?raw';
import '../../src/style.css';
import { type App, createApp, findElements } from '../../src/app';
import type { Scene } from '../../src/model/scene';

/** Replace the document body with index.html's body and start the app on it. */
export function mountApp(initial?: Scene): App {
  const doc = new DOMParser().parseFromString(indexHtml, 'text/html');
  for (const s of doc.body.querySelectorAll('script')) s.remove();
  const nodes = Array.from(doc.body.childNodes); // copy first: the NodeList is live
  document.body.replaceChildren(...nodes.map((n) => document.adoptNode(n)));
  return createApp(findElements(document), initial);
}
