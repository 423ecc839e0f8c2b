// Reading and checking TRSX files. There is no public XSD to validate against (NLU-NOTES §4), so
// `validateTrsx` checks the documented structure (NLU-NOTES §2.3–2.4 and the two real Mix exports):
// root element and namespace, locale, element order, required attributes, unique names, and that every
// reference resolves (intentref, conceptref of links, relations, dictionaries and annotations,
// sourceref), that top-level annotations only use concepts their intent links, nested annotations
// follow a relation, counts are positive integers. Parsing uses fast-xml-parser (order preserved, so
// sample text and annotations keep their positions).
import { XMLParser, XMLValidator } from 'fast-xml-parser';
import type { ValidationProblem } from './problems.ts';
import { TRSX_NAMESPACE } from './trsx.ts';

interface El {
  readonly name: string;
  readonly attrs: Readonly<Record<string, string>>;
  readonly children: ReadonlyArray<El | string>;
  readonly path: string;
}

type Raw = Record<string, unknown>;

function toEl(node: Raw, path: string): El | string | undefined {
  if ('#text' in node) return String(node['#text']);
  const name = Object.keys(node).find((k) => k !== ':@');
  if (name === undefined) return undefined;
  const attrs = (node[':@'] as Record<string, string> | undefined) ?? {};
  const rawChildren = (node[name] as Raw[] | undefined) ?? [];
  const counters = new Map<string, number>();
  const children: Array<El | string> = [];
  for (const c of rawChildren) {
    const cname = Object.keys(c).find((k) => k !== ':@');
    const n = cname === undefined || cname === '#text' ? 0 : (counters.get(cname) ?? 0) + 1;
    if (cname !== undefined && cname !== '#text') counters.set(cname, n);
    const el = toEl(c, `${path}/${cname}[${n}]`);
    if (el !== undefined) children.push(el);
  }
  return { name, attrs: { ...attrs }, children, path };
}

const elements = (el: El, name?: string): El[] =>
  el.children.filter((c): c is El => typeof c !== 'string' && (name === undefined || c.name === name));

function parseXml(xml: string): { root: El; declaration: boolean } | { problem: ValidationProblem } {
  const valid = XMLValidator.validate(xml, { allowBooleanAttributes: false });
  if (valid !== true)
    return {
      problem: { source: 'xml', path: `line ${valid.err.line}`, message: `not well-formed XML: ${valid.err.msg}` },
    };
  const parser = new XMLParser({
    preserveOrder: true,
    ignoreAttributes: false,
    attributeNamePrefix: '',
    trimValues: false,
    parseTagValue: false,
    parseAttributeValue: false,
    processEntities: true,
    ignoreDeclaration: false,
    commentPropName: false,
  });
  const nodes = parser.parse(xml) as Raw[];
  const declaration = nodes.some((n) => '?xml' in n);
  const roots = nodes.filter((n) => !('?xml' in n) && !('#text' in n && String(n['#text']).trim() === ''));
  if (roots.length !== 1)
    return { problem: { source: 'structure', path: '/', message: `expected one root element, found ${roots.length}` } };
  const name = Object.keys(roots[0]!).find((k) => k !== ':@')!;
  const root = toEl(roots[0]!, `/${name}`);
  if (root === undefined || typeof root === 'string')
    return { problem: { source: 'structure', path: '/', message: 'no root element' } };
  return { root, declaration };
}

export interface TrsxAnnotation {
  readonly concept: string;
  /** UTF-16 offsets into the sample's text; `end` exclusive. */
  readonly start: number;
  readonly end: number;
  readonly text: string;
  readonly children: readonly TrsxAnnotation[];
}

export interface TrsxSample {
  readonly intent: string | undefined;
  readonly count: string | undefined;
  /** The text as Mix sees it: a token break at every element edge, whitespace collapsed, trimmed. */
  readonly text: string;
  readonly annotations: readonly TrsxAnnotation[];
  readonly attrs: Readonly<Record<string, string>>;
}

export interface TrsxDocument {
  readonly attrs: Readonly<Record<string, string>>;
  readonly metadata: ReadonlyArray<{ readonly key: string; readonly value: string }>;
  readonly intents: ReadonlyArray<{ readonly name: string; readonly links: readonly string[] }>;
  readonly concepts: ReadonlyArray<{
    readonly name: string;
    readonly attrs: Readonly<Record<string, string>>;
    readonly relations: ReadonlyArray<{ readonly type: string; readonly conceptref: string }>;
  }>;
  readonly dictionaries: ReadonlyArray<{
    readonly conceptref: string;
    readonly entries: ReadonlyArray<{ readonly literal: string; readonly value: string | undefined }>;
  }>;
  readonly samples: readonly TrsxSample[];
}

function textOf(el: El): string {
  return el.children.map((c) => (typeof c === 'string' ? c : textOf(c))).join('');
}

