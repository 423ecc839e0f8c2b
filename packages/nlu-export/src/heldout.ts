// Held-out utterances for the NLU bench (models/<scenario>/nlu/heldout.yaml). They are paraphrases
// written by hand and are never read by the corpus generator; this module only turns the file into
// evaluation examples with exact spans. File format:
//   utterances:
//     - text: could you fetch the gold housing for me
//       lang: en
//       intent: bring_object            # null = out of scope
//       entities:                       # in order of occurrence
//         - { entity: object, value: "EdelGold B-", text: gold housing }
import yaml from 'js-yaml';
import type { EntitySpan } from '@skillflow/core';

/** Structurally the server's `HeldOutExample`: spans are UTF-16 offsets, `end` exclusive. */
export interface HeldOutUtterance {
  readonly text: string;
  readonly lang: string;
  readonly intent: string | null;
  readonly entities: readonly EntitySpan[];
}

/**
 * Reads a held-out file. Entity spans are found left to right: each entity's `text` is searched after
 * the end of the previous one. Problems (missing fields, a `text` that is not in the utterance) are
 * returned, and the utterance is left out.
 */
export function parseHeldOut(yamlText: string): { utterances: HeldOutUtterance[]; problems: string[] } {
  const problems: string[] = [];
  let data: unknown;
  try {
    data = yaml.load(yamlText);
  } catch (e) {
    return { utterances: [], problems: [`YAML syntax error: ${(e as Error).message}`] };
  }
  const list = Array.isArray(data) ? data : (data as Record<string, unknown> | null)?.['utterances'];
  if (!Array.isArray(list)) return { utterances: [], problems: ["expected a list under 'utterances'"] };
  const utterances: HeldOutUtterance[] = [];
  list.forEach((item: unknown, i) => {
    const u = item as Record<string, unknown>;
    const where = `utterance ${i + 1}`;
    if (typeof u?.['text'] !== 'string' || u['text'].trim() === '') {
      problems.push(`${where}: no text`);
      return;
    }
    if (typeof u['lang'] !== 'string') {
      problems.push(`${where}: no lang`);
      return;
    }
    if (u['intent'] !== null && typeof u['intent'] !== 'string') {
      problems.push(`${where}: intent must be a name or null`);
      return;
    }
    const text = u['text'];
    const raw = u['entities'] ?? [];
    if (!Array.isArray(raw)) {
      problems.push(`${where}: entities must be a list`);
      return;
    }
    const entities: EntitySpan[] = [];
    let from = 0;
    for (const e of raw as Array<Record<string, unknown>>) {
      if (typeof e?.['entity'] !== 'string' || typeof e['value'] !== 'string' || typeof e['text'] !== 'string') {
        problems.push(`${where}: an entity needs entity, value and text`);
        return;
      }
      const start = text.indexOf(e['text'], from);
      if (start < 0) {
        problems.push(`${where}: '${e['text']}' does not occur in '${text}' (after offset ${from})`);
        return;
      }
      from = start + e['text'].length;
      entities.push({ entity: e['entity'], value: e['value'], start, end: from });
    }
    utterances.push({ text, lang: u['lang'], intent: (u['intent'] as string | null) ?? null, entities });
  });
  return { utterances, problems };
}
