import {
  Composer,
  CST,
  Document,
  isCollection,
  isMap,
  isScalar,
  isSeq,
  parseDocument,
  Parser,
  Scalar,
  type Node as YamlNode,
  type Pair,
  YAMLMap,
  type YAMLSeq,
} from 'yaml';
import {
  canonicalToStringOptions,
  dumpYaml,
  MODEL_YAML_OPTIONS,
  styleCanonically,
  YAML11_BOOLEANS,
} from './yamlSource.ts';

/**
 * Saving a hand-edited YAML file without destroying what people wrote there.
 *
 * `updateYamlText(text, data)` changes `text` so that it reads back as `data`, touching only what
 * differs: a changed scalar is rewritten in place (keeping its quoting or block style and the
 * comment after it), a removed key or list item disappears together with the comment lines right
 * above it, a new key is inserted after the key that precedes it in `data` (a new list item where
 * the list diff puts it), and a renamed key whose value did not change keeps its place. Everything
 * else — comments, key order, blank lines, flow or block style, indentation — stays byte for byte.
 *
 * It works on the `yaml` package's concrete syntax tree (which prints back exactly the text it was
 * read from), located through the composed Document's `srcToken` links; new parts are written in
 * the canonical style of `dumpYaml`. A file with no content yet gets the canonical text. Pure.
 */
export function updateYamlText(originalText: string, newData: unknown): string {
  return updateYamlDocument(originalText, newData).text;
}

/**
 * `updateYamlText` plus whether the text could be kept: `preserved` is false when the original
 * did not parse as one YAML document (or, as a safety net, when the patched text would not read
 * back as `newData`) and the canonical text was written instead.
 */
export function updateYamlDocument(originalText: string, newData: unknown): { text: string; preserved: boolean } {
  const target = jsonValue(newData);
  const crlf = originalText.includes('\r\n');
  const source = originalText === '' || originalText.endsWith('\n') ? originalText : `${originalText}\n`;
  const tokens = [...new Parser().parse(source)];
  const docs = [...new Composer({ ...MODEL_YAML_OPTIONS, keepSourceTokens: true }).compose(tokens)];
  const doc = docs[0];
  if (docs.length > 1 || (doc && (doc.errors.length || doc.warnings.length)))
    return { text: dumpYaml(target), preserved: false };
  const docToken = tokens.find((t): t is CST.Document => t.type === 'document');
  if (docs.length === 0 || doc?.contents === null) {
    // Only comments (or nothing): keep them as the file's head.
    return { text: `${source}${dumpYaml(target)}`, preserved: true };
  }
  if (!doc || !docToken) return { text: dumpYaml(target), preserved: false };
  const editor = new TextEditor(doc);
  if (!editor.patch(doc.contents, target, { indent: 0, inFlow: false, afterKey: false })) {
    // A different kind of root (or an empty map): new canonical content under the file's head and
    // above its closing comments.
    const fresh = [...new Parser().parse(dumpYaml(target))].find((t): t is CST.Document => t.type === 'document');
    if (!fresh?.value) return { text: dumpYaml(target), preserved: false };
    docToken.value = fresh.value;
  }
  let text = tokens.map((t) => CST.stringify(t)).join('');
  if (crlf) text = text.replace(/\r?\n/g, '\r\n');
  // The patch is built from the parts it keeps; a case it does not foresee must not write data
  // that differs from what was asked for.
  if (!readsBackAs(text, target)) return { text: dumpYaml(target), preserved: false };
  return { text, preserved: true };
}

function readsBackAs(text: string, target: Json): boolean {
  const back = parseDocument(text, MODEL_YAML_OPTIONS);
  if (back.errors.length || back.warnings.length) return false;
  try {
    return jsonEqual(back.toJS() ?? null, target);
  } catch {
    // An alias whose anchor went away with an edited value.
    return false;
  }
}

/**
 * Where a value sits: the column of its collection's entries, whether inside `{…}` / `[…]`,
 * whether it follows a key (a block scalar's text is then indented one step more), and the tokens
 * before its first entry (the parent's `key:` line and the comments under it).
 */