/** Sample text and annotation offsets the way an importer must read them (NLU-NOTES §2.4). */
function readSample(el: El): { text: string; annotations: TrsxAnnotation[] } {
  let out = '';
  let pendingSpace = false;
  const pendingStarts: Array<{ set(start: number): void }> = [];
  const append = (t: string) => {
    for (const ch of t) {
      if (/\s/.test(ch)) {
        if (out.length > 0) pendingSpace = true;
        continue;
      }
      if (pendingSpace) out += ' ';
      pendingSpace = false;
      for (const p of pendingStarts.splice(0)) p.set(out.length);
      out += ch;
    }
  };
  const edge = () => {
    if (out.length > 0) pendingSpace = true;
  };
  const walk = (node: El): TrsxAnnotation[] => {
    const result: TrsxAnnotation[] = [];
    for (const c of node.children) {
      if (typeof c === 'string') {
        append(c);
        continue;
      }
      if (c.name !== 'annotation') continue;
      edge();
      let start = -1;
      pendingStarts.push({ set: (s) => (start = s) });
      const children = walk(c);
      const end = out.length;
      if (start < 0) start = end;
      result.push({ concept: c.attrs['conceptref'] ?? '', start, end, text: out.slice(start, end), children });
      edge();
    }
    return result;
  };
  const annotations = walk(el);
  return { text: out, annotations };
}

/** Parses a TRSX file into its parts (throws on XML that is not well-formed). */
export function parseTrsx(xml: string): TrsxDocument {
  const r = parseXml(xml);
  if ('problem' in r) throw new Error(r.problem.message);
  return documentOf(r.root);
}

function documentOf(root: El): TrsxDocument {
  const one = (parent: El, name: string) => elements(parent, name)[0];
  const md = one(root, 'metadata');
  const metadata = md ? elements(md, 'entry').map((e) => ({ key: e.attrs['key'] ?? '', value: textOf(e) })) : [];
  const ontology = one(root, 'ontology');
  const intentsEl = ontology ? one(ontology, 'intents') : undefined;
  const conceptsEl = ontology ? one(ontology, 'concepts') : undefined;
  const intents = intentsEl
    ? elements(intentsEl, 'intent').map((i) => ({
        name: i.attrs['name'] ?? '',
        links: elements(i, 'links').flatMap((l) => elements(l, 'link').map((k) => k.attrs['conceptref'] ?? '')),
      }))
    : [];
  const concepts = conceptsEl
    ? elements(conceptsEl, 'concept').map((c) => ({
        name: c.attrs['name'] ?? '',
        attrs: c.attrs,
        relations: elements(c, 'relations').flatMap((r) =>
          elements(r, 'relation').map((x) => ({
            type: x.attrs['type'] ?? '',
            conceptref: x.attrs['conceptref'] ?? '',
          })),
        ),
      }))
    : [];
  const dictionaries = elements(root, 'dictionaries').flatMap((ds) =>
    elements(ds, 'dictionary').map((d) => ({
      conceptref: d.attrs['conceptref'] ?? '',
      entries: elements(d, 'entry').map((e) => ({ literal: e.attrs['literal'] ?? '', value: e.attrs['value'] })),
    })),
  );
  const samples = elements(root, 'samples').flatMap((ss) =>
    elements(ss, 'sample').map((s) => ({
      intent: s.attrs['intentref'],
      count: s.attrs['count'],
      attrs: s.attrs,
      ...readSample(s),
    })),
  );
  return { attrs: root.attrs, metadata, intents, concepts, dictionaries, samples };
}

/** Concepts Mix provides (NLU-NOTES §2.3): `nuance_*`, DATE, TIME, YES_NO and the referrer concepts. */
export function isPredefinedConcept(name: string): boolean {
  return /^nuance_/.test(name) || /^(DATE|TIME|YES_NO|REF_[A-Z]+)$/.test(name);
}

const PROJECT_CHILDREN = ['metadata', 'sources', 'ontology', 'dictionaries', 'samples'];
const BOOL = /^(true|false)$/;

