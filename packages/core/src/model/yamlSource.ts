import yaml from 'js-yaml';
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

interface NodeRecord {
  line: number;
  kind: string | null;
  result: unknown;
  children: NodeRecord[];
}

/** Model files are small; refuse anything that could only be an accident or an attack. */
export const MAX_MODEL_FILE_BYTES = 8 * 1024 * 1024;

/**
 * Parses YAML with js-yaml and records where each node started, via js-yaml's `listener` hook, so
 * that semantic errors found later ("unknown parent concept") can name the line. Never throws.
 */
export function parseYaml(file: SourceFile): { ok: true; parsed: ParsedYaml } | { ok: false; issue: CoreIssue } {
  if (file.text.length > MAX_MODEL_FILE_BYTES) {
    return { ok: false, issue: { code: 'file_too_large', file: file.path, message: `file is larger than ${MAX_MODEL_FILE_BYTES} bytes` } };
  }
  const root: NodeRecord = { line: 0, kind: null, result: undefined, children: [] };
  const stack: NodeRecord[] = [root];
  let data: unknown;
  try {
    data = yaml.load(file.text, {
      filename: file.path,
      // JSON_SCHEMA-like core schema: no custom tags, nothing executable (js-yaml 4 has no unsafe tags).
      schema: yaml.CORE_SCHEMA,
      listener(event, state) {
        if (event === 'open') {
          const node: NodeRecord = { line: state.line + 1, kind: null, result: undefined, children: [] };
          stack[stack.length - 1]!.children.push(node);
          stack.push(node);
        } else {
          const node = stack.pop();
          if (node) {
            node.kind = state.kind;
            node.result = state.result;
          }
        }
      },
    });
  } catch (e) {
    const err = e as { mark?: { line?: number }; reason?: string; message?: string };
    return {
      ok: false,
      issue: {
        code: 'yaml_syntax',
        file: file.path,
        ...(err.mark?.line !== undefined ? { line: err.mark.line + 1 } : {}),
        message: `YAML syntax error: ${err.reason ?? err.message ?? String(e)}`,
      },
    };
  }
  const top = root.children[0];
  return {
    ok: true,
    parsed: {
      data,
      lineOf(path) {
        let node: NodeRecord | undefined = top;
        let line = top?.line;
        for (const segment of path) {
          if (!node) break;
          const next = childAt(node, segment);
          if (!next) break;
          line = next.line;
          node = next.value;
        }
        return line;
      },
    },
  };
}

/** Children of a mapping alternate key, value; of a sequence they are the items. */
function childAt(node: NodeRecord, segment: string | number): { line: number; value: NodeRecord | undefined } | undefined {
  if (node.kind === 'mapping') {
    for (let i = 0; i + 1 < node.children.length; i += 2) {
      const key = node.children[i]!;
      if (String(key.result) === String(segment)) return { line: key.line, value: node.children[i + 1] };
    }
    return undefined;
  }
  if (node.kind === 'sequence' && typeof segment === 'number') {
    const item = node.children[segment];
    return item ? { line: item.line, value: item } : undefined;
  }
  return undefined;
}

/** Deterministic YAML text for saving models (sorted nothing: keys keep the model's order). */
export function dumpYaml(data: unknown): string {
  return yaml.dump(data, { lineWidth: 120, noRefs: true, quotingType: '"' });
}