interface Place {
  readonly indent: number;
  readonly inFlow: boolean;
  readonly afterKey: boolean;
  readonly lead?: CST.SourceToken[];
}

type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

/** The data as JSON would carry it (keys with `undefined` values dropped), which is what YAML holds. */
function jsonValue(data: unknown): Json {
  return data === undefined ? null : (JSON.parse(JSON.stringify(data)) as Json);
}

function isObject(v: unknown): v is { [key: string]: Json } {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/** Equality of JSON values; the order of keys does not matter (a mapping has none). */
function jsonEqual(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  if (Array.isArray(a)) {
    const bs = b as unknown[];
    return a.length === bs.length && a.every((x, i) => jsonEqual(x, bs[i]));
  }
  const ak = Object.keys(a);
  const bo = b as Record<string, unknown>;
  return (
    ak.length === Object.keys(bo).length &&
    ak.every((k) => Object.hasOwn(bo, k) && jsonEqual((a as Record<string, unknown>)[k], bo[k]))
  );
}

function isScalarValue(v: Json): v is null | boolean | number | string {
  return v === null || typeof v !== 'object';
}

class TextEditor {
  constructor(readonly doc: Document) {}

  readonly #values = new WeakMap<object, unknown>();

  /** The JS value of a node, each node converted once (the diff asks for every subtree). */
  valueOf(node: unknown): unknown {
    if (node === null || node === undefined) return null;
    const known = this.#values.get(node as object);
    if (known !== undefined || this.#values.has(node as object)) return known;
    let value: unknown;
    if (isScalar(node)) value = node.toJS(this.doc) ?? null;
    else if (isMap(node) && (node.items as Pair[]).every((p) => isScalar(p.key))) {
      const out: Record<string, unknown> = {};
      for (const p of node.items as Pair[]) out[String((p.key as Scalar).value)] = this.valueOf(p.value);
      value = out;
    } else if (isSeq(node)) value = (node.items as unknown[]).map((i) => this.valueOf(i));
    else value = (node as YamlNode).toJS(this.doc) ?? null;
    this.#values.set(node as object, value);
    return value;
  }

  /** Makes `node` read as `value` in place; false when only replacing the whole value can do it. */
  patch(node: unknown, value: Json, place: Place): boolean {
    if (jsonEqual(this.valueOf(node), value)) return true;
    const src = (node as YamlNode | null)?.srcToken;
    if (isScalar(node) && CST.isScalar(src) && isScalarValue(value) && !node.anchor && !node.tag) {
      setScalar(src, value, { afterKey: place.afterKey, inFlow: place.inFlow, indent: place.indent });
      return true;
    }
    if (isMap(node) && isObject(value) && !node.anchor && !node.tag) return this.patchMap(node, value, place);
    if (isSeq(node) && Array.isArray(value) && !node.anchor && !node.tag) return this.patchSeq(node, value, place);
    return false;
  }

  private patchMap(node: YAMLMap, value: { [key: string]: Json }, place: Place): boolean {
    const token = node.srcToken as CST.BlockMap | CST.FlowCollection | undefined;
    if (token?.type !== 'block-map' && token?.type !== 'flow-collection') return false;
    const pairs = node.items as Pair[];
    const keyOf = (p: Pair) => (isScalar(p.key) && p.srcToken ? String(p.key.value) : undefined);
    if (pairs.some((p) => keyOf(p) === undefined)) return false;
    const wanted = Object.keys(value);
    const byKey = new Map(pairs.map((p) => [keyOf(p)!, p]));
    const removed = pairs.filter((p) => !(keyOf(p)! in value));
    const added = wanted.filter((k) => !byKey.has(k));
    // A key that went away while one with the same value came: a rename, kept where it was.
    for (const k of [...added]) {
      const was = removed.find((p) => jsonEqual(this.valueOf(p.value), value[k]));
      const keyToken = (was?.key as YamlNode | undefined)?.srcToken;
      if (!was || !CST.isScalar(keyToken)) continue;
      setScalar(keyToken, k, { implicitKey: true, inFlow: token.type === 'flow-collection', indent: token.indent });
      byKey.delete(keyOf(was)!);
      byKey.set(k, was);
      removed.splice(removed.indexOf(was), 1);
      added.splice(added.indexOf(k), 1);
    }
    if (token.type === 'flow-collection') {
      // Flow maps are small (`{ x: 1, y: 2 }`); a changed key set rewrites the map in flow style.
      if (removed.length || added.length) return false;
      return wanted.every((k) =>
        this.patch(byKey.get(k)!.value, value[k]!, { indent: token.indent, inFlow: true, afterKey: false }),
      );
    }
    if (wanted.length === 0) return false;
    for (const k of wanted) {
      const pair = byKey.get(k);
      if (!pair) continue;
      const done = this.patch(pair.value, value[k]!, {
        indent: token.indent,
        inFlow: false,
        afterKey: true,
        ...(pair.srcToken?.sep ? { lead: pair.srcToken.sep } : {}),
      });
      if (!done) replaceBlockMapValue(pair.srcToken!, k, value[k]!, token.indent, flowStyleOf(pair.value));
    }
    const gone = new Set(removed.map((p) => p.srcToken!));
    const out: CST.CollectionItem[] = token.items.filter((item) => !gone.has(item));
    const itemOf = new Map<string, CST.CollectionItem>([...byKey].map(([k, p]) => [k, p.srcToken!]));
    // New entries are spaced like most entries of the map (hand-written maps often have a blank
    // line between nodes).
    const spaced =
      token.items.slice(1).filter((i) => i.start[0]?.type === 'newline').length * 2 > token.items.length - 1;
    for (const k of added) {
      const item = renderBlockMapItem(k, value[k]!, token.indent);
      if (spaced) item.start.unshift({ type: 'newline', offset: 0, indent: 0, source: '\n' });
      const before = wanted
        .slice(0, wanted.indexOf(k))
        .reverse()
        .find((b) => itemOf.has(b));
      out.splice(before === undefined ? 0 : out.indexOf(itemOf.get(before)!) + 1, 0, item);
      itemOf.set(k, item);
    }
    setBlockItems(token, out, place.lead);
    return true;
  }

  private patchSeq(node: YAMLSeq, value: Json[], place: Place): boolean {
    const token = node.srcToken as CST.BlockSequence | CST.FlowCollection | undefined;
    if (token?.type !== 'block-seq' && token?.type !== 'flow-collection') return false;
    const items = node.items as unknown[];
    const before = items.map((i) => this.valueOf(i));
    const steps = alignLists(before, value);
    if (token.type === 'flow-collection') {
      if (steps.some((s) => s.old === undefined || s.new === undefined)) return false;
      return steps.every((s) =>
        this.patch(items[s.old!], value[s.new!]!, { indent: token.indent, inFlow: true, afterKey: false }),
      );
    }
    if (value.length === 0) return false;
    const out: CST.CollectionItem[] = [];
    for (const s of steps) {
      if (s.new === undefined) continue;
      if (s.old === undefined) {
        out.push(renderBlockSeqItem(value[s.new]!, token.indent));
        continue;
      }
      const item = token.items[s.old]!;
      const done = this.patch(items[s.old], value[s.new]!, { indent: token.indent, inFlow: false, afterKey: false });
      if (!done) replaceBlockSeqValue(item, value[s.new]!, token.indent, flowStyleOf(items[s.old]));
      out.push(item);
    }
    setBlockItems(token, out, place.lead);
    return true;
  }
}

/**
 * Lines up two lists by their longest common subsequence; between two kept items, removed and
 * added items are paired up (an edited item keeps its place and its comments), the rest are
 * removals (`new` undefined) or additions (`old` undefined).
 */
function alignLists(before: readonly unknown[], after: readonly unknown[]): { old?: number; new?: number }[] {
  const n = before.length;
  const m = after.length;
  const lcs: number[][] = Array.from({ length: n + 1 }, () => new Array<number>(m + 1).fill(0));
  for (let i = n - 1; i >= 0; i--)
    for (let j = m - 1; j >= 0; j--)
      lcs[i]![j] = jsonEqual(before[i], after[j])
        ? lcs[i + 1]![j + 1]! + 1
        : Math.max(lcs[i + 1]![j]!, lcs[i]![j + 1]!);
  const steps: { old?: number; new?: number }[] = [];
  let i = 0;
  let j = 0;
  const gap = (oldEnd: number, newEnd: number) => {
    while (i < oldEnd && j < newEnd) steps.push({ old: i++, new: j++ });
    while (i < oldEnd) steps.push({ old: i++ });
    while (j < newEnd) steps.push({ new: j++ });
  };
  while (i < n && j < m) {
    if (jsonEqual(before[i], after[j])) {
      steps.push({ old: i++, new: j++ });
      continue;
    }
    // Find the next match along the LCS; everything before it is one gap.
    let oi = i;
    let nj = j;
    while (oi < n && nj < m && !jsonEqual(before[oi], after[nj])) {
      if (lcs[oi + 1]![nj]! >= lcs[oi]![nj + 1]!) oi++;
      else nj++;
    }
    gap(oi, nj);
  }
  gap(n, m);
  return steps;
}

/**
 * Rewrites one scalar token to `value`, keeping its style where the style can carry the value:
 * quoted stays quoted, a block scalar stays a block scalar; plain becomes double-quoted only when
 * plain text would read back as something else (`'12'`, `'true'`, `'on'`, `'a: b'`).
 */
function setScalar(
  token: CST.FlowScalar | CST.BlockScalar,
  value: null | boolean | number | string,
  context: { afterKey?: boolean; implicitKey?: boolean; inFlow: boolean; indent: number },
): void {
  if (typeof value !== 'string') {
    CST.setScalarValue(token, scalarSource(value), { ...context, type: Scalar.PLAIN });
    return;
  }
  const current =
    token.type === 'single-quoted-scalar'
      ? Scalar.QUOTE_SINGLE
      : token.type === 'double-quoted-scalar'
        ? Scalar.QUOTE_DOUBLE
        : token.type === 'block-scalar'
          ? undefined
          : Scalar.PLAIN;
  let type: Scalar.Type | undefined = current;
  if (type === undefined && (context.implicitKey || context.inFlow)) type = Scalar.QUOTE_DOUBLE;
  if (type === Scalar.PLAIN && !readsBackAsString(value, context)) type = Scalar.QUOTE_DOUBLE;
  // A `|+` block would swallow the blank lines that follow it in the file; a single-quoted
  // scalar cannot escape a line break.
  if (value.endsWith('\n') || (type === Scalar.QUOTE_SINGLE && value.includes('\n'))) type = Scalar.QUOTE_DOUBLE;
  CST.setScalarValue(token, value, { ...context, ...(type ? { type } : {}) });
  if (token.type === 'double-quoted-scalar') {
    // On one line, with escapes: continuation lines of a quoted scalar would have to be indented
    // past the enclosing block, which `setScalarValue` does not know inside `{…}`.
    token.source = doubleQuoted(value);
    return;
  }
  if (
    token.type === 'block-scalar' &&
    token.props[0]?.type === 'block-scalar-header' &&
    token.props[0].source.startsWith('>')
  ) {
    // `setScalarValue` writes folded text as one line; fold it as `dumpYaml` would.
    const folded = foldedBody(value, context.afterKey ? context.indent + 2 : token.indent);
    if (folded) {
      token.props[0].source = folded.header;
      token.source = folded.body;
    }
  }
}

/** A YAML double-quoted scalar on one line: JSON's escapes, plus those for what YAML may not print. */
function doubleQuoted(value: string): string {
  return JSON.stringify(value).replace(
    /[\u007f-\u0084\u0086-\u009f\ufffe\uffff]/g,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`,
  );
}

function scalarSource(value: null | boolean | number): string {
  return new Document(value).toString().trimEnd();
}

/** Whether `value`, written plain at this place, would be read back as the same string. */
function readsBackAsString(value: string, context: { implicitKey?: boolean; inFlow: boolean }): boolean {
  if (YAML11_BOOLEANS.test(value) || value === '' || value.includes('\n')) return false;
  const probe: CST.FlowScalar = { type: 'scalar', offset: 0, indent: 0, source: '' };
  CST.setScalarValue(probe, value, {
    implicitKey: context.implicitKey ?? false,
    inFlow: context.inFlow,
    type: Scalar.PLAIN,
  });
  if (probe.type !== 'scalar') return true; // the yaml package quoted it already
  const back = parseDocument(context.inFlow ? `[${probe.source}]` : `k: ${probe.source}`, MODEL_YAML_OPTIONS);
  if (back.errors.length || back.warnings.length) return false;
  const data: unknown = back.toJS();
  return (context.inFlow ? (data as unknown[])[0] : (data as { k: unknown }).k) === value;
}

/** Header and body of a folded block scalar at content column `indent`, folded at the canonical width. */
function foldedBody(value: string, indent: number): { header: string; body: string } | undefined {
  const doc = new Document({ k: value });
  const scalar = (doc.contents as YAMLMap).items[0]!.value as Scalar;
  scalar.type = Scalar.BLOCK_FOLDED;
  const text = doc.toString(canonicalToStringOptions(Math.max(0, indent - 2)));
  const m = /^k: ([>|][^\n]*)\n([\s\S]*)$/.exec(text);
  if (!m) return undefined;
  const body = m[2]!
    .split('\n')
    .map((line) => (line ? ' '.repeat(indent) + line.replace(/^ {2}/, '') : line))
    .join('\n');
  return { header: m[1]!, body };
}

/** How the author wrote a flow collection: `{ x: 1 }` (padded) or `{x: 1}`; undefined for block style. */
type FlowStyle = { readonly padded: boolean } | undefined;

function flowStyleOf(node: unknown): FlowStyle {
  if (!isCollection(node) || !node.flow) return undefined;
  const token = node.srcToken as CST.FlowCollection | undefined;
  return {
    padded: token?.type !== 'flow-collection' || token.items[0]?.start.some((t) => t.type === 'space') === true,
  };
}

/**
 * Canonical text of `data` (a map or list) placed at column `indent`, parsed back into CST tokens
 * so its items can be spliced into the edited file. The value at `flowAt` keeps the flow style its
 * author wrote it in.
 */
function renderCollection(
  what: { readonly entries: readonly (readonly [string, Json])[] } | { readonly items: readonly Json[] },
  indent: number,
  flowAt?: { key: string | number; style: FlowStyle },
): CST.BlockMap | CST.BlockSequence {
  const doc = new Document(null, { aliasDuplicateObjects: false });
  if ('items' in what) doc.contents = doc.createNode(what.items);
  else {
    // Entries as pairs, in their order: a JS object would put a key `'0'` before `'a'`.
    const map = new YAMLMap(doc.schema);
    for (const [k, v] of what.entries) map.add(doc.createPair(k, v));
    doc.contents = map;
  }
  const node = flowAt?.style ? (doc.contents as YAMLMap | YAMLSeq).get(flowAt.key, true) : undefined;
  if (isCollection(node)) node.flow = true;
  styleCanonically(doc, indent);
  const text = doc
    .toString({ ...canonicalToStringOptions(indent), flowCollectionPadding: flowAt?.style?.padded ?? true })
    .split('\n')
    .map((line) => (line ? ' '.repeat(indent) + line : line))
    .join('\n');
  const parsed = [...new Parser().parse(text)].find((t): t is CST.Document => t.type === 'document');
  const value = parsed?.value;
  if (!value || (value.type !== 'block-map' && value.type !== 'block-seq'))
    throw new Error(`canonical text did not parse as a block collection: ${text}`);
  return value;
}

// A placeholder entry first, so that the rendered entry has the form of a non-first item.
const PLACEHOLDER = '__placeholder__';

function renderBlockMapItem(key: string, value: Json, indent: number, flow?: FlowStyle): CST.CollectionItem {
  return (
    renderCollection(
      {
        entries: [
          [PLACEHOLDER, 0],
          [key, value],
        ],
      },
      indent,
      { key, style: flow },
    ) as CST.BlockMap
  ).items[1]!;
}

function renderBlockSeqItem(value: Json, indent: number, flow?: FlowStyle): CST.CollectionItem {
  return (renderCollection({ items: [0, value] }, indent, { key: 1, style: flow }) as CST.BlockSequence).items[1]!;
}

/** New value for an existing `key: value` entry; the key (and the comments above it) stay. */
function replaceBlockMapValue(
  item: CST.CollectionItem,
  key: string,
  value: Json,
  indent: number,
  flow: FlowStyle,
): void {
  const fresh = renderBlockMapItem(key, value, indent, flow);
  const explicit = item.start.findIndex((t) => t.type === 'explicit-key-ind');
  if (explicit >= 0) {
    // `? key` / `: value` becomes `key: value`; the lines above the `?` stay.
    let k = 0;
    while (fresh.start[k]?.type === 'space') k++;
    item.start = [...item.start.slice(0, explicit), ...fresh.start.slice(k)];
    item.key = fresh.key!;
    delete (item as { explicitKey?: true }).explicitKey;
  }
  item.sep = fresh.sep!;
  item.value = fresh.value!;
}

/** New value for an existing `- value` item; the comments above it stay. */
function replaceBlockSeqValue(item: CST.CollectionItem, value: Json, indent: number, flow: FlowStyle): void {
  const fresh = renderBlockSeqItem(value, indent, flow);
  const dash = item.start.findIndex((t) => t.type === 'seq-item-ind');
  const freshDash = fresh.start.findIndex((t) => t.type === 'seq-item-ind');
  item.start = [...item.start.slice(0, Math.max(0, dash)), ...fresh.start.slice(Math.max(0, freshDash))];
  item.value = fresh.value!;
}

/**
 * Sets the entries of a block collection. The first entry's indentation (and the comments above
 * it) are written by the parent, every other entry starts with its own, so an entry that moves to
 * or away from the first place gets its leading whitespace adjusted.
 */
function setBlockItems(
  token: CST.BlockMap | CST.BlockSequence,
  items: CST.CollectionItem[],
  lead: CST.SourceToken[] | undefined,
): void {
  const oldFirst = token.items[0];
  // The comment lines right above the first entry are written in the parent's tokens; they go
  // with the entry they describe.
  if (oldFirst && !items.includes(oldFirst) && lead) dropCommentLinesAtEnd(lead);
  items.forEach((item, i) => {
    if (i === 0 && item !== oldFirst) {
      let k = 0;
      while (k < item.start.length && (item.start[k]!.type === 'space' || item.start[k]!.type === 'newline')) k++;
      item.start = item.start.slice(k);
    } else if (i > 0 && item === oldFirst && token.indent > 0 && item.start[0]?.type !== 'space') {
      item.start = [{ type: 'space', offset: 0, indent: 0, source: ' '.repeat(token.indent) }, ...item.start];
    }
  });
  token.items = items as typeof token.items;
}

/**
 * Removes the comment lines at the end of `tokens` (`…\n  # a\n  # b\n  `), up to a blank line
 * or the line's own content; the indentation of the next line stays.
 */
function dropCommentLinesAtEnd(tokens: CST.SourceToken[]): void {
  let end = tokens.length;
  if (tokens[end - 1]?.type === 'space') end--;
  let cut = end;
  for (;;) {
    // A comment line is [space] comment newline, and the token before it ends a line.
    let i = cut - 1;
    if (tokens[i]?.type !== 'newline' || tokens[i - 1]?.type !== 'comment') break;
    i -= 2;
    if (tokens[i]?.type === 'space') i--;
    if (tokens[i]?.type !== 'newline') break;
    cut = i + 1;
  }
  tokens.splice(cut, end - cut);
}
