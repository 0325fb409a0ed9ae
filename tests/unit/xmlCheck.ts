/**
 * A tiny XML well-formedness check for the figure writers' output (node has no DOMParser): tags
 * balance, attributes are quoted, no raw `<` or stray `&` in text or attributes. Returns the
 * problems found (empty when well-formed) and the elements in document order.
 */
export interface XmlElement {
  readonly name: string;
  readonly attrs: Readonly<Record<string, string>>;
  /** The element's own text (children's text not included). */
  text: string;
}

const ENTITY = /&(?:amp|lt|gt|quot|apos|#\d+|#x[0-9a-fA-F]+);/y;

function badAmpersand(s: string): boolean {
  for (let i = s.indexOf('&'); i >= 0; i = s.indexOf('&', i + 1)) {
    ENTITY.lastIndex = i;
    if (!ENTITY.test(s)) return true;
  }
  return false;
}

/** Check `xml`; `problems` is empty when it is well-formed. */
export function checkXml(xml: string): { problems: string[]; elements: XmlElement[] } {
  const problems: string[] = [];
  const elements: XmlElement[] = [];
  const stack: XmlElement[] = [];
  let i = 0;
  let roots = 0;
  const body = xml.replace(/^<\?xml[^?]*\?>\s*/, '');
  while (i < body.length) {
    const lt = body.indexOf('<', i);
    const text = body.slice(i, lt < 0 ? body.length : lt);
    if (badAmpersand(text)) problems.push(`stray & in text: ${text.slice(0, 40)}`);
    if (text.includes('>')) problems.push(`raw > in text: ${text.slice(0, 40)}`);
    const top = stack[stack.length - 1];
    if (top) top.text += text;
    else if (text.trim() !== '') problems.push(`text outside the root: ${text.slice(0, 40)}`);
    if (lt < 0) break;
    const gt = body.indexOf('>', lt);
    if (gt < 0) {
      problems.push('unclosed tag');
      break;
    }
    const tag = body.slice(lt + 1, gt);
    i = gt + 1;
    if (tag.startsWith('/')) {
      const open = stack.pop();
      if (open?.name !== tag.slice(1).trim()) problems.push(`</${tag.slice(1)}> closes <${open?.name}>`);
      continue;
    }
    const selfClosing = tag.endsWith('/');
    const m = /^([A-Za-z][\w:.-]*)([\s\S]*?)\/?$/.exec(tag);
    if (!m) {
      problems.push(`bad tag <${tag.slice(0, 40)}>`);
      continue;
    }
    const attrs: Record<string, string> = {};
    const rest = (m[2] ?? '').trim();
    const attrRe = /([A-Za-z_:][\w:.-]*)="([^"<]*)"\s*/y;
    let at = 0;
    while (at < rest.length) {
      attrRe.lastIndex = at;
      const a = attrRe.exec(rest);
      if (!a) {
        problems.push(`bad attributes in <${m[1]}>: ${rest.slice(at, at + 40)}`);
        break;
      }
      const [, k = '', v = ''] = a;
      if (k in attrs) problems.push(`duplicate attribute ${k}`);
      if (badAmpersand(v)) problems.push(`stray & in attribute ${k}`);
      attrs[k] = v;
      at = attrRe.lastIndex;
    }
    const el: XmlElement = { name: m[1] ?? '', attrs, text: '' };
    elements.push(el);
    if (stack.length === 0) roots++;
    if (!selfClosing) stack.push(el);
  }
  if (stack.length) problems.push(`unclosed <${stack.map((e) => e.name).join('>, <')}>`);
  if (roots !== 1) problems.push(`${roots} root elements`);
  return { problems, elements };
}

/** Undo the five XML entities. */
export const unescapeXml = (s: string): string =>
  s.replace(
    /&(amp|lt|gt|quot|apos);/g,
    (_, e: string) => ({ amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" })[e] ?? '',
  );
