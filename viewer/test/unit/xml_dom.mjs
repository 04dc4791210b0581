// A minimal XML DOM (DOMParser, Document, Element) for node tests of code that parses XML with
// the browser's DOMParser: three's ColladaLoader and urdf-loader. Well-formed input only; enough
// of the DOM for those two loaders (childNodes, children, nodeName, nodeType, textContent,
// getAttribute, hasAttribute, getElementsByTagName, querySelector with tag and [attr="v"]).

class XmlNode {
  constructor(nodeType, nodeName) {
    this.nodeType = nodeType;
    this.nodeName = nodeName;
    this.childNodes = [];
    this.parentNode = null;
  }

  get children() { return this.childNodes.filter((c) => c.nodeType === 1); }
  get parentElement() { return this.parentNode && this.parentNode.nodeType === 1 ? this.parentNode : null; }
  get textContent() { return this.childNodes.map((c) => c.textContent).join(''); }

  append(child) {
    child.parentNode = this;
    this.childNodes.push(child);
  }

  *descendants() {
    for (const c of this.children) {
      yield c;
      yield* c.descendants();
    }
  }

  getElementsByTagName(name) {
    return [...this.descendants()].filter((e) => name === '*' || e.nodeName === name);
  }

  querySelectorAll(selector) {
    const m = /^([\w:.-]*)(?:\[([\w:.-]+)="([^"]*)"\])?$/.exec(selector.trim());
    if (!m) throw new Error(`xml_dom: unsupported selector ${selector}`);
    const [, tag, attr, value] = m;
    return [...this.descendants()].filter((e) => (!tag || e.nodeName === tag) && (!attr || e.getAttribute(attr) === value));
  }

  querySelector(selector) { return this.querySelectorAll(selector)[0] ?? null; }
}

class XmlText extends XmlNode {
  constructor(text) {
    super(3, '#text');
    this.text = text;
  }

  get textContent() { return this.text; }
}

export class Element extends XmlNode {
  constructor(name, attributes) {
    super(1, name);
    this.tagName = name;
    this.attrs = attributes;
  }

  getAttribute(name) { return this.attrs.has(name) ? this.attrs.get(name) : null; }
  hasAttribute(name) { return this.attrs.has(name); }
}

export class Document extends XmlNode {
  constructor() { super(9, '#document'); }

  get documentElement() { return this.children[0] ?? null; }
}

const ENTITIES = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'" };
const decode = (s) => s.replace(/&(#x[0-9a-f]+|#[0-9]+|\w+);/gi, (all, e) => {
  if (e[0] === '#') return String.fromCodePoint(e[1] === 'x' || e[1] === 'X' ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10));
  return ENTITIES[e] ?? all;
});

/** Parses well-formed XML text into a Document; throws on a mismatched or unclosed tag. */
export function parseXml(text) {
  const doc = new Document();
  const stack = [doc];
  const token = /<!--[\s\S]*?-->|<!\[CDATA\[([\s\S]*?)\]\]>|<\?[\s\S]*?\?>|<!DOCTYPE[^>]*>|<\/([^\s>]+)\s*>|<([^\s/>]+)((?:\s+[^\s=/>]+\s*=\s*(?:"[^"]*"|'[^']*'))*)\s*(\/?)>|([^<]+)/g;
  let m;
  while ((m = token.exec(text)) !== null) {
    const top = stack[stack.length - 1];
    const [all, cdata, close, open, attrText, selfClose, chars] = m;
    if (chars !== undefined) {
      if (top !== doc) top.append(new XmlText(decode(chars)));
    } else if (cdata !== undefined) {
      top.append(new XmlText(cdata));
    } else if (close !== undefined) {
      if (top.nodeName !== close) throw new Error(`xml_dom: </${close}> closes <${top.nodeName}>`);
      stack.pop();
    } else if (open !== undefined) {
      const attrs = new Map();
      for (const a of attrText.matchAll(/([^\s=]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g)) attrs.set(a[1], decode(a[2] ?? a[3]));
      const e = new Element(open, attrs);
      top.append(e);
      if (!selfClose) stack.push(e);
    } else if (all.startsWith('<') && !/^<(!--|\?|!DOCTYPE)/.test(all)) {
      throw new Error(`xml_dom: cannot parse ${all.slice(0, 40)}`);
    }
  }
  if (stack.length !== 1) throw new Error(`xml_dom: <${stack[stack.length - 1].nodeName}> is not closed`);
  return doc;
}

export class DOMParser {
  parseFromString(text) { return parseXml(text); }
}

/** Installs DOMParser, Document and Element as globals (what the loaders expect). */
export function installXmlDom() {
  globalThis.DOMParser = DOMParser;
  globalThis.Document = Document;
  globalThis.Element = Element;
}