/** Problems of a TRSX file; an empty list means it follows the documented structure. */
export function validateTrsx(xml: string): ValidationProblem[] {
  const r = parseXml(xml);
  if ('problem' in r) return [r.problem];
  const root = r.root;
  const problems: ValidationProblem[] = [];
  const report = (path: string, message: string) => problems.push({ source: 'structure', path, message });
  if (!r.declaration) report('/', 'no XML declaration (<?xml version="1.0" encoding="UTF-8" ...?>)');
  if (root.name !== 'project') {
    report(root.path, `the root element must be <project>, not <${root.name}>`);
    return problems;
  }
  // Root attributes.
  if (root.attrs['xmlns:nuance'] !== TRSX_NAMESPACE) report(root.path, `xmlns:nuance must be '${TRSX_NAMESPACE}'`);
  const lang = root.attrs['xml:lang'];
  if (lang === undefined) report(root.path, 'xml:lang is required');
  else if (!/^[a-z]{3}-[A-Z]{3}$/.test(lang))
    report(root.path, `xml:lang '${lang}' is not a Mix locale like 'eng-USA' or 'deu-DEU'`);
  const version = root.attrs['nuance:version'];
  if (version !== undefined && !/^2\.\d+$/.test(version))
    report(root.path, `nuance:version '${version}' is not a TRSX 2.x version`);
  for (const a of Object.keys(root.attrs)) {
    if (a.includes(':') && !a.startsWith('nuance:') && !a.startsWith('xmlns:') && !a.startsWith('xml:'))
      report(root.path, `attribute '${a}' has an undeclared namespace prefix`);
  }

  // Children and their order.
  let lastIndex = -1;
  const seenOnce = new Set<string>();
  for (const c of root.children) {
    if (typeof c === 'string') {
      if (c.trim() !== '') report(root.path, `text '${c.trim().slice(0, 40)}' directly inside <project>`);
      continue;
    }
    const idx = PROJECT_CHILDREN.indexOf(c.name);
    if (idx < 0) {
      report(c.path, `<${c.name}> is not allowed in <project> (allowed: ${PROJECT_CHILDREN.join(', ')})`);
      continue;
    }
    if (idx < lastIndex)
      report(
        c.path,
        `<${c.name}> comes after <${PROJECT_CHILDREN[lastIndex]}>; the order is ${PROJECT_CHILDREN.join(', ')}`,
      );
    lastIndex = Math.max(lastIndex, idx);
    if (c.name !== 'samples' && c.name !== 'dictionaries') {
      if (seenOnce.has(c.name)) report(c.path, `more than one <${c.name}>`);
      seenOnce.add(c.name);
    }
  }
  const onlyElements = (el: El, allowed: readonly string[]) => {
    for (const c of el.children) {
      if (typeof c === 'string') {
        if (c.trim() !== '') report(el.path, `unexpected text '${c.trim().slice(0, 40)}' in <${el.name}>`);
      } else if (!allowed.includes(c.name)) report(c.path, `<${c.name}> is not allowed in <${el.name}>`);
    }
  };
  const required = (el: El, attr: string) => {
    const v = el.attrs[attr];
    if (v === undefined || v === '') {
      report(el.path, `<${el.name}> needs a non-empty '${attr}'`);
      return undefined;
    }
    return v;
  };

  // metadata, sources
  for (const m of elements(root, 'metadata')) {
    onlyElements(m, ['entry']);
    for (const e of elements(m, 'entry')) required(e, 'key');
  }
  const sources = new Set<string>(['nuance_custom_data']);
  for (const s of elements(root, 'sources')) {
    onlyElements(s, ['source']);
    for (const src of elements(s, 'source')) {
      const name = required(src, 'name');
      if (name !== undefined) sources.add(name);
      const type = src.attrs['type'];
      if (type !== undefined && !['CUSTOM', 'PREBUILT', 'REJECTION'].includes(type))
        report(src.path, `source type '${type}' is not CUSTOM, PREBUILT or REJECTION`);
      if (src.attrs['useForOOV'] !== undefined && !BOOL.test(src.attrs['useForOOV']))
        report(src.path, "useForOOV must be 'true' or 'false'");
    }
  }
  const checkSourceref = (el: El) => {
    const ref = el.attrs['sourceref'];
    if (ref !== undefined && !sources.has(ref)) report(el.path, `sourceref '${ref}' names no declared source`);
  };

  // ontology
  const intents = new Map<string, Set<string>>();
  const concepts = new Map<string, El>();
  const relationsOf = new Map<string, Set<string>>();
  const ontology = elements(root, 'ontology')[0];
  if (ontology) {
    onlyElements(ontology, ['intents', 'concepts']);
    for (const ci of elements(ontology, 'concepts')) {
      onlyElements(ci, ['concept']);
      for (const c of elements(ci, 'concept')) {
        const name = required(c, 'name');
        checkSourceref(c);
        if (name === undefined) continue;
        if (concepts.has(name)) report(c.path, `concept '${name}' is declared twice`);
        if (isPredefinedConcept(name)) report(c.path, `concept '${name}' has the name of a predefined Mix concept`);
        concepts.set(name, c);
        for (const a of ['freetext', 'dynamic'])
          if (c.attrs[a] !== undefined && !BOOL.test(c.attrs[a]!)) report(c.path, `${a} must be 'true' or 'false'`);
        onlyElements(c, ['regex', 'settings', 'relations']);
        const rel = new Set<string>();
        for (const rs of elements(c, 'relations')) {
          onlyElements(rs, ['relation']);
          for (const x of elements(rs, 'relation')) {
            const type = required(x, 'type');
            if (type !== undefined && !['isA', 'hasA', 'hasReferrers'].includes(type))
              report(x.path, `relation type '${type}' is not isA, hasA or hasReferrers`);
            const ref = required(x, 'conceptref');
            if (ref !== undefined) rel.add(ref);
          }
        }
        relationsOf.set(name, rel);
        for (const st of elements(c, 'settings')) {
          onlyElements(st, ['setting']);
          for (const x of elements(st, 'setting')) {
            required(x, 'name');
            required(x, 'value');
          }
        }
      }
    }
    const declared = (ref: string) => concepts.has(ref) || isPredefinedConcept(ref);
    for (const [name, rel] of relationsOf) {
      for (const ref of rel)
        if (!declared(ref))
          report(concepts.get(name)!.path, `concept '${name}' relates to '${ref}', which is not declared`);
    }
    for (const ii of elements(ontology, 'intents')) {
      onlyElements(ii, ['intent']);
      for (const i of elements(ii, 'intent')) {
        const name = required(i, 'name');
        checkSourceref(i);
        if (name === undefined) continue;
        if (intents.has(name)) report(i.path, `intent '${name}' is declared twice`);
        const links = new Set<string>();
        onlyElements(i, ['links']);
        for (const ls of elements(i, 'links')) {
          onlyElements(ls, ['link']);
          for (const l of elements(ls, 'link')) {
            const ref = required(l, 'conceptref');
            checkSourceref(l);
            if (ref === undefined) continue;
            if (!declared(ref)) report(l.path, `intent '${name}' links '${ref}', which is not declared`);
            links.add(ref);
          }
        }
        intents.set(name, links);
      }
    }
  }
  const declaredConcept = (ref: string) => concepts.has(ref) || isPredefinedConcept(ref);

  // dictionaries
  for (const ds of elements(root, 'dictionaries')) {
    onlyElements(ds, ['dictionary']);
    for (const d of elements(ds, 'dictionary')) {
      const ref = required(d, 'conceptref');
      if (ref === undefined) continue;
      if (!concepts.has(ref)) report(d.path, `dictionary for '${ref}', which is not a declared concept`);
      else if (concepts.get(ref)!.attrs['freetext'] === 'true')
        report(d.path, `dictionary for the freetext concept '${ref}'`);
      onlyElements(d, ['entry']);
      const literals = new Map<string, string | undefined>();
      for (const e of elements(d, 'entry')) {
        const literal = required(e, 'literal');
        checkSourceref(e);
        if (literal === undefined) continue;
        const value = e.attrs['value'] ?? literal;
        if (literals.has(literal) && literals.get(literal) !== value)
          report(e.path, `literal '${literal}' of '${ref}' has two values ('${literals.get(literal)}', '${value}')`);
        literals.set(literal, value);
      }
    }
  }

  // samples
  for (const ss of elements(root, 'samples')) {
    onlyElements(ss, ['sample']);
    for (const s of elements(ss, 'sample')) {
      checkSourceref(s);
      const intent = s.attrs['intentref'];
      if (intent !== undefined && intent !== 'NO_INTENT' && !intents.has(intent))
        report(s.path, `intentref '${intent}' names no declared intent`);
      const count = s.attrs['count'];
      if (count !== undefined && !/^[1-9][0-9]*$/.test(count))
        report(s.path, `count '${count}' is not a positive integer`);
      for (const a of ['excluded', 'fullyVerified', 'protected'])
        if (s.attrs[a] !== undefined && !BOOL.test(s.attrs[a]!)) report(s.path, `${a} must be 'true' or 'false'`);
      const links = intent !== undefined && intent !== 'NO_INTENT' ? intents.get(intent) : undefined;
      const checkAnnotations = (el: El, outer: string | undefined) => {
        for (const c of el.children) {
          if (typeof c === 'string') continue;
          if (c.name !== 'annotation') {
            report(c.path, `<${c.name}> is not allowed in a sample (only text and <annotation>)`);
            continue;
          }
          const ref = required(c, 'conceptref');
          if (ref === undefined) continue;
          if (!declaredConcept(ref)) report(c.path, `annotation with '${ref}', which is not declared`);
          if (outer === undefined) {
            if (links !== undefined && !links.has(ref) && !isPredefinedConcept(ref))
              report(c.path, `intent '${intent}' does not link '${ref}', so its samples cannot annotate it`);
          } else if (!isPredefinedConcept(outer) && !(relationsOf.get(outer)?.has(ref) ?? false)) {
            report(c.path, `'${ref}' is nested in '${outer}', which has no relation to it`);
          }
          if (textOf(c).trim() === '') report(c.path, 'empty annotation');
          checkAnnotations(c, ref);
        }
      };
      checkAnnotations(s, undefined);
    }
  }
  return problems;
}
