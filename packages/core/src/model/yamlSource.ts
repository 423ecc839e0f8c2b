import {
  Document,
  isCollection,
  isMap,
  isPair,
  isScalar,
  isSeq,
  LineCounter,
  parseDocument,
  Scalar,
  visit,
  type Node as YamlNode,
  type YAMLError,
} from 'yaml';
import type { CoreIssue } from '../issues.ts';

/** A model file as the loader sees it: its path (for messages) and its text. No I/O in core. */
export interface SourceFile {
  readonly path: string;
  readonly text: string;
}

/** Parsed YAML plus a way back from a data path to the line it was written on. */
export interface ParsedYaml {
  readonly data: unknown;
  /** 1-based line of the deepest existing prefix of `path` (the key's line for mapping entries). */
  lineOf(path: readonly (string | number)[]): number | undefined;
}

/** Model files are small; refuse anything that could only be an accident or an attack. */
export const MAX_MODEL_FILE_BYTES = 8 * 1024 * 1024;

/** Aliases may not expand a small file into a huge value ("billion laughs"). */
const MAX_ALIAS_COUNT = 100;

/**
 * How model files are read, here and wherever a model file is re-parsed for editing: YAML 1.2
 * core schema (no custom tags, nothing executable), unique keys, no `<<` merges.
 */
export const MODEL_YAML_OPTIONS = {
  version: '1.2',
  schema: 'core',
  uniqueKeys: true,
  merge: false,
  prettyErrors: true,
} as const;

/**
 * Parses YAML with the `yaml` package and keeps the document's node ranges, so that semantic errors
 * found later ("unknown parent concept") can name the line. Never throws.
 */
export function parseYaml(file: SourceFile): { ok: true; parsed: ParsedYaml } | { ok: false; issue: CoreIssue } {
  if (file.text.length > MAX_MODEL_FILE_BYTES) {
    return {
      ok: false,
      issue: { code: 'file_too_large', file: file.path, message: `file is larger than ${MAX_MODEL_FILE_BYTES} bytes` },
    };
  }
  const lines = new LineCounter();
  const doc = parseDocument(file.text, { ...MODEL_YAML_OPTIONS, lineCounter: lines });
  // An unknown tag (`!!js/function`) is only a warning to the yaml package; a model file with one
  // is refused, like every other thing that is not plain data.
  const problem = doc.errors[0] ?? doc.warnings[0];
  if (problem) return { ok: false, issue: syntaxIssue(file.path, problem) };
  let data: unknown;
  try {
    data = doc.contents === null ? undefined : doc.toJS({ maxAliasCount: MAX_ALIAS_COUNT });
  } catch (e) {
    // Unresolved or excessive aliases surface only when the value is built.
    return {
      ok: false,
      issue: { code: 'yaml_syntax', file: file.path, message: `YAML syntax error: ${(e as Error).message}` },
    };
  }
  const lineAt = (offset: number) => lines.linePos(offset).line;
  const top = doc.contents;
  return {
    ok: true,
    parsed: {
      data,
      lineOf(path) {
        let node: unknown = top;
        let line = top?.range ? lineAt(top.range[0]) : undefined;
        for (const segment of path) {
          const next = childAt(node, segment);
          if (!next) break;
          if (next.at !== undefined) line = lineAt(next.at);
          node = next.value;
        }
        return line;
      },
    },
  };
}

/** The entry of a mapping (located at its key) or the item of a sequence a path segment names. */
function childAt(node: unknown, segment: string | number): { at: number | undefined; value: unknown } | undefined {
  if (isMap(node)) {
    for (const pair of node.items) {
      const key = isScalar(pair.key) ? pair.key.value : pair.key;
      if (String(key) === String(segment))
        return {
          at: (pair.key as YamlNode | null)?.range?.[0] ?? (pair.value as YamlNode | null)?.range?.[0],
          value: pair.value,
        };
    }
    return undefined;
  }
  if (isSeq(node) && typeof segment === 'number') {
    const item = node.items[segment];
    if (item === undefined) return undefined;
    return {
      at: isPair(item) ? (item.key as YamlNode | null)?.range?.[0] : (item as YamlNode | null)?.range?.[0],
      value: item,
    };
  }
  return undefined;
}

const SYNTAX_MESSAGES: Partial<Record<YAMLError['code'], string>> = {
  DUPLICATE_KEY: 'duplicated mapping key',
  TAG_RESOLVE_FAILED: 'unknown tag (model files hold plain data only)',
  MULTIPLE_DOCS: 'a model file holds one YAML document (found a second one after ---)',
  TAB_AS_INDENT: 'a tab where YAML needs spaces: indent with spaces only',
};

function syntaxIssue(path: string, e: YAMLError): CoreIssue {
  const line = e.linePos?.[0].line;
  // yaml's messages end with " at line L, column C:" and a source excerpt; file:line says that.
  const own = e.message.split('\n')[0]!.replace(/ at line \d+, column \d+:?$/, '');
  const message = SYNTAX_MESSAGES[e.code] ? `${SYNTAX_MESSAGES[e.code]} (${own})` : own;
  return {
    code: 'yaml_syntax',
    file: path,
    ...(line !== undefined ? { line } : {}),
    message: `YAML syntax error: ${message}`,
  };
}

/**
 * Strings a YAML 1.1 reader (PyYAML, Rasa, older editors' language servers) takes for booleans.
 * YAML 1.2 reads them as strings, but written plain they would change meaning elsewhere, so the
 * canonical form quotes them. (`y` and `n` are left plain, as PyYAML reads them: every node's
 * `position` has a `y`.)
 */
export const YAML11_BOOLEANS = /^(?:yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF)$/;

/** Canonical text is at most this wide; longer strings are folded (`>-`) at word boundaries. */
export const CANONICAL_LINE_WIDTH = 120;

/**
 * Gives every node of `doc` the canonical style: block collections, plain scalars where they read
 * back the same, double quotes otherwise, folded block scalars for long text. `indent` is the
 * column the document will be placed at (when it is spliced into a bigger file).
 */
export function styleCanonically(doc: Document, indent = 0): void {
  visit(doc, {
    Scalar(key, node, path) {
      if (typeof node.value !== 'string') return;
      const value = node.value;
      // Text ending in a line break would need a `|+` block, which swallows the blank lines after
      // it when the text is spliced into a file; double quotes say it on one line.
      if (YAML11_BOOLEANS.test(value) || value.endsWith('\n')) {
        node.type = Scalar.QUOTE_DOUBLE;
        return;
      }
      if (key === 'key') return;
      // Measured like js-yaml measured it when the bundled files were written, so they stay canonical.
      const column = indent + path.filter((p) => isCollection(p)).length * 2;
      if (
        value.length > CANONICAL_LINE_WIDTH - column &&
        value.includes(' ') &&
        !value.includes('\n') &&
        value.trim() === value
      )
        node.type = Scalar.BLOCK_FOLDED;
    },
  });
}

/** The options canonical text is written with (`dumpYaml`, new parts of edited files). */
export function canonicalToStringOptions(indent = 0) {
  return {
    lineWidth: Math.max(40, CANONICAL_LINE_WIDTH - indent),
    indent: 2,
    indentSeq: true,
    singleQuote: false,
  } as const;
}

/** Deterministic YAML text for saving models (sorted nothing: keys keep the model's order). */
export function dumpYaml(data: unknown): string {
  const doc = new Document(data, { aliasDuplicateObjects: false });
  styleCanonically(doc);
  return doc.toString(canonicalToStringOptions());
}
