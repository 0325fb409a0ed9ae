/** Small DOM helpers. Text always goes through textContent, never innerHTML. */
import type { GeometryKey } from '../../math/hermite';
import { createNotice, type Notice } from './notice';

/** The element with `id`, checked to be of type `ctor`; throws with a clear message otherwise. */
export function byId<T extends Element>(root: Document | HTMLElement, id: string, ctor: { new (): T }): T {
  const el = 'getElementById' in root ? root.getElementById(id) : root.querySelector(`#${id}`);
  if (!(el instanceof ctor)) throw new Error(`Hermite Lab: page markup is missing #${id}`);
  return el;
}

/** Create an element with attributes and text. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Readonly<Record<string, string>> = {},
  text?: string,
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (text !== undefined) el.textContent = text;
  return el;
}

/**
 * Set textContent only when it changed (no layout work for unchanged numbers). An element that
 * holds one text node keeps it and has its data changed: setting textContent would replace the
 * node, and with it its layout object, on every frame a live number changes.
 */
export function patchText(el: Node, text: string): void {
  if (el.textContent === text) return;
  const only = el.firstChild;
  if (text !== '' && only !== null && only === el.lastChild && only.nodeType === Node.TEXT_NODE)
    (only as Text).data = text;
  else el.textContent = text;
}

// Each element's last transform, as translateTo wrote it (reading style.transform back would
// give the browser's serialisation, not the string written).
const transforms = new WeakMap<HTMLElement, string>();

/**
 * Write a live number whose element is a fixed box (`boxClass`, a relayout boundary in
 * style.css) while the text has at most `maxChars` characters, the width that box was made for,
 * and sizes itself again when longer (docs/performance.md, "Relayout boundaries").
 */
export function patchBoxedText(el: HTMLElement, text: string, maxChars: number, boxClass: string): void {
  patchText(el, text);
  const boxed = text.length <= maxChars;
  if (el.classList.contains(boxClass) !== boxed) el.classList.toggle(boxClass, boxed);
}

/** Move `el` to (x, y) CSS px with a transform, written only when its text (0.1 px) changed. */
export function translateTo(el: HTMLElement, x: number, y: number): void {
  const t = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
  if (transforms.get(el) === t) return;
  transforms.set(el, t);
  el.style.transform = t;
}

/**
 * Show or hide `el` only when that changes: writing `hidden` with its current value still
 * invalidates the element's style, which each frame's panel update would pay for.
 */
export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}

/** Set an attribute only when it changed. */
export function patchAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

export { ENTRY_DESCRIPTION, ENTRY_LABEL } from '../../model/state/scene';

/** Append "p" + subscript, with a prime for tangents, as DOM nodes (e.g. p′₀). */
export function entryLabelNodes(key: GeometryKey): Node[] {
  const tangent = key === 'dp0' || key === 'dp1';
  const sub = h('sub', {}, key.endsWith('0') ? '0' : '1');
  return [document.createTextNode(tangent ? 'p′' : 'p'), sub];
}

const notices = new WeakMap<Document, Notice>();

/**
 * A notice on the page's #notice live region, for input code that was not handed the app's one
 * (one per document; null when the page has no #notice).
 */
export function pageNotice(doc: Document): Notice | null {
  const hit = notices.get(doc);
  if (hit) return hit;
  const el = doc.getElementById('notice');
  if (!el) return null;
  const n = createNotice(el);
  notices.set(doc, n);
  return n;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** The SVG document `svg` as a node of `doc` (never through innerHTML); null if it does not parse. */
export function importSvg(doc: Document, svg: string): SVGSVGElement | null {
  const parsed = new DOMParser().parseFromString(svg, 'image/svg+xml');
  const root = parsed.documentElement;
  if (root.namespaceURI !== SVG_NS || root.localName !== 'svg' || parsed.getElementsByTagName('parsererror').length)
    return null;
  const node = doc.importNode(root, true);
  return node instanceof SVGSVGElement ? node : null;
}
